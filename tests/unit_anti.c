/* unit_anti.c - anti-dive, anti-lift and anti-squat and the rest of a K&C
 * sheet: the side-view slopes and anti-percentages of the paper's vehicle
 * (bias 0.6, outboard and inboard brakes, rear and front drive) to their
 * printed digits; every figure against an independent computation here:
 * the slopes, the wheelbase change and the ride rates from finite
 * differences of exact closures (susp_close_ground, the wheel moved by
 * +-0.01 mm), roll camber and roll steer from the body rolled by +-1e-4 rad
 * with both wheels closed on the ground, the ride frequency, heave and
 * pitch rates from those ride rates and the lever rule, and the compliance
 * under a longitudinal force at P and at W and an aligning moment from a
 * stiffness assembled here out of the exact link lengths' differences, the
 * preload's share of the wheel rate (gravity on) from the strut's second
 * difference of exact closures; on the paper's vehicle, the MacPherson
 * one and with another bias, drive, brakes and CG height. */
#include "check.h"
#include "compliance.h"
#include "fixtures.h"
#include "quantities.h"
#include "ride.h"
#include "travel.h"

#include <stdlib.h>

#define DEG (180.0 / M_PI)
#define DZ 0.01     /* mm: the wheel's move either side */
#define PHI 1e-4    /* rad: the body's roll either side */

static struct vehicle paper, mac;

/* ---- independent figures, from exact closures ------------------------------ */

/* a carrier point q (design position) placed by the carrier's pose */
static void placed(const struct pose *carrier, const double *q, vec3 out)
{
	pose_apply(carrier, q, out);
}

/* corner c closed for the body pose with its contact point at height z */
static struct pose closed(const struct corner *c, const struct pose *body, double z)
{
	struct pose cp;
	struct ks_err err;
	pose_identity(&cp);
	if (susp_close_ground(c, body, z, &cp, &err)) {
		printf("closure failed: %s\n", err.msg);
		exit(1);
	}
	return cp;
}

struct fd_corner {
	double slope_P, slope_W; /* dx / dz of the carrier's points at P and at W, body held */
	double ratio, K, ride;   /* the strut's shortening per mm of P's rise, ks ratio^2, in series with the tyre */
};

static struct fd_corner fd_corner(const struct corner *c)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose id, up, down;
	vec3 Pu, Pd, Wu, Wd;
	struct fd_corner f;
	pose_identity(&id);
	up = closed(c, &id, DZ);
	down = closed(c, &id, -DZ);
	placed(&up, c->pt[SUSP_CONTACT], Pu);
	placed(&down, c->pt[SUSP_CONTACT], Pd);
	placed(&up, c->pt[L->wheel_center], Wu);
	placed(&down, c->pt[L->wheel_center], Wd);
	f.slope_P = (Pu[0] - Pd[0]) / (Pu[2] - Pd[2]);
	f.slope_W = (Wu[0] - Wd[0]) / (Wu[2] - Wd[2]);
	f.ratio = (susp_strut_length(c, &id, &down) - susp_strut_length(c, &id, &up)) / (2 * DZ);
	f.K = susp_rate(c) * f.ratio * f.ratio;
	f.ride = c->tyre_rate > 0 ? 1 / (1 / f.K + 1 / c->tyre_rate) : f.K;
	return f;
}

/* the spin axis's camber and toe (rad) of a corner closed with its wheel
 * on the ground (the wheel circle's lowest point at z = 0) for the body pose */
static void wheel_angles(const struct corner *c, const struct pose *body, double *camber, double *toe)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose cp;
	struct ks_err err;
	vec3 W, S, a;
	pose_identity(&cp);
	if (susp_close_held(c, body, HOLD_WHEEL_CIRCLE, 0, &cp, &err)) {
		printf("closure failed: %s\n", err.msg);
		exit(1);
	}
	placed(&cp, c->pt[L->wheel_center], W);
	placed(&cp, c->pt[L->spindle], S);
	v3_sub(W, S, a);
	v3_scale(a, 1 / v3_norm(a), a);
	*camber = asin(-a[2]);
	*toe = atan2(a[0], fabs(a[1]));
}

/* roll camber and roll steer of corner i (rad per rad of the body's roll
 * towards it) and its axle's roll steer (+ left per rad of roll + left
 * side up): the body rolled by +-PHI about X, both wheels on the ground */
