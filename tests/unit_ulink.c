/* unit_ulink.c - a spring on a link held to the body by a universal joint
 * and to the carrier by a ball: the paper's rear left with N1 a point of
 * the trailing link N12-N13 (and a seat near the link's line), its spring
 * length and motion ratio against an independent computation written here
 * (the corner closed at the wheel centre's travel, the link's pose from the
 * joint's two angles - about the chassis axis, then the link's - solved by
 * Gauss-Newton so that it points at the ball, the spring point carried by
 * it, the ratio as central differences against the contact point's
 * height), the difference from the old approximation (N1 a carrier point),
 * the mirrored corner, cornering, and bad joints refused. */
#include "check.h"
#include "cornering.h"
#include "lua_vehicle.h"
#include "travel.h"
#include "ulink.h"
#include "travel_row_at.h"

#include <stdlib.h>
#include <string.h>

static struct vehicle paper, link_v, near_v;

/* the trailing link N12-N13 is the multi-link's chain 4 */
#define TRAILING 4

static void on_link(struct vehicle *v, const vec3 N1)
{
	struct ks_err err;
	struct corner *c = &v->corner[KS_RL];
	c->spring_on = SPRING_ON_LINK;
	c->ulink.chain = TRAILING;
	v3_set(c->ulink.chassis, -0.54, 0.84, 0);
	v3_set(c->ulink.link, 0, 0, 1);
	if (N1)
		v3_copy(N1, c->pt[1]);
	susp_mirror(c, &v->corner[KS_RR]);
	if (veh_validate(v, &err)) {
		printf("the link-spring vehicle is refused: %s\n", err.msg);
		exit(1);
	}
}

static void load(void)
{
	struct ks_err err;
	static const vec3 seat = { -1177.55, 646, 180 }; /* 35 % along N12 -> N13, 30 mm below the line */
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err)) {
		printf("cannot load: %s\n", err.msg);
		exit(1);
	}
	link_v = paper;
	on_link(&link_v, NULL);
	near_v = paper;
	on_link(&near_v, seat);
}

/* p turned by th about the unit e through the origin (Rodrigues) */
static void rot(const vec3 e, double th, const vec3 p, vec3 out)
{
	vec3 x;
	double c = cos(th), s = sin(th), ed = v3_dot(e, p);
	v3_cross(e, p, x);
	for (int i = 0; i < 3; i++)
		out[i] = c * p[i] + s * x[i] + (1 - c) * ed * e[i];
}

/* the U-joint's rotation: about the link axis l by b, then about the chassis axis k by a */
static void ujoint(const vec3 k, const vec3 l, double a, double b, const vec3 p, vec3 out)
{
	vec3 q;
	rot(l, b, p, q);
	rot(k, a, q, out);
}

struct indep {
	double length, height;
};

/* the corner closed with its wheel centre at travel s; N1 as a point of the
 * link (on_link) or of the carrier */
static struct indep closure(const struct corner *c, double s, int link)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *B = c->pt[12];
	struct pose id, carrier;
	struct corner_state st;
	struct ks_err err;
	struct indep out;
	vec3 k, l, A, d, d0, N1, r, W, ax, P;
	double a = 0, b = 0;
	pose_identity(&id);
	pose_identity(&carrier);
	if (susp_close_held(c, &id, HOLD_WHEEL_CENTRE, c->pt[L->wheel_center][2] + s, &carrier, &err)) {
		printf("closure at %g mm: %s\n", s, err.msg);
		exit(1);
	}
	if (!link) {
		pose_apply(&carrier, c->pt[1], N1);
	} else {
		v3_normalize(c->ulink.chassis, k);
		v3_normalize(c->ulink.link, l);
		pose_apply(&carrier, c->pt[11], A);
		v3_sub(A, B, d);
		v3_normalize(d, d);
		v3_sub(c->pt[11], B, d0);
		v3_normalize(d0, d0);
		/* Gauss-Newton on R(a, b) d0 = d */
		for (int it = 0; it < 50; it++) {
			vec3 f, fa, fb;
			double h = 1e-7, J[3][2], g[2], M[3], det;
			ujoint(k, l, a, b, d0, f);
			ujoint(k, l, a + h, b, d0, fa);
			ujoint(k, l, a, b + h, d0, fb);
			for (int i = 0; i < 3; i++) {
				J[i][0] = (fa[i] - f[i]) / h;
				J[i][1] = (fb[i] - f[i]) / h;
				f[i] -= d[i];
			}
			if (v3_norm(f) < 1e-14)
				break;
			M[0] = M[1] = M[2] = g[0] = g[1] = 0;
			for (int i = 0; i < 3; i++) {
				M[0] += J[i][0] * J[i][0], M[1] += J[i][0] * J[i][1], M[2] += J[i][1] * J[i][1];
				g[0] += J[i][0] * f[i], g[1] += J[i][1] * f[i];
			}
			det = M[0] * M[2] - M[1] * M[1];
			a -= (M[2] * g[0] - M[1] * g[1]) / det;
			b -= (M[0] * g[1] - M[1] * g[0]) / det;
		}
		v3_sub(c->pt[1], B, r);
		ujoint(k, l, a, b, r, N1);
		v3_add(N1, B, N1);
	}
	susp_place(c, &id, &carrier, &st);
	susp_wheel(c, &st, W, ax, P);
	out.length = v3_dist(N1, c->pt[2]);
	out.height = P[2];
	return out;
}

