/* unit_anti_arms.c - the anti-lift and anti-squat of rears whose wheel
 * carrier is an arm turning about a body axis NA-NB: the semi-trailing
 * saloon (vehicles/semi_trailing.lua) and the same car with pure trailing
 * arms (the axis parallel to Y), each also with another load setup (bias,
 * inboard brakes, all-wheel drive, CG height).  Every figure against this
 * test's own exact closure, which knows nothing of screws: the arm turned
 * about the line NA-NB by +-1e-6 rad (a rotation about a line), the
 * side-view slopes dx/dz of P and W its central differences, and the
 * anti-percentages those slopes give with L, h and the shares; the slopes
 * again from the side-view instant centre, where the axis meets the wheel's
 * plane (a point in that plane turns about it in the side view); and at
 * +20 mm of bump (the arm turned until W is 20 mm higher, by bisection),
 * travel's rows against the slopes there, P then the wheel circle's lowest
 * point. */
#include "check.h"
#include "fixtures.h"
#include "geometry.h"
#include "travel.h"

#include <string.h>

#define TH 1e-6 /* rad: the arm's turn either side */

/* p turned by th about the line through a along the unit vector u */
static void turned(const double *p, const double *a, const double *u, double th, double out[3])
{
	double r[3] = { p[0] - a[0], p[1] - a[1], p[2] - a[2] };
	double d = u[0] * r[0] + u[1] * r[1] + u[2] * r[2];
	double x[3] = { u[1] * r[2] - u[2] * r[1], u[2] * r[0] - u[0] * r[2], u[0] * r[1] - u[1] * r[0] };
	for (int j = 0; j < 3; j++)
		out[j] = a[j] + r[j] * cos(th) + x[j] * sin(th) + u[j] * d * (1 - cos(th));
}

/* corner c's arm axis: its point NA and its unit direction NA -> NB */
static void axis_of(const struct corner *c, const double **a, double u[3])
{
	double n = 0;
	*a = c->pt[3];
	for (int j = 0; j < 3; j++) {
		u[j] = c->pt[4][j] - c->pt[3][j];
		n += u[j] * u[j];
	}
	for (int j = 0; j < 3; j++)
		u[j] /= sqrt(n);
}

/* the side-view slope dx/dz of the carrier point p as the arm turns about
 * th0 (central difference over +-TH) */
static double slope_at(const struct corner *c, const double *p, double th0)
{
	const double *a;
	double u[3], up[3], down[3];
	axis_of(c, &a, u);
	turned(p, a, u, th0 + TH, up);
	turned(p, a, u, th0 - TH, down);
	return (up[0] - down[0]) / (up[2] - down[2]);
}

/* the side-view slope of the contact point with the arm turned by th: the
 * wheel circle's lowest point there (the wheel's radius the design's W - P,
 * the spin axis along S -> W), moved as a point of the arm */
static double slope_contact(const struct corner *c, double th)
{
	const double *a;
	double u[3], W[3], S[3], sp[3], d[3], C[3], up[3], down[3], n = 0, m = 0, R = 0;
	axis_of(c, &a, u);
	turned(c->pt[5], a, u, th, W);
	turned(c->pt[6], a, u, th, S);
	for (int j = 0; j < 3; j++) {
		sp[j] = W[j] - S[j];
		n += sp[j] * sp[j];
		R += (c->pt[5][j] - c->pt[SUSP_CONTACT][j]) * (c->pt[5][j] - c->pt[SUSP_CONTACT][j]);
	}
	for (int j = 0; j < 3; j++)
		sp[j] /= sqrt(n);
	for (int j = 0; j < 3; j++) {
		d[j] = sp[2] * sp[j] - (j == 2); /* -(z - (z.a) a): down in the wheel's plane */
		m += d[j] * d[j];
	}
	for (int j = 0; j < 3; j++)
		C[j] = W[j] + sqrt(R) * d[j] / sqrt(m);
	turned(C, a, u, TH, up);
	turned(C, a, u, -TH, down);
	return (up[0] - down[0]) / (up[2] - down[2]);
}

/* the turn that raises corner c's wheel centre by dz (bisection on
 * [-0.5, 0.5] rad) */
