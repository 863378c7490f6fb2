/* unit_rocker.c - a spring through a rocker: the paper's front left with a
 * pushrod rocker (its motion ratio, rocker rate and angle, spring length at
 * the design and at -+25 mm of travel), each figure also from an
 * independent exact closure written here (the arm placed by the travel
 * closure, the rocker's angle solved from the rod's length by Newton, the
 * spring's length, the ratio and the rocker rate as central differences
 * against the contact point's height), on the Formula Student car's pushrod
 * front and pullrod rear and a rod on the carrier; bad rockers refused with
 * the vehicle unchanged; the two cornering solvers agreeing. */
#include "check.h"
#include "cornering.h"
#include "lua_vehicle.h"
#include "rocker.h"
#include "rotate_about.h"
#include "travel.h"
#include "travel_row_at.h"

#include <stdlib.h>
#include <string.h>

#define DEG (180.0 / M_PI)

static struct vehicle paper, fs;

static const struct susp_rocker paper_rocker = { 1, ROCKER_ON_LOWER_ARM,
	{ { 1350, 700, 215 }, { 1350, 440, 640 } }, { { 1300, 380, 600 }, { 1400, 380, 600 } },
	{ { 1350, 400, 680 }, { 1350, 150, 700 } } };

static void with_rocker(struct vehicle *v, int axle, const struct susp_rocker *r)
{
	struct ks_err err;
	int l = ks_corner_at(axle, 0), rt = ks_corner_at(axle, 1);
	v->corner[l].rocker = *r;
	susp_mirror(&v->corner[l], &v->corner[rt]);
	if (veh_validate(v, &err)) {
		printf("the rocker vehicle is refused: %s\n", err.msg);
		exit(1);
	}
}

static void load(void)
{
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err) || vfile_load("vehicles/fs_pushrod.lua", &fs, &err)) {
		printf("cannot load a vehicle: %s\n", err.msg);
		exit(1);
	}
	with_rocker(&paper, KS_FRONT, &paper_rocker);
}

/* ---- the independent closure ---------------------------------------------------- */

/* The member's point with the carrier at `carrier` (body at rest): on the
 * carrier by its pose; on an arm (ball joint a, pivots b, c) turned about
 * the pivots by the angle between the ball joint's design and its place on
 * the carrier, seen along the pivot axis. */
static void member_point(const struct corner *c, const struct pose *carrier, vec3 out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	int ch = -1;
	if (c->rocker.rod_on == ROCKER_ON_LOWER_ARM)
		ch = L->lower_arm;
	else if (c->rocker.rod_on == ROCKER_ON_UPPER_ARM)
		ch = 0; /* a double wishbone's upper arm N4 | N51-N52 */
	if (ch < 0) {
		pose_apply(carrier, c->rocker.rod[0], out);
		return;
	}
	{
		const struct susp_chain *k = &L->chain[ch];
		vec3 e, ball, r0, r1, n;
		v3_sub(c->pt[k->c], c->pt[k->b], e);
		v3_normalize(e, e);
		pose_apply(carrier, c->pt[k->a], ball);
		v3_sub(c->pt[k->a], c->pt[k->b], r0);
		v3_sub(ball, c->pt[k->b], r1);
		{ /* the parts along the axis left out */
			double d0 = v3_dot(r0, e), d1 = v3_dot(r1, e);
			for (int j = 0; j < 3; j++)
				r0[j] -= d0 * e[j], r1[j] -= d1 * e[j];
		}
		v3_cross(r0, r1, n);
		rotate_about(c->pt[k->b], e, atan2(v3_dot(n, e), v3_dot(r0, r1)), c->rocker.rod[0], out);
	}
}

struct indep {
	double angle, length, height; /* rad, mm, the contact point's height (body at rest) */
};

/* The corner closed with its wheel centre at travel s (body at rest), the
 * rocker's angle by Newton on |R(th) - M| = the rod's design length from
 * th0, the spring's length. */
