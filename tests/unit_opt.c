/* unit_opt.c - strut-mount optimisation, number for number: the gradient of
 * K (eq. 36) against finite differences, the optima of Table 6 as verified
 * in man/guide/optimisation.md, the cornering with both optima applied, the
 * min-roll objective, boxes refused, interruption, and the `opt` command
 * itself (apply, undo, progress, the model left alone). */
#include "box_sample.h"
#include "check.h"
#include "commands.h"
#include "lua_vehicle.h"
#include "optimize.h"
#include "steering.h"

#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

static struct vehicle paper;

static void load_paper(void)
{
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		exit(1);
	}
}

/* field by field, to the bit (no padding compared) */
static int same_corner(const struct corner *a, const struct corner *b)
{
	if (a->kind != b->kind || a->ks != b->ks || a->spring_off != b->spring_off)
		return 0;
	for (int p = 0; p < SUSP_MAXPTS; p++)
		if (memcmp(a->pt[p], b->pt[p], sizeof(vec3)))
			return 0;
	return 1;
}

static int same_vehicle(const struct vehicle *a, const struct vehicle *b)
{
	if (strcmp(a->name, b->name) || a->mass != b->mass || memcmp(a->cg, b->cg, sizeof(vec3)))
		return 0;
	for (int i = 0; i < KS_NCORNERS; i++)
		if (!same_corner(&a->corner[i], &b->corner[i]))
			return 0;
	for (int x = 0; x < KS_NAXLES; x++)
		if (a->box[x].set != b->box[x].set || memcmp(a->box[x].lo, b->box[x].lo, sizeof a->box[x].lo) ||
		    memcmp(a->box[x].hi, b->box[x].hi, sizeof a->box[x].hi))
			return 0;
	return 1;
}

static void kfun(int axle, struct opt_kfun *f)
{
	struct ks_err err;
	if (opt_kfun_init(&paper.corner[2 * axle], f, &err)) {
		printf("opt_kfun_init: %s\n", err.msg);
		exit(1);
	}
}

static void test_gradient(void)
{
	TEST("eq. 36: K at the design mounts is the corner's K of paper example (22.187, 21.210)") {
		struct opt_kfun f;
		double ratio;
		kfun(KS_FRONT, &f);
		CHECK_NEAR(opt_kfun_eval(&f, paper.corner[KS_FL].pt[1], paper.corner[KS_FL].pt[2], NULL, &ratio), 22.187, 0.0005);
		CHECK_NEAR(ratio, 0.8600, 0.00005);
		kfun(KS_REAR, &f);
		CHECK_NEAR(opt_kfun_eval(&f, paper.corner[KS_RL].pt[1], paper.corner[KS_RL].pt[2], NULL, &ratio), 21.210, 0.0005);
		CHECK_NEAR(ratio, 0.8408, 0.00005);
	}
	TEST("eq. 36: K from s.(v + w x N1) equals ks((r_s.S_H)/(r_H.S_H))^2 of susp_kinematics at moved mounts") {
		unsigned seed = 7;
		for (int axle = 0; axle < KS_NAXLES; axle++) {
			struct opt_kfun f;
			kfun(axle, &f);
			for (int i = 0; i < 20; i++) {
				double x[6];
				struct vehicle v;
				struct vehicle_config cfg;
				struct vehicle_kin k;
				struct ks_err err;
				box_point(&paper.box[axle], &seed, x);
				opt_apply(&paper, axle, x, x + 3, &v);
				veh_config_design(&cfg);
				CHECK(veh_kinematics(&v, &cfg, &k, &err) == KS_OK);
				CHECK_NEAR(opt_kfun_eval(&f, x, x + 3, NULL, NULL), k.c[2 * axle].K, 1e-9);
				CHECK_NEAR(k.c[2 * axle + 1].K, k.c[2 * axle].K, 1e-9); /* the mirrored side */
			}
		}
	}
	TEST("eq. 36: the derived gradient of K agrees with central differences (both axles, 40 points)") {
		double worst = 0, w;
		for (int axle = 0; axle < KS_NAXLES; axle++) {
			struct opt_kfun f;
			kfun(axle, &f);
			CHECK(kgrad_check(&f, &paper.box[axle], 12345u + (unsigned)axle, 20, &w) == 0);
			worst = fmax(worst, w);
		}
		printf("     largest |analytic - central difference| = %.3g N/mm per mm\n", worst);
	}
}

struct table6_row {
	const char *name;
	int axle;
	double N1[3], N3[3], K_before, K_after, gain_pct;
	const char *bounds;
};

static const struct table6_row table6[2] = {
	{ "front", KS_FRONT, { 1490, 625.37, 205 }, { 1509.42, 570, 822 }, 22.19, 29.19, 31.55,
	  "N1.x=max N1.z=min N3.y=max N3.z=max" },
	{ "rear", KS_REAR, { -1406.2, 678.68, 211 }, { -1605.0, 615, 933 }, 21.21, 32.87, 54.97,
	  "N1.x=min N1.z=min N3.y=max N3.z=max" },
};

static struct opt_k_result best[KS_NAXLES];

