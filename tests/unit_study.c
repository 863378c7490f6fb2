/* unit_study.c - what sens, mc and doe stand on: par_run gives
 * the same results in item order for 1 to 8 threads and stops at a prefix
 * when its poll says so; the counter's numbers are uniform and the same for
 * (seed, sample, coordinate) however they are asked; the inverse normal to
 * 1.15e-9; statistics, percentiles, ranks with ties and Spearman's rank
 * correlation against hand figures; a moved coordinate of an axle moves its
 * mirror; the quantities of the paper's vehicle (paper example, 4, 6). */
#include "check.h"
#include "lua_vehicle.h"
#include "parallel.h"
#include "quantities.h"
#include "study.h"

#include <math.h>
#include <stdlib.h>
#include <time.h>

struct squares {
	double *out;
	int *worker_seen;
	int wait_other;  /* item 0 waits until a worker other than the first has run one */
	int other_ran;
};

static void square(void *ctx, int i, int w)
{
	struct squares *s = ctx;
	double x = i;
	/* the first item waits (a bounded poll, 10 s at most) until another
	 * worker has run one, when there is another: that a second worker
	 * takes items never depends on how fast the first one is */
	if (w > 0)
		__atomic_store_n(&s->other_ran, 1, __ATOMIC_RELEASE);
	if (i == 0 && s->wait_other)
		for (int k = 0; k < 10000 && !__atomic_load_n(&s->other_ran, __ATOMIC_ACQUIRE); k++)
			nanosleep(&(struct timespec){ 0, 1000000 }, NULL);
	for (int k = 0; k < 200; k++) /* a little work, so that threads overlap */
		x = x * 0.5 + i * 0.5;
	s->out[i] = x * x + 1e-3 * i;
	s->worker_seen[w] = 1;
}

static int stop_at(void *ctx, int prefix, int done)
{
	(void)done;
	return prefix >= *(int *)ctx;
}