static void fd_roll(const struct vehicle *v, int i, double *camber, double *steer, double *axle_steer)
{
	double cam[2][2], toe[2][2]; /* [side][+-] */
	int axle = ks_axle_of(i);
	for (int k = 0; k < 2; k++) {
		struct pose body;
		vec3 zero = { 0, 0, 0 };
		pose_from_euler(k ? -PHI : PHI, 0, 0, zero, &body);
		for (int side = 0; side < 2; side++)
			wheel_angles(&v->corner[ks_corner_at(axle, side)], &body, &cam[side][k], &toe[side][k]);
	}
	{
		int side = ks_is_right(i);
		double towards = side ? 1 : -1; /* positive roll lifts the left side */
		*camber = towards * (cam[side][0] - cam[side][1]) / (2 * PHI);
		*steer = towards * (toe[side][0] - toe[side][1]) / (2 * PHI);
		/* steer + left: -toe on the left, +toe on the right */
		*axle_steer = 0.5 * ((toe[1][0] - toe[1][1]) - (toe[0][0] - toe[0][1])) / (2 * PHI);
	}
}

/* L (the design contact points' mean x, front minus rear) */
static double wheelbase(const struct vehicle *v)
{
	return 0.5 * (v->corner[KS_FL].pt[0][0] + v->corner[KS_FR].pt[0][0]) -
	       0.5 * (v->corner[KS_RL].pt[0][0] + v->corner[KS_RR].pt[0][0]);
}

static void geo_of(const struct vehicle *v, struct geo_vehicle *g)
{
	struct ks_err err;
	if (geo_vehicle_rest(v, g, &err)) {
		printf("geometry failed: %s\n", err.msg);
		exit(1);
	}
}

static void anti_of(const struct vehicle *v, struct anti *an)
{
	struct geo_vehicle g;
	struct ks_err err;
	geo_of(v, &g);
	if (anti_vehicle(v, &g, an, &err)) {
		printf("anti failed: %s\n", err.msg);
		exit(1);
	}
}

/* ---- the figures of the paper's vehicle ------------------------------------- */

static void test_paper_figures(void)
{
	struct geo_vehicle g;
	struct anti an;
	geo_of(&paper, &g);
	anti_of(&paper, &an);
	TEST("anti-features: side-view slopes, paper FL tan(theta_P) 0.05397, tan(theta_W) 0.00290") {
		CHECK_NEAR(g.c[KS_FL].sv_slope_P, 0.05397, 5e-6);
		CHECK_NEAR(g.c[KS_FL].sv_slope_W, 0.00290, 5e-6);
	}
	TEST("anti-features: side-view slopes, paper RL tan(theta_P) -0.39816, tan(theta_W) -0.22181") {
		CHECK_NEAR(g.c[KS_RL].sv_slope_P, -0.39816, 5e-6);
		CHECK_NEAR(g.c[KS_RL].sv_slope_W, -0.22181, 5e-6);
	}
	TEST("anti-features: paper, bias 0.6, outboard brakes: anti-dive 9.714 %, rear anti-lift 47.779 %") {
		CHECK_NEAR(an.axle[KS_FRONT].braking_pct, 9.714, 5e-4);
		CHECK_NEAR(an.axle[KS_REAR].braking_pct, 47.779, 5e-4);
		CHECK_NEAR(an.wheelbase, 2700, 1e-12);
		CHECK_NEAR(an.cg_height, 900, 1e-12);
		CHECK_NEAR(an.brake_bias, 0.6, 0);
	}
	TEST("anti-features: paper, rear drive: rear anti-squat 66.544 %, the front not driven (0)") {
		CHECK_NEAR(an.axle[KS_REAR].traction_pct, 66.544, 5e-4);
		CHECK_NEAR(an.axle[KS_REAR].drive_share, 1, 0);
		CHECK_NEAR(an.axle[KS_FRONT].drive_share, 0, 0);
		CHECK(an.axle[KS_FRONT].traction_pct == 0 && !signbit(an.axle[KS_FRONT].traction_pct));
	}
	TEST("anti-features: paper, inboard front brakes: anti-dive 0.522 % (the braking force at W)") {
		struct vehicle v = paper;
		struct anti a;
		v.drive.brakes[KS_FRONT] = KS_BRAKES_INBOARD;
		anti_of(&v, &a);
		CHECK_NEAR(a.axle[KS_FRONT].braking_pct, 0.522, 5e-4);
		CHECK(a.axle[KS_FRONT].brakes_at_W && !a.axle[KS_REAR].brakes_at_W);
		CHECK_NEAR(a.axle[KS_REAR].braking_pct, 47.779, 5e-4);
	}
	TEST("anti-features: paper, front drive: front anti-lift 0.870 %, the rear not driven") {
		struct vehicle v = paper;
		struct anti a;
		v.drive.drive = KS_DRIVE_FRONT;
		anti_of(&v, &a);
		CHECK_NEAR(a.axle[KS_FRONT].traction_pct, 0.870, 5e-4);
		CHECK_NEAR(a.axle[KS_REAR].traction_pct, 0, 0);
		CHECK_NEAR(a.axle[KS_REAR].drive_share, 0, 0);
	}
	TEST("anti-features check: 1 kN of braking at P extends the FL spring by 62.75 N = 1000 tan(theta_P) / ratio") {
		/* virtual work: -1000 N along X at P against the spring's force F along its line, body held */
		CHECK_NEAR(1000 * g.c[KS_FL].sv_slope_P / g.c[KS_FL].motion_ratio, 62.75, 5e-3);
	}
}

