/* unit_joints.c - corners held by joints at the body: the trailing arm and
 * the semi-trailing arm (the carrier on a revolute about the body axis
 * NA-NB) and the three-link (the carrier on a ball joint NA plus two rods).
 * Every figure is checked against a computation of the test's own that
 * knows no screws: the arm turned about its axis by a small angle (its own
 * rotation formula), the three-link closed by the test's own Newton on the
 * two rods' lengths; the motion ratio, the camber and toe change per mm
 * and the exact closure at 30 mm of travel come from those positions.  A
 * corner that is not one degree of freedom is refused naming its joints.
 * The forces on the joints (link_forces.h) are checked by balances summed
 * here from the points: the carrier's (forces and moments about O), a
 * revolute arm's about its axis with the tyre and the spring alone, the
 * rocker's about its axis, the loaded arm's about its pivots, and the
 * spring's force by the virtual work of the exact closure. */
#include "check.h"
#include "fixtures.h"
#include "geometry.h"
#include "link_forces.h"

#include <math.h>
#include <string.h>

#define DEG (180.0 / M_PI)

static const char front[] =
	"  front = double_wishbone {\n"
	"    contact = {1285, 705, 0}, spring = 28,\n"
	"    wheel_center = {1285, 705, 290}, spindle = {1285, 605, 290},\n"
	"    N1 = {1275, 590, 195}, N3 = {1300, 520, 640}, N4 = {1275, 615, 545},\n"
	"    N51 = {1180, 380, 540}, N52 = {1400, 380, 552}, N6 = {1150, 650, 300},\n"
	"    N7 = {1140, 340, 305}, N8 = {1290, 675, 140}, N91 = {1100, 330, 160},\n"
	"    N92 = {1440, 330, 158},\n"
	"  },\n";

/* a vehicle file of the front above and the rear `rear` */
static int load(const char *path, const char *rear, struct vehicle *v, struct ks_err *err)
{
	char text[4096];
	snprintf(text, sizeof text, "return vehicle {\n  name = 'joints', mass = 1180, cg = {0, 0, 520},\n%s%s}\n",
		front, rear);
	if (fixture_write(path, text))
		return -1;
	return vfile_load(path, v, err);
}

/* ---- the test's own kinematics: no screws --------------------------------- */

/* p turned by th about the line through A along the unit vector u (Rodrigues) */
static void turn(const double *p, const double *A, const double *u, double th, double *out)
{
	double r[3], x[3], c = cos(th), s = sin(th), d;
	for (int i = 0; i < 3; i++)
		r[i] = p[i] - A[i];
	d = u[0] * r[0] + u[1] * r[1] + u[2] * r[2];
	x[0] = u[1] * r[2] - u[2] * r[1];
	x[1] = u[2] * r[0] - u[0] * r[2];
	x[2] = u[0] * r[1] - u[1] * r[0];
	for (int i = 0; i < 3; i++)
		out[i] = A[i] + r[i] * c + x[i] * s + u[i] * d * (1 - c);
}

static double dist(const double *a, const double *b)
{
	return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* camber and toe (rad) of the spin axis spindle -> wheel centre */
static void angles(const double *W, const double *S, double *camber, double *toe)
{
	double a[3], n;
	for (int i = 0; i < 3; i++)
		a[i] = W[i] - S[i];
	n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
	*camber = asin(-a[2] / n);
	*toe = atan2(a[0], fabs(a[1]));
}

/* A carrier position of the test: its points P, W, S, N1 (the others' body
 * points stay) */
struct posn {
	double P[3], W[3], S[3], N1[3];
};

/* the arm of corner c turned by th about NA -> NB */
static void arm_turned(const struct corner *c, double th, struct posn *q)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *A = c->pt[3], *B = c->pt[4];
	double u[3], n;
	for (int i = 0; i < 3; i++)
		u[i] = B[i] - A[i];
	n = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
	for (int i = 0; i < 3; i++)
		u[i] /= n;
	turn(c->pt[SUSP_CONTACT], A, u, th, q->P);
	turn(c->pt[L->wheel_center], A, u, th, q->W);
	turn(c->pt[L->spindle], A, u, th, q->S);
	turn(c->pt[L->strut[0]], A, u, th, q->N1);
}