static void test_table6(void)
{
	for (int i = 0; i < 2; i++) {
		const struct table6_row *t = &table6[i];
		char name[128];
		snprintf(name, sizeof name, "Table 6 / optimisation table %s: N1, N3 within 0.5 mm, K %.2f -> %.2f within 0.01",
			t->name, t->K_before, t->K_after);
		TEST(name) {
			struct ks_err err;
			struct opt_k_result *r = &best[t->axle];
			char b[160];
			CHECK(opt_strut_K(&paper, t->axle, NULL, r, &err) == KS_OK);
			CHECK_VEC_DIGITS(r->a.N1, t->N1, 3, 0.5);
			CHECK_VEC_DIGITS(r->a.N3, t->N3, 3, 0.5);
			CHECK_NEAR(r->a.K_before, t->K_before, 0.005);
			CHECK_NEAR(r->a.K_after, t->K_after, 0.01);
			CHECK(r->evaluations > 0 && r->starts == 73);
			opt_bounds_text(&r->a, b, sizeof b);
			CHECK(!strcmp(b, t->bounds));
			printf("     K %.4f -> %.4f (%+.3f %%) at N1 (%.3f, %.3f, %.3f) N3 (%.3f, %.3f, %.3f), %d evaluations\n",
				r->a.K_before, r->a.K_after, r->a.gain_pct, r->a.N1[0], r->a.N1[1], r->a.N1[2],
				r->a.N3[0], r->a.N3[1], r->a.N3[2], r->evaluations);
		}
		snprintf(name, sizeof name, "Table 6 / optimisation table %s: gain +%.2f %% (from K to 2 decimals; exact within 0.05)",
			t->name, t->gain_pct);
		TEST(name) {
			const struct opt_axle *a = &best[t->axle].a;
			double rounded = 100 * (round(a->K_after * 100) / round(a->K_before * 100) - 1);
			CHECK_NEAR(rounded, t->gain_pct, 0.005);
			CHECK_NEAR(a->gain_pct, t->gain_pct, 0.05);
		}
		snprintf(name, sizeof name, "Table 6 %s: global - 200000 random mounts in the box find no larger K", t->name);
		TEST(name) {
			struct opt_kfun f;
			unsigned seed = 99 + (unsigned)i;
			double top = 0;
			kfun(t->axle, &f);
			for (int k = 0; k < 200000; k++) {
				double x[6], K;
				box_point(&paper.box[t->axle], &seed, x);
				K = opt_kfun_eval(&f, x, x + 3, NULL, NULL);
				if (K > top)
					top = K;
			}
			CHECK(top <= best[t->axle].a.K_after + 1e-9);
			printf("     best random K %.4f <= %.4f\n", top, best[t->axle].a.K_after);
		}
		snprintf(name, sizeof name, "Table 6 %s: the optimum satisfies the bound-constrained optimality (KKT) conditions",
			t->name);
		TEST(name) {
			struct opt_kfun f;
			const struct opt_axle *a = &best[t->axle].a;
			double g[6];
			kfun(t->axle, &f);
			opt_kfun_eval(&f, a->N1, a->N3, g, NULL);
			for (int j = 0; j < 6; j++) {
				int on = a->on_bound[j / 3][j % 3];
				if (on == 0)
					CHECK_NEAR(g[j], 0, 1e-6);     /* stationary inside */
				else
					CHECK(g[j] * on > 0);          /* pushing against the bound it sits on */
			}
		}
	}
	TEST("opt_apply: both sides take the optimum, the right mirrored (y -> -y); nothing else moves") {
		struct vehicle v;
		opt_apply(&paper, KS_FRONT, best[0].a.N1, best[0].a.N3, &v);
		CHECK_VEC_DIGITS(v.corner[KS_FL].pt[1], best[0].a.N1, 3, 0);
		CHECK_VEC_DIGITS(v.corner[KS_FL].pt[2], best[0].a.N3, 3, 0);
		CHECK_NEAR(v.corner[KS_FR].pt[1][1], -best[0].a.N1[1], 0);
		CHECK_NEAR(v.corner[KS_FR].pt[2][1], -best[0].a.N3[1], 0);
		CHECK_NEAR(v.corner[KS_FR].pt[2][0], best[0].a.N3[0], 0);
		CHECK(same_corner(&v.corner[KS_RL], &paper.corner[KS_RL]) && same_corner(&v.corner[KS_RR], &paper.corner[KS_RR]));
		for (int p = 0; p < SUSP_MAXPTS; p++)
			if (p != 1 && p != 2)
				CHECK(!memcmp(v.corner[KS_FL].pt[p], paper.corner[KS_FL].pt[p], sizeof(vec3)));
	}
}

/* An independent reference: NLopt's LD_MMA (another algorithm) from n
 * random starts, in mm. */
static double ref_objective(unsigned n, const double *x, double *grad, void *data)
{
	(void)n;
	return opt_kfun_eval(data, x, x + 3, grad, NULL);
}

static double reference_max(const struct opt_kfun *f, const struct strut_box *b, int n, unsigned seed)
{
	nlopt_opt opt = nlopt_create(NLOPT_LD_MMA, 6);
	double lb[6], ub[6], top = 0;
	for (int j = 0; j < 6; j++) {
		lb[j] = b->lo[j / 3][j % 3];
		ub[j] = b->hi[j / 3][j % 3];
	}
	nlopt_set_lower_bounds(opt, lb);
	nlopt_set_upper_bounds(opt, ub);
	nlopt_set_max_objective(opt, ref_objective, (void *)f);
	nlopt_set_xtol_abs1(opt, 1e-7);
	nlopt_set_maxeval(opt, 2000);
	for (int i = 0; i < n; i++) {
		double x[6], K;
		box_point(b, &seed, x);
		if (nlopt_optimize(opt, x, &K) > 0 && K > top)
			top = K;
	}
	nlopt_destroy(opt);
	return top;
}