/* ---- every figure against finite differences ---------------------------------- */

static void check_vehicle(const char *name, const struct vehicle *v)
{
	struct geo_vehicle g;
	struct anti an;
	struct ride rd;
	struct ks_err err;
	struct fd_corner f[KS_NCORNERS];
	double L = wheelbase(v), h = v->cg[2];
	char t[200];
	geo_of(v, &g);
	anti_of(v, &an);
	for (int i = 0; i < KS_NCORNERS; i++)
		f[i] = fd_corner(&v->corner[i]);
	snprintf(t, sizeof t, "anti-features %s: side-view slopes of P and W, each corner, as finite differences of "
		"the exact closure", name);
	TEST(t)
		for (int i = 0; i < KS_NCORNERS; i++) {
			CHECK_NEAR(g.c[i].sv_slope_P, f[i].slope_P, 1e-6);
			CHECK_NEAR(g.c[i].sv_slope_W, f[i].slope_W, 1e-6);
		}
	snprintf(t, sizeof t, "anti-features %s: anti-dive, anti-lift and anti-squat from those slopes, L and h", name);
	TEST(t) {
		double p = veh_brake_bias(v), sf = veh_drive_front(v);
		int inb_f = v->drive.brakes[KS_FRONT] == KS_BRAKES_INBOARD, inb_r = v->drive.brakes[KS_REAR] == KS_BRAKES_INBOARD;
		double tf_b = inb_f ? 0.5 * (f[KS_FL].slope_W + f[KS_FR].slope_W) : 0.5 * (f[KS_FL].slope_P + f[KS_FR].slope_P);
		double tr_b = inb_r ? 0.5 * (f[KS_RL].slope_W + f[KS_RR].slope_W) : 0.5 * (f[KS_RL].slope_P + f[KS_RR].slope_P);
		double tf_d = 0.5 * (f[KS_FL].slope_W + f[KS_FR].slope_W), tr_d = 0.5 * (f[KS_RL].slope_W + f[KS_RR].slope_W);
		CHECK_NEAR(an.axle[KS_FRONT].braking_pct, 100 * tf_b * (L / h) * p, 1e-4);
		CHECK_NEAR(an.axle[KS_REAR].braking_pct, 100 * -tr_b * (L / h) * (1 - p), 1e-4);
		CHECK_NEAR(an.axle[KS_FRONT].traction_pct, 100 * tf_d * (L / h) * sf, 1e-4);
		CHECK_NEAR(an.axle[KS_REAR].traction_pct, 100 * -tr_d * (L / h) * (1 - sf), 1e-4);
	}
	snprintf(t, sizeof t, "wheelbase change %s: the wheel centre's x per mm of its rise (+ longer), each corner", name);
	TEST(t)
		for (int i = 0; i < KS_NCORNERS; i++)
			CHECK_NEAR(g.axle[ks_axle_of(i)].wheelbase_rate[ks_is_right(i)], (i < KS_RL ? 1 : -1) * f[i].slope_W, 1e-6);
	snprintf(t, sizeof t, "roll camber and roll steer %s: the body rolled by +-1e-4 rad, both wheels closed on the "
		"ground", name);
	TEST(t)
		for (int i = 0; i < KS_NCORNERS; i++) {
			double cam, steer, axle_steer;
			const struct geo_axle *ga = &g.axle[ks_axle_of(i)];
			fd_roll(v, i, &cam, &steer, &axle_steer);
			CHECK_NEAR(ga->roll_camber[ks_is_right(i)], cam, 1e-6);
			CHECK_NEAR(ga->roll_steer[ks_is_right(i)], steer, 1e-6);
			CHECK_NEAR(ga->roll_steer_axle, axle_steer, 1e-6);
		}
	snprintf(t, sizeof t, "ride %s: ride rate, sprung mass, frequency, heave and pitch rates from the motion ratio's "
		"finite differences", name);
	TEST(t) {
		double xf = 0.5 * (v->corner[KS_FL].pt[0][0] + v->corner[KS_FR].pt[0][0]), xr = xf - L;
		double heave = 0, pitch = 0;
		CHECK(ride_vehicle(v, &g, &rd, &err) == KS_OK);
		for (int i = 0; i < KS_NCORNERS; i++) {
			double share = i < KS_RL ? (v->cg[0] - xr) / L : (xf - v->cg[0]) / L, m = 0.5 * v->mass * share;
			double dx = v->corner[i].pt[0][0] - v->cg[0];
			CHECK_NEAR(rd.c[i].wheel_rate, f[i].K, 1e-6 * f[i].K);
			CHECK_NEAR(rd.c[i].ride_rate, f[i].ride, 1e-6 * f[i].ride);
			CHECK_NEAR(rd.c[i].sprung_mass, m, 1e-9);
			CHECK_NEAR(rd.c[i].static_load, m * 9.80665, 1e-9);
			CHECK_NEAR(rd.c[i].frequency, sqrt(f[i].ride * 1000 / m) / (2 * M_PI), 1e-6);
			heave += f[i].ride;
			pitch += f[i].ride * dx * dx;
		}
		CHECK_NEAR(rd.heave_rate, heave, 1e-6 * heave);
		CHECK_NEAR(rd.pitch_rate, pitch / 1000 * M_PI / 180, 1e-6 * pitch / 1000 * M_PI / 180);
	}
}