static struct indep closure(const struct corner *c, double s, double th0)
{
	const struct susp_rocker *r = &c->rocker;
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose id, carrier;
	struct corner_state st;
	struct ks_err err;
	struct indep out;
	vec3 e, M, R, Q, W, a, P;
	double rod = v3_dist(r->rod[0], r->rod[1]), th = th0;
	pose_identity(&id);
	pose_identity(&carrier);
	if (susp_close_held(c, &id, HOLD_WHEEL_CENTRE, c->pt[L->wheel_center][2] + s, &carrier, &err)) {
		printf("closure at %g mm: %s\n", s, err.msg);
		exit(1);
	}
	member_point(c, &carrier, M);
	v3_sub(r->axis[1], r->axis[0], e);
	v3_normalize(e, e);
	for (int it = 0; it < 60; it++) {
		double h = 1e-7, f0, f1;
		rotate_about(r->axis[0], e, th, r->rod[1], R);
		f0 = v3_dist(R, M) - rod;
		rotate_about(r->axis[0], e, th + h, r->rod[1], R);
		f1 = v3_dist(R, M) - rod;
		if (fabs(f0) < 1e-13)
			break;
		th -= f0 * h / (f1 - f0);
	}
	rotate_about(r->axis[0], e, th, r->spring[0], Q);
	susp_place(c, &id, &carrier, &st);
	susp_wheel(c, &st, W, a, P);
	out.angle = th;
	out.length = v3_dist(Q, r->spring[1]);
	out.height = P[2];
	return out;
}

/* the code's figures at travel s against the independent closure's: the
 * angle, the length, and the ratio and the rocker rate as central
 * differences (+-0.01 mm of travel) against the contact point's height */
static void compare(const struct vehicle *v, int i, double s)
{
	const struct corner *c = &v->corner[i];
	struct geo_corner g = row_at(v, i, s);
	struct indep m = closure(c, s, g.rocker_angle), lo = closure(c, s - 0.01, m.angle),
		     hi = closure(c, s + 0.01, m.angle);
	double dz = hi.height - lo.height;
	CHECK_NEAR(g.rocker_angle * DEG, m.angle * DEG, 1e-7);
	CHECK_NEAR(g.spring_length, m.length, 1e-7);
	CHECK_NEAR(g.motion_ratio, -(hi.length - lo.length) / dz, 2e-6);
	CHECK_NEAR(g.rocker_rate * DEG, (hi.angle - lo.angle) / dz * DEG, 2e-6);
}

static void test_paper(void)
{
	TEST("rocker: paper front left with the pushrod rocker: motion ratio 0.8691, rocker 0.61222 deg/mm, spring 250.799 mm at the design") {
		struct geo_corner g = row_at(&paper, KS_FL, 0);
		CHECK_NEAR(g.motion_ratio, 0.8691, 5e-5);
		CHECK_NEAR(g.rocker_rate * DEG, 0.61222, 5e-6);
		CHECK_NEAR(g.rocker_angle * DEG, 0, 1e-9);
		CHECK_NEAR(g.spring_length, 250.799, 5e-4);
		CHECK_NEAR(g.K, 30 * g.motion_ratio * g.motion_ratio, 1e-9);
	}
	TEST("rocker: paper front left at -25 mm: motion ratio 0.8083, rocker angle -15.2230 deg, spring 271.757 mm") {
		struct geo_corner g = row_at(&paper, KS_FL, -25);
		CHECK_NEAR(g.motion_ratio, 0.8083, 5e-5);
		CHECK_NEAR(g.rocker_angle * DEG, -15.2230, 5e-5);
		CHECK_NEAR(g.spring_length, 271.757, 5e-4);
	}
	TEST("rocker: paper front left at +25 mm: motion ratio 0.9290, rocker angle +15.6868 deg, spring 228.302 mm") {
		struct geo_corner g = row_at(&paper, KS_FL, 25);
		CHECK_NEAR(g.motion_ratio, 0.9290, 5e-5);
		CHECK_NEAR(g.rocker_angle * DEG, 15.6868, 5e-5);
		CHECK_NEAR(g.spring_length, 228.302, 5e-4);
	}
	TEST("rocker: paper front left: angle, spring length, ratio and rocker rate equal an independent closure, -25 .. +25 mm") {
		for (double s = -25; s <= 25.001; s += 12.5)
			compare(&paper, KS_FL, s);
	}
	TEST("rocker: the mirrored right corner has the left's ratio and spring length, its angle of the other sign") {
		struct geo_corner l = row_at(&paper, KS_FL, 25), r = row_at(&paper, KS_FR, 25);
		CHECK_NEAR(r.motion_ratio, l.motion_ratio, 1e-9);
		CHECK_NEAR(r.spring_length, l.spring_length, 1e-9);
		CHECK_NEAR(r.rocker_angle, -l.rocker_angle, 1e-9);
	}
	TEST("rocker: analyze's K of the paper front is ks ratio^2 of the rocker (22.662 N/mm), the rear untouched (21.210)") {
		struct vehicle_config cfg;
		struct vehicle_kin k;
		struct ks_err err;
		veh_config_design(&cfg);
		CHECK(veh_kinematics(&paper, &cfg, &k, &err) == KS_OK);
		CHECK_NEAR(k.c[KS_FL].K, 30 * 0.869141 * 0.869141, 5e-3);
		CHECK_NEAR(k.c[KS_RL].K, 21.210, 5e-4);
		CHECK_NEAR(k.c[KS_FL].strut_length, 250.799, 5e-4);
	}
}

