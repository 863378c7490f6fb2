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
#include "antiroll.h"
#include "compliance.h"
#include "cornering.h"
#include "link_forces.h"
#include "optimize.h"
#include "lua_vehicle.h"
#include "travel.h"
#include "ulink.h"
#include "travel_row_at.h"

#include <stdlib.h>
#include <string.h>

static struct vehicle paper, link_v, near_v, bar_v;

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
	/* and an anti-roll bar whose drop link sits on the same link, 60 % along it, 17 mm below its line */
	bar_v = paper;
	{
		struct susp_bar *b = &bar_v.corner[KS_RL].bar;
		memset(b, 0, sizeof *b);
		b->on = 1;
		v3_set(b->pivot, -1000, 560, 420);
		v3_set(b->arm, -1120, 600, 420);
		v3_set(b->link, -1121.4, 609.8, 240);
		b->link_on = SPRING_ON_LINK;
		b->rate = 20;
	}
	on_link(&bar_v, seat);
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

/* The test's own placing of the trailing link's point q (design) with the
 * carrier at `carrier`, the body held: the link's pose from the joint's two
 * angles (about the chassis axis, then the link's), solved by Gauss-Newton
 * so that the link points from its joint's centre N13 at its ball N12. */
static void link_pt(const struct corner *c, const struct pose *carrier, const vec3 q, vec3 out)
{
	const double *B = c->pt[12];
	vec3 k, l, A, d, d0, r;
	double a = 0, b = 0;
	v3_normalize(c->ulink.chassis, k);
	v3_normalize(c->ulink.link, l);
	pose_apply(carrier, c->pt[11], A);
	v3_sub(A, B, d);
	v3_normalize(d, d);
	v3_sub(c->pt[11], B, d0);
	v3_normalize(d0, d0);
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
	v3_sub(q, B, r);
	ujoint(k, l, a, b, r, out);
	v3_add(out, B, out);
}

/* the anti-roll bar's arm angle (right-hand about +Y) that closes its drop
 * link to the link point T (body held at the design): Newton from 0 */
static double bar_angle(const struct susp_bar *b, const vec3 T)
{
	double th = 0, L = v3_dist(b->arm, b->link);
	vec3 r;
	v3_sub(b->arm, b->pivot, r);
	for (int it = 0; it < 60; it++) {
		double c = cos(th), s = sin(th), f, df;
		vec3 A = { b->pivot[0] + r[0] * c + r[2] * s, b->pivot[1] + r[1], b->pivot[2] - r[0] * s + r[2] * c };
		vec3 dA = { -r[0] * s + r[2] * c, 0, -r[0] * c - r[2] * s }, e;
		v3_sub(A, T, e);
		f = v3_dot(e, e) - L * L;
		df = 2 * v3_dot(e, dA);
		th -= f / df;
		if (fabs(f) < 1e-11)
			break;
	}
	return th;
}

struct indep {
	double length, height, bar;
	vec3 contact; /* the carrier's point at the design's contact point */
};

/* the corner closed with its wheel centre at travel s; N1 as a point of the
 * link (on_link) or of the carrier */
static struct indep closure(const struct corner *c, double s, int link)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose id, carrier;
	struct corner_state st;
	struct ks_err err;
	struct indep out;
	vec3 N1, W, ax, P;
	pose_identity(&id);
	pose_identity(&carrier);
	if (susp_close_held(c, &id, HOLD_WHEEL_CENTRE, c->pt[L->wheel_center][2] + s, &carrier, &err)) {
		printf("closure at %g mm: %s\n", s, err.msg);
		exit(1);
	}
	if (!link)
		pose_apply(&carrier, c->pt[1], N1);
	else
		link_pt(c, &carrier, c->pt[1], N1);
	susp_place(c, &id, &carrier, &st);
	susp_wheel(c, &st, W, ax, P);
	out.length = v3_dist(N1, c->pt[2]);
	out.height = P[2];
	pose_apply(&carrier, c->pt[SUSP_CONTACT], out.contact);
	out.bar = 0;
	if (c->bar.on) {
		vec3 T;
		link_pt(c, &carrier, c->bar.link, T);
		out.bar = bar_angle(&c->bar, T);
	}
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