static double turn_raising(const struct corner *c, double dz)
{
	const double *a, *W = c->pt[5];
	double u[3], lo = -0.5, hi = 0.5, q[3];
	int neg;
	axis_of(c, &a, u);
	turned(W, a, u, lo, q);
	neg = q[2] - W[2] - dz < 0;
	for (int k = 0; k < 200; k++) {
		double mid = 0.5 * (lo + hi);
		turned(W, a, u, mid, q);
		if ((q[2] - W[2] - dz < 0) == neg)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

/* the slope at the point p of the wheel's plane from the side-view instant
 * centre I (the axis at p's y): p moves normal to I -> p in the side view */
static double slope_from_ic(const struct corner *c, const double *p)
{
	const double *a;
	double u[3], t, I[3];
	axis_of(c, &a, u);
	t = (p[1] - a[1]) / u[1];
	for (int j = 0; j < 3; j++)
		I[j] = a[j] + t * u[j];
	return -(p[2] - I[2]) / (p[0] - I[0]);
}

/* L (the design contact points' mean x, front minus rear) */
static double wheelbase(const struct vehicle *v)
{
	return 0.5 * (v->corner[KS_FL].pt[0][0] + v->corner[KS_FR].pt[0][0]) -
	       0.5 * (v->corner[KS_RL].pt[0][0] + v->corner[KS_RR].pt[0][0]);
}

/* the rear's anti-lift (braking) and anti-squat (traction), % from the
 * rear corners' slopes */
static void rear_anti(const struct vehicle *v, const double sP[2], const double sW[2], double *lift, double *squat)
{
	double L = wheelbase(v), h = v->cg[2];
	double rear_brake = 1 - veh_brake_bias(v), rear_drive = 1 - veh_drive_front(v);
	int inboard = v->drive.brakes[KS_REAR] == KS_BRAKES_INBOARD;
	double tb = inboard ? 0.5 * (sW[0] + sW[1]) : 0.5 * (sP[0] + sP[1]);
	*lift = 100 * -tb * (L / h) * rear_brake;
	*squat = 100 * -0.5 * (sW[0] + sW[1]) * (L / h) * rear_drive;
}

static void check_arms(const char *name, const struct vehicle *v)
{
	struct geo_vehicle g;
	struct anti an;
	struct ks_err err;
	double sP[2], sW[2], lift, squat;
	char t[240];
	int ok;
	snprintf(t, sizeof t, "%s: geometry and anti-features solve", name);
	TEST(t) {
		CHECK((ok = geo_vehicle_rest(v, &g, &err) == KS_OK));
		if (ok)
			CHECK((ok = anti_vehicle(v, &g, &an, &err) == KS_OK));
	}
	if (!ok)
		return;
	for (int s = 0; s < 2; s++) {
		const struct corner *c = &v->corner[KS_RL + s];
		sP[s] = slope_at(c, c->pt[SUSP_CONTACT], 0);
		sW[s] = slope_at(c, c->pt[5], 0);
	}
	snprintf(t, sizeof t, "%s: side-view slopes at P and W of both rear corners, the arm turned about NA-NB", name);
	TEST(t)
		for (int s = 0; s < 2; s++) {
			const struct corner *c = &v->corner[KS_RL + s];
			CHECK_NEAR(g.c[KS_RL + s].sv_slope_P, sP[s], 1e-8);
			CHECK_NEAR(g.c[KS_RL + s].sv_slope_W, sW[s], 1e-8);
			CHECK_NEAR(sP[s], slope_from_ic(c, c->pt[SUSP_CONTACT]), 1e-8);
			CHECK_NEAR(sW[s], slope_from_ic(c, c->pt[5]), 1e-8);
			CHECK_NEAR(slope_contact(c, 0), sP[s], 1e-9); /* at the design the wheel's lowest point is P */
		}
	rear_anti(v, sP, sW, &lift, &squat);
	snprintf(t, sizeof t, "%s: rear anti-lift (braking) and anti-squat (traction) from those slopes, L and h", name);
	TEST(t) {
		CHECK_NEAR(an.axle[KS_REAR].braking_pct, lift, 1e-5);
		CHECK_NEAR(an.axle[KS_REAR].traction_pct, squat, 1e-5);
	}
	snprintf(t, sizeof t, "%s: at +20 mm of bump travel's slopes and anti are the arm's turned there", name);
	TEST(t) {
		struct travel_row r;
		CHECK((ok = travel_at(v, KS_RL, TRAVEL_BUMP, 20, &r, &err) == KS_OK));
		if (ok) {
			double P20[2], W20[2], l20, s20;
			for (int s = 0; s < 2; s++) {
				const struct corner *c = &v->corner[KS_RL + s];
				double th = turn_raising(c, 20);
				P20[s] = slope_contact(c, th);
				W20[s] = slope_at(c, c->pt[5], th);
			}
			CHECK_NEAR(r.c[0].sv_slope_P, P20[0], 1e-6);
			CHECK_NEAR(r.c[0].sv_slope_W, W20[0], 1e-6);
			CHECK(r.anti_ok);
			rear_anti(v, P20, W20, &l20, &s20);
			CHECK_NEAR(r.anti.braking_pct, l20, 1e-4);
			CHECK_NEAR(r.anti.traction_pct, s20, 1e-4);
			CHECK(fabs(r.anti.traction_pct - an.axle[KS_REAR].traction_pct) > 0.1); /* it moves with the travel */
		}
	}
}

/* the saloon with its rear block replaced by rear, written to path */
static int with_rear(const char *rear, const char *path, struct vehicle *v)
{
	static char text[16384];
	const char *from = "  rear = semi_trailing_arm {", *to = "\n  },\n";
	char *a, *b;
	struct ks_err err;
	FILE *f = fopen("vehicles/semi_trailing.lua", "r");
	size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
	if (f)
		fclose(f);
	text[n] = 0;
	if (!(a = strstr(text, from)) || !(b = strstr(a, to)))
		return -1;
	b += strlen(to);
	{
		FILE *o = fopen(path, "w");
		if (!o)
			return -1;
		fwrite(text, 1, (size_t)(a - text), o);
		fputs(rear, o);
		fputs(b, o);
		if (fclose(o))
			return -1;
	}
	if (vfile_load(path, v, &err)) {
		printf("cannot load %s: %s\n", path, err.msg);
		return -1;
	}
	return 0;
}

/* another load setup: bias 0.7, inboard rear brakes (the braking at W),
 * all-wheel drive 0.35 front, the CG 460 mm high */
static void other_setup(const struct vehicle *from, struct vehicle *v)
{
	*v = *from;
	v->drive.has_bias = 1;
	v->drive.brake_bias = 0.7;
	v->drive.brakes[KS_REAR] = KS_BRAKES_INBOARD;
	v->drive.drive = KS_DRIVE_ALL;
	v->drive.has_drive_front = 1;
	v->drive.drive_front = 0.35;
	v->cg[2] = 460;
}

/* a pure trailing arm: the axis parallel to Y through pivots 425 mm ahead
 * of the axle and 30 mm above the wheel centre (the side-view instant
 * centre is the axis itself) */
static const char trailing_rear[] =
	"  rear = trailing_arm {\n"
	"    contact = {-1285, 705, 0}, spring = 45,\n"
	"    wheel_center = {-1285, 705, 290}, spindle = {-1285, 605, 290},\n"
	"    NA = {-860, 640, 320}, NB = {-860, 420, 320},\n"
	"    N1 = {-1190, 610, 190}, N3 = {-1205, 590, 480},\n"
	"  },\n";

int main(void)
{
	static struct vehicle semi, trail, v;
	struct geo_vehicle g;
	struct anti an;
	struct ks_err err;
	fixture_load("vehicles/semi_trailing.lua", &semi);
	TEST("semi-trailing saloon: rear anti-lift 98.7606 %, anti-squat 22.8202 % (both resist the pitch); "
	     "slopes at P -0.49957, at W -0.04617") {
		CHECK(geo_vehicle_rest(&semi, &g, &err) == KS_OK && anti_vehicle(&semi, &g, &an, &err) == KS_OK);
		CHECK_NEAR(an.axle[KS_REAR].braking_pct, 98.7606, 5e-5);
		CHECK_NEAR(an.axle[KS_REAR].traction_pct, 22.8202, 5e-5);
		CHECK_NEAR(g.c[KS_RL].sv_slope_P, -0.49957, 5e-6);
		CHECK_NEAR(g.c[KS_RL].sv_slope_W, -0.04617, 5e-6);
		CHECK_NEAR(veh_brake_bias(&semi), 0.6, 0);
		CHECK_NEAR(veh_drive_front(&semi), 0, 0);
	}
	check_arms("semi-trailing saloon", &semi);
	other_setup(&semi, &v);
	check_arms("semi-trailing saloon, bias 0.7, inboard rear brakes, all-wheel drive 0.35, CG 460 mm", &v);
	TEST("trailing-arm saloon: loads (build/tests/out/anti_arms_trailing.lua)") {
		CHECK(with_rear(trailing_rear, "build/tests/out/anti_arms_trailing.lua", &trail) == 0);
	}
	if (trail.corner[KS_RL].kind == SUSP_TRAILING_ARM) {
		TEST("trailing-arm saloon: slopes -320/425 at P, -30/425 at W (the pivot axis is the instant centre); "
		     "anti-lift 148.851 %, anti-squat 34.887 %") {
			CHECK(geo_vehicle_rest(&trail, &g, &err) == KS_OK && anti_vehicle(&trail, &g, &an, &err) == KS_OK);
			CHECK_NEAR(g.c[KS_RL].sv_slope_P, -320.0 / 425, 1e-9);
			CHECK_NEAR(g.c[KS_RL].sv_slope_W, -30.0 / 425, 1e-9);
			CHECK_NEAR(an.axle[KS_REAR].braking_pct, 148.851, 5e-4);
			CHECK_NEAR(an.axle[KS_REAR].traction_pct, 34.887, 5e-4);
		}
		check_arms("trailing-arm saloon", &trail);
		other_setup(&trail, &v);
		check_arms("trailing-arm saloon, bias 0.7, inboard rear brakes, all-wheel drive 0.35, CG 460 mm", &v);
	}
	return check_report();
}