static void test_other_rockers(void)
{
	TEST("rocker: the Formula Student car's pushrod front and pullrod rear equal an independent closure, -25 .. +25 mm") {
		for (double s = -25; s <= 25.001; s += 12.5) {
			compare(&fs, KS_FL, s);
			compare(&fs, KS_RL, s);
		}
	}
	TEST("rocker: the Formula Student car's pullrod compresses its spring in bump (motion ratio > 0) and the rocker turns + in bump") {
		struct geo_corner g = row_at(&fs, KS_RL, 0), f = row_at(&fs, KS_FL, 0);
		CHECK(g.motion_ratio > 0.5 && f.motion_ratio > 0.5);
		CHECK(g.rocker_rate > 0 && f.rocker_rate > 0);
	}
	TEST("rocker: a rod from the carrier (the paper's rocker, its rod on the upright) equals an independent closure") {
		struct vehicle v = paper;
		struct susp_rocker r = paper_rocker;
		r.rod_on = ROCKER_ON_CARRIER;
		with_rocker(&v, KS_FRONT, &r);
		for (double s = -25; s <= 25.001; s += 25)
			compare(&v, KS_FL, s);
	}
}

static void test_refused(void)
{
	static const struct { const char *field; int what; } bad[] = {
		{ "rocker.rod", 0 }, { "rocker.axis", 1 }, { "rocker.rod", 2 }, { "rocker.spring", 3 }, { "rocker.rod_on", 4 },
	};
	TEST("rocker: bad rockers are refused naming the field (zero rod, coincident axis, rocker points on the axis, no such member), the vehicle unchanged") {
		for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
			struct vehicle v = paper, keep;
			struct susp_rocker *r = &v.corner[KS_FL].rocker;
			struct ks_err err;
			switch (bad[k].what) {
			case 0: v3_copy(r->rod[0], r->rod[1]); break;
			case 1: v3_copy(r->axis[0], r->axis[1]); break;
			case 2: v3_set(r->rod[1], 1320, 380, 600); break;
			case 3: v3_set(r->spring[0], 1390, 380, 600); break;
			case 4: v.corner[KS_FL].kind = SUSP_MULTILINK; r->rod_on = ROCKER_ON_LOWER_ARM; break;
			}
			keep = v;
			CHECK(veh_validate(&v, &err) == KS_EINPUT);
			CHECK(strstr(err.msg, bad[k].field) != NULL);
			CHECK(!memcmp(&v, &keep, sizeof v));
		}
	}
}

static void test_cornering(void)
{
	static struct cornering a, b;
	struct ks_err err;
	TEST("rocker: corner 3: the paper's procedure and the exact check converge and agree to 0.01 deg and 0.1 mm (paper vehicle with the rocker, the FS car)") {
		const struct vehicle *vs[2] = { &paper, &fs };
		for (int k = 0; k < 2; k++)
			for (int m = 0; m < LOAD_NMODELS; m++) {
				CHECK(corn_solve(vs[k], 3, (enum load_model)m, &a, &err) == KS_OK);
				CHECK(corn_check(vs[k], 3, (enum load_model)m, &b, &err) == KS_OK);
				CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.01);
				CHECK_NEAR(a.final.pitch * DEG, b.final.pitch * DEG, 0.01);
				for (int j = 0; j < 3; j++)
					CHECK_NEAR(a.final.cg[j], b.final.cg[j], 0.1);
			}
	}
}

int main(void)
{
	load();
	test_paper();
	test_other_rockers();
	test_refused();
	test_cornering();
	return check_report();
}