static void test_global(void)
{
	for (int axle = 0; axle < KS_NAXLES; axle++) {
		char name[160];
		snprintf(name, sizeof name, "global, %s: 300 runs of LD_MMA from random starts find no stiffer mount "
			"(Table 5 box and 12 random sub-boxes)", ks_axle_names[axle]);
		TEST(name) {
			struct opt_kfun f;
			unsigned seed = 2024 + (unsigned)axle;
			double worst = -1;
			kfun(axle, &f);
			for (int k = 0; k <= 12; k++) {
				struct vehicle v = paper;
				struct strut_box *b = &v.box[axle];
				struct opt_k_result r;
				struct ks_err err;
				double ref;
				if (k > 0) /* a random sub-box of Table 5's */
					for (int j = 0; j < 2; j++)
						for (int a = 0; a < 3; a++) {
							double lo = paper.box[axle].lo[j][a], w = paper.box[axle].hi[j][a] - lo;
							double u1 = rnd(&seed), u2 = rnd(&seed);
							b->lo[j][a] = lo + w * fmin(u1, u2);
							b->hi[j][a] = lo + w * fmax(u1, u2);
						}
				CHECK(opt_strut_K(&v, axle, NULL, &r, &err) == KS_OK);
				ref = reference_max(&f, b, 300, seed);
				CHECK(r.a.K_after >= ref - 1e-6);
				if (ref - r.a.K_after > worst)
					worst = ref - r.a.K_after;
			}
			printf("     largest (reference - opt strut) K = %.3g N/mm\n", worst);
		}
	}
}

static void both_optima(struct vehicle *v)
{
	opt_apply(&paper, KS_FRONT, best[0].a.N1, best[0].a.N3, v);
	opt_apply(v, KS_REAR, best[1].a.N1, best[1].a.N3, v);
}

static void test_cornering(void)
{
	struct cornering *c = malloc(sizeof *c);
	struct ks_err err;
	struct vehicle v;
	both_optima(&v);
	TEST("optimisation table: both optima, corner 3.0 model paper, four springs: roll 2.133 deg, pitch -0.017 deg") {
		CHECK(corn_solve(&v, 3.0, LOAD_PAPER, c, &err) == KS_OK);
		CHECK_NEAR(c->final.roll * DEG, 2.133, 0.0005);
		CHECK_NEAR(c->final.pitch * DEG, -0.017, 0.0005);
	}
	TEST("optimisation table: both optima, RR spring off: roll 4.363 deg, pitch -1.212 deg, CG (-18.98, -68.47, 867.60)") {
		static const double cg[3] = { -18.98, -68.47, 867.60 };
		v.corner[KS_RR].spring_off = 1;
		CHECK(corn_solve(&v, 3.0, LOAD_PAPER, c, &err) == KS_OK);
		CHECK_NEAR(c->final.roll * DEG, 4.363, 0.0005);
		CHECK_NEAR(c->final.pitch * DEG, -1.212, 0.0005);
		CHECK_VEC_DIGITS(c->final.cg, cg, 3, 0.005);
	}
	free(c);
}

static int polls_left;
static int stop_after(void *ctx, double fraction, const char *what)
{
	(void)ctx;
	CHECK(fraction >= 0 && fraction <= 1);
	CHECK(what && !strstr(what, "opt strut") && !strstr(what, "objective=")); /* the model's words */
	return --polls_left < 0;
}