static void test_finite_differences(void)
{
	struct vehicle v;
	check_vehicle("(paper)", &paper);
	check_vehicle("(MacPherson front)", &mac);
	/* another load setup and CG: bias 0.7, inboard front brakes, all-wheel
	 * drive 30 % front, the CG 550 mm high and 300 mm ahead; tyres */
	v = paper;
	v.drive.has_bias = 1;
	v.drive.brake_bias = 0.7;
	v.drive.brakes[KS_FRONT] = KS_BRAKES_INBOARD;
	v.drive.drive = KS_DRIVE_ALL;
	v.drive.has_drive_front = 1;
	v.drive.drive_front = 0.3;
	v.cg[0] = 300;
	v.cg[2] = 550;
	for (int i = 0; i < KS_NCORNERS; i++)
		v.corner[i].tyre_rate = 150;
	check_vehicle("(paper, bias 0.7, inboard front, all-wheel drive 0.3, CG 550 mm high, tyres 150 N/mm)", &v);
	v = mac;
	v.drive.drive = KS_DRIVE_FRONT;
	v.drive.brakes[KS_REAR] = KS_BRAKES_INBOARD;
	v.cg[2] = 450;
	check_vehicle("(MacPherson, front drive, inboard rear brakes, CG 450 mm high)", &v);
	TEST("anti-features: each axle's shares and brakes as the vehicle gives them (bias 0.7, all-wheel drive 0.3)") {
		struct vehicle w = paper;
		struct anti a;
		w.drive.has_bias = 1;
		w.drive.brake_bias = 0.7;
		w.drive.drive = KS_DRIVE_ALL;
		anti_of(&w, &a);
		CHECK_NEAR(a.axle[KS_FRONT].brake_share, 0.7, 1e-15);
		CHECK_NEAR(a.axle[KS_REAR].brake_share, 0.3, 1e-15);
		CHECK_NEAR(a.axle[KS_FRONT].drive_share, 0.5, 0); /* all-wheel drive, no share given */
		CHECK_NEAR(a.axle[KS_REAR].drive_share, 0.5, 0);
		/* a higher CG: less anti (the same slopes hold off a smaller share of a larger transfer) */
		w.cg[2] = 1800;
		{
			struct anti b;
			anti_of(&w, &b);
			CHECK_NEAR(b.axle[KS_FRONT].braking_pct, a.axle[KS_FRONT].braking_pct / 2, 1e-9);
		}
	}
}

