/* unit_travel_steer.c - wheel travel and steering with exact closure:
 * every row closed, bump and roll, the reach of the linkage ending the
 * rows with a note; steer 0, steer there and back, the steer ratio against
 * the steer curve, symmetric steering, geometry and cornering in the
 * steered position; bad input (rack beyond closure, wheel points and
 * spring_on in vehicle files) with one message and the model unchanged. */
#include "check.h"
#include "cornering.h"
#include "lua_vehicle.h"
#include "optimize.h"
#include "quantities.h"
#include "steering.h"
#include "travel.h"

#include <stdlib.h>

#define DEG (180.0 / M_PI)

static struct vehicle paper;

static void load(void)
{
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		exit(1);
	}
}

/* the largest |link length - design length| of a corner in a configuration */
static double link_error(const struct corner *c, const struct pose *body, const struct pose *carrier)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct corner_state st;
	unsigned char link[SUSP_NWRENCH][2];
	double worst = 0;
	int n = susp_links(L, link);
	susp_place(c, body, carrier, &st);
	for (int l = 0; l < n; l++)
		worst = fmax(worst, fabs(v3_dist(st.pt[link[l][0]], st.pt[link[l][1]]) -
					  v3_dist(c->pt[link[l][0]], c->pt[link[l][1]])));
	return worst;
}

static int finite_corner(const struct geo_corner *c)
{
	const double v[] = { c->camber, c->toe, c->caster, c->kpi, c->scrub, c->trail, c->kingpin_offset,
		c->camber_gain, c->bump_steer, c->fvsa, c->svsa, c->motion_ratio, c->K, c->wheel_travel,
		c->P[0], c->P[1], c->P[2], c->W[0], c->W[1], c->W[2] };
	for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
		if (!isfinite(v[i]))
			return 0;
	return 1;
}

/* ---- travel ---------------------------------------------------------------- */

struct rows {
	const struct vehicle *v;
	int axle, n, bad;
	double worst_link, worst_height, worst_ground;
	struct travel_row last;
};

static int check_row(void *ctx, const struct travel_row *r)
{
	struct rows *k = ctx;
	for (int side = 0; side < 2; side++) {
		const struct corner *c = &k->v->corner[2 * k->axle + side];
		const struct susp_layout *L = susp_layout(c->kind);
		struct corner_state st;
		k->worst_link = fmax(k->worst_link, link_error(c, &r->body, &r->carrier[side]));
		susp_place(c, &r->body, &r->carrier[side], &st);
		k->worst_height = fmax(k->worst_height, fabs(susp_hold_height(c, &st, HOLD_WHEEL_CENTRE) -
							     (c->pt[L->wheel_center][2] + r->side_travel[side])));
		k->worst_ground = fmax(k->worst_ground, fabs(r->c[side].P[2]));
		k->bad |= !finite_corner(&r->c[side]);
	}
	k->bad |= !isfinite(r->axle.rc_height) || !isfinite(r->roll) || !isfinite(r->heave);
	k->last = *r;
	k->n++;
	return 0;
}

static int range(double from, double to, double step, double *out)
{
	int n = (int)floor((to - from) / step + 1e-9) + 1;
	for (int i = 0; i < n; i++)
		out[i] = from + i * step;
	return n;
}