static void test_roll(void)
{
	static struct opt_roll_result r;
	struct ks_err err;
	int use[2] = { 1, 1 };
	TEST("objective=roll at AY 3: the min-roll mounts roll no more than the max-K ones (2.133 deg), inside the boxes") {
		CHECK(opt_strut_roll(&paper, use, 3.0, LOAD_PAPER, NULL, &r, &err) == KS_OK);
		CHECK_NEAR(r.before.roll * DEG, 3.053, 0.0005);
		CHECK_NEAR(r.max_K.roll * DEG, 2.133, 0.0005);
		CHECK_NEAR(r.max_K.pitch * DEG, -0.017, 0.0005);
		CHECK_NEAR(r.max_K.K[0], best[0].a.K_after, 1e-9);
		CHECK_NEAR(r.max_K.K[1], best[1].a.K_after, 1e-9);
		CHECK(r.best.roll <= r.max_K.roll + 1e-12);
		CHECK(r.best.roll > 0);
		CHECK(r.evaluations > 2);
		for (int a = 0; a < 2; a++) {
			CHECK_NEAR(r.a[a].K_after, r.best.K[a], 1e-9);
			for (int k = 0; k < 3; k++) {
				CHECK(r.a[a].N1[k] >= paper.box[a].lo[0][k] && r.a[a].N1[k] <= paper.box[a].hi[0][k]);
				CHECK(r.a[a].N3[k] >= paper.box[a].lo[1][k] && r.a[a].N3[k] <= paper.box[a].hi[1][k]);
			}
		}
		printf("     roll %.4f -> max-K %.4f -> min-roll %.4f deg (pitch %.4f), K %.3f/%.3f, %d cornering solves\n",
			r.before.roll * DEG, r.max_K.roll * DEG, r.best.roll * DEG, r.best.pitch * DEG, r.best.K[0], r.best.K[1],
			r.evaluations);
	}
	TEST("objective=roll: a local minimum - moving any coordinate 1 mm inside the box raises the roll") {
		struct cornering *c = malloc(sizeof *c);
		struct vehicle v0, v;
		opt_apply(&paper, KS_FRONT, r.a[0].N1, r.a[0].N3, &v0);
		opt_apply(&v0, KS_REAR, r.a[1].N1, r.a[1].N3, &v0);
		for (int a = 0; a < 2; a++)
			for (int j = 0; j < 6; j++)
				for (int sgn = -1; sgn <= 1; sgn += 2) {
					double x[6];
					memcpy(x, r.a[a].N1, sizeof(vec3));
					memcpy(x + 3, r.a[a].N3, sizeof(vec3));
					x[j] += sgn;
					if (x[j] < paper.box[a].lo[j / 3][j % 3] || x[j] > paper.box[a].hi[j / 3][j % 3])
						continue;
					opt_apply(&v0, a, x, x + 3, &v);
					CHECK(corn_solve(&v, 3.0, LOAD_PAPER, c, &err) == KS_OK);
					CHECK(c->final.roll >= r.best.roll - 1e-9);
				}
		free(c);
	}
	TEST("objective=roll over the front mounts only leaves the rear as it is") {
		static struct opt_roll_result f;
		int front[2] = { 1, 0 };
		CHECK(opt_strut_roll(&paper, front, 3.0, LOAD_PAPER, NULL, &f, &err) == KS_OK);
		CHECK_NEAR(f.best.K[1], 21.2105, 0.0001);
		CHECK_VEC_DIGITS(f.best.N1[1], paper.corner[KS_RL].pt[1], 3, 0);
		CHECK(f.best.roll < f.before.roll);
		CHECK(f.best.roll <= f.max_K.roll + 1e-12);
	}
	TEST("interrupted runs fail with KS_EINTR and a message (max K and min roll)") {
		struct opt_k_result k;
		struct opt_monitor mon = { stop_after, NULL };
		polls_left = 3;
		CHECK(opt_strut_K(&paper, KS_FRONT, &mon, &k, &err) == KS_EINTR);
		/* the core's words are the model's (the command adds "opt strut front") */
		CHECK(!strncmp(err.msg, "front axle: interrupted after ", 30) && !strstr(err.msg, "opt"));
		polls_left = 10;
		CHECK(opt_strut_roll(&paper, use, 3.0, LOAD_PAPER, &mon, &r, &err) == KS_EINTR);
		CHECK(!strncmp(err.msg, "min roll: interrupted after ", 28) && strstr(err.msg, "cornering solves") &&
		      !strstr(err.msg, "opt") && !strstr(err.msg, "objective"));
	}
}

static void test_boxes(void)
{
	struct ks_err err;
	TEST("boxes refused: none, NaN, min > max, N1 and N3 able to coincide - naming axle, joint and axis") {
		struct strut_box b = paper.box[KS_FRONT];
		struct vehicle v = paper;
		struct opt_k_result k;
		CHECK(veh_box_check(&b, KS_FRONT, &err) == KS_OK);
		v.box[KS_FRONT].set = 0;
		CHECK(opt_strut_K(&v, KS_FRONT, NULL, &k, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "front: the vehicle gives no strut box for this axle") != NULL);
		b = paper.box[KS_FRONT];
		b.hi[0][0] = 1e300;
		CHECK(veh_box_check(&b, KS_FRONT, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "front: strut_box.N1: axis x: [1190, 1e+300] mm is out of range") != NULL);
		b = paper.box[KS_REAR];
		b.hi[1][2] = NAN;
		CHECK(veh_box_check(&b, KS_REAR, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "rear: strut_box.N3: axis z: min and max must be finite") != NULL);
		b = paper.box[KS_FRONT];
		b.lo[0][1] = 900;
		CHECK(veh_box_check(&b, KS_FRONT, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "front: strut_box.N1: axis y: min 900 > max 800") != NULL);
		b = paper.box[KS_FRONT];
		b.lo[1][2] = 300;            /* N3 z [300, 822] meets N1 z [205, 355]; x and y already meet */
		CHECK(veh_box_check(&b, KS_FRONT, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "front: strut_box: the boxes of N1 and N3 overlap on every axis") != NULL);
		CHECK(strstr(err.msg, "z [205, 355] and [300, 822]") != NULL);
	}
	TEST("opt strut on a refused box or a spring off leaves the answer unset and says why") {
		struct vehicle v = paper;
		struct opt_k_result k;
		v.box[KS_REAR].set = 0;
		CHECK(opt_strut_K(&v, KS_REAR, NULL, &k, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "rear:") != NULL);
		v = paper;
		v.corner[KS_FL].spring_off = 1;
		CHECK(opt_strut_K(&v, KS_FRONT, NULL, &k, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "FL spring is off") != NULL);
	}
	TEST("a box that excludes the current mounts still works: the optimum lies in it") {
		struct vehicle v = paper;
		struct opt_k_result k;
		struct opt_kfun f;
		unsigned seed = 5;
		double top = 0;
		/* front N1 x in [1400, 1490] (the mount is at 1340), N3 z in [700, 822] (it is at 672) */
		v.box[KS_FRONT].lo[0][0] = 1400;
		v.box[KS_FRONT].lo[1][2] = 700;
		CHECK(opt_strut_K(&v, KS_FRONT, NULL, &k, &err) == KS_OK);
		CHECK_NEAR(k.a.K_before, 22.187, 0.0005);
		CHECK_VEC_DIGITS(k.a.N1_before, paper.corner[KS_FL].pt[1], 3, 0);
		for (int j = 0; j < 3; j++) {
			CHECK(k.a.N1[j] >= v.box[0].lo[0][j] && k.a.N1[j] <= v.box[0].hi[0][j]);
			CHECK(k.a.N3[j] >= v.box[0].lo[1][j] && k.a.N3[j] <= v.box[0].hi[1][j]);
		}
		kfun(KS_FRONT, &f);
		for (int i = 0; i < 50000; i++) {
			double x[6], K;
			box_point(&v.box[KS_FRONT], &seed, x);
			K = opt_kfun_eval(&f, x, x + 3, NULL, NULL);
			top = K > top ? K : top;
		}
		CHECK(top <= k.a.K_after + 1e-9);
		/* the paper's optimum lies in this smaller box too */
		CHECK_NEAR(k.a.K_after, 29.1917, 0.0001);
	}
}