/* The three-link carrier turned about its ball joint NA by the rotation
 * vector phi (the test's own: Rodrigues about phi / |phi|). */
static void ball_turned(const struct corner *c, const double *phi, const double *p, double *out)
{
	double n = sqrt(phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2]), u[3];
	if (n < 1e-300) {
		memcpy(out, p, 3 * sizeof *out);
		return;
	}
	for (int i = 0; i < 3; i++)
		u[i] = phi[i] / n;
	turn(p, c->pt[3], u, n, out);
}

/* the three residuals: the two rods' lengths and the contact point's height */
static void three_link_res(const struct corner *c, const double *phi, double Pz, double *e)
{
	double a[3];
	ball_turned(c, phi, c->pt[4], a);
	e[0] = dist(a, c->pt[5]) - dist(c->pt[4], c->pt[5]);
	ball_turned(c, phi, c->pt[6], a);
	e[1] = dist(a, c->pt[7]) - dist(c->pt[6], c->pt[7]);
	ball_turned(c, phi, c->pt[SUSP_CONTACT], a);
	e[2] = a[2] - Pz;
}

/* Newton (finite-difference Jacobian, Cramer) for the three-link carrier with
 * its contact point at height Pz; its points in q */
static int three_link_close(const struct corner *c, double Pz, struct posn *q)
{
	const struct susp_layout *L = susp_layout(c->kind);
	double phi[3] = { 0, 0, 0 };
	for (int it = 0; it < 50; it++) {
		double e[3], J[3][3], h = 1e-7, det, x[3];
		three_link_res(c, phi, Pz, e);
		if (fabs(e[0]) + fabs(e[1]) + fabs(e[2]) < 1e-12)
			break;
		for (int j = 0; j < 3; j++) {
			double p2[3] = { phi[0], phi[1], phi[2] }, ep[3], em[3];
			p2[j] += h;
			three_link_res(c, p2, Pz, ep);
			p2[j] -= 2 * h;
			three_link_res(c, p2, Pz, em);
			for (int i = 0; i < 3; i++)
				J[i][j] = (ep[i] - em[i]) / (2 * h);
		}
		det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
		      J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
		if (fabs(det) < 1e-300)
			return -1;
		for (int k = 0; k < 3; k++) {
			double M[3][3];
			memcpy(M, J, sizeof M);
			for (int i = 0; i < 3; i++)
				M[i][k] = -e[i];
			x[k] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
				M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) / det;
		}
		for (int k = 0; k < 3; k++)
			phi[k] += x[k];
	}
	ball_turned(c, phi, c->pt[SUSP_CONTACT], q->P);
	ball_turned(c, phi, c->pt[L->wheel_center], q->W);
	ball_turned(c, phi, c->pt[L->spindle], q->S);
	ball_turned(c, phi, c->pt[L->strut[0]], q->N1);
	return 0;
}

/* Rates from two positions qm, qp either side of the design: the motion
 * ratio (the strut's compression per mm the contact point rises) and the
 * camber and toe change per mm of the wheel centre's rise */
static void rates(const struct corner *c, const struct posn *qm, const struct posn *qp, double *ratio,
		double *camber_gain, double *toe_gain)
{
	const double *N3 = c->pt[susp_layout(c->kind)->strut[1]];
	double gm, gp, tm, tp, dW = qp->W[2] - qm->W[2];
	*ratio = -(dist(qp->N1, N3) - dist(qm->N1, N3)) / (qp->P[2] - qm->P[2]);
	angles(qm->W, qm->S, &gm, &tm);
	angles(qp->W, qp->S, &gp, &tp);
	*camber_gain = (gp - gm) / dW;
	*toe_gain = (tp - tm) / dW;
}