/* the ratio by central differences (+-0.01 mm of travel) against the contact point's height */
static double indep_ratio(const struct corner *c, double s, int link)
{
	struct indep lo = closure(c, s - 0.01, link), hi = closure(c, s + 0.01, link);
	return -(hi.length - lo.length) / (hi.height - lo.height);
}

static void compare(const struct vehicle *v, int i, double s)
{
	struct geo_corner g = row_at(v, i, s);
	CHECK_NEAR(g.spring_length, closure(&v->corner[i], s, 1).length, 1e-7);
	CHECK_NEAR(g.motion_ratio, indep_ratio(&v->corner[i], s, 1), 2e-6);
	CHECK_NEAR(g.K, 30 * g.motion_ratio * g.motion_ratio, 1e-9);
}

int main(void)
{
	load();
	TEST("link spring: paper rear left, N1 a point of the trailing link: length and ratio equal an independent closure, -30 .. +30 mm") {
		for (double s = -30; s <= 30.001; s += 15)
			compare(&link_v, KS_RL, s);
	}
	TEST("link spring: the paper's rear at design, N1 on the trailing link: the closure's ratio 0.38786, K 4.5131") {
		double r = indep_ratio(&link_v.corner[KS_RL], 0, 1);
		CHECK_NEAR(r, 0.38786, 5e-6);
		CHECK_NEAR(30 * r * r, 4.5131, 5e-5);
	}
	TEST("link spring: a seat near the link's line: length and ratio equal an independent closure, -30 .. +30 mm") {
		for (double s = -30; s <= 30.001; s += 15)
			compare(&near_v, KS_RL, s);
	}
	TEST("link spring: the right corner mirrors the left: the same length and ratio at +20 mm") {
		struct geo_corner l = row_at(&near_v, KS_RL, 20), r = row_at(&near_v, KS_RR, 20);
		CHECK_NEAR(r.motion_ratio, l.motion_ratio, 1e-9);
		CHECK_NEAR(r.spring_length, l.spring_length, 1e-9);
	}
	TEST("link spring: the old approximation (N1 a carrier point) differs; both ratios from the independent closure") {
		struct vehicle carrier_v = near_v;
		double rl, rc;
		carrier_v.corner[KS_RL].spring_on = carrier_v.corner[KS_RR].spring_on = SPRING_ON_CARRIER;
		rl = indep_ratio(&near_v.corner[KS_RL], 0, 1);
		rc = indep_ratio(&carrier_v.corner[KS_RL], 0, 0);
		CHECK_NEAR(row_at(&near_v, KS_RL, 0).motion_ratio, rl, 2e-6);
		CHECK_NEAR(row_at(&carrier_v, KS_RL, 0).motion_ratio, rc, 2e-6);
		printf("  ratio on the link %.5f, as a carrier point %.5f: %+.2f %%\n", rl, rc, 100 * (rc - rl) / rl);
		CHECK(fabs(rc - rl) > 1e-3);
	}
	TEST("link spring: the design position's figure is the same by the screw code and by susp_strut_length") {
		struct pose id;
		struct corner_kin k;
		struct corner_state st;
		struct ks_err err;
		pose_identity(&id);
		susp_place(&near_v.corner[KS_RL], &id, &id, &st);
		CHECK(susp_kinematics(&near_v.corner[KS_RL], &st, &k, &err) == KS_OK);
		CHECK_NEAR(k.strut_length, susp_strut_length(&near_v.corner[KS_RL], &id, &id), 1e-12);
		CHECK_NEAR(k.strut_length, v3_dist(near_v.corner[KS_RL].pt[1], near_v.corner[KS_RL].pt[2]), 1e-9);
	}
	TEST("link spring: corner 3: the paper's procedure and the exact check converge and agree to 0.01 deg") {
		static struct cornering a, b;
		struct ks_err err;
		for (int m = 0; m < LOAD_NMODELS; m++) {
			CHECK(corn_solve(&near_v, 3, (enum load_model)m, &a, &err) == KS_OK);
			CHECK(corn_check(&near_v, 3, (enum load_model)m, &b, &err) == KS_OK);
			CHECK_NEAR(a.final.roll, b.final.roll, 0.01 / 57.29577951);
			CHECK_NEAR(a.final.pitch, b.final.pitch, 0.01 / 57.29577951);
		}
	}
	TEST("link spring: bad joints refused naming the field; the corner unchanged") {
		struct ks_err err;
		struct corner c = near_v.corner[KS_RL], keep = c;
		v3_set(c.ulink.link, 0, 0.2, 1);
		CHECK(susp_validate(&c, &err) == KS_EINPUT && strstr(err.msg, "ujoint: the chassis and link axes are") != NULL);
		c = keep;
		v3_set(c.ulink.chassis, 0, 0, 0);
		CHECK(susp_validate(&c, &err) == KS_EINPUT && strstr(err.msg, "ujoint.chassis: the axis is zero") != NULL);
		c = keep;
		c.ulink.chain = -1;
		CHECK(susp_validate(&c, &err) == KS_EINPUT && strstr(err.msg, "spring_link: the spring's link must be one of the "
			"multi-link's rods, named by its carrier point (accepted: N4, N6, N8, N10, N12)") != NULL);
		c = keep;
		CHECK(susp_corner_equal(&near_v.corner[KS_RL], &keep));
	}
	return check_report();
}