static void test_travel_rows(void)
{
	TEST("anti-features in travel rows: at +20 mm of bump the slopes are the finite differences there") {
		struct travel_row r;
		struct ks_err err;
		const struct corner *c = &paper.corner[KS_FL];
		const struct susp_layout *L = susp_layout(c->kind);
		double W0 = c->pt[L->wheel_center][2], s[2];
		struct pose id, cp[2];
		vec3 Wp[2];
		CHECK(travel_at(&paper, KS_FL, TRAVEL_BUMP, 20, &r, &err) == KS_OK);
		pose_identity(&id);
		for (int k = 0; k < 2; k++) {
			pose_identity(&cp[k]);
			CHECK(susp_follow(c, &id, HOLD_WHEEL_CENTRE, 0, W0 + 20 + (k ? -DZ : DZ), &cp[k], &s[k], &err) == KS_OK);
			placed(&cp[k], c->pt[L->wheel_center], Wp[k]);
		}
		CHECK_NEAR(r.c[0].sv_slope_W, (Wp[0][0] - Wp[1][0]) / (Wp[0][2] - Wp[1][2]), 1e-6);
		CHECK(r.anti_ok);
		CHECK_NEAR(r.anti.braking_pct, 100 * r.c[0].sv_slope_P * 3 * 0.6, 1e-9);
		CHECK(fabs(r.anti.braking_pct - 9.714) > 0.1); /* it moves with the travel */
	}
}

/* ---- the compliance against a stiffness assembled here ------------------------------- */

/* the lengths the bushings and the strut resist, for the carrier's points
 * moved by the twist eps T (x -> x + eps (v + w x x)): each rod's and arm
 * leg's length, a slider's top mount's offsets from the strut's axis along
 * two directions normal to it, the strut's length */
static int lengths(const struct corner *c, const screw6 T, double eps, double out[SUSP_NWRENCH + 1])
{
	const struct susp_layout *L = susp_layout(c->kind);
	vec3 p[SUSP_MAXPTS];
	int n = 0;
	for (int i = 0; i < L->npts; i++) {
		vec3 u;
		v3_copy(c->pt[i], p[i]);
		if (L->on_body[i])
			continue;
		v3_cross(T + 3, c->pt[i], u);
		v3_add(u, T, u);
		for (int j = 0; j < 3; j++)
			p[i][j] += eps * u[j];
	}
	for (int k = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		if (ch->kind == CHAIN_ROD) {
			out[n++] = v3_dist(p[ch->a], p[ch->b]);
		} else if (ch->kind == CHAIN_ARM) {
			out[n++] = v3_dist(p[ch->a], p[ch->b]);
			out[n++] = v3_dist(p[ch->a], p[ch->c]);
		} else {
			/* the tube's axis through its lower point a along a -> b of the
			 * design; two normals to it, turned with the carrier */
			vec3 d0, n1, n2, m1, m2, r, x = { 1, 0, 0 };
			v3_sub(c->pt[ch->b], c->pt[ch->a], d0);
			v3_scale(d0, 1 / v3_norm(d0), d0);
			v3_cross(d0, x, n1);
			v3_scale(n1, 1 / v3_norm(n1), n1);
			v3_cross(d0, n1, n2);
			v3_cross(T + 3, n1, m1);
			v3_cross(T + 3, n2, m2);
			for (int j = 0; j < 3; j++) {
				m1[j] = n1[j] + eps * m1[j];
				m2[j] = n2[j] + eps * m2[j];
			}
			v3_sub(p[ch->b], p[ch->a], r);
			out[n++] = v3_dot(r, m1);
			out[n++] = v3_dot(r, m2);
		}
	}
	out[n] = v3_dist(p[L->strut[0]], p[L->strut[1]]);
	return n;
}