/* the screw code's corner and geometry at rest against the test's rates */
static void check_corner(const struct vehicle *v, int i, double ratio, double camber_gain, double toe_gain,
		const double *axis_point, const double *axis_dir)
{
	struct vehicle_kin k;
	struct geo_vehicle g;
	struct ks_err err;
	const struct corner_kin *ck;
	fixture_design_kin(v, &k);
	ck = &k.c[i];
	CHECK(ck->rank == 5);
	CHECK_NEAR(ck->ratio, ratio, 1e-6);
	CHECK_NEAR(ck->K, susp_rate(&v->corner[i]) * ratio * ratio, 1e-4);
	for (int w = 0; w < SUSP_NWRENCH; w++)
		CHECK_NEAR(scr_reciprocal(ck->wrench[w], ck->S_H), 0, 1e-9);
	if (axis_dir) {
		/* S_H a pure turn about the axis: w along it, v = A x w */
		double wn = sqrt(v3_dot(ck->S_H + 3, ck->S_H + 3)), cr = fabs(v3_dot(ck->S_H + 3, axis_dir)) / wn, m[3];
		CHECK_NEAR(cr, 1, 1e-12);
		v3_cross(axis_point, ck->S_H + 3, m);
		for (int j = 0; j < 3; j++)
			CHECK_NEAR(ck->S_H[j], m[j], 1e-9 * (1 + fabs(m[j])));
	}
	CHECK(geo_vehicle_rest(v, &g, &err) == KS_OK);
	CHECK(g.c[i].kingpin == GEO_KINGPIN_NONE);
	CHECK_NEAR(g.c[i].camber_gain * DEG, camber_gain * DEG, 1e-6);
	CHECK_NEAR(g.c[i].bump_steer * DEG, toe_gain * DEG, 1e-6);
	CHECK_NEAR(g.c[i].motion_ratio, ratio, 1e-6);
}

static const char semi_rear[] =
	"  rear = semi_trailing_arm {\n"
	"    contact = {-1285, 705, 0}, spring = 60,\n"
	"    wheel_center = {-1285, 705, 290}, spindle = {-1285, 605, 290},\n"
	"    NA = {-1000, 500, 240}, pivot_inner = {-1109.2, 200, 253.1},\n"
	"    N1 = {-1190, 560, 180}, N3 = {-1205, 545, 470},\n"
	"  },\n";

static const char trailing_rear[] =
	"  rear = trailing_arm {\n"
	"    contact = {-1285, 705, 0}, spring = 50,\n"
	"    wheel_center = {-1285, 705, 290}, spindle = {-1285, 605, 290},\n"
	"    NA = {-860, 690, 300}, NB = {-860, 500, 300},\n"
	"    N1 = {-1180, 640, 200}, N3 = {-1200, 630, 520},\n"
	"  },\n";

static const char three_rear[] =
	"  rear = three_link {\n"
	"    contact = {-1285, 705, 0}, spring = 55,\n"
	"    wheel_center = {-1285, 705, 290}, spindle = {-1285, 605, 290},\n"
	"    arm_pivot = {-900, 520, 300},\n"
	"    N4 = {-1300, 560, 420}, N5 = {-1300, 260, 440},\n"
	"    lower_link_outer = {-1320, 600, 160}, lower_link_inner = {-1330, 250, 180},\n"
	"    N1 = {-1290, 560, 180}, N3 = {-1300, 520, 470},\n"
	"  },\n";

