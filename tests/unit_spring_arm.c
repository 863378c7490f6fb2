/* unit_spring_arm.c - a strut on the lower arm (spring on the arm): the motion ratio
 * and K both ways, the two cornering solvers agreeing with the spring on
 * the arm, and the strut-mount optimiser with N1 a point of the arm (eq. 36
 * with the arm's twist, its gradient, its optimum against another
 * algorithm). */
#include "box_sample.h"
#include "check.h"
#include "lua_vehicle.h"
#include "optimize.h"

#include <nlopt.h>
#include <stdlib.h>

#define DEG (180.0 / M_PI)

static struct vehicle paper, arm; /* arm: the paper's front strut on the lower arm */

static void load(void)
{
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		exit(1);
	}
	arm = paper;
	arm.corner[KS_FL].spring_on = arm.corner[KS_FR].spring_on = SPRING_ON_LOWER_ARM;
	if (veh_validate(&arm, &err)) {
		printf("the arm-mounted vehicle is refused: %s\n", err.msg);
		exit(1);
	}
}

static void kin(const struct vehicle *v, struct vehicle_kin *k)
{
	struct vehicle_config cfg;
	struct ks_err err;
	veh_config_design(&cfg);
	if (veh_kinematics(v, &cfg, k, &err)) {
		printf("kinematics: %s\n", err.msg);
		exit(1);
	}
}

static void test_spring_on_arm(void)
{
	struct vehicle_kin k;
	TEST("spring on the arm: paper front with N1 on the lower arm: motion ratio 0.6775, K 13.771 N/mm") {
		kin(&arm, &k);
		CHECK_NEAR(k.c[KS_FL].ratio, 0.6775, 5e-5);
		CHECK_NEAR(k.c[KS_FL].K, 13.771, 5e-4);
		CHECK_NEAR(k.c[KS_FR].K, 13.771, 5e-4);
		/* the rear (a multi-link, no arm) is untouched */
		CHECK_NEAR(k.c[KS_RL].K, 21.210, 5e-4);
	}
	TEST("spring on the arm: paper front with N1 on the carrier (the paper's model): motion ratio 0.8600, K 22.187 N/mm") {
		kin(&paper, &k);
		CHECK_NEAR(k.c[KS_FL].ratio, 0.8600, 5e-5);
		CHECK_NEAR(k.c[KS_FL].K, 22.187, 5e-4);
	}
	TEST("spring on the arm: the strut's rate on the arm is the slope of its length over the exact closure (+-0.01 mm of heave)") {
		/* body heave h with the carrier closed: dl/dh = -ratio (the body
		 * moving up by r_H.S_H per unit S_H, the strut lengthening by
		 * strut_rate), so the ratio from S_H equals the finite slope */
		struct pose body, carrier[2];
		struct ks_err err;
		double l[2], hgt = 0.01;
		for (int s = 0; s < 2; s++) {
			vec3 t = { 0, 0, s ? -hgt : hgt };
			pose_from_euler(0, 0, 0, t, &body);
			pose_identity(&carrier[s]);
			CHECK(susp_close(&arm.corner[KS_FL], &body, &carrier[s], &err) == KS_OK);
			l[s] = susp_strut_length(&arm.corner[KS_FL], &body, &carrier[s]);
		}
		kin(&arm, &k);
		CHECK_NEAR((l[0] - l[1]) / (2 * hgt), k.c[KS_FL].ratio, 1e-6);
	}
}