static void test_travel(void)
{
	static double t[400];
	struct geo_sweep res;
	struct ks_err err;
	struct geo_vehicle g;

	TEST("travel FL -80 80 1: 161 rows, each closed exactly (links to 1e-9 mm, the wheel centre at "
	     "design + travel, both contact points on the ground)") {
		struct rows k = { .v = &paper, .axle = KS_FRONT };
		int n = range(-80, 80, 1, t);
		CHECK(travel_sweep(&paper, KS_FL, TRAVEL_BUMP, n, t, check_row, &k, &res, &err) == KS_OK);
		CHECK(res.nrows == 161 && k.n == 161 && !res.stopped);
		CHECK(k.worst_link < 1e-9 && k.worst_height < 1e-9 && k.worst_ground < 1e-9 && !k.bad);
		CHECK_NEAR(k.last.travel, 80, 0);
	}
	TEST("the travel row at 0 is the geometry at rest") {
		struct travel_row r;
		CHECK(geo_vehicle_rest(&paper, &g, &err) == KS_OK);
		CHECK(travel_at(&paper, KS_FL, TRAVEL_BUMP, 0, &r, &err) == KS_OK);
		CHECK_NEAR(r.c[0].camber, g.c[KS_FL].camber, 1e-12);
		CHECK_NEAR(r.c[0].caster, g.c[KS_FL].caster, 1e-12);
		CHECK_NEAR(r.c[0].scrub, g.c[KS_FL].scrub, 1e-9);
		CHECK_NEAR(r.axle.rc_height, g.axle[KS_FRONT].rc_height, 1e-9);
		CHECK_NEAR(r.axle.track_change, 0, 1e-9);
		CHECK_NEAR(r.c[0].K, 22.187, 5e-4);
	}
	TEST("travel in bump moves the body down onto the wheels, camber grows negative, K rises") {
		struct travel_row r;
		CHECK(travel_at(&paper, KS_FL, TRAVEL_BUMP, 40, &r, &err) == KS_OK);
		CHECK_NEAR(r.side_travel[0], 40, 0);
		CHECK_NEAR(r.side_travel[1], 40, 0);
		CHECK_NEAR(r.roll, 0, 1e-12);
		CHECK(r.heave < -39 && r.heave > -41);
		CHECK(r.c[0].camber < 0 && r.c[1].camber < 0);
		CHECK(r.c[0].K > 22.187);
	}
	TEST("travel in roll: the right wheel opposite, the body rolls towards the bumped side; "
	     "FL at +s mirrors FR at -s; the roll centre leaves the centreline") {
		struct travel_row up, down;
		CHECK(travel_at(&paper, KS_FL, TRAVEL_ROLL, 30, &up, &err) == KS_OK);
		CHECK(travel_at(&paper, KS_FL, TRAVEL_ROLL, -30, &down, &err) == KS_OK);
		CHECK_NEAR(up.side_travel[1], -30, 0);
		CHECK(up.roll < 0); /* left side down: a negative roll about +X */
		CHECK_NEAR(up.roll, -down.roll, 1e-12);
		CHECK_NEAR(up.c[0].camber, down.c[1].camber, 1e-9);
		CHECK_NEAR(up.c[0].toe, down.c[1].toe, 1e-9);
		CHECK_NEAR(up.axle.rc[1], -down.axle.rc[1], 1e-6);
		CHECK(fabs(up.axle.rc[1]) > 10);
		CHECK_NEAR(up.axle.rc_height, down.axle.rc_height, 1e-6);
	}
	TEST("bad input: a range that crosses the reach (FL 280 to 320 by 5) keeps the rows before it and "
	     "ends with a note naming the travel and the link; the model is unchanged, no NaN") {
		struct vehicle keep = paper;
		struct rows k = { .v = &paper, .axle = KS_FRONT };
		int n = range(280, 320, 5, t);
		CHECK(travel_sweep(&paper, KS_FL, TRAVEL_BUMP, n, t, check_row, &k, &res, &err) == KS_OK);
		printf("     %s\n", res.note);
		CHECK(res.stopped && res.nrows == 5 && k.n == 5 && !k.bad);
		CHECK_NEAR(res.stop_at, 305, 0);
		CHECK(strstr(res.note, "FL wheel travel 305 mm (bump): beyond the linkage's reach, which ends at 300.") &&
		      strstr(res.note, "front corner FL: link N8-N92 locks the linkage there"));
		CHECK(!memcmp(&keep, &paper, sizeof keep));
	}
	TEST("bad input: a range that starts beyond the reach gives no row and one message") {
		const double far[2] = { -300, -290 };
		struct rows k = { .v = &paper, .axle = KS_FRONT };
		CHECK(travel_sweep(&paper, KS_FR, TRAVEL_BUMP, 2, far, check_row, &k, &res, &err) == KS_ECLOSE);
		printf("     %s\n", err.msg);
		CHECK(k.n == 0 && res.nrows == 0);
		CHECK(strstr(err.msg, "FR wheel travel -300 mm (bump): beyond the linkage's reach, which ends at -229.") != NULL);
		CHECK(strstr(err.msg, "link N4-N51 locks") != NULL);
	}
	TEST("travel and steering far beyond the reach (1e10 mm: more 2 mm steps than an int holds, 1e300) fail "
	     "naming where the reach ends, as 1e9 does; the carrier is left where it was") {
		const double far[3] = { 1e9, 1e10, 1e300 };
		for (int i = 0; i < 3; i++) {
			struct travel_row r;
			struct steer_row sr;
			struct corner c = paper.corner[KS_FL];
			struct pose id, p;
			double reached = -1;
			pose_identity(&id);
			pose_identity(&p);
			CHECK(travel_at(&paper, KS_FL, TRAVEL_BUMP, far[i], &r, &err) == KS_ECLOSE);
			CHECK(strstr(err.msg, "beyond the linkage's reach, which ends at 300.6 mm: front corner FL: link N8-N92"));
			CHECK(steer_at(&paper, KS_FRONT, -far[i], &sr, &err) == KS_ECLOSE);
			CHECK(strstr(err.msg, "beyond the linkage's reach, which ends at -88.64 mm: front corner FL: link N6-N7"));
			CHECK(susp_follow(&c, &id, HOLD_WHEEL_CENTRE, 0, far[i], &p, &reached, &err) == KS_ECLOSE);
			CHECK(reached > 0 && reached < 1e-6);
			CHECK(!memcmp(&p, &id, sizeof p));
		}
	}
	TEST("travel: the rear multi-link travels too (RL -60 60 by 10, exact closure)") {
		struct rows k = { .v = &paper, .axle = KS_REAR };
		int n = range(-60, 60, 10, t);
		CHECK(travel_sweep(&paper, KS_RL, TRAVEL_BUMP, n, t, check_row, &k, &res, &err) == KS_OK);
		CHECK(k.n == 13 && k.worst_link < 1e-9 && k.worst_height < 1e-9 && !k.bad);
	}
	TEST("travel: bad arguments are refused (a corner that is none, a travel that is not finite)") {
		const double nan1[1] = { NAN };
		CHECK(travel_sweep(&paper, 7, TRAVEL_BUMP, 1, t, NULL, NULL, &res, &err) == KS_EINPUT);
		CHECK(!strstr(err.msg, "travel:"));
		CHECK(travel_sweep(&paper, KS_FL, TRAVEL_BUMP, 1, nan1, NULL, NULL, &res, &err) == KS_EINPUT);
		CHECK(!strcmp(err.msg, "wheel travel: every value must be a finite number of mm"));
	}
}

/* ---- steering ------------------------------------------------------------------ */