static void test_arm(const char *what, const char *rear, const char *path)
{
	struct vehicle v;
	struct ks_err err;
	struct posn qm, qp;
	double ratio, cg, tg, u[3], h = 1e-5;
	const struct corner *c;
	char name[400];
	snprintf(name, sizeof name, "%s: loads; the wheel carrier turns about NA-NB", what);
	int loaded = 0;
	TEST(name) {
		CHECK((loaded = load(path, rear, &v, &err) == KS_OK));
	}
	if (!loaded)
		return;
	c = &v.corner[KS_RL];
	v3_sub(c->pt[4], c->pt[3], u);
	v3_normalize(u, u);
	arm_turned(c, -h, &qm);
	arm_turned(c, h, &qp);
	rates(c, &qm, &qp, &ratio, &cg, &tg);
	snprintf(name, sizeof name, "%s: S_H the turn about NA-NB, motion ratio, K, camber and toe per mm from the arm "
		"turned by +-1e-5 rad (ratio %.6f, camber %.5f deg/mm, toe %.5f deg/mm)", what, ratio, cg * DEG, tg * DEG);
	TEST(name) {
		check_corner(&v, KS_RL, ratio, cg, tg, c->pt[3], u);
		check_corner(&v, KS_RR, ratio, cg, tg, NULL, NULL); /* the mirror */
	}
	snprintf(name, sizeof name, "%s: exact closure at +30 mm of wheel travel is the arm turned about its axis", what);
	TEST(name) {
		/* the test's own bisection on the angle that raises W by 30 mm */
		double lo = -0.5, hi = 0.5, W0 = c->pt[susp_layout(c->kind)->wheel_center][2];
		struct posn q;
		struct pose body, carrier;
		struct corner_state st;
		arm_turned(c, lo, &q);
		int neg_lo = q.W[2] - W0 - 30 < 0;
		for (int it = 0; it < 200; it++) {
			double mid = 0.5 * (lo + hi);
			arm_turned(c, mid, &q);
			if ((q.W[2] - W0 - 30 < 0) == neg_lo)
				lo = mid;
			else
				hi = mid;
		}
		arm_turned(c, 0.5 * (lo + hi), &q);
		pose_identity(&body);
		pose_identity(&carrier);
		CHECK(susp_close_held(c, &body, HOLD_WHEEL_CENTRE, W0 + 30, &carrier, &err) == KS_OK);
		susp_place(c, &body, &carrier, &st);
		CHECK_NEAR(dist(st.pt[SUSP_CONTACT], q.P), 0, 1e-6);
		CHECK_NEAR(dist(st.pt[susp_layout(c->kind)->spindle], q.S), 0, 1e-6);
		CHECK_NEAR(susp_strut_length(c, &body, &carrier), dist(q.N1, c->pt[2]), 1e-6);
	}
}

static void test_three_link(void)
{
	struct vehicle v;
	struct ks_err err;
	struct posn qm, qp, q0;
	double ratio, cg, tg, h = 1e-4;
	const struct corner *c;
	char name[400];
	int loaded = 0;
	TEST("three-link: loads (ball joint NA, upper link N4-N5, lower link N6-N7)") {
		CHECK((loaded = load("build/tests/out/joints_three.lua", three_rear, &v, &err) == KS_OK));
	}
	if (!loaded)
		return;
	c = &v.corner[KS_RL];
	CHECK(three_link_close(c, 0, &q0) == 0);
	CHECK_NEAR(dist(q0.P, c->pt[SUSP_CONTACT]), 0, 1e-9);
	CHECK(three_link_close(c, -h, &qm) == 0);
	CHECK(three_link_close(c, h, &qp) == 0);
	rates(c, &qm, &qp, &ratio, &cg, &tg);
	snprintf(name, sizeof name, "three-link: motion ratio, K, camber and toe per mm against the test's own closure "
		"of the rods at P +-1e-4 mm (ratio %.6f, camber %.5f deg/mm, toe %.5f deg/mm)", ratio, cg * DEG, tg * DEG);
	TEST(name) {
		struct vehicle_kin k;
		double m[3];
		check_corner(&v, KS_RL, ratio, cg, tg, NULL, NULL);
		/* the carrier turns about the ball joint: S_H's axis passes through NA */
		fixture_design_kin(&v, &k);
		v3_cross(c->pt[3], k.c[KS_RL].S_H + 3, m);
		for (int j = 0; j < 3; j++)
			CHECK_NEAR(k.c[KS_RL].S_H[j], m[j], 1e-9 * (1 + fabs(m[j])));
	}
}