/* the carrier moved by h along the twist T = [v; w]: x -> Rot(h w) x + h v */
static void twist_pose(const screw6 T, double h, struct pose *p)
{
	vec3 w = { h * T[3], h * T[4], h * T[5] };
	pose_identity(p);
	rot_from_vector(w, p->R);
	v3_set(p->t, h * T[0], h * T[1], h * T[2]);
}

/* the step of the carrier's unit twist e_j: 1e-3 mm, 1e-6 rad */
#define TWIST_STEP(j) ((j) < 3 ? 1e-3 : 1e-6)

/* the spring's lengthening (spring) or the bar arm's turn (!spring) per
 * unit carrier twist e_j, by central differences of the test's own
 * placing of the link's points */
static void fd_row(const struct corner *c, int spring, double q[6])
{
	for (int j = 0; j < 6; j++) {
		screw6 e = { 0, 0, 0, 0, 0, 0 };
		double h = TWIST_STEP(j), f[2];
		e[j] = 1;
		for (int k = 0; k < 2; k++) {
			struct pose p;
			vec3 X;
			twist_pose(e, k ? -h : h, &p);
			link_pt(c, &p, spring ? c->pt[1] : c->bar.link, X);
			f[k] = spring ? v3_dist(X, c->pt[2]) : bar_angle(&c->bar, X);
		}
		q[j] = (f[0] - f[1]) / (2 * h);
	}
}

/* K of the corner with bushings of 2000 N/mm on every link */
static void stiffness(struct corner c, int spring_off, int bar, double K[6][6])
{
	struct ks_err err;
	for (int k = 0; k < SUSP_NWRENCH; k++)
		c.bushing[k] = 2000;
	c.spring_off = spring_off;
	c.bar.on = bar;
	if (cmpl_stiffness(&c, K, &err)) {
		printf("     cmpl_stiffness: %s\n", err.msg);
		CHECK(0);
	}
}

/* K1 - K0 against k q q^T, element by element */
static void check_row(double K1[6][6], double K0[6][6], double k, const double q[6])
{
	for (int a = 0; a < 6; a++)
		for (int b = 0; b < 6; b++) {
			double want = k * q[a] * q[b], scale = k * fabs(q[a]) * v3_norm(q) + k * fabs(q[b]) * v3_norm(q + 3) + 1e-9;
			CHECK_NEAR(K1[a][b] - K0[a][b], want, 2e-6 * scale);
		}
}

/* the link's own balance from what lf_solve reports: the ball's force on
 * the carrier (reversed on the link), the loads on it, the body's force and
 * couple at the joint; the couple normal to both axes (design pose) */
static void check_link_balance(const struct corner *c, const struct lf_corner *r)
{
	const double *A = c->pt[11], *B = c->pt[12];
	vec3 F = { 0, 0, 0 }, M = { 0, 0, 0 }, t, Fb;
	int jt = -1;
	for (int j = 0; j < r->njoints; j++)
		if (r->joint[j] == 11)
			jt = j;
	CHECK(r->ujoint && r->ujoint_chain == TRAILING && r->ujoint_point == 12 && jt >= 0);
	if (jt < 0)
		return;
	v3_scale(r->joint_force[jt], -1, Fb);
	v3_add(F, Fb, F);
	v3_cross(A, Fb, t);
	v3_add(M, t, M);
	for (int k = 0; k < r->link_nloads; k++) {
		v3_add(F, r->link_load[k], F);
		v3_cross(r->link_load_point[k], r->link_load[k], t);
		v3_add(M, t, M);
	}
	v3_add(F, r->ujoint_force, F);
	v3_cross(B, r->ujoint_force, t);
	v3_add(M, t, M);
	v3_add(M, r->ujoint_couple, M);
	CHECK(v3_norm(F) < 1e-8 * 5000 && v3_norm(M) < 1e-8 * 5000 * 2000);
	{
		vec3 k, l;
		v3_normalize(c->ulink.chassis, k);
		v3_normalize(c->ulink.link, l);
		CHECK(fabs(v3_dot(r->ujoint_couple, k)) < 1e-9 * (1 + v3_norm(r->ujoint_couple)));
		CHECK(fabs(v3_dot(r->ujoint_couple, l)) < 1e-9 * (1 + v3_norm(r->ujoint_couple)));
	}
	CHECK(r->residual_force < 1e-8 * 5000 && r->residual_moment < 1e-8 * 5000 * 2000);
}