static double max_point_offset(const struct vehicle *v, const struct vehicle_config *cfg)
{
	double worst = 0;
	struct pose id;
	pose_identity(&id);
	for (int i = 0; i < KS_NCORNERS; i++) {
		struct corner_state a, b;
		struct corner d = v->corner[i];
		d.rack = 0;
		susp_place(&v->corner[i], &cfg->body, &cfg->carrier[i], &a);
		susp_place(&d, &id, &id, &b);
		for (int p = 0; p < susp_layout(d.kind)->npts; p++)
			worst = fmax(worst, v3_dist(a.pt[p], b.pt[p]));
	}
	return worst;
}

struct steer_rows {
	const struct vehicle *v;
	int n, bad;
	double worst_link, worst_ground;
	struct steer_row first, last;
};

static int check_steer(void *ctx, const struct steer_row *r)
{
	struct steer_rows *k = ctx;
	struct pose id;
	pose_identity(&id);
	for (int side = 0; side < 2; side++) {
		struct corner c = k->v->corner[side];
		c.rack = r->rack;
		k->worst_link = fmax(k->worst_link, link_error(&c, &id, &r->carrier[side]));
		k->worst_ground = fmax(k->worst_ground, fabs(r->c[side].P[2]));
		k->bad |= !finite_corner(&r->c[side]);
	}
	k->bad |= !isfinite(r->ackermann) || !isfinite(r->ratio_mean);
	if (!k->n)
		k->first = *r;
	k->last = *r;
	k->n++;
	return 0;
}