static void test_refused(void)
{
	struct vehicle v;
	struct ks_err err;
	char rear[600];
	TEST("not one degree of freedom: a trailing arm whose pivots coincide is refused naming them") {
		snprintf(rear, sizeof rear, "%s", trailing_rear);
		char *p = strstr(rear, "NB = {-860, 500, 300}");
		memcpy(p, "NB = {-860, 690, 300}", strlen("NB = {-860, 690, 300}"));
		CHECK(load("build/tests/out/joints_bad1.lua", rear, &v, &err) != KS_OK);
		CHECK(strstr(err.msg, "NA and NB coincide") && strstr(err.msg, "revolute axis NA-NB"));
		printf("     %s\n", err.msg);
	}
	TEST("a trailing arm's axis must be parallel to Y: a swept one is refused naming its pivots") {
		snprintf(rear, sizeof rear, "%s", trailing_rear);
		char *p = strstr(rear, "NB = {-860, 500, 300}");
		memcpy(p, "NB = {-900, 500, 300}", strlen("NB = {-900, 500, 300}"));
		CHECK(load("build/tests/out/joints_bad2.lua", rear, &v, &err) != KS_OK);
		CHECK(strstr(err.msg, "NA, NB") && strstr(err.msg, "parallel to Y") && strstr(err.msg, "semi_trailing_arm"));
		printf("     %s\n", err.msg);
	}
	TEST("not one degree of freedom: a three-link whose lower link points at the ball joint is refused naming the "
	     "dependent joints") {
		/* N7 on the line N6 -> NA: the rod's force passes through the ball */
		snprintf(rear, sizeof rear, "%s", three_rear);
		char *p = strstr(rear, "lower_link_inner = {-1330, 250, 180}");
		const char *with = "lower_link_inner = {-1068, 552, 244}"; /* N6 + 0.6 (NA - N6) */
		memcpy(p, with, strlen(with));
		CHECK(load("build/tests/out/joints_bad3.lua", rear, &v, &err) != KS_OK);
		CHECK(strstr(err.msg, "rank 4") && strstr(err.msg, "the wheel has 2 degrees of freedom, not 1") && strstr(err.msg, "ball joint NA") && strstr(err.msg, "N6-N7"));
		printf("     %s\n", err.msg);
	}
}


/* ---- the forces on the joints: balances summed from the points ------------ */

static void add_force(double *F, double *M, const double *at, const double *f)
{
	double m[3];
	v3_add(F, f, F);
	v3_cross(at, f, m);
	v3_add(M, m, M);
}

/* k times the unit vector a -> b */
static void along(const double *a, const double *b, double k, double *out)
{
	v3_sub(b, a, out);
	v3_scale(out, k / v3_norm(out), out);
}

/* the moment of f at p about the axis through A along the unit e */
static double axis_moment(const double *p, const double *f, const double *A, const double *e)
{
	double r[3], m[3];
	v3_sub(p, A, r);
	v3_cross(r, f, m);
	return v3_dot(m, e);
}

/* The forces of corner i (design position) under F at P against the test's
 * balances; prints the joints' loads in the test's name. */