/* ---- a steered model ---------------------------------------------------------- */

/* analyze's K of FL for the steered vehicle v with the front mounts x
 * applied (veh_config_rest, veh_kinematics); NAN if it does not close */
static double analyzed_K(const struct vehicle *v, const double x[6], double *ratio)
{
	static struct vehicle w;
	struct vehicle_config cfg;
	struct vehicle_kin k;
	opt_apply(v, KS_FRONT, x, x + 3, &w);
	if (veh_config_rest(&w, &cfg, NULL) || veh_kinematics(&w, &cfg, &k, NULL))
		return NAN;
	if (ratio)
		*ratio = k.c[KS_FL].ratio;
	return k.c[KS_FL].K;
}

/* A steered corner rests elsewhere (the carrier turned by the rack, the
 * road holding the wheel), and there its N1 has moved with the carrier or
 * the lower arm: K of any mounts must be analyze's K of the steered model
 * with those mounts applied, for the paper's front (strut on the carrier,
 * on the lower arm) and for the MacPherson front, whose steered rest moves
 * with its mounts; opt's gradient that of central differences of
 * analyze's K. */
static void test_steered(void)
{
	static const char *const files[3] = { "vehicles/zhou2020.lua", "build/tests/out/opt_arm.lua", "vehicles/macpherson.lua" };
	static const char *const field = "spring_on = \"carrier\",";
	static const double rack[2] = { 20, -30 };
	struct ks_err err;
	FILE *f = fopen("build/tests/out/opt_arm.lua", "w"), *in = fopen("vehicles/zhou2020.lua", "r");
	{
		/* the paper's vehicle with its front strut on the lower arm */
		char text[8192], *at;
		size_t n = in ? fread(text, 1, sizeof text - 1, in) : 0;
		text[n] = 0;
		at = strstr(text, field);
		CHECK(f && at);
		if (f && at)
			fprintf(f, "%.*sspring_on = \"lower_arm\",%s", (int)(at - text), text, at + strlen(field));
		if (f)
			fclose(f);
		if (in)
			fclose(in);
	}
	for (int fi = 0; fi < 3; fi++)
		for (int ri = 0; ri < 2; ri++) {
			static struct vehicle base, v;
			static struct opt_k_result r;
			struct opt_kfun kf;
			char name[320];
			unsigned seed = 31u + (unsigned)(7 * fi + ri);
			double worst = 0;
			if (vfile_load(files[fi], &base, &err) || steer_set(&base, KS_FRONT, rack[ri], &v, &err)) {
				printf("cannot load and steer %s: %s\n", files[fi], err.msg);
				exit(1);
			}
			snprintf(name, sizeof name, "opt on a steered model (%s, rack %g mm): K of 20 mounts of the box is analyze's "
				"K of the steered model with them applied (to 1e-9), the gradient at 10 of them the central "
				"differences of analyze's K, K before and after analyze's", files[fi], rack[ri]);
			TEST(name) {
				const struct corner *c = &v.corner[KS_FL];
				const struct susp_layout *L = susp_layout(c->kind);
				double x[6], ratio, want_ratio = 0;
				CHECK(c->spring_on == (fi == 1 ? SPRING_ON_LOWER_ARM : SPRING_ON_CARRIER));
				CHECK(opt_kfun_init(c, &kf, &err) == KS_OK);
				for (int j = 0; j < 3; j++) {
					x[j] = c->pt[L->strut[0]][j];
					x[3 + j] = c->pt[L->strut[1]][j];
				}
				CHECK_NEAR(opt_kfun_eval(&kf, x, x + 3, NULL, &ratio), analyzed_K(&v, x, &want_ratio), 1e-9);
				CHECK_NEAR(ratio, want_ratio, 1e-9);
				for (int i = 0; i < 20; i++) {
					double g[6];
					box_point(&v.box[KS_FRONT], &seed, x);
					CHECK_NEAR(opt_kfun_eval(&kf, x, x + 3, g, NULL), analyzed_K(&v, x, NULL), 1e-9);
					for (int j = 0; i < 10 && j < 6; j++) {
						/* (not opt's own step: a MacPherson's gradient is central differences of
						 * that K, at 1e-3 mm) */
						double xp[6], xm[6], h = 2e-3, fd;
						memcpy(xp, x, sizeof xp);
						memcpy(xm, x, sizeof xm);
						xp[j] += h;
						xm[j] -= h;
						fd = (analyzed_K(&v, xp, NULL) - analyzed_K(&v, xm, NULL)) / (2 * h);
						CHECK_NEAR(g[j], fd, 1e-6 + 1e-5 * fabs(fd));
						worst = fmax(worst, fabs(g[j] - fd));
					}
				}
				CHECK(opt_strut_K(&v, KS_FRONT, NULL, &r, &err) == KS_OK);
				for (int j = 0; j < 3; j++) {
					x[j] = c->pt[L->strut[0]][j];
					x[3 + j] = c->pt[L->strut[1]][j];
				}
				CHECK_NEAR(r.a.K_before, analyzed_K(&v, x, &want_ratio), 1e-9);
				CHECK_NEAR(r.a.ratio_before, want_ratio, 1e-9);
				memcpy(x, r.a.N1, sizeof(vec3));
				memcpy(x + 3, r.a.N3, sizeof(vec3));
				CHECK_NEAR(r.a.K_after, analyzed_K(&v, x, &want_ratio), 1e-9);
				CHECK_NEAR(r.a.ratio_after, want_ratio, 1e-9);
				CHECK(r.a.K_after > r.a.K_before);
				printf("     K %.4f -> %.4f; largest |gradient - central difference| %.3g N/mm per mm\n", r.a.K_before,
					r.a.K_after, worst);
			}
		}
	TEST("opt on the paper's model steered by 20 mm: K before is analyze's 21.906 N/mm (it was the design's N1 "
	     "against the steered S_H: 22.18)") {
		static struct vehicle v;
		static struct opt_k_result r;
		CHECK(steer_set(&paper, KS_FRONT, 20, &v, &err) == KS_OK);
		CHECK(opt_strut_K(&v, KS_FRONT, NULL, &r, &err) == KS_OK);
		CHECK_NEAR(r.a.K_before, 21.9060, 5e-5);
	}
}