int main(void)
{
	struct vehicle paper;
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		return 1;
	}

	TEST("par_run: the same results in item order for 1 to 8 threads") {
		enum { N = 5000 };
		static double ref[N], got[N];
		int seen[8] = { 0 };
		struct squares s = { ref, seen, 0, 0 };
		struct par_run r = { .n = N, .nthreads = 1, .job = square, .ctx = &s };
		CHECK(par_run(&r) == N);
		for (int t = 2; t <= 8; t++) {
			s.out = got;
			memset(got, 0, sizeof got);
			r.nthreads = t;
			s.wait_other = 1;
			s.other_ran = 0;
			CHECK(par_run(&r) == N);
			CHECK(!memcmp(got, ref, sizeof got));
		}
		CHECK(seen[1]); /* a second worker ran items */
	}

	TEST("par_run: a poll that stops keeps a finished prefix") {
		enum { N = 20000 };
		static double out[N];
		int seen[4] = { 0 }, at = 3000;
		struct squares s = { out, seen, 0, 0 };
		for (int t = 1; t <= 3; t++) {
			struct par_run r = { .n = N, .nthreads = t, .chunk = 50, .job = square, .ctx = &s, .poll = stop_at,
				.poll_ctx = &at };
			int p;
			for (int i = 0; i < N; i++)
				out[i] = -1;
			p = par_run(&r);
			/* one thread stops at the chunk that reaches the prefix; threads
			 * stop as soon as the calling thread sees it (all may be done) */
			CHECK(t == 1 ? p == at : p >= at);
			for (int i = 0; i < p; i++)
				CHECK(out[i] >= 0);
		}
	}

	TEST("par_shard: contiguous shares that cover the items once") {
		long first, last, next = 0;
		for (int k = 1; k <= 7; k++) {
			par_shard(100, k, 7, &first, &last);
			CHECK(first == next && last >= first && last - first >= 14 && last - first <= 15);
			next = last;
		}
		CHECK(next == 100);
		par_shard(2, 2, 3, &first, &last);
		CHECK(first == 0 && last == 1);
	}

	TEST("study_uniform: in (0, 1), mean 1/2, variance 1/12, a function of (seed, sample, coordinate)") {
		double s = 0, ss = 0;
		int n = 200000;
		for (int i = 0; i < n; i++) {
			double u = study_uniform(7, (uint64_t)i, 3);
			CHECK(u > 0 && u < 1);
			s += u;
			ss += (u - 0.5) * (u - 0.5);
		}
		CHECK_NEAR(s / n, 0.5, 3e-3);
		CHECK_NEAR(ss / n, 1.0 / 12, 1e-3);
		CHECK(study_uniform(7, 11, 3) == study_uniform(7, 11, 3));
		CHECK(study_uniform(7, 11, 3) != study_uniform(8, 11, 3));
		CHECK(study_uniform(7, 11, 3) != study_uniform(7, 12, 3));
		CHECK(study_uniform(7, 11, 3) != study_uniform(7, 11, 4));
	}

	TEST("study_norminv: the quantile to 1.15e-9 relative (Acklam), over the whole range") {
		double ps[] = { 1e-12, 1e-6, 0.001, 0.02, 0.02425, 0.1, 0.3, 0.7, 0.975, 0.999, 1 - 1e-9 };
		for (size_t i = 0; i < sizeof ps / sizeof ps[0]; i++) {
			double x = study_norminv(ps[i]), t = x;
			/* the exact quantile: Newton on erfc from x */
			for (int k = 0; k < 4; k++)
				t -= (0.5 * erfc(-t / M_SQRT2) - ps[i]) * sqrt(2 * M_PI) * exp(t * t / 2);
			CHECK(fabs(x - t) <= 1.2e-9 * fabs(t));
		}
		CHECK(study_norminv(0.5) == 0);
	}

	TEST("study_deviation: normal tol = 3 sigma, uniform on +-tol, 0 for tol 0, rounded to 1e-6 mm") {
		double s = 0, ss = 0, mx = 0;
		int n = 100000;
		for (int i = 0; i < n; i++) {
			double d = study_deviation(STUDY_NORMAL, 0.6, 1, (uint64_t)i, 0), u;
			s += d;
			ss += d * d;
			CHECK(fabs(d * 1e6 - round(d * 1e6)) < 1e-6);
			u = study_deviation(STUDY_UNIFORM, 0.6, 1, (uint64_t)i, 1);
			CHECK(fabs(u) <= 0.6);
			mx = fmax(mx, fabs(u));
			CHECK(study_deviation(STUDY_NORMAL, 0, 1, (uint64_t)i, 2) == 0);
		}
		CHECK_NEAR(s / n, 0, 3e-3);
		CHECK_NEAR(sqrt(ss / n), 0.2, 2e-3);
		CHECK(mx > 0.599);
	}

	TEST("study_stats: mean, sd, percentiles (linear between order statistics), NaN left out") {
		double x[101];
		struct study_stats S;
		for (int i = 0; i < 100; i++)
			x[i] = 100 - i; /* 100 .. 1 */
		x[100] = NAN;
		study_stats(x, 101, &S);
		CHECK(S.n == 100);
		CHECK_NEAR(S.mean, 50.5, 1e-12);
		CHECK_NEAR(S.sd, sqrt(100.0 * 101 / 12), 1e-12); /* of 1..100 with n - 1 */
		CHECK_NEAR(S.p[0], 1.99, 1e-12);
		CHECK_NEAR(S.p[1], 5.95, 1e-12);
		CHECK_NEAR(S.p[2], 50.5, 1e-12);
		CHECK_NEAR(S.p[3], 95.05, 1e-12);
		CHECK_NEAR(S.p[4], 99.01, 1e-12);
		CHECK(S.min == 1 && S.max == 100);
		for (int i = 0; i < 10; i++)
			x[i] = 0.1 + 0.2;
		study_stats(x, 10, &S);
		CHECK(S.sd == 0 && S.mean == x[0]);
	}

	TEST("study_stats: values near the largest double (their differences overflow) have finite statistics") {
		const double x[] = { 1.7e308, -1.7e308, 9e307, -5e307, 1.2e308 };
		long double mean = 0, ss = 0;
		struct study_stats S;
		/* the figures in long double, whose range holds the sums */
		for (int i = 0; i < 5; i++)
			mean += x[i];
		mean /= 5;
		for (int i = 0; i < 5; i++)
			ss += ((long double)x[i] - mean) * ((long double)x[i] - mean);
		study_stats(x, 5, &S);
		CHECK(S.n == 5);
		CHECK(isfinite(S.mean) && isfinite(S.sd));
		CHECK_NEAR(S.mean / 1e307, (double)(mean / 1e307L), 1e-12);
		CHECK_NEAR(S.sd / 1e307, (double)(sqrtl(ss / 4) / 1e307L), 1e-12);
		CHECK(S.min == -1.7e308 && S.max == 1.7e308);
		/* sorted: -1.7e308 -5e307 9e307 1.2e308 1.7e308; p50 the middle one,
		 * p1 and p5 0.04 and 0.2 of the way from the first to the second */
		CHECK(S.p[2] == 9e307);
		CHECK_NEAR(S.p[0] / 1e307, -17 + 0.04 * (-5 + 17), 1e-12);
		CHECK_NEAR(S.p[1] / 1e307, -17 + 0.2 * (-5 + 17), 1e-12);
		CHECK(isfinite(S.p[4]) && S.p[4] <= 1.7e308);
	}

	TEST("study_ranks, study_rank_corr: ties share their mean rank; monotone gives +-1") {
		double x[] = { 3, 1, 4, 1, 5, NAN, 9 }, r[7], y[7], ry[7];
		int scratch[7];
		CHECK(study_ranks(x, 7, r, scratch) == 6);
		CHECK(r[0] == 3 && r[1] == 1.5 && r[3] == 1.5 && r[2] == 4 && r[4] == 5 && isnan(r[5]) && r[6] == 6);
		for (int i = 0; i < 7; i++)
			y[i] = -exp(x[i]);
		study_ranks(y, 7, ry, scratch);
		CHECK_NEAR(study_rank_corr(r, ry, 7), -1, 1e-12);
		CHECK_NEAR(study_rank_corr(r, r, 7), 1, 1e-12);
		for (int i = 0; i < 7; i++)
			y[i] = 2;
		study_ranks(y, 7, ry, scratch);
		CHECK(study_rank_corr(r, ry, 7) == 0); /* a constant column */
	}

	TEST("study_move: an axle's coordinate moves the right corner as the mirror") {
		struct study_coord c = { { KS_FL, KS_FR }, 2, 2, 1, 0 }; /* front N3 y */
		struct vehicle v;
		double d = 1.5;
		char name[64], key[64];
		CHECK(study_apply(&paper, &c, &d, 1, &v, &err) == KS_OK);
		CHECK(v.corner[KS_FL].pt[2][1] == paper.corner[KS_FL].pt[2][1] + 1.5);
		CHECK(v.corner[KS_FR].pt[2][1] == paper.corner[KS_FR].pt[2][1] - 1.5);
		CHECK(v.corner[KS_FR].pt[2][0] == paper.corner[KS_FR].pt[2][0]);
		CHECK(!strcmp(study_point_name(&paper, &c, name, sizeof name), "front.N3"));
		CHECK(!strcmp(study_coord_key(&paper, &c, "d_", key, sizeof key), "d_front_N3_y_mm"));
	}

	TEST("qty_eval: roll 3.0526 deg (cornering table), K FL 22.187 N/mm (paper example), caster 3.4807 deg (wheel geometry) at once") {
		int q[] = { qty_find("roll"), qty_find("K_FL"), qty_find("caster_FL"), qty_find("rc_height_front"),
			qty_find("kpi_FL") };
		double out[5];
		struct qty_case c = { 3.0, LOAD_PAPER, 0 };
		CHECK(qty_eval(&paper, &c, q, 5, out, NULL, &err) == KS_OK);
		CHECK_NEAR(out[0], 3.0526, 5e-5);
		CHECK_NEAR(out[1], 22.187, 5e-4);
		CHECK_NEAR(out[2], 3.4807, 5e-5);
		CHECK_NEAR(out[3], 50.16, 5e-3);
		CHECK_NEAR(out[4], 8.4672, 5e-5);
		CHECK(qty_find("nothing") == -1);
		for (int i = 0; i < qty_count; i++)
			CHECK(!strcmp(qty_names[i], qty_table[i].name) && qty_find(qty_names[i]) == i);
	}
	return check_report();
}
