/* unit_geometry.c - wheel geometry: the figures of the paper's front-left,
 * one test per quantity; the rates from S_H against finite travel with exact
 * closure; the roll centre from S_H against the exact velocity of P; a
 * symmetric vehicle; wheel geometry's defaults; the multi-link's virtual
 * kingpin against the exact closure; a kingpin parallel to the ground
 * refused. */
#include "check.h"
#include "lua_vehicle.h"
#include "travel.h"

#include <stdlib.h>

#define DEG (180.0 / M_PI)

static struct vehicle paper;
static struct geo_vehicle g;

static void load(void)
{
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err) || geo_vehicle_rest(&paper, &g, &err)) {
		printf("cannot load the paper's vehicle or its geometry: %s\n", err.msg);
		exit(1);
	}
}

static void row_at(int lead, enum travel_mode mode, double s, struct travel_row *r)
{
	struct ks_err err;
	if (travel_at(&paper, lead, mode, s, r, &err)) {
		printf("travel %s %g: %s\n", ks_corner_names[lead], s, err.msg);
		exit(1);
	}
}

static void test_rest_figures(void)
{
	const struct geo_corner *fl = &g.c[KS_FL];
	TEST("wheel geometry: camber 0 deg (paper front-left, wheel_center {1360, 770, 300}, spindle {1360, 670, 300})")
		CHECK_NEAR(fl->camber * DEG, 0, 1e-12);
	TEST("wheel geometry: toe 0 deg (paper front-left)")
		CHECK_NEAR(fl->toe * DEG, 0, 1e-12);
	TEST("wheel geometry: caster 3.4807 deg (paper front-left)")
		CHECK_NEAR(fl->caster * DEG, 3.4807, 5e-5);
	TEST("wheel geometry: kingpin inclination 8.4672 deg (paper front-left)")
		CHECK_NEAR(fl->kpi * DEG, 8.4672, 5e-5);
	TEST("wheel geometry: scrub radius 3.229 mm (paper front-left)")
		CHECK_NEAR(fl->scrub, 3.229, 5e-4);
	TEST("wheel geometry: mechanical trail 11.787 mm (paper front-left)")
		CHECK_NEAR(fl->trail, 11.787, 5e-4);
	TEST("wheel geometry: kingpin offset at the wheel centre 47.889 mm (paper front-left)")
		CHECK_NEAR(fl->kingpin_offset, 47.889, 5e-4);
	TEST("wheel geometry: front kinematic roll-centre height 50.16 mm (paper front axle)") {
		CHECK_NEAR(g.axle[KS_FRONT].rc_height, 50.16, 5e-3);
		CHECK_NEAR(g.axle[KS_FRONT].rc[2], 50.16, 5e-3); /* the ground is z = 0 at rest */
	}
	TEST("wheel geometry: spin axis +Y (outboard), contact point (1360, 770, 0) the lowest point of the wheel circle") {
		const double a[3] = { 0, 1, 0 }, P[3] = { 1360, 770, 0 };
		CHECK_VEC_DIGITS(fl->a, a, 3, 1e-12);
		CHECK_VEC_DIGITS(fl->P, P, 3, 1e-9);
		CHECK_NEAR(fl->tyre_radius, 300, 0);
		CHECK(fl->W_given && fl->S_given);
		CHECK(fl->kingpin == GEO_KINGPIN_JOINTS);
	}
	TEST("wheel geometry sign: the right corner's spin axis points outboard (-Y), its KPI and scrub equal the left's") {
		CHECK_NEAR(g.c[KS_FR].a[1], -1, 1e-12);
		CHECK_NEAR(g.c[KS_FR].kpi, fl->kpi, 1e-12);
		CHECK_NEAR(g.c[KS_FR].scrub, fl->scrub, 1e-9);
	}
	TEST("paper example in geometry: motion ratio and K, FL 0.8600 / 22.187, RL 0.8408 / 21.210") {
		CHECK_NEAR(fl->motion_ratio, 0.8600, 5e-5);
		CHECK_NEAR(fl->K, 22.187, 5e-4);
		CHECK_NEAR(g.c[KS_RL].motion_ratio, 0.8408, 5e-5);
		CHECK_NEAR(g.c[KS_RL].K, 21.210, 5e-4);
	}
	TEST("spring on the arm in geometry: with the strut on the lower arm, motion ratio 0.6775 and K 13.771 N/mm") {
		struct vehicle v = paper;
		struct geo_vehicle ga;
		struct ks_err err;
		v.corner[KS_FL].spring_on = v.corner[KS_FR].spring_on = SPRING_ON_LOWER_ARM;
		CHECK(geo_vehicle_rest(&v, &ga, &err) == KS_OK);
		CHECK_NEAR(ga.c[KS_FL].motion_ratio, 0.6775, 5e-5);
		CHECK_NEAR(ga.c[KS_FL].K, 13.771, 5e-4);
		/* the spring does not move the wheel: the rest of the geometry stands */
		CHECK_NEAR(ga.c[KS_FL].camber_gain, fl->camber_gain, 1e-15);
	}
	TEST("geometry: the camber gain is minus the inverse front-view swing arm (small angles, camber 0)")
		CHECK_NEAR(fl->camber_gain, -1 / fl->fvsa, 1e-3 / fl->fvsa);
	printf("     FL: camber gain %.5f deg/mm, bump steer %.5f deg/mm, FVSA %.1f mm, SVSA %.1f mm, "
		"FVIC height %.1f, SVIC height %.1f; RC migration front %.4f, rear %.4f mm/mm; "
		"rear RC %.3f mm; roll axis %.3f deg, %.2f mm under the CG\n",
		fl->camber_gain * DEG, fl->bump_steer * DEG, fl->fvsa, fl->svsa, fl->fv_ic[2], fl->sv_ic[2],
		g.axle[KS_FRONT].rc_migration, g.axle[KS_REAR].rc_migration, g.axle[KS_REAR].rc_height,
		g.roll_axis_incl * DEG, g.roll_axis_height_cg);
}