static void test_steer(void)
{
	struct vehicle v, w;
	struct vehicle_config cfg;
	struct ks_err err;
	struct geo_sweep res;

	TEST("steer 0 changes nothing") {
		struct geo_vehicle a, b;
		CHECK(steer_set(&paper, KS_FRONT, 0, &v, &err) == KS_OK);
		CHECK(!memcmp(&v, &paper, sizeof v));
		CHECK(geo_vehicle_rest(&paper, &a, &err) == KS_OK && geo_vehicle_rest(&v, &b, &err) == KS_OK);
		CHECK(!memcmp(&a, &b, sizeof a));
	}
	TEST("steer +25 then -10 and -15 returns the design position to 1e-9 mm") {
		CHECK(steer_set(&paper, KS_FRONT, 25, &v, &err) == KS_OK);
		CHECK(veh_config_rest(&v, &cfg, &err) == KS_OK);
		CHECK(max_point_offset(&v, &cfg) > 10); /* steered: the carrier points moved */
		CHECK(steer_set(&v, KS_FRONT, -10, &w, &err) == KS_OK);
		CHECK(steer_set(&w, KS_FRONT, -15, &v, &err) == KS_OK);
		CHECK(veh_config_rest(&v, &cfg, &err) == KS_OK);
		CHECK(max_point_offset(&v, &cfg) < 1e-9);
	}
	TEST("a steer sweep there and back (0, 5, ..., 40, ..., 5, 0 mm) returns the design position to "
	     "1e-9 mm, every row closed (links with the rack, the wheel circle on the ground)") {
		double r[17];
		struct steer_rows k = { .v = &paper };
		for (int i = 0; i < 17; i++)
			r[i] = 5.0 * (i <= 8 ? i : 16 - i);
		CHECK(steer_sweep(&paper, KS_FRONT, 17, r, check_steer, &k, &res, &err) == KS_OK);
		CHECK(k.n == 17 && !k.bad && k.worst_link < 1e-9 && k.worst_ground < 1e-9);
		for (int side = 0; side < 2; side++)
			for (int j = 0; j < 9; j++) {
				CHECK_NEAR(k.last.carrier[side].R[j], j % 4 == 0, 1e-12);
				if (j < 3)
					CHECK_NEAR(k.last.carrier[side].t[j], 0, 1e-9);
			}
	}
	TEST("the steer ratio from the rack's twist equals the slope of the road-wheel angle over "
	     "+-0.5 mm of rack to 1e-4 deg/mm (at 0 and 30 mm)") {
		for (int i = 0; i < 2; i++) {
			double r0 = 30.0 * i;
			struct steer_row a, up, down;
			CHECK(steer_at(&paper, KS_FRONT, r0, &a, &err) == KS_OK);
			CHECK(steer_at(&paper, KS_FRONT, r0 + 0.5, &up, &err) == KS_OK);
			CHECK(steer_at(&paper, KS_FRONT, r0 - 0.5, &down, &err) == KS_OK);
			for (int side = 0; side < 2; side++)
				CHECK_NEAR(a.ratio[side] * DEG, (up.angle[side] - down.angle[side]) * DEG, 1e-4);
		}
	}
	TEST("a symmetric axle steers symmetrically: angle_L(r) = -angle_R(-r), one Ackermann figure at "
	     "+-r, none straight ahead") {
		struct steer_row p, m, z;
		CHECK(steer_at(&paper, KS_FRONT, 20, &p, &err) == KS_OK);
		CHECK(steer_at(&paper, KS_FRONT, -20, &m, &err) == KS_OK);
		CHECK(steer_at(&paper, KS_FRONT, 0, &z, &err) == KS_OK);
		CHECK_NEAR(p.angle[0], -m.angle[1], 1e-9);
		CHECK_NEAR(p.angle[1], -m.angle[0], 1e-9);
		CHECK(p.ackermann_defined && m.ackermann_defined && !z.ackermann_defined);
		CHECK_NEAR(p.ackermann, m.ackermann, 1e-6);
		CHECK_NEAR(z.ackermann, 0, 0);
		/* the rack to the left steers this axle to the right (tie rods behind the wheel centres):
		 * the right wheel is the inner one and turns more */
		CHECK(p.angle[0] < 0 && p.angle[1] < p.angle[0]);
		CHECK_NEAR(p.inner, -p.angle[1], 1e-15);
		{
			/* Ackermann's outer angle for the inner one: cot(o) - cot(i) = t / L */
			double t = 1540, L = 1360 + 1340, oA = atan(1 / (1 / tan(p.inner) + t / L));
			CHECK_NEAR(p.ackermann, 100 * (p.inner - p.outer) / (p.inner - oA), 1e-9);
		}
		printf("     rack +20 mm: left %.3f deg, right %.3f deg, Ackermann %.1f %%, steer ratio %.4f deg/mm\n",
			p.angle[0] * DEG, p.angle[1] * DEG, p.ackermann, p.ratio_mean * DEG);
	}
	TEST("geometry in the steered position is the steer row's: toe_L = -angle_L, toe_R = angle_R") {
		struct geo_vehicle gs;
		struct steer_row s;
		CHECK(steer_set(&paper, KS_FRONT, 20, &v, &err) == KS_OK);
		CHECK(geo_vehicle_rest(&v, &gs, &err) == KS_OK);
		CHECK(steer_at(&paper, KS_FRONT, 20, &s, &err) == KS_OK);
		CHECK_NEAR(gs.c[KS_FL].toe, -s.angle[0], 1e-9);
		CHECK_NEAR(gs.c[KS_FR].toe, s.angle[1], 1e-9);
		CHECK_NEAR(gs.c[KS_FL].caster, s.c[0].caster, 1e-9);
		CHECK_NEAR(gs.axle[KS_FRONT].rc_height, s.axle.rc_height, 1e-6);
		CHECK_NEAR(gs.c[KS_RL].toe, 0, 1e-12); /* the rear is not steered */
	}
	TEST("corner in the steered position (rack 20 mm): both solvers start from the steered rest and "
	     "agree to 0.01 deg and 0.1 mm, AY 0 and 3, both models") {
		static struct cornering a, b;
		CHECK(steer_set(&paper, KS_FRONT, 20, &v, &err) == KS_OK);
		CHECK(veh_config_rest(&v, &cfg, &err) == KS_OK);
		for (int m = 0; m < LOAD_NMODELS; m++)
			for (int ay = 0; ay <= 3; ay += 3) {
				CHECK(corn_solve(&v, ay, (enum load_model)m, &a, &err) == KS_OK);
				CHECK(corn_check(&v, ay, (enum load_model)m, &b, &err) == KS_OK);
				CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.01);
				CHECK_NEAR(a.final.pitch * DEG, b.final.pitch * DEG, 0.01);
				for (int j = 0; j < 3; j++)
					CHECK_NEAR(a.final.cg[j], b.final.cg[j], 0.1);
			}
		/* hist[0] is the steered rest, and the rack stays in every closure */
		CHECK(corn_solve(&v, 3, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(link_error(&v.corner[KS_FL], &a.cfg.body, &a.cfg.carrier[KS_FL]) < 1e-9);
		{
			static struct cornering straight;
			CHECK(corn_solve(&paper, 3, LOAD_PAPER, &straight, &err) == KS_OK);
			CHECK(fabs(a.final.roll - straight.final.roll) > 1e-6);
			printf("     AY 3, model paper: roll %.4f deg steered by 20 mm of rack, %.4f deg straight\n",
				a.final.roll * DEG, straight.final.roll * DEG);
		}
	}
	TEST("bad input: rack travel beyond closure (steer front +200) is refused naming the axle, the "
	     "corner, the rack travel, where the reach ends and the link; the vehicle is untouched") {
		memset(&w, 0x5a, sizeof w);
		v = w;
		CHECK(steer_set(&paper, KS_FRONT, 200, &v, &err) == KS_ECLOSE);
		printf("     %s\n", err.msg);
		/* the core's words are the model's: no command in them (the command adds "steer front +200 mm") */
		CHECK(!strncmp(err.msg, "front corner F", 14) && strstr(err.msg, "rack travel 200 mm") &&
		      strstr(err.msg, "which ends at 88.") && strstr(err.msg, "link N6-N7 locks") && !strstr(err.msg, "steer"));
		CHECK(!memcmp(&v, &w, sizeof v));
		CHECK(steer_sweep(&paper, KS_FRONT, 1, (const double[]){ 150 }, NULL, NULL, &res, &err) == KS_ECLOSE);
		CHECK(!strncmp(err.msg, "front rack travel 150 mm: beyond the linkage's reach", 52) && !strstr(err.msg, "steer"));
	}
	TEST("a steer sweep past the reach keeps its rows and ends with a note (0 to 120 by 20)") {
		double r[7];
		struct steer_rows k = { .v = &paper };
		for (int i = 0; i < 7; i++)
			r[i] = 20.0 * i;
		CHECK(steer_sweep(&paper, KS_FRONT, 7, r, check_steer, &k, &res, &err) == KS_OK);
		CHECK(res.stopped && res.nrows == 5 && k.n == 5 && !k.bad);
		CHECK_NEAR(res.stop_at, 100, 0);
		CHECK(strstr(res.note, "rack travel 100 mm") != NULL);
	}
}

/* ---- the motion ratio away from the design position ------------------------------ */

/* The contact point of corner c, the carrier at its pose (ground frame),
 * from the points alone: the lowest point of the wheel circle, radius
 * R = W_z - P_z of the design about W in the plane normal to
 * a = (W - S)/|W - S|, is W - R n/|n|, n = z - (a.z) a; the contact point is
 * the file's, moved as that lowest point moves from the design's. */
static void lowest(const vec3 W, const vec3 S, double R, vec3 out)
{
	vec3 a, n;
	v3_sub(W, S, a);
	v3_normalize(a, a);
	for (int j = 0; j < 3; j++)
		n[j] = (j == 2) - a[2] * a[j];
	v3_normalize(n, n);
	for (int j = 0; j < 3; j++)
		out[j] = W[j] - R * n[j];
}

static void contact_point(const struct corner *c, const struct pose *carrier, vec3 P)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *W0 = c->pt[L->wheel_center], *S0 = c->pt[L->spindle], *P0 = c->pt[SUSP_CONTACT];
	double R = W0[2] - P0[2];
	vec3 W, S, low, low0;
	pose_apply(carrier, W0, W);
	pose_apply(carrier, S0, S);
	lowest(W, S, R, low);
	lowest(W0, S0, R, low0);
	for (int j = 0; j < 3; j++)
		P[j] = P0[j] + low[j] - low0[j];
}