/* forces at rest against the virtual work of the test's own closure: the
 * tyre force F at the carrier's point P, the spring and the bar (its moment
 * as reported) do no net work along the wheel's travel:
 * F.dP + f_s dL + m_b dtheta = 0 */
static void check_rest(const struct vehicle *v, const vec3 F)
{
	const struct corner *c = &v->corner[KS_RL];
	struct lf_corner r;
	struct ks_err err;
	struct indep lo, hi;
	vec3 P, dP;
	double h = 0.01, fs;
	if (lf_rest(v, KS_RL, F, &r, P, &err)) {
		printf("     lf_rest: %s\n", err.msg);
		CHECK(0);
		return;
	}
	CHECK_NEAR(v3_dist(P, c->pt[SUSP_CONTACT]), 0, 1e-9);
	check_link_balance(c, &r);
	CHECK(r.two_force[4] == 0 && r.force[4] == 0);
	lo = closure(c, -h, 1);
	hi = closure(c, h, 1);
	v3_sub(hi.contact, lo.contact, dP);
	fs = -(v3_dot(F, dP) + r.bar_moment * (hi.bar - lo.bar)) / (hi.length - lo.length);
	printf("     spring %.4f N by the solve, %.4f N by virtual work", r.spring, fs);
	if (c->bar.on)
		printf("; the bar's moment %.1f N mm", r.bar_moment);
	printf("\n");
	CHECK_NEAR(r.spring, fs, 2e-6 * fabs(fs) + 1e-6);
}

/* the rear corners after corner 3 and corner 3 ax=-4 (the tyre forces on
 * the carriers: the linkage model): balanced, the spring the load case's
 * own (F0 + its change), which its own equilibrium found */
static void check_case(const struct vehicle *v)
{
	static struct cornering corn;
	struct ks_err err;
	for (int m = 0; m < 2; m++) {
		struct load_case lc;
		corn_load_case(v, 3, m ? -4 : 0, LOAD_LINKAGE, &lc);
		if (corn_solve_lc(v, &lc, CORN_MAXITER, &corn, &err)) {
			printf("     load case: %s\n", err.msg);
			CHECK(0);
			continue;
		}
		for (int i = KS_RL; i <= KS_RR; i++) {
			struct lf_case f;
			if (lf_load_case(v, &corn, i, &f, &err)) {
				printf("     %s: %s\n", ks_corner_names[i], err.msg);
				CHECK(0);
				continue;
			}
			CHECK_NEAR(f.f.spring, f.case_spring, 1e-6 * fmax(1, fabs(f.case_spring)));
			CHECK(f.f.ujoint && f.f.residual_force < 1e-8 * 5000 && f.f.residual_moment < 1e-8 * 5000 * 2000);
		}
	}
}

/* K of the corner with its spring's mounts at N1 (a point of the link,
 * design position) and N3 by the test's own closure: the carrier closed at
 * +-0.01 mm of travel (cr, with the contact point's heights Pz; the
 * spring adds no constraint, so the carrier's motion does not depend on the
 * mounts), N1 placed by the link, the ratio by central differences */
struct kclose {
	struct pose cr[2];
	double Pz[2];
};

static void kclose_init(const struct corner *c, struct kclose *k)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose id;
	struct ks_err err;
	pose_identity(&id);
	for (int j = 0; j < 2; j++) {
		struct corner_state st;
		vec3 W, ax, P;
		pose_identity(&k->cr[j]);
		if (susp_close_held(c, &id, HOLD_WHEEL_CENTRE, c->pt[L->wheel_center][2] + (j ? -0.01 : 0.01), &k->cr[j], &err)) {
			printf("closure: %s\n", err.msg);
			exit(1);
		}
		susp_place(c, &id, &k->cr[j], &st);
		susp_wheel(c, &st, W, ax, P);
		k->Pz[j] = P[2];
	}
}

static double kclose_K(const struct corner *c, const struct kclose *k, const vec3 N1, const vec3 N3)
{
	double l[2], r;
	for (int j = 0; j < 2; j++) {
		vec3 X;
		link_pt(c, &k->cr[j], N1, X);
		l[j] = v3_dist(X, N3);
	}
	r = -(l[0] - l[1]) / (k->Pz[0] - k->Pz[1]);
	return c->ks * r * r;
}