static void test_rates(void)
{
	TEST("camber gain and bump steer from S_H equal the slope of travel over +-0.5 mm to 1e-4 deg/mm") {
		for (int i = 0; i < KS_NCORNERS; i++) {
			struct travel_row up, down;
			row_at(i, TRAVEL_BUMP, 0.5, &up);
			row_at(i, TRAVEL_BUMP, -0.5, &down);
			CHECK_NEAR(g.c[i].camber_gain * DEG, (up.c[i % 2].camber - down.c[i % 2].camber) * DEG, 1e-4);
			CHECK_NEAR(g.c[i].bump_steer * DEG, (up.c[i % 2].toe - down.c[i % 2].toe) * DEG, 1e-4);
			/* and much closer than that: the slope is O(h^2) from the rate */
			CHECK_NEAR(g.c[i].camber_gain, up.c[i % 2].camber - down.c[i % 2].camber, 1e-8);
		}
	}
	TEST("the roll-centre height from S_H equals the one from the exact velocity of P "
	     "(central differences of the exact closure, +-0.01 mm)") {
		for (int a = 0; a < KS_NAXLES; a++) {
			struct travel_row up, down;
			double h = 0.01, n[2][2], r[2], det, y, z;
			row_at(2 * a, TRAVEL_BUMP, h, &up);
			row_at(2 * a, TRAVEL_BUMP, -h, &down);
			for (int side = 0; side < 2; side++) {
				/* the carrier's point at P, in the body frame, at +-h */
				const double *P0 = paper.corner[2 * a + side].pt[SUSP_CONTACT];
				vec3 pw, pu, pd;
				pose_apply(&up.carrier[side], P0, pw);
				pose_invert_apply(&up.body, pw, pu);
				pose_apply(&down.carrier[side], P0, pw);
				pose_invert_apply(&down.body, pw, pd);
				n[side][0] = (pu[1] - pd[1]) / (2 * h);
				n[side][1] = (pu[2] - pd[2]) / (2 * h);
				r[side] = n[side][0] * P0[1] + n[side][1] * P0[2];
			}
			det = n[0][0] * n[1][1] - n[0][1] * n[1][0];
			y = (r[0] * n[1][1] - n[0][1] * r[1]) / det;
			z = (n[0][0] * r[1] - r[0] * n[1][0]) / det;
			CHECK_NEAR(z, g.axle[a].rc_height, 1e-6);
			CHECK_NEAR(y, 0, 1e-6);
		}
	}
	TEST("the roll-centre migration equals the slope of travel's roll-centre height over +-0.5 mm") {
		for (int a = 0; a < KS_NAXLES; a++) {
			struct travel_row up, down;
			row_at(2 * a, TRAVEL_BUMP, 0.5, &up);
			row_at(2 * a, TRAVEL_BUMP, -0.5, &down);
			CHECK_NEAR(g.axle[a].rc_migration, up.axle.rc_height - down.axle.rc_height, 1e-4);
		}
	}
	TEST("geometry: the track rate is the slope of travel's track change over +-0.5 mm (both sides: twice)") {
		struct travel_row up, down;
		row_at(KS_FL, TRAVEL_BUMP, 0.5, &up);
		row_at(KS_FL, TRAVEL_BUMP, -0.5, &down);
		CHECK_NEAR(2 * g.c[KS_FL].track_rate, up.axle.track_change - down.axle.track_change, 1e-5);
	}
}

