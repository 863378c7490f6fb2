/* bench_opt.c - opt strut: time and evaluations to the global optimum of
 * each axle (max K, eq. 36) and of the min-roll objective, on one core.
 * Prints figures; asserts nothing about time. */
#include "bench.h"
#include "lua_vehicle.h"
#include "optimize.h"

#include <math.h>
#include <stdlib.h>

int main(void)
{
	static struct vehicle v;
	static struct opt_roll_result rr;
	static const double table6_K[KS_NAXLES] = { 29.19, 32.87 }; /* the paper's Table 6, K after (N/mm) */
	struct ks_err err;
	int use[KS_NAXLES] = { 1, 1 };
	double t0, t;
	int n;

	if (vfile_load("vehicles/zhou2020.lua", &v, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	for (int a = 0; a < KS_NAXLES; a++) {
		struct opt_k_result r;
		char name[96];
		double tmin = INFINITY;
		n = 50;
		t0 = bench_now();
		for (int i = 0; i < n; i++) {
			double t1 = bench_now();
			if (opt_strut_K(&v, a, NULL, &r, &err)) {
				fprintf(stderr, "%s\n", err.msg);
				return 1;
			}
			t1 = bench_now() - t1;
			tmin = t1 < tmin ? t1 : tmin;
		}
		t = (bench_now() - t0) / n;
		snprintf(name, sizeof name, "opt strut %s: %d evals, K %.3f%s", ks_axle_names[a], r.evaluations,
			r.a.K_after, fabs(r.a.K_after - table6_K[a]) <= 0.01 ?
			" (as man/guide/optimisation.md)" : " (NOT as man/guide/optimisation.md)");
		bench_report(name, t * 1e3, "ms", "20 ms");
		snprintf(name, sizeof name, "opt strut %s, fastest of %d", ks_axle_names[a], n);
		bench_report(name, tmin * 1e3, "ms", "20 ms");
	}
	n = 5;
	t0 = bench_now();
	for (int i = 0; i < n; i++)
		if (opt_strut_roll(&v, use, 3.0, LOAD_PAPER, NULL, &rr, &err)) {
			fprintf(stderr, "%s\n", err.msg);
			return 1;
		}
	t = (bench_now() - t0) / n;
	{
		char name[128];
		snprintf(name, sizeof name, "opt both objective=roll 3: %d+%d evals %.4f deg",
			rr.evaluations, rr.evaluations_K, rr.best.roll * 180 / M_PI);
		bench_report(name, t * 1e3, "ms", "-");
	}
	return 0;
}