static void check_forces(const char *what, const struct vehicle *v, int i, const double *F)
{
	const struct corner *c = &v->corner[i];
	const struct susp_layout *L = susp_layout(c->kind);
	const struct susp_rocker *rk = &c->rocker;
	struct lf_corner r;
	struct ks_err err;
	double P[3], sf[3] = { 0, 0, 0 }, sm[3] = { 0, 0, 0 }, f[3], scale = v3_norm(F), mr = 0;
	char name[600];
	int n;
	TEST(what) {
		CHECK(lf_rest(v, i, F, &r, P, &err) == KS_OK);
	}
	if (lf_rest(v, i, F, &r, P, &err))
		return;
	/* the spring's force from the virtual work of the exact closure */
	{
		const double h = 0.01;
		struct pose body, cp[2];
		double l[2], W[2][3], work = 0;
		pose_identity(&body);
		for (int s = 0; s < 2; s++) {
			pose_identity(&cp[s]);
			if (susp_close_ground(c, &body, s ? -h : h, &cp[s], &err))
				printf("     closure: %s\n", err.msg);
			pose_apply(&cp[s], c->pt[SUSP_CONTACT], W[s]);
			l[s] = susp_strut_length(c, &body, &cp[s]);
		}
		for (int j = 0; j < 3; j++)
			work += F[j] * (W[0][j] - W[1][j]);
		mr = -work / (l[0] - l[1]); /* F.dP + f_s dl = 0 */
	}
	n = snprintf(name, sizeof name, "%s: spring %.3f N = -F.dP/dl of the exact closure (%.3f N)", what, r.spring, mr);
	for (int j = 0; j < r.njoints && n > 0 && (size_t)n < sizeof name; j++)
		n += snprintf(name + n, sizeof name - (size_t)n, "; %s %.2f N, %.1f N mm", L->pt[r.joint[j]],
			v3_norm(r.joint_force[j]), v3_norm(r.joint_moment[j]));
	TEST(name) {
		CHECK_NEAR(r.spring, mr, 1e-5 * fabs(r.spring));
	}
	snprintf(name, sizeof name, "%s: the carrier's balance summed from the points (tyre, rods, joints' forces and "
		"couples, the spring or the rocker's rod)", what);
	TEST(name) {
		add_force(sf, sm, P, F);
		for (int k = 0; k < r.nlinks; k++)
			if (r.two_force[k]) {
				along(c->pt[r.link[k][0]], c->pt[r.link[k][1]], r.force[k], f);
				add_force(sf, sm, c->pt[r.link[k][0]], f);
			}
		for (int j = 0; j < r.njoints; j++) {
			const struct susp_chain *ch = &L->chain[r.joint_chain[j]];
			if (ch->kind == CHAIN_SPHERICAL || ch->kind == CHAIN_REVOLUTE || (r.arm_loaded && r.joint[j] == r.arm_ball)) {
				add_force(sf, sm, c->pt[r.joint[j]], r.joint_force[j]);
				v3_add(sm, r.joint_moment[j], sm);
			}
			if (ch->kind == CHAIN_REVOLUTE) {
				/* the couple is normal to the axis */
				double d[3];
				v3_sub(c->pt[ch->b], c->pt[ch->a], d);
				CHECK_NEAR(v3_dot(r.joint_moment[j], d) / v3_norm(d), 0, 1e-9 * scale * 1000);
			}
		}
		if (!rk->on) {
			along(c->pt[L->strut[1]], c->pt[L->strut[0]], r.spring, f); /* away from N3 */
			add_force(sf, sm, c->pt[L->strut[0]], f);
		} else if (rk->rod_on == ROCKER_ON_CARRIER) {
			along(rk->rod[1], rk->rod[0], r.rod_force, f); /* away from the rocker */
			add_force(sf, sm, rk->rod[0], f);
		}
		CHECK_NEAR(v3_norm(sf), 0, 1e-9 * scale);
		CHECK_NEAR(v3_norm(sm), 0, 1e-6 * scale);
	}
	if (L->chain[0].kind == CHAIN_REVOLUTE && !rk->on) {
		/* the arm's balance about its axis takes the tyre and the spring alone */
		snprintf(name, sizeof name, "%s: about the axis NA-NB the tyre's moment and the spring's cancel", what);
		TEST(name) {
			double e[3], fs[3];
			v3_sub(c->pt[4], c->pt[3], e);
			v3_normalize(e, e);
			along(c->pt[L->strut[1]], c->pt[L->strut[0]], r.spring, fs);
			CHECK_NEAR(axis_moment(P, F, c->pt[3], e) + axis_moment(c->pt[L->strut[0]], fs, c->pt[3], e), 0,
				1e-6 * scale);
		}
	}
	if (rk->on) {
		snprintf(name, sizeof name, "%s: the rocker's balance about its axis (spring %.3f N, rod %.3f N)%s", what,
			r.spring, r.rod_force, rk->rod_on == ROCKER_ON_CARRIER ? "" : "; the arm's about its pivots");
		TEST(name) {
			double e[3], fq[3], fr[3], fm[3];
			v3_sub(rk->axis[1], rk->axis[0], e);
			v3_normalize(e, e);
			along(rk->spring[1], rk->spring[0], r.spring, fq); /* the spring pushes Q away from N */
			along(rk->rod[0], rk->rod[1], r.rod_force, fr);    /* the rod pushes R away from M */
			CHECK_NEAR(axis_moment(rk->spring[0], fq, rk->axis[0], e) + axis_moment(rk->rod[1], fr, rk->axis[0], e),
				0, 1e-6 * scale);
			v3_scale(fr, -1, fm);
			CHECK_NEAR(v3_dist(fm, r.rod_member_force), 0, 1e-9 * scale);
			if (rk->rod_on != ROCKER_ON_CARRIER) {
				/* the arm: its ball joint's force on the carrier is -(its force on the arm) */
				const struct susp_chain *ch = &L->chain[r.arm_chain];
				double d[3], fa[3];
				int jt = 0;
				while (jt < r.njoints && r.joint[jt] != ch->a)
					jt++;
				v3_sub(c->pt[ch->c], c->pt[ch->b], d);
				v3_normalize(d, d);
				v3_scale(r.joint_force[jt], -1, fa);
				CHECK(jt < r.njoints);
				CHECK_NEAR(axis_moment(c->pt[ch->a], fa, c->pt[ch->b], d) +
					axis_moment(rk->rod[0], fm, c->pt[ch->b], d), 0, 1e-6 * scale);
			}
		}
	}
}