/* The motion ratio of corner c (the spring on the carrier) with the body
 * held at `body` where its held height `hold` is h0 (the carrier closed
 * there at `carrier`), by finite differences of exact closures (the links
 * checked to keep their lengths): the strut's lengthening per mm the wheel
 * sinks at its contact point P, -dl/dz, z the height of the carrier's point
 * at P, each derivative by the five-point stencil over +-2 steps of 0.01 mm
 * of the held height.  Where P is the lowest point of the wheel circle (the
 * paper's wheel) that is also per mm of P's height, the circle's tangent
 * being level there.  NAN if a closure fails. */
static double fd_ratio(const struct corner *c, const struct pose *body, const struct pose *carrier,
		enum susp_hold hold, double h0)
{
	static const int k[4] = { -2, -1, 1, 2 };
	const struct susp_layout *L = susp_layout(c->kind);
	const double h = 0.01;
	struct ks_err err;
	double l[4], z[4], dl, dz;
	vec3 P, q;
	contact_point(c, carrier, P);
	pose_invert_apply(carrier, P, q); /* the carrier's point at P */
	for (int j = 0; j < 4; j++) {
		struct pose p = *carrier;
		vec3 n1, n3, x;
		if (susp_close_held(c, body, hold, h0 + k[j] * h, &p, &err) || link_error(c, body, &p) > 1e-9)
			return NAN;
		pose_apply(&p, c->pt[L->strut[0]], n1);
		pose_apply(body, c->pt[L->strut[1]], n3);
		l[j] = v3_dist(n1, n3);
		pose_apply(&p, q, x);
		z[j] = x[2];
	}
	dl = (8 * (l[2] - l[1]) - (l[3] - l[0])) / (12 * h);
	dz = (8 * (z[2] - z[1]) - (z[3] - z[0])) / (12 * h);
	return -dl / dz;
}

/* Steering the front of v by `rack` mm: the steer row's, the steered rest's
 * (veh_kinematics: analyze; qty_eval: sens, mc, doe) and the geometry's
 * ratio and K against fd_ratio with the rack held and the contact point at
 * its design height, each contact point where contact_point puts it. */
static void steered_ratio(const struct vehicle *base, double rack)
{
	struct vehicle v;
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct steer_row row;
	struct geo_vehicle g;
	struct ks_err err;
	struct pose id;
	const struct qty_case qc = { 0, LOAD_PAPER, 0 };
	int q[4] = { qty_find("K_FL"), qty_find("K_FR"), qty_find("ratio_FL"), qty_find("ratio_FR") };
	double qv[4];
	pose_identity(&id);
	CHECK(steer_at(base, KS_FRONT, rack, &row, &err) == KS_OK);
	CHECK(steer_set(base, KS_FRONT, rack, &v, &err) == KS_OK);
	CHECK(veh_config_rest(&v, &cfg, &err) == KS_OK && veh_kinematics(&v, &cfg, &k, &err) == KS_OK);
	CHECK(geo_vehicle_rest(&v, &g, &err) == KS_OK);
	CHECK(qty_eval(&v, &qc, q, 4, qv, NULL, &err) == KS_OK);
	for (int side = 0; side < 2; side++) {
		const struct corner *cn = &v.corner[side];
		double want = fd_ratio(cn, &id, &row.carrier[side], HOLD_WHEEL_CIRCLE, cn->pt[SUSP_CONTACT][2]);
		vec3 P;
		contact_point(cn, &row.carrier[side], P);
		for (int j = 0; j < 3; j++) {
			CHECK_NEAR(row.c[side].P[j], P[j], 1e-9);
			CHECK_NEAR(g.c[side].P[j], P[j], 1e-9);
		}
		CHECK_NEAR(P[2], cn->pt[SUSP_CONTACT][2], 1e-9);
		CHECK_NEAR(row.c[side].motion_ratio, want, 1e-6);
		CHECK_NEAR(k.c[side].ratio, want, 1e-6);
		CHECK_NEAR(k.c[side].K, cn->ks * want * want, 1e-4);
		CHECK_NEAR(g.c[side].K, cn->ks * want * want, 1e-4);
		CHECK_NEAR(qv[side], cn->ks * want * want, 1e-4);
		CHECK_NEAR(qv[2 + side], want, 1e-6);
	}
	printf("     rack %+g mm: FL ratio %.6f, FR %.6f\n", rack, k.c[0].ratio, k.c[1].ratio);
}