static void test_cornering(void)
{
	static struct cornering a, b, c;
	struct ks_err err;
	TEST("spring on the arm with cornering table: spring on the arm: the paper's procedure and the exact check agree to 0.01 deg and 0.1 mm, AY 0..7") {
		for (int m = 0; m < LOAD_NMODELS; m++)
			for (double ay = 0; ay <= 7.0001; ay += 1.0) {
				CHECK(corn_solve(&arm, ay, (enum load_model)m, &a, &err) == KS_OK);
				CHECK(corn_check(&arm, ay, (enum load_model)m, &b, &err) == KS_OK);
				CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.01);
				CHECK_NEAR(a.final.pitch * DEG, b.final.pitch * DEG, 0.01);
				for (int j = 0; j < 3; j++)
					CHECK_NEAR(a.final.cg[j], b.final.cg[j], 0.1);
			}
	}
	TEST("spring on the arm with cornering table: the softer arm-mounted front rolls more than the paper's 3.053 deg at AY 3") {
		CHECK(corn_solve(&arm, 3, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(corn_solve(&paper, 3, LOAD_PAPER, &c, &err) == KS_OK);
		CHECK_NEAR(c.final.roll * DEG, 3.053, 5e-4);
		CHECK(a.final.roll * DEG > c.final.roll * DEG + 0.2);
		printf("     roll at AY 3, model paper: spring on the carrier %.3f deg, on the lower arm %.3f deg\n",
			c.final.roll * DEG, a.final.roll * DEG);
	}
}

static double ref_objective(unsigned n, const double *x, double *grad, void *data)
{
	(void)n;
	return opt_kfun_eval(data, x, x + 3, grad, NULL);
}

static void test_opt(void)
{
	struct opt_kfun f;
	struct ks_err err;
	if (opt_kfun_init(&arm.corner[KS_FL], &f, &err)) {
		printf("opt_kfun_init: %s\n", err.msg);
		exit(1);
	}
	TEST("opt, spring on the arm: K of eq. 36 at the design mounts is spring on the arm's 13.771 N/mm (ratio 0.6775)") {
		double ratio;
		CHECK_NEAR(opt_kfun_eval(&f, arm.corner[KS_FL].pt[1], arm.corner[KS_FL].pt[2], NULL, &ratio), 13.771, 5e-4);
		CHECK_NEAR(ratio, 0.6775, 5e-5);
	}
	TEST("opt, spring on the arm: K of eq. 36 equals susp_kinematics' K at 30 moved mounts") {
		unsigned seed = 99;
		for (int i = 0; i < 30; i++) {
			double x[6];
			struct vehicle v;
			struct vehicle_kin k;
			box_point(&arm.box[KS_FRONT], &seed, x);
			opt_apply(&arm, KS_FRONT, x, x + 3, &v);
			kin(&v, &k);
			CHECK_NEAR(opt_kfun_eval(&f, x, x + 3, NULL, NULL), k.c[KS_FL].K, 1e-9);
			CHECK_NEAR(k.c[KS_FR].K, k.c[KS_FL].K, 1e-9);
		}
	}
	TEST("opt, spring on the arm: the analytic gradient of K agrees with central differences (30 points)") {
		double worst;
		CHECK(kgrad_check(&f, &arm.box[KS_FRONT], 4242, 30, &worst) == 0);
		printf("     largest |analytic - central difference| = %.3g N/mm per mm\n", worst);
	}
	TEST("opt strut front, spring on the arm: no stiffer mount from 200 LD_MMA runs; K before 13.771") {
		static struct opt_k_result r;
		nlopt_opt o = nlopt_create(NLOPT_LD_MMA, 6);
		double lb[6], ub[6], top = 0;
		unsigned seed = 77;
		const struct strut_box *b = &arm.box[KS_FRONT];
		CHECK(opt_strut_K(&arm, KS_FRONT, NULL, &r, &err) == KS_OK);
		CHECK_NEAR(r.a.K_before, 13.771, 5e-4);
		for (int j = 0; j < 6; j++) {
			lb[j] = b->lo[j / 3][j % 3];
			ub[j] = b->hi[j / 3][j % 3];
		}
		nlopt_set_lower_bounds(o, lb);
		nlopt_set_upper_bounds(o, ub);
		nlopt_set_max_objective(o, ref_objective, &f);
		nlopt_set_xtol_abs1(o, 1e-7);
		nlopt_set_maxeval(o, 2000);
		for (int i = 0; i < 200; i++) {
			double x[6], K;
			box_point(b, &seed, x);
			if (nlopt_optimize(o, x, &K) > 0 && K > top)
				top = K;
		}
		nlopt_destroy(o);
		CHECK(r.a.K_after >= top - 1e-6);
		CHECK(r.a.K_after > r.a.K_before);
		/* the optimum's K is the corner's K with the mounts applied */
		{
			struct vehicle v;
			struct vehicle_kin k;
			opt_apply(&arm, KS_FRONT, r.a.N1, r.a.N3, &v);
			kin(&v, &k);
			CHECK_NEAR(k.c[KS_FL].K, r.a.K_after, 1e-9);
		}
		printf("     spring on the arm: K %.3f -> %.3f N/mm (+%.2f %%), N1 (%.2f, %.2f, %.2f), N3 (%.2f, %.2f, %.2f)\n",
			r.a.K_before, r.a.K_after, r.a.gain_pct, r.a.N1[0], r.a.N1[1], r.a.N1[2], r.a.N3[0], r.a.N3[1], r.a.N3[2]);
	}
}

int main(void)
{
	load();
	test_spring_on_arm();
	test_cornering();
	test_opt();
	return check_report();
}