/* K = sum k_i g_i g_i^T + ks g_s g_s^T, g = d(length)/dT by central differences */
static void stiffness(const struct corner *c, double K[6][6])
{
	double g[6][SUSP_NWRENCH + 1];
	memset(K, 0, 36 * sizeof(double));
	for (int a = 0; a < 6; a++) {
		screw6 e = { 0, 0, 0, 0, 0, 0 };
		double up[SUSP_NWRENCH + 1], down[SUSP_NWRENCH + 1], h = a < 3 ? 1e-4 : 1e-7;
		e[a] = 1;
		lengths(c, e, h, up);
		lengths(c, e, -h, down);
		for (int k = 0; k <= SUSP_NWRENCH; k++)
			g[a][k] = (up[k] - down[k]) / (2 * h);
	}
	for (int a = 0; a < 6; a++)
		for (int b = 0; b < 6; b++) {
			for (int k = 0; k < SUSP_NWRENCH; k++)
				K[a][b] += c->bushing[k] * g[a][k] * g[b][k];
			K[a][b] += susp_rate(c) * g[a][SUSP_NWRENCH] * g[b][SUSP_NWRENCH];
		}
}

/* K x = w by Gaussian elimination with partial pivoting (moments in N m, rotations in mrad) */
static void solve6(const double K[6][6], const screw6 w, screw6 x)
{
	double A[6][7];
	for (int i = 0; i < 6; i++) {
		for (int j = 0; j < 6; j++)
			A[i][j] = K[i][j] / ((i < 3 ? 1 : 1000) * (j < 3 ? 1 : 1000));
		A[i][6] = i < 3 ? w[i] : w[i] / 1000;
	}
	for (int col = 0; col < 6; col++) {
		int piv = col;
		for (int r = col + 1; r < 6; r++)
			if (fabs(A[r][col]) > fabs(A[piv][col]))
				piv = r;
		for (int j = 0; j < 7; j++) {
			double tmp = A[col][j];
			A[col][j] = A[piv][j];
			A[piv][j] = tmp;
		}
		for (int r = col + 1; r < 6; r++) {
			double f = A[r][col] / A[col][col];
			for (int j = col; j < 7; j++)
				A[r][j] -= f * A[col][j];
		}
	}
	for (int i = 5; i >= 0; i--) {
		double s = A[i][6];
		for (int j = i + 1; j < 6; j++)
			s -= A[i][j] * x[j];
		x[i] = s / A[i][i];
	}
	for (int i = 3; i < 6; i++)
		x[i] /= 1000;
}

/* toe and camber (deg) of the carrier displaced by the small twist x, and
 * its contact point's motion, by a difference of the displaced points */
static void displaced_angles(const struct corner *c, const screw6 x, double *toe, double *camber, vec3 dP)
{
	const struct susp_layout *L = susp_layout(c->kind);
	double tc[2][2];
	for (int k = 0; k < 2; k++) {
		double eps = k ? -1e-3 : 1e-3;
		vec3 p[3], a;
		const double *q[3] = { c->pt[L->wheel_center], c->pt[L->spindle], c->pt[SUSP_CONTACT] };
		for (int m = 0; m < 3; m++) {
			vec3 u;
			v3_cross(x + 3, q[m], u);
			v3_add(u, x, u);
			for (int j = 0; j < 3; j++)
				p[m][j] = q[m][j] + eps * u[j];
		}
		v3_sub(p[0], p[1], a);
		v3_scale(a, 1 / v3_norm(a), a);
		tc[k][0] = atan2(a[0], fabs(a[1]));
		tc[k][1] = asin(-a[2]);
		if (!k)
			for (int j = 0; j < 3; j++)
				dP[j] = (p[2][j] - q[2][j]) / eps;
	}
	*toe = (tc[0][0] - tc[1][0]) / 2e-3 * DEG;
	*camber = (tc[0][1] - tc[1][1]) / 2e-3 * DEG;
}