/* ---- a strut that constrains the carrier (MacPherson, MacPherson) ------------ */

static void test_macpherson(void)
{
	static struct vehicle mac;
	static struct opt_k_result r;
	struct ks_err err;
	struct opt_kfun f;
	const struct strut_box *b;

	if (vfile_load("vehicles/macpherson.lua", &mac, &err)) {
		printf("cannot load vehicles/macpherson.lua: %s\n", err.msg);
		exit(1);
	}
	b = &mac.box[KS_FRONT];
	CHECK(opt_kfun_init(&mac.corner[KS_FL], &f, &err) == KS_OK);
	TEST("opt, MacPherson: K of moved mounts comes from the full kinematics (S_H moves with N1, N3)") {
		unsigned seed = 21;
		CHECK(f.full == 1);
		CHECK_NEAR(opt_kfun_eval(&f, mac.corner[KS_FL].pt[1], mac.corner[KS_FL].pt[2], NULL, NULL), 27.448, 5e-4);
		for (int i = 0; i < 20; i++) {
			double x[6];
			struct vehicle v;
			struct vehicle_config cfg;
			struct vehicle_kin k;
			box_point(b, &seed, x);
			opt_apply(&mac, KS_FRONT, x, x + 3, &v);
			veh_config_design(&cfg);
			CHECK(veh_kinematics(&v, &cfg, &k, &err) == KS_OK);
			CHECK_NEAR(opt_kfun_eval(&f, x, x + 3, NULL, NULL), k.c[KS_FL].K, 1e-9);
			CHECK_NEAR(k.c[KS_FR].K, k.c[KS_FL].K, 1e-9);
		}
	}
	TEST("opt, MacPherson: only the strut's line and N3 matter (N1 along the line leaves K alone)") {
		const double *N1 = mac.corner[KS_FL].pt[1], *N3 = mac.corner[KS_FL].pt[2];
		vec3 m;
		for (int j = 0; j < 3; j++)
			m[j] = N1[j] + 0.3 * (N3[j] - N1[j]);
		CHECK_NEAR(opt_kfun_eval(&f, m, N3, NULL, NULL), opt_kfun_eval(&f, N1, N3, NULL, NULL), 1e-9);
	}
	TEST("opt, MacPherson: a strut of zero length gives K = 0 and ratio 0, never a NaN") {
		const double *N3 = mac.corner[KS_FL].pt[2];
		double ratio = 1, g[6];
		CHECK(opt_kfun_eval(&f, N3, N3, g, &ratio) == 0 && ratio == 0);
		for (int j = 0; j < 6; j++)
			CHECK(isfinite(g[j]));
	}
	TEST("opt, MacPherson: the optimum is at least as good as the best of an 8^6 grid of the box") {
		double top = 0, x[6];
		int n = 8;
		CHECK(opt_strut_K(&mac, KS_FRONT, NULL, &r, &err) == KS_OK);
		for (long m = 0; m < 262144; m++) {
			long q = m;
			for (int j = 0; j < 6; j++, q /= n)
				x[j] = b->lo[j / 3][j % 3] + (b->hi[j / 3][j % 3] - b->lo[j / 3][j % 3]) * (double)(q % n) / (n - 1);
			top = fmax(top, opt_kfun_eval(&f, x, x + 3, NULL, NULL));
		}
		CHECK(r.a.K_after >= top);
		CHECK_NEAR(r.a.K_before, 27.448, 5e-4);
		CHECK(r.a.full_kinematics == 1 && best[KS_FRONT].a.full_kinematics == 0);
		for (int j = 0; j < 3; j++) {
			CHECK(r.a.N1[j] >= b->lo[0][j] && r.a.N1[j] <= b->hi[0][j]);
			CHECK(r.a.N3[j] >= b->lo[1][j] && r.a.N3[j] <= b->hi[1][j]);
		}
		printf("     K %.4f -> %.4f at N1 (%.3f, %.3f, %.3f) N3 (%.3f, %.3f, %.3f); best of the grid %.4f\n",
			r.a.K_before, r.a.K_after, r.a.N1[0], r.a.N1[1], r.a.N1[2], r.a.N3[0], r.a.N3[1], r.a.N3[2], top);
	}
	TEST("opt, MacPherson: the optimum is stationary inside and pushes against the bounds it sits on (KKT)") {
		double g[6];
		int inside = 0;
		opt_kfun_eval(&f, r.a.N1, r.a.N3, g, NULL);
		for (int j = 0; j < 6; j++) {
			int on = r.a.on_bound[j / 3][j % 3];
			if (on == 0) {
				inside++;
				CHECK_NEAR(g[j], 0, 1e-5);
			} else {
				CHECK(g[j] * on > 0);
			}
		}
		CHECK(inside >= 1); /* the box of vehicles/macpherson.lua has an interior optimum in N3.x */
	}
	TEST("opt, MacPherson: the applied optimum is a sound vehicle whose front K is K_after") {
		struct model m;
		struct vehicle v;
		struct vehicle_config cfg;
		struct vehicle_kin k;
		opt_apply(&mac, KS_FRONT, r.a.N1, r.a.N3, &v);
		model_init(&m);
		CHECK(model_commit(&m, &v, "opt", &err) == KS_OK);
		veh_config_design(&cfg);
		CHECK(veh_kinematics(&m.veh, &cfg, &k, &err) == KS_OK);
		CHECK_NEAR(k.c[KS_FL].K, r.a.K_after, 1e-9);
		for (int w = 0; w < SUSP_NWRENCH; w++)
			CHECK_NEAR(scr_reciprocal(k.c[KS_FL].wrench[w], k.c[KS_FL].S_H), 0, 1e-9);
		model_free(&m);
	}
	TEST("opt objective=roll, MacPherson front: the cornering roll at AY 3 is no worse than at the max-K optimum") {
		static struct opt_roll_result rr;
		int use[KS_NAXLES] = { 1, 0 };
		CHECK(opt_strut_roll(&mac, use, 3.0, LOAD_PAPER, NULL, &rr, &err) == KS_OK);
		CHECK(fabs(rr.best.roll) <= fabs(rr.max_K.roll) + 1e-12);
		CHECK(fabs(rr.max_K.roll) < fabs(rr.before.roll));
		CHECK_NEAR(rr.max_K.K[KS_FRONT], r.a.K_after, 1e-9);
	}
}