static void test_forces(void)
{
	struct vehicle v;
	struct ks_err err;
	const double Fz[3] = { 0, 0, 1000 }, Fc[3] = { -800, -1500, 3000 };
	int ok = 0;
	TEST("forces: vehicles/semi_trailing.lua, vehicles/fs_pushrod.lua and a three-link load") {
		CHECK((ok = vfile_load("vehicles/semi_trailing.lua", &v, &err) == KS_OK));
	}
	if (!ok)
		return;
	check_forces("forces, semi-trailing rear left, 1 kN vertical", &v, KS_RL, Fz);
	check_forces("forces, semi-trailing rear right, braking and cornering", &v, KS_RR, Fc);
	if (load("build/tests/out/joints_three_forces.lua", three_rear, &v, &err) == KS_OK) {
		check_forces("forces, three-link rear left, 1 kN vertical", &v, KS_RL, Fz);
		check_forces("forces, three-link rear left, braking and cornering", &v, KS_RL, Fc);
	}
	if (vfile_load("vehicles/fs_pushrod.lua", &v, &err) == KS_OK) {
		check_forces("forces, FS pushrod front left (rod on the lower arm), 1 kN vertical", &v, KS_FL, Fz);
		check_forces("forces, FS pushrod front right, braking and cornering", &v, KS_FR, Fc);
		check_forces("forces, FS pullrod rear left (rod on the upper arm), braking and cornering", &v, KS_RL, Fc);
	}
	if (load("build/tests/out/joints_trailing_forces.lua", trailing_rear, &v, &err) == KS_OK) {
		/* a rocker on the carrier: a trailing arm's spring through a rocker */
		struct corner *c = &v.corner[KS_RL];
		struct susp_rocker rk = { .on = 1, .rod_on = ROCKER_ON_CARRIER,
			.rod = { { -1180, 640, 200 }, { -1150, 600, 480 } },
			.axis = { { -1100, 700, 480 }, { -1200, 700, 480 } },
			.spring = { { -1150, 700, 380 }, { -1150, 400, 390 } } };
		c->rocker = rk;
		susp_mirror(c, &v.corner[KS_RR]);
		TEST("forces: a trailing arm whose spring acts through a rocker on the arm validates") {
			CHECK(susp_validate(c, &err) == KS_OK);
		}
		check_forces("forces, trailing arm, the rod on the carrier, braking and cornering", &v, KS_RL, Fc);
	}
}

int main(void)
{
	test_arm("semi-trailing arm", semi_rear, "build/tests/out/joints_semi.lua");
	test_arm("trailing arm", trailing_rear, "build/tests/out/joints_trailing.lua");
	test_three_link();
	test_refused();
	test_forces();
	return check_report();
}