static void check_compliance(const char *name, const struct vehicle *v)
{
	char t[200];
	snprintf(t, sizeof t, "compliance %s: longitudinal 1 kN at P and at W, aligning 1 kN m, against a stiffness of "
		"the exact link lengths' differences", name);
	TEST(t)
		for (int i = 0; i < KS_NCORNERS; i++) {
			const struct corner *c = &v->corner[i];
			const struct susp_layout *L = susp_layout(c->kind);
			double K[6][6], e = c->pt[L->wheel_center][1] > 0 ? 1 : -1;
			struct cmpl_corner cc;
			struct ks_err err;
			CHECK(cmpl_corner(c, &cc, &err) == KS_OK);
			stiffness(c, K);
			for (int l = 0; l < CMPL_NLOADS; l++) {
				screw6 w = { 0, 0, 0, 0, 0, 0 }, x;
				const double *at = l == CMPL_LONG_W ? c->pt[L->wheel_center] : c->pt[SUSP_CONTACT];
				double toe, camber;
				vec3 dP;
				if (l == CMPL_LATERAL)
					w[1] = -e * 1000;
				else if (l == CMPL_ALIGNING)
					w[5] = e * 1e6; /* the wheel's front outboard */
				else
					w[0] = -1000;
				if (l != CMPL_ALIGNING)
					v3_cross(at, w, w + 3);
				solve6((const double (*)[6])K, w, x);
				displaced_angles(c, x, &toe, &camber, dP);
				CHECK_NEAR(cc.load[l].toe_deg, toe, 1e-6 + 1e-5 * fabs(toe));
				CHECK_NEAR(cc.load[l].camber_deg, camber, 1e-6 + 1e-5 * fabs(camber));
				for (int j = 0; j < 3; j++)
					CHECK_NEAR(cc.load[l].P_motion[j], dP[j], 1e-6 + 1e-5 * fabs(dP[j]));
			}
			CHECK_NEAR(cc.toe_deg_per_kN, cc.load[CMPL_LATERAL].toe_deg, 0);
			CHECK_NEAR(cc.lateral_mm_per_kN, -e * cc.load[CMPL_LATERAL].P_motion[1], 0);
		}
}

static void test_compliance(void)
{
	struct vehicle v = paper, m = mac;
	for (int i = 0; i < KS_NCORNERS; i++)
		for (int k = 0; k < SUSP_NWRENCH; k++) {
			v.corner[i].bushing[k] = 5000;
			m.corner[i].bushing[k] = 3000;
		}
	check_compliance("(paper, bushings 5000 N/mm)", &v);
	check_compliance("(MacPherson, bushings 3000 N/mm)", &m);
	TEST("compliance signs: braking at P, paper FL, bushings 5000: the contact point moves rearward, the right "
	     "wheel's toe and camber are the left's; an aligning moment turns both wheels' fronts outboard (toe-out)") {
		struct cmpl_corner l, r;
		struct ks_err err;
		CHECK(cmpl_corner(&v.corner[KS_FL], &l, &err) == KS_OK && cmpl_corner(&v.corner[KS_FR], &r, &err) == KS_OK);
		CHECK(l.load[CMPL_LONG_P].P_motion[0] < 0 && l.load[CMPL_LONG_W].P_motion[0] < 0);
		CHECK(l.load[CMPL_ALIGNING].toe_deg < 0);
		for (int k = 0; k < CMPL_NLOADS; k++) {
			CHECK_NEAR(r.load[k].toe_deg, l.load[k].toe_deg, 1e-9);
			CHECK_NEAR(r.load[k].camber_deg, l.load[k].camber_deg, 1e-9);
			CHECK_NEAR(r.load[k].P_motion[1], -l.load[k].P_motion[1], 1e-9);
		}
		CHECK_NEAR(l.toe_deg_per_kN, 0.0886, 5e-5); /* the lateral case stands */
	}
}

/* ---- with the weight: the springs' preload in the wheel rate --------------------------- */

/* the strut's length with corner c's wheel (its circle's lowest point) at
 * height z, the body held */
static double strut_at(const struct corner *c, double z)
{
	struct pose id, cp;
	struct ks_err err;
	pose_identity(&id);
	pose_identity(&cp);
	if (susp_close_held(c, &id, HOLD_WHEEL_CIRCLE, z, &cp, &err)) {
		printf("closure failed: %s\n", err.msg);
		exit(1);
	}
	return susp_strut_length(c, &id, &cp);
}