static void test_symmetry(void)
{
	TEST("a symmetric vehicle: each roll centre on y = 0, the left and right figures equal") {
		for (int a = 0; a < KS_NAXLES; a++) {
			const struct geo_corner *l = &g.c[2 * a], *r = &g.c[2 * a + 1];
			CHECK_NEAR(g.axle[a].rc[1], 0, 1e-9);
			CHECK_NEAR(g.axle[a].rc_lateral, 0, 1e-9);
			CHECK_NEAR(r->camber, l->camber, 1e-12);
			CHECK_NEAR(r->toe, l->toe, 1e-12);
			CHECK_NEAR(r->caster, l->caster, 1e-12);
			CHECK_NEAR(r->kpi, l->kpi, 1e-12);
			CHECK_NEAR(r->scrub, l->scrub, 1e-9);
			CHECK_NEAR(r->trail, l->trail, 1e-9);
			CHECK_NEAR(r->kingpin_offset, l->kingpin_offset, 1e-9);
			CHECK_NEAR(r->camber_gain, l->camber_gain, 1e-12);
			CHECK_NEAR(r->bump_steer, l->bump_steer, 1e-12);
			CHECK_NEAR(r->fvsa, l->fvsa, 1e-6);
			CHECK_NEAR(r->svsa, l->svsa, 1e-6);
			CHECK_NEAR(r->motion_ratio, l->motion_ratio, 1e-12);
			CHECK_NEAR(r->K, l->K, 1e-12);
			CHECK_NEAR(r->fv_ic[1], -l->fv_ic[1], 1e-6);
		}
		/* the roll axis of a symmetric vehicle lies in y = 0 */
		CHECK_NEAR(g.roll_axis_dir[1], 0, 1e-12);
	}
	TEST("geometry: an asymmetric axle (FR's upper ball joint 10 mm lower) puts the roll centre off y = 0, "
	     "where the two contact lines meet") {
		struct vehicle v = paper;
		struct geo_vehicle ga;
		struct ks_err err;
		v.corner[KS_FR].pt[susp_point_index(SUSP_DOUBLE_WISHBONE, "N4")][2] -= 10;
		CHECK(veh_validate(&v, &err) == KS_OK);
		CHECK(geo_vehicle_rest(&v, &ga, &err) == KS_OK);
		CHECK(fabs(ga.axle[KS_FRONT].rc[1]) > 1);
		for (int side = 0; side < 2; side++) {
			const struct geo_corner *c = &ga.c[side];
			/* the centre lies on each line through P normal to P's velocity */
			double d = (ga.axle[KS_FRONT].rc[1] - c->P[1]) * c->P_rate[1] + (ga.axle[KS_FRONT].rc[2] - c->P[2]) * c->P_rate[2];
			CHECK_NEAR(d, 0, 1e-9);
		}
	}
}