/* ---- the command -------------------------------------------------------- */

static int nprogress, progress_done;
static double last_fraction;
/* the session's progress hook: every step of the run, then the end */
static void record_progress(struct session *s, double fraction, const char *what)
{
	(void)s;
	CHECK(fraction >= last_fraction - 1e-12 || fraction == 1.0);
	CHECK(fraction >= 0 && fraction <= 1);
	last_fraction = fraction;
	if (!what) {
		CHECK(fraction == 1.0);
		progress_done = 1;
		return;
	}
	CHECK(*what);
	nprogress++;
}

static enum ks_status run(struct session *s, const char *line, struct rec **out, struct ks_err *err)
{
	return cmd_exec(s, line, out, err);
}

static void test_command(void)
{
	static struct session s;
	volatile sig_atomic_t stop = 0;
	struct ks_err err;
	struct rec *r;
	struct vehicle orig;

	memset(&s, 0, sizeof s);
	model_init(&s.model);
	TEST("opt: the paper's vehicle loads into a session") {
		CHECK(model_commit(&s.model, &paper, "load", &err) == KS_OK);
	}
	s.interrupted = &stop;
	orig = s.model.veh;

	TEST("opt strut front proposes: the record's keys and figures, the model left alone") {
		CHECK(run(&s, "opt strut front", &r, &err) == KS_OK);
		CHECK(!strcmp(rec_get(r, "axle")->str, "front"));
		CHECK_NEAR(rec_get_num(r, "K_before", 0), 22.187, 0.0005);
		CHECK_NEAR(rec_get_num(r, "K_after", 0), 29.19, 0.01);
		CHECK_NEAR(rec_get_num(r, "gain_pct", 0), 31.55, 0.05);
		CHECK_NEAR(rec_get_num(r, "N1.1", 0), 625.37, 0.5);
		CHECK_NEAR(rec_get_num(r, "N3.0", 0), 1509.42, 0.5);
		CHECK_NEAR(rec_get_num(r, "N1_before.0", 0), 1340, 0);
		CHECK_NEAR(rec_get_num(r, "N3_before.2", 0), 672, 0);
		CHECK(rec_get(r, "evaluations") && rec_get(r, "evaluations")->ival > 0);
		CHECK(rec_get(r, "applied") && rec_get(r, "applied")->ival == 0);
		CHECK(same_vehicle(&s.model.veh, &orig));
		CHECK(s.model.nundo == 0);
		rec_free(r);
	}
	TEST("opt strut both apply writes both optima (one undo step); undo restores the original mounts exactly") {
		CHECK(run(&s, "opt strut both apply", &r, &err) == KS_OK);
		CHECK(rec_get(r, "applied")->ival == 1);
		CHECK_NEAR(rec_get_num(r, "rear.K_after", 0), 32.87, 0.01);
		CHECK_NEAR(rec_get_num(r, "rear.gain_pct", 0), 54.97, 0.05);
		CHECK_NEAR(s.model.veh.corner[KS_FR].pt[1][1], -rec_get_num(r, "front.N1.1", 0), 0);
		CHECK_NEAR(s.model.veh.corner[KS_RL].pt[2][0], rec_get_num(r, "rear.N3.0", 0), 0);
		CHECK(s.model.nundo == 1);
		rec_free(r);
		CHECK(model_undo(&s.model, NULL, 0) == 0);
		CHECK(same_vehicle(&s.model.veh, &orig));
	}
	TEST("bad words get a usage message naming the accepted values; the model is unchanged") {
		static const char *const bad[][2] = {
			{ "opt strut middle", "unknown axle 'middle' (accepted: front, rear, both)" },
			{ "opt strut front objective=comfort", "unknown objective 'comfort' (accepted: K, roll)" },
			{ "opt spring front", "usage: opt strut front|rear|both" },
			{ "opt strut", "usage: opt strut front|rear|both" },
			{ "opt strut front 3 apply", "AY and model= go with objective=roll" },
			{ "opt strut both objective=roll 0 apply", "AY must not be 0" },
			{ "opt strut both objective=roll model=bogus apply", "unknown model 'bogus' (accepted: paper, linkage)" },
			{ "opt strut front wobble", "AY (m/s^2) must be a finite number, not 'wobble'" },
			{ "opt strut front 3 wobble", "one word too many ('wobble')" },
		};
		for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
			CHECK(run(&s, bad[i][0], &r, &err) == KS_EINPUT);
			CHECK(r == NULL);
			if (!strstr(err.msg, bad[i][1]))
				printf("     %s -> %s\n", bad[i][0], err.msg);
			CHECK(strstr(err.msg, bad[i][1]) != NULL);
		}
		CHECK(same_vehicle(&s.model.veh, &orig));
	}
	TEST("an axle without a strut_box: a clear message, the model unchanged") {
		s.model.veh.box[KS_REAR].set = 0;
		orig = s.model.veh;
		CHECK(run(&s, "opt strut both apply", &r, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "rear: the vehicle file gives no strut_box") != NULL);
		CHECK(same_vehicle(&s.model.veh, &orig));
		s.model.veh.box[KS_REAR] = paper.box[KS_REAR];
		orig = s.model.veh;
	}
	TEST("objective=roll apply: record beside the max-K optimum, progress shown, undo restores") {
		s.progress = record_progress;
		nprogress = 0;
		last_fraction = 0;
		CHECK(run(&s, "opt strut both objective=roll 3 apply", &r, &err) == KS_OK);
		CHECK(nprogress > 10 && progress_done);
		CHECK_NEAR(rec_get_num(r, "max_K.roll_deg", 0), 2.133, 0.0005);
		CHECK_NEAR(rec_get_num(r, "max_K.K_front", 0), 29.19, 0.01);
		CHECK_NEAR(rec_get_num(r, "max_K.K_rear", 0), 32.87, 0.01);
		CHECK(rec_get_num(r, "roll_deg", 9) <= rec_get_num(r, "max_K.roll_deg", 0) + 1e-9);
		CHECK_NEAR(rec_get_num(r, "roll_before_deg", 0), 3.053, 0.0005);
		CHECK(rec_get(r, "pitch_deg") && rec_get(r, "front.K_after") && rec_get(r, "rear.N3"));
		CHECK(rec_get(r, "applied")->ival == 1);
		CHECK_NEAR(s.model.veh.corner[KS_FL].pt[1][1], rec_get_num(r, "front.N1.1", 0), 0);
		rec_free(r);
		CHECK(model_undo(&s.model, NULL, 0) == 0);
		CHECK(same_vehicle(&s.model.veh, &orig));
		s.progress = NULL;
	}
	TEST("Ctrl-C during opt strut ... apply: KS_EINTR, a message, the model unchanged") {
		stop = 1;
		CHECK(run(&s, "opt strut both objective=roll 3 apply", &r, &err) == KS_EINTR);
		CHECK(strstr(err.msg, "interrupted") && strstr(err.msg, "the model is unchanged"));
		CHECK(run(&s, "opt strut front apply", &r, &err) == KS_EINTR);
		CHECK(same_vehicle(&s.model.veh, &orig));
		CHECK(s.model.nundo == 0);
		stop = 0;
	}
	free(s.cornering);
	model_free(&s.model);
}

int main(void)
{
	load_paper();
	test_gradient();
	test_table6();
	test_global();
	test_cornering();
	test_roll();
	test_boxes();
	test_macpherson();
	test_steered();
	test_command();
	return check_report();
}