static void test_ratio_away(void)
{
	struct vehicle mac;
	struct vehicle_kin k;
	struct ks_err err;
	const struct corner *fl = &paper.corner[KS_FL];
	double W0 = fl->pt[susp_layout(fl->kind)->wheel_center][2];

	if (vfile_load("vehicles/macpherson.lua", &mac, &err)) {
		printf("cannot load the MacPherson vehicle: %s\n", err.msg);
		exit(1);
	}
	TEST("travel, paper front-left (wheel_center 300 mm above P, spindle 100 mm inboard): the motion ratio "
	     "0.8464 at -40 mm and 0.8784 at +40 mm, r_H through the lowest point of the wheel circle") {
		struct travel_row down, up;
		CHECK(travel_at(&paper, KS_FL, TRAVEL_BUMP, -40, &down, &err) == KS_OK);
		CHECK(travel_at(&paper, KS_FL, TRAVEL_BUMP, 40, &up, &err) == KS_OK);
		CHECK_NEAR(down.c[0].motion_ratio, 0.8464, 5e-5);
		CHECK_NEAR(up.c[0].motion_ratio, 0.8784, 5e-5);
		printf("     FL: ratio %.6f at -40 mm, %.6f at +40 mm\n", down.c[0].motion_ratio, up.c[0].motion_ratio);
	}
	TEST("travel: the motion ratio and K of every row are the strut's change per mm of the contact point's "
	     "height from exact closures (to 1e-6; K = ks ratio^2): paper FL -80..80, RL (multi-link) -60..60, "
	     "MacPherson FL -60..60, FR in roll") {
		const struct { const struct vehicle *v; int lead; enum travel_mode mode; double from, to; } c[] = {
			{ &paper, KS_FL, TRAVEL_BUMP, -80, 80 }, { &paper, KS_RL, TRAVEL_BUMP, -60, 60 },
			{ &mac, KS_FL, TRAVEL_BUMP, -60, 60 }, { &paper, KS_FL, TRAVEL_ROLL, -60, 60 },
		};
		for (size_t i = 0; i < sizeof c / sizeof c[0]; i++)
			for (double s = c[i].from; s <= c[i].to; s += 20) {
				struct travel_row r;
				CHECK(travel_at(c[i].v, c[i].lead, c[i].mode, s, &r, &err) == KS_OK);
				for (int side = 0; side < 2; side++) {
					const struct corner *cn = &c[i].v->corner[ks_corner_at(c[i].lead / 2, side)];
					double w0 = cn->pt[susp_layout(cn->kind)->wheel_center][2];
					double want = fd_ratio(cn, &r.body, &r.carrier[side], HOLD_WHEEL_CENTRE,
						w0 + r.side_travel[side]);
					CHECK_NEAR(r.c[side].motion_ratio, want, 1e-6);
					CHECK_NEAR(r.c[side].K, cn->ks * want * want, 1e-4);
				}
			}
	}
	TEST("travel 0 is the design: ratio 0.8600, K 22.187 (FL), 0.8408, 21.210 (RL), as analyze gives them") {
		struct travel_row f, r;
		CHECK(travel_at(&paper, KS_FL, TRAVEL_BUMP, 0, &f, &err) == KS_OK);
		CHECK(travel_at(&paper, KS_RL, TRAVEL_BUMP, 0, &r, &err) == KS_OK);
		CHECK(veh_kinematics_design(&paper, &k, &err) == KS_OK);
		CHECK_NEAR(f.c[0].motion_ratio, 0.8600, 5e-5);
		CHECK_NEAR(f.c[0].K, 22.187, 5e-4);
		CHECK_NEAR(r.c[0].motion_ratio, 0.8408, 5e-5);
		CHECK_NEAR(r.c[0].K, 21.210, 5e-4);
		CHECK_NEAR(f.c[0].K, k.c[KS_FL].K, 1e-9);
		CHECK_NEAR(r.c[0].K, k.c[KS_RL].K, 1e-9);
		CHECK_NEAR(k.c[KS_FL].ratio, 0.8600, 5e-5);
		CHECK_NEAR(k.c[KS_RL].ratio, 0.8408, 5e-5);
		CHECK_NEAR(fd_ratio(fl, &f.body, &f.carrier[0], HOLD_WHEEL_CENTRE, W0), k.c[KS_FL].ratio, 1e-6);
	}
	TEST("steering: a steer row's motion ratio and K, the steered rest's (analyze, sens, mc, doe: "
	     "veh_kinematics) and the geometry's are the strut's change per mm of the contact point's height, the "
	     "rack held (rack 20 and -30 mm, to 1e-6)") {
		steered_ratio(&paper, 20);
		steered_ratio(&paper, -30);
	}
}

/* ---- a wheel whose contact point is not the lowest point of a level circle -------- */

static char text[8192];
static void variants(const char *path, int n, const char *const *from, const char *const *to);

/* The paper's linkage and contact points, FL with 1.1458 deg of static
 * camber (its spindle 2 mm above the wheel centre), RL with -1.4321 deg
 * (2.5 mm below) and its wheel centre 4 mm ahead of the contact point, so
 * that neither contact point is the lowest point of its wheel circle. */