static void test_preload(void)
{
	TEST("preload (gravity on, paper): F0 2829.71 N front, 2937.32 N rear from the heave and pitch of the weight; "
	     "its share F0 d(ratio)/dz against the strut's second difference of exact closures") {
		struct vehicle v = paper;
		struct geo_vehicle g;
		struct ride rd;
		struct ks_err err;
		double d = 0.5, ratio[KS_NCORNERS], rate[KS_NCORNERS], A[2][2] = { { 0 } }, F[2];
		v.drive.gravity = 1;
		geo_of(&v, &g);
		CHECK(ride_vehicle(&v, &g, &rd, &err) == KS_OK);
		CHECK(rd.gravity);
		for (int i = 0; i < KS_NCORNERS; i++) {
			const struct corner *c = &v.corner[i];
			double up = strut_at(c, d), mid = strut_at(c, 0), down = strut_at(c, -d);
			ratio[i] = (down - up) / (2 * d);           /* the strut shortens as the wheel rises */
			rate[i] = -(up - 2 * mid + down) / (d * d); /* d(ratio)/dz */
			A[0][ks_axle_of(i)] += ratio[i];
			A[1][ks_axle_of(i)] += ratio[i] * c->pt[SUSP_CONTACT][0];
		}
		/* sum F0 ratio = m g, sum F0 ratio x = m g x_cg, left = right */
		{
			double W = v.mass * 9.80665, det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
			F[0] = (W * A[1][1] - W * v.cg[0] * A[0][1]) / det;
			F[1] = (A[0][0] * W * v.cg[0] - A[1][0] * W) / det;
		}
		CHECK_NEAR(F[0], 2829.71, 5e-3);
		CHECK_NEAR(F[1], 2937.32, 5e-3);
		for (int i = 0; i < KS_NCORNERS; i++) {
			CHECK_NEAR(rd.c[i].static_force, F[ks_axle_of(i)], 1e-3);
			CHECK_NEAR(rd.c[i].preload_rate, F[ks_axle_of(i)] * rate[i], 1e-3 * fabs(F[ks_axle_of(i)] * rate[i]) + 1e-6);
			CHECK_NEAR(rd.c[i].wheel_rate, rd.c[i].spring_rate + rd.c[i].preload_rate, 1e-12);
			CHECK(fabs(rd.c[i].preload_rate) > 1e-3); /* not nothing */
		}
		/* without gravity none */
		CHECK(ride_vehicle(&paper, &g, &rd, &err) == KS_OK);
		CHECK(!rd.gravity && rd.c[KS_FL].preload_rate == 0 && rd.c[KS_FL].wheel_rate == rd.c[KS_FL].spring_rate);
	}
}

/* ---- the studies' quantities ------------------------------------------------------------ */

static void test_quantities(void)
{
	TEST("quantities: anti_braking_front/rear, anti_traction_front/rear, roll_steer_FL, roll_camber_RR, "
	     "ride_frequency_RL are the figures above") {
		const char *names[] = { "anti_braking_front", "anti_braking_rear", "anti_traction_front", "anti_traction_rear",
			"roll_steer_FL", "roll_camber_RR", "ride_frequency_RL" };
		int idx[7];
		double x[7], cam, steer, axle_steer;
		struct qty_case qc = { 3, LOAD_PAPER, 0 };
		struct ks_err err;
		struct fd_corner f = fd_corner(&paper.corner[KS_RL]);
		for (int k = 0; k < 7; k++)
			CHECK((idx[k] = qty_find(names[k])) >= 0);
		CHECK(qty_eval(&paper, &qc, idx, 7, x, NULL, &err) == KS_OK);
		CHECK_NEAR(x[0], 9.714, 5e-4);
		CHECK_NEAR(x[1], 47.779, 5e-4);
		CHECK_NEAR(x[2], 0, 0);
		CHECK_NEAR(x[3], 66.544, 5e-4);
		fd_roll(&paper, KS_FL, &cam, &steer, &axle_steer);
		CHECK_NEAR(x[4], steer, 1e-6);
		fd_roll(&paper, KS_RR, &cam, &steer, &axle_steer);
		CHECK_NEAR(x[5], cam, 1e-6);
		CHECK_NEAR(x[6], sqrt(f.K * 1000 / (0.5 * 1000 * 1360.0 / 2700)) / (2 * M_PI), 1e-6);
	}
}

int main(void)
{
	fixture_load("vehicles/zhou2020.lua", &paper);
	fixture_load("vehicles/macpherson.lua", &mac);
	test_paper_figures();
	test_finite_differences();
	test_travel_rows();
	test_compliance();
	test_preload();
	test_quantities();
	return check_report();
}
