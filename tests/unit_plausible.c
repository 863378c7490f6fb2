/* unit_plausible.c - the plausibility warnings' thresholds: the
 * paper's vehicle has none; a motion ratio above PLAUS_RATIO_MAX or below 0
 * is named with its corner and number (no hardpoint layout of the paper's
 * kind reaches a ratio above 2 within the wheel's envelope, so the
 * kinematics of the paper's vehicle are given the ratio to judge). */
#include "check.h"
#include "lua_vehicle.h"
#include "plausible.h"

#include <stdlib.h>

static int has(const struct plausibility *p, const char *a, const char *b)
{
	for (int i = 0; i < p->n; i++)
		if (strstr(p->msg[i], a) && (!b || strstr(p->msg[i], b)))
			return 1;
	return 0;
}

int main(void)
{
	struct vehicle v;
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct plausibility p;
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &v, &err) || veh_config_rest(&v, &cfg, &err) ||
	    veh_kinematics(&v, &cfg, &k, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		return 1;
	}
	TEST("the paper's vehicle: no warning") {
		veh_plausibility(&v, &k, &p);
		CHECK(p.n == 0);
		CHECK_NEAR(k.c[0].ratio, 0.8600, 5e-5);
	}
	TEST("a motion ratio above 2: the corner, the ratio and the limit") {
		k.c[0].ratio = 2.5;
		veh_plausibility(&v, &k, &p);
		CHECK(p.n == 1);
		CHECK(has(&p, "front corner FL", "the motion ratio 2.5000 is above 2: the strut moves more than the wheel"));
		k.c[0].ratio = PLAUS_RATIO_MAX; /* at the limit: none */
		veh_plausibility(&v, &k, &p);
		CHECK(p.n == 0);
	}
	TEST("a negative motion ratio: the strut lengthens as the wheel rises") {
		k.c[2].ratio = -0.25; /* (a right corner that mirrors its left is judged on the left) */
		veh_plausibility(&v, &k, &p);
		CHECK(p.n == 1);
		CHECK(has(&p, "rear corner RL", "the motion ratio -0.2500 is negative"));
	}
	return check_report();
}