static void test_camber(void)
{
	static const char *const from[] = { "spindle = {1360, 670, 300}",
		"wheel_center = {-1340, 760, 300}, spindle = {-1340, 660, 300}" };
	static const char *const to[] = { "spindle = {1360, 670, 302}",
		"wheel_center = {-1336, 760, 300}, spindle = {-1336, 660, 297.5}" };
	struct vehicle cam;
	struct ks_err err;
	struct pose id;
	const int corners[2] = { KS_FL, KS_RL };
	const double paper_K[2] = { 22.187, 21.210 }, paper_ratio[2] = { 0.8600, 0.8408 };

	pose_identity(&id);
	variants("build/tests/out/cambered.lua", 2, from, to);
	if (vfile_load("build/tests/out/cambered.lua", &cam, &err)) {
		printf("cannot load the cambered vehicle: %s\n", err.msg);
		exit(1);
	}
	TEST("static camber (FL 1.1458 deg; RL -1.4321 deg, its wheel centre 4 mm ahead of P): at the design position "
	     "geometry, travel 0, analyze (show corners), opt's K and qty_eval (sens, mc, doe) give one K, r_H through "
	     "the file's contact point: 22.187 and 21.210 N/mm, the strut's change per mm the wheel rises there, from "
	     "exact closures") {
		struct geo_vehicle g;
		struct vehicle_kin kd, kr;
		struct vehicle_config cfg;
		double qv[4];
		const struct qty_case qc = { 0, LOAD_PAPER, 0 };
		int q[4] = { qty_find("K_FL"), qty_find("K_RL"), qty_find("ratio_FL"), qty_find("ratio_RL") };
		CHECK(geo_vehicle_rest(&cam, &g, &err) == KS_OK);
		CHECK(veh_kinematics_design(&cam, &kd, &err) == KS_OK);
		CHECK(veh_config_rest(&cam, &cfg, &err) == KS_OK && veh_kinematics(&cam, &cfg, &kr, &err) == KS_OK);
		CHECK(qty_eval(&cam, &qc, q, 4, qv, NULL, &err) == KS_OK);
		CHECK_NEAR(g.c[KS_FL].camber * DEG, 1.1458, 5e-5);
		CHECK_NEAR(g.c[KS_RL].camber * DEG, -1.4321, 5e-5);
		for (int i = 0; i < 2; i++) {
			const struct corner *c = &cam.corner[corners[i]];
			const struct susp_layout *L = susp_layout(c->kind);
			struct travel_row t;
			struct opt_kfun f;
			double want = fd_ratio(c, &id, &id, HOLD_WHEEL_CENTRE, c->pt[L->wheel_center][2]);
			double K = kd.c[corners[i]].K;
			CHECK(travel_at(&cam, corners[i], TRAVEL_BUMP, 0, &t, &err) == KS_OK);
			CHECK(opt_kfun_init(c, &f, &err) == KS_OK);
			CHECK_NEAR(want, paper_ratio[i], 5e-5);
			CHECK_NEAR(kd.c[corners[i]].ratio, want, 1e-6);
			CHECK_NEAR(K, c->ks * want * want, 1e-4);
			CHECK_NEAR(K, paper_K[i], 5e-4);
			CHECK_NEAR(g.c[corners[i]].K, K, 1e-9);
			CHECK_NEAR(g.c[corners[i]].motion_ratio, kd.c[corners[i]].ratio, 1e-9);
			CHECK_NEAR(t.c[0].K, K, 1e-9);
			CHECK_NEAR(t.c[0].motion_ratio, kd.c[corners[i]].ratio, 1e-9);
			CHECK_NEAR(kr.c[corners[i]].K, K, 1e-9);
			CHECK_NEAR(qv[i], K, 1e-9);
			CHECK_NEAR(qv[2 + i], kd.c[corners[i]].ratio, 1e-9);
			CHECK_NEAR(opt_kfun_eval(&f, c->pt[L->strut[0]], c->pt[L->strut[1]], NULL, NULL), K, 1e-9);
			/* the contact point the geometry measures from is the file's */
			for (int j = 0; j < 3; j++) {
				CHECK_NEAR(g.c[corners[i]].P[j], c->pt[SUSP_CONTACT][j], 0);
				CHECK_NEAR(t.c[0].P[j], c->pt[SUSP_CONTACT][j], 1e-9);
			}
			printf("     %s: camber %.4f deg, K %.4f N/mm (geometry %.4f, travel 0 %.4f)\n", ks_corner_names[corners[i]],
				g.c[corners[i]].camber * DEG, K, g.c[corners[i]].K, t.c[0].K);
		}
	}
	TEST("static camber, travel: every row's ratio and K are the strut's change per mm the wheel rises at its "
	     "contact point, the file's contact point moved as the lowest point of the wheel circle moves, from exact "
	     "closures (to 1e-6): FL and RL -60..60, FL in roll, and +-0.05 mm about the design; the contact points "
	     "there to 1e-9 mm and on the ground") {
		const struct { int lead; enum travel_mode mode; } c[] = {
			{ KS_FL, TRAVEL_BUMP }, { KS_RL, TRAVEL_BUMP }, { KS_FL, TRAVEL_ROLL },
		};
		const double s[] = { -60, -40, -20, -0.05, 0.05, 20, 40, 60 };
		for (size_t i = 0; i < sizeof c / sizeof c[0]; i++)
			for (size_t k = 0; k < sizeof s / sizeof s[0]; k++) {
				struct travel_row r;
				CHECK(travel_at(&cam, c[i].lead, c[i].mode, s[k], &r, &err) == KS_OK);
				for (int side = 0; side < 2; side++) {
					const struct corner *cn = &cam.corner[ks_corner_at(c[i].lead / 2, side)];
					double w0 = cn->pt[susp_layout(cn->kind)->wheel_center][2];
					double want = fd_ratio(cn, &r.body, &r.carrier[side], HOLD_WHEEL_CENTRE,
						w0 + r.side_travel[side]);
					vec3 P;
					contact_point(cn, &r.carrier[side], P);
					for (int j = 0; j < 3; j++)
						CHECK_NEAR(r.c[side].P[j], P[j], 1e-9);
					CHECK_NEAR(P[2], 0, 1e-9);
					CHECK_NEAR(r.c[side].motion_ratio, want, 1e-6);
					CHECK_NEAR(r.c[side].K, cn->ks * want * want, 1e-4);
				}
				if (k == 3 || k == 4) /* beside the design position's */
					CHECK_NEAR(r.c[0].K, paper_K[c[i].lead / 2], 3e-3);
			}
	}
	TEST("static camber, steering (rack 20 and -30 mm): the steer row's, the steered rest's (veh_kinematics, "
	     "geometry, qty_eval) ratio and K from exact closures, the contact point held at the design height, the "
	     "rack held (to 1e-6)") {
		steered_ratio(&cam, 20);
		steered_ratio(&cam, -30);
	}
}