/* the test's own search of the box for the largest K: 4000 pseudo-random
 * points, then a compass search (each coordinate +-step inside the box, the
 * step halved when nothing improves) from the best five */
static double search_box(const struct corner *c, const struct kclose *k, const struct strut_box *b)
{
	static double pts[4000][6], K[4000];
	unsigned long long seed = 12345;
	double best = 0;
	for (int i = 0; i < 4000; i++) {
		for (int j = 0; j < 6; j++) {
			seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
			pts[i][j] = b->lo[j / 3][j % 3] + (double)(seed >> 11) / 9007199254740992.0 * (b->hi[j / 3][j % 3] -
				b->lo[j / 3][j % 3]);
		}
		K[i] = kclose_K(c, k, pts[i], pts[i] + 3);
	}
	for (int start = 0; start < 5; start++) {
		int m = 0;
		double x[6], Kx, step = 0.25;
		for (int i = 1; i < 4000; i++)
			if (K[i] > K[m])
				m = i;
		memcpy(x, pts[m], sizeof x);
		Kx = K[m];
		K[m] = -1;
		while (step > 1e-7) {
			int moved = 0;
			for (int j = 0; j < 6; j++)
				for (int sg = -1; sg <= 1; sg += 2) {
					double y[6], lo = b->lo[j / 3][j % 3], hi = b->hi[j / 3][j % 3], Ky;
					memcpy(y, x, sizeof y);
					y[j] = fmin(hi, fmax(lo, x[j] + sg * step * (hi - lo)));
					Ky = kclose_K(c, k, y, y + 3);
					if (Ky > Kx) {
						memcpy(x, y, sizeof x);
						Kx = Ky;
						moved = 1;
					}
				}
			if (!moved)
				step /= 2;
		}
		best = fmax(best, Kx);
	}
	return best;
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
	TEST("link spring: forces at rest (fz 4000, fy -2500, fx 800 N): the carrier and the link balanced (its universal "
	     "joint's couple normal to both axes), the spring equal to the virtual work of the test's own closure") {
		vec3 F = { 800, -2500, 4000 }, Fz = { 0, 0, 4000 };
		check_rest(&near_v, F);
		check_rest(&near_v, Fz);
		check_rest(&link_v, F);
	}
	TEST("link spring: forces after corner 3 and corner 3 ax=-4 (linkage model): the spring from the solve is the "
	     "load case's own") {
		check_case(&near_v);
	}
	TEST("link spring: compliance: the spring's row of the carrier's stiffness is ks q q^T, q by central differences "
	     "of the test's own closure under each unit twist of the carrier") {
		double K1[6][6], K0[6][6], q[6];
		stiffness(near_v.corner[KS_RL], 0, 0, K1);
		stiffness(near_v.corner[KS_RL], 1, 0, K0);
		fd_row(&near_v.corner[KS_RL], 1, q);
		check_row(K1, K0, 30, q);
		/* and not the carrier point's row */
		CHECK(fabs(q[2]) > 0.01);
	}
	TEST("link bar: the drop link on the trailing link: the arm's angle and its gain equal the test's own closure, "
	     "-30 .. +30 mm; its row of the stiffness kt b b^T, b by central differences") {
		const struct corner *c = &bar_v.corner[KS_RL];
		const struct susp_layout *L = susp_layout(c->kind);
		double K1[6][6], K0[6][6], b[6];
		for (double s = -30; s <= 30.001; s += 15) {
			struct pose id, carrier;
			struct corner_state st;
			struct corner_kin kin;
			struct ks_err err;
			struct indep x = closure(c, s, 1), lo = closure(c, s - 0.01, 1), hi = closure(c, s + 0.01, 1);
			double th, gain;
			pose_identity(&id);
			pose_identity(&carrier);
			CHECK(susp_close_held(c, &id, HOLD_WHEEL_CENTRE, c->pt[L->wheel_center][2] + s, &carrier, &err) == KS_OK);
			susp_place(c, &id, &carrier, &st);
			CHECK(arb_angle(c, &st, &th, &err) == KS_OK);
			CHECK_NEAR(th, x.bar, 1e-9);
			CHECK(susp_kinematics_at(c, &st, CONTACT_WHEEL, &kin, &err) == KS_OK);
			gain = arb_gain(c, &st, &kin, th);
			/* S_H raises the body over the wheel: the gain is the turn per mm the wheel drops */
			CHECK_NEAR(gain, -(hi.bar - lo.bar) / (hi.height - lo.height), 1e-6 * fabs(gain) + 1e-9);
			if (s == 0)
				printf("     at design: the bar arm turns %.6f deg per mm of the wheel's rise\n",
					(hi.bar - lo.bar) / (hi.height - lo.height) * 57.29577951);
		}
		stiffness(*c, 0, 1, K1);
		stiffness(*c, 0, 0, K0);
		fd_row(c, 0, b);
		check_row(K1, K0, arb_kt(&c->bar), b);
		CHECK(fabs(b[2]) > 1e-4);
	}
	TEST("link bar: forces at rest with the bar sharing the load: both links' loads balanced, the virtual work "
	     "with the bar's moment; after corner 3 the spring is the load case's own") {
		vec3 F = { 800, -2500, 4000 };
		check_rest(&bar_v, F);
		check_case(&bar_v);
	}
	TEST("link bar: link_on = \"link\" without the spring on a link is refused naming the field") {
		struct ks_err err;
		struct corner c = bar_v.corner[KS_RL];
		c.spring_on = SPRING_ON_CARRIER;
		CHECK(susp_validate(&c, &err) == KS_EINPUT && strstr(err.msg, "antiroll_bar.link_on: \"link\" puts the "
			"drop link on the spring's link") != NULL);
	}
	TEST("link spring: opt strut rear moves N1 (a point of the link) and N3 in their boxes: K before and after equal "
	     "the test's own closure, and no point of its own search of the box gives a larger K") {
		static struct opt_k_result r;
		const struct corner *c = &near_v.corner[KS_RL];
		struct kclose k;
		struct ks_err err;
		double best;
		CHECK(opt_strut_K(&near_v, KS_REAR, NULL, &r, &err) == KS_OK);
		kclose_init(c, &k);
		CHECK_NEAR(r.a.K_before, kclose_K(c, &k, c->pt[1], c->pt[2]), 1e-6 * r.a.K_before);
		CHECK_NEAR(r.a.K_after, kclose_K(c, &k, r.a.N1, r.a.N3), 1e-6 * r.a.K_after);
		best = search_box(c, &k, &near_v.box[KS_REAR]);
		printf("     K %.4f -> %.4f N/mm by opt strut, %.4f by the test's search\n", r.a.K_before, r.a.K_after, best);
		CHECK(r.a.K_after >= best * (1 - 1e-6));
		CHECK(r.a.K_after <= best * (1 + 1e-4));
		for (int j = 0; j < 3; j++) {
			CHECK(r.a.N1[j] >= near_v.box[KS_REAR].lo[0][j] && r.a.N1[j] <= near_v.box[KS_REAR].hi[0][j]);
			CHECK(r.a.N3[j] >= near_v.box[KS_REAR].lo[1][j] && r.a.N3[j] <= near_v.box[KS_REAR].hi[1][j]);
		}
	}
	TEST("link spring: opt's gradient of K in N1 and N3 equals central differences of the test's own closure") {
		struct opt_kfun f;
		struct kclose k;
		struct ks_err err;
		const struct corner *c = &near_v.corner[KS_RL];
		double g[6];
		vec3 N1 = { -1200, 700, 250 }, N3 = { -1450, 500, 800 };
		CHECK(opt_kfun_init(c, &f, &err) == KS_OK);
		kclose_init(c, &k);
		CHECK_NEAR(opt_kfun_eval(&f, N1, N3, g, NULL), kclose_K(c, &k, N1, N3), 1e-6 * kclose_K(c, &k, N1, N3));
		for (int j = 0; j < 6; j++) {
			vec3 p[2][2];
			double K[2], h = 1e-3;
			for (int sg = 0; sg < 2; sg++) {
				v3_copy(N1, p[sg][0]);
				v3_copy(N3, p[sg][1]);
				p[sg][j / 3][j % 3] += sg ? -h : h;
				K[sg] = kclose_K(c, &k, p[sg][0], p[sg][1]);
			}
			CHECK_NEAR(g[j], (K[0] - K[1]) / (2 * h), 1e-5 * (fabs(g[j]) + 1e-3));
		}
	}
	return check_report();
}