static void test_defaults_and_kingpin(void)
{
	TEST("wheel geometry defaults: without wheel_center and spindle W is the contact point raised by the tyre radius, "
	     "the spin axis Y, and geometry says so") {
		struct vehicle v = paper;
		struct geo_vehicle ga;
		struct ks_err err;
		for (int i = 0; i < KS_NCORNERS; i++) {
			v.corner[i].given = 0;
			v.corner[i].tyre_radius = 320;
			susp_wheel_defaults(&v.corner[i], v.tyre_radius);
		}
		CHECK(geo_vehicle_rest(&v, &ga, &err) == KS_OK);
		CHECK(!ga.c[KS_FL].W_given && !ga.c[KS_FL].S_given);
		CHECK_NEAR(ga.c[KS_FL].W[2], 320, 1e-12);
		CHECK_NEAR(ga.c[KS_FL].a[1], 1, 1e-12);
		CHECK_NEAR(ga.c[KS_FL].tyre_radius, 320, 0);
		/* the offset at the wheel centre follows the higher W; the rest stands */
		CHECK(fabs(ga.c[KS_FL].kingpin_offset - g.c[KS_FL].kingpin_offset) > 1);
		CHECK_NEAR(ga.c[KS_FL].scrub, g.c[KS_FL].scrub, 1e-9);
		CHECK_NEAR(ga.axle[KS_FRONT].rc_height, g.axle[KS_FRONT].rc_height, 1e-9);
	}
	TEST("multi-link: the virtual kingpin (instant axis, toe link N8-N9 steering, wheel centre held) equals the "
	     "screw axis of the exact closure's finite displacement over +-0.01 mm of toe-link travel") {
		const struct geo_corner *rl = &g.c[KS_RL];
		const struct corner *c = &paper.corner[KS_RL];
		struct pose id, p[2], rel, inv;
		struct ks_err err;
		double reached, ang;
		vec3 k;
		CHECK(rl->kingpin == GEO_KINGPIN_INSTANT);
		pose_identity(&id);
		for (int s = 0; s < 2; s++) {
			struct corner m = *c;
			p[s] = id;
			CHECK(susp_follow(&m, &id, HOLD_WHEEL_CENTRE, s ? -0.01 : 0.01, c->pt[susp_layout(c->kind)->wheel_center][2],
				&p[s], &reached, &err) == KS_OK);
		}
		/* rel = p0 after p1^-1: its rotation axis from the skew part of R */
		pose_identity(&inv);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				inv.R[3 * i + j] = p[1].R[3 * j + i];
		pose_compose(&p[0], &inv, &rel);
		v3_set(k, rel.R[7] - rel.R[5], rel.R[2] - rel.R[6], rel.R[3] - rel.R[1]);
		v3_normalize(k, k);
		if (k[2] < 0)
			v3_scale(k, -1, k);
		ang = acos(fmin(1.0, v3_dot(k, rl->k)));
		CHECK_NEAR(ang * DEG, 0, 1e-4);
		printf("     RL virtual kingpin: caster %.3f deg, KPI %.3f deg, scrub %.2f mm, trail %.2f mm, pitch %.3f mm/rad\n",
			rl->caster * DEG, rl->kpi * DEG, rl->scrub, rl->trail, rl->k_pitch);
	}
	TEST("bad input: a kingpin axis nearly parallel to the ground is refused naming the corner and the joints; "
	     "the model and the result are untouched") {
		struct vehicle v = paper, keep;
		struct geo_vehicle ga, sentinel;
		struct ks_err err;
		int n4 = susp_point_index(SUSP_DOUBLE_WISHBONE, "N4");
		/* the upper ball joint 5 mm above the lower one, 480 mm inboard */
		v3_set(v.corner[KS_FL].pt[n4], 1359.5, 256.7, 207);
		keep = v;
		memset(&sentinel, 0x5a, sizeof sentinel);
		ga = sentinel;
		CHECK(geo_vehicle_rest(&v, &ga, &err) == KS_EINPUT);
		printf("     %s\n", err.msg);
		CHECK(strstr(err.msg, "front corner FL") && strstr(err.msg, "kingpin axis N8-N4") &&
		      strstr(err.msg, "parallel to the ground"));
		CHECK(!memcmp(&v, &keep, sizeof v));
		CHECK(!memcmp(&ga, &sentinel, sizeof ga));
	}
}

int main(void)
{
	load();
	test_rest_figures();
	test_rates();
	test_symmetry();
	test_defaults_and_kingpin();
	return check_report();
}