/* ---- vehicle files ------------------------------------------------------------- */


/* vehicles/zhou2020.lua with the text from[k] replaced by to[k] (each
 * once), written to path; its text stays in `text` */
static void variants(const char *path, int n, const char *const *from, const char *const *to)
{
	FILE *f = fopen("vehicles/zhou2020.lua", "r");
	size_t len = f ? fread(text, 1, sizeof text - 1, f) : 0;
	char out[8400];
	if (f)
		fclose(f);
	text[len] = 0;
	snprintf(out, sizeof out, "%s", text);
	for (int k = 0; k < n; k++) {
		char *at = strstr(out, from[k]), rest[8400];
		if (!at) {
			printf("variant: '%s' is not in the paper's vehicle\n", from[k]);
			exit(1);
		}
		snprintf(rest, sizeof rest, "%s", at + strlen(from[k]));
		snprintf(at, sizeof out - (size_t)(at - out), "%s%s", to[k], rest);
	}
	f = fopen(path, "w");
	if (!f || fputs(out, f) < 0 || fclose(f)) {
		printf("variant: cannot write %s\n", path);
		exit(1);
	}
}

static void variant(const char *path, const char *from, const char *to)
{
	variants(path, 1, &from, &to);
}

static int line_of(const char *needle)
{
	const char *at = strstr(text, needle);
	int line = 1;
	for (const char *p = text; at && p < at; p++)
		line += *p == '\n';
	return line;
}

static void bad_file(const char *name, const char *from, const char *to, const char *corner, const char *want)
{
	char path[128], where[160];
	struct vehicle v;
	struct ks_err err;
	snprintf(path, sizeof path, "build/tests/out/geometry_%s.lua", name);
	variant(path, from, to);
	/* the line of the field at fault: the one the variant changed */
	snprintf(where, sizeof where, "%s:%d: front corner %s: ", path, line_of(from), corner);
	memset(&v, 0x5a, sizeof v);
	CHECK(vfile_load(path, &v, &err) != KS_OK);
	printf("     %s\n", err.msg);
	CHECK(!strncmp(err.msg, where, strlen(where)));
	CHECK(strstr(err.msg, want) != NULL);
	CHECK(!strstr(err.msg, "nan"));
	CHECK(((unsigned char *)&v)[0] == 0x5a);
}

static void test_files(void)
{
	TEST("bad input: spindle equal to wheel_center: one message naming the file, line, corner and point")
		bad_file("spindle", "spindle = {1360, 670, 300}", "spindle = {1360, 770, 300}", "FL",
			"spindle: it coincides with wheel_center");
	TEST("bad input: a spin axis more than 45 deg from Y: one message naming the file, line, corner and point")
		bad_file("spin45", "spindle = {1360, 670, 300}", "spindle = {1360, 720, 400}", "FL",
			"spindle: the spin axis spindle -> wheel_center is 63.4 deg from the outboard Y axis");
	TEST("bad input: a spring_on that is not known: one message naming the file, line, corner and the word")
		bad_file("spring_on", "spring_on = \"carrier\",", "spring_on = \"tower\",", "FL",
			"spring_on: 'tower' is not where a double_wishbone's strut can sit (accepted: carrier, lower_arm, link)");
	TEST("bad input: a kingpin axis parallel to the ground: one message naming the file, line, corner and "
	     "the joints")
		bad_file("kingpin", "N4 = {1330, 664.5, 687}", "N4 = {1359.5, 256.7, 207}", "FL",
			"N4: the kingpin axis N8-N4 is 89.4 deg from the vertical, nearly parallel to the ground (at most 80 deg)");
	/* the rack moves both inner joints left: FR's inboard, where its tie rod
	 * reaches less far than FL's */
	TEST("bad input: a rack in a vehicle file beyond closure: one message naming the file, line, corner, "
	     "rack travel and link")
		bad_file("rack", "spring_on = \"carrier\",", "spring_on = \"carrier\", rack = 95,", "FR",
			"rack travel 95 mm: beyond the linkage's reach, which ends at 88.64 mm: link N6-N7 locks the linkage there");
	TEST("vehicle files: save writes a steered vehicle's rack and it loads back identically") {
		struct vehicle v, back;
		struct ks_err err;
		FILE *f;
		CHECK(steer_set(&paper, KS_FRONT, 12.5, &v, &err) == KS_OK);
		f = fopen("build/tests/out/geometry_steered.lua", "w");
		CHECK(f && vfile_write(f, &v) == 0);
		if (f)
			fclose(f);
		CHECK(vfile_load("build/tests/out/geometry_steered.lua", &back, &err) == KS_OK);
		CHECK(!memcmp(back.corner, v.corner, sizeof v.corner));
		CHECK_NEAR(back.corner[KS_FR].rack, 12.5, 0);
	}
}

int main(void)
{
	load();
	test_travel();
	test_steer();
	test_ratio_away();
	test_camber();
	test_files();
	return check_report();
}
