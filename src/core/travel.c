/* travel.c - wheel travel of an axle with exact closure (see travel.h). */
#include "travel.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const char *const travel_mode_names[TRAVEL_NMODES] = { "bump", "roll" };

/* An axle in the body frame (the body in its design pose). */
struct axle_pos {
	const struct vehicle *v;
	int axle, lead;          /* lead: 0 the left, 1 the right corner */
	enum travel_mode mode;
	struct pose carrier[2];
	double travel[2];        /* each side's wheel travel now, mm */
};

static double target(const struct axle_pos *a, int side, double s)
{
	return side == a->lead || a->mode == TRAVEL_BUMP ? s : -s;
}

/* The axle at rest; the lead corner's index checked. */
static enum ks_status axle_start(const struct vehicle *v, int lead, enum travel_mode mode, struct axle_pos *a,
		struct ks_err *err)
{
	struct pose id;
	if (lead < 0 || lead >= KS_NCORNERS)
		return ks_fail(err, KS_EINPUT, "unknown corner %d (FL, FR, RL, RR)", lead);
	if ((unsigned)mode >= TRAVEL_NMODES)
		return ks_fail(err, KS_EINPUT, "unknown mode of travel %d (%s, %s)", (int)mode, travel_mode_names[TRAVEL_BUMP],
			travel_mode_names[TRAVEL_ROLL]);
	memset(a, 0, sizeof *a);
	a->v = v;
	a->axle = lead / 2;
	a->lead = lead % 2;
	a->mode = mode;
	pose_identity(&id);
	for (int side = 0; side < 2; side++) {
		int i = ks_corner_at(a->axle, side);
		const struct corner *c = &v->corner[i];
		struct corner_state st;
		enum ks_status s = susp_rest(c, &a->carrier[side], err);
		if (s) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			return s;
		}
		susp_place(c, &id, &a->carrier[side], &st);
		a->travel[side] = susp_hold_height(c, &st, HOLD_WHEEL_CENTRE) - c->pt[susp_layout(c->kind)->wheel_center][2];
	}
	return KS_OK;
}

/* Move the axle to the lead travel s, each carrier following its path
 * (susp_follow); on failure the axle stays where it was and err names the
 * lead travel where the reach ends and the link. */
static enum ks_status move_to(struct axle_pos *a, double s, struct ks_err *err)
{
	struct pose id, next[2];
	double lead0 = a->travel[a->lead];
	pose_identity(&id);
	for (int side = 0; side < 2; side++) {
		int i = ks_corner_at(a->axle, side);
		const struct corner *c = &a->v->corner[i];
		double W0 = c->pt[susp_layout(c->kind)->wheel_center][2], reached;
		enum ks_status st;
		next[side] = a->carrier[side];
		st = susp_follow(c, &id, HOLD_WHEEL_CENTRE, c->rack, W0 + target(a, side, s), &next[side], &reached, err);
		if (st) {
			/* both wheels' travels move linearly with the lead's */
			ks_err_prefix(err, "%s wheel travel %g mm (%s): beyond the linkage's reach, which ends at %.4g mm: "
				"%s corner %s", ks_corner_names[ks_corner_at(a->axle, a->lead)], s, travel_mode_names[a->mode],
				lead0 + reached * (s - lead0), ks_axle_names[a->axle], ks_corner_names[i]);
			return st;
		}
	}
	for (int side = 0; side < 2; side++) {
		a->carrier[side] = next[side];
		a->travel[side] = target(a, side, s);
	}
	return KS_OK;
}

/* The contact points of the axle's two wheels with the body at G (the
 * carriers' poses relative to the body composed with it). */
static void ground_contacts(const struct axle_pos *a, const struct pose *G, vec3 P[2])
{
	for (int side = 0; side < 2; side++) {
		const struct corner *c = &a->v->corner[ks_corner_at(a->axle, side)];
		struct corner_state cs;
		struct pose carrier;
		vec3 W, ax;
		pose_compose(G, &a->carrier[side], &carrier);
		susp_place(c, G, &carrier, &cs);
		susp_wheel(c, &cs, W, ax, P[side]);
	}
}

/* a placing whose contact points are this close to z = 0 is on the ground */
#define GROUND_TOL 1e-12 /* mm */
#define GROUND_ITERATIONS 30

/* The row of the axle's position: the body placed on the ground. */
static enum ks_status make_row(const struct axle_pos *a, double s, struct travel_row *row, struct ks_err *err)
{
	struct pose G;
	vec3 P[2], zero = { 0, 0, 0 };
	double phi = 0, heave = 0;
	enum ks_status st;
	memset(row, 0, sizeof *row);
	/* roll about X that levels the contact points, then heave onto z = 0.
	 * A contact point moves a little with the roll itself (the lowest point
	 * of a wheel circle is taken along the ground's vertical, the design's
	 * offset beside it is kept in the ground's frame: suspension.h), so the
	 * placing is repeated from where it put them until both are on z = 0. */
	pose_identity(&G);
	for (int it = 0; it < GROUND_ITERATIONS; it++) {
		double d;
		vec3 q;
		struct pose turn;
		ground_contacts(a, &G, P);
		if (fabs(P[0][2]) <= GROUND_TOL && fabs(P[1][2]) <= GROUND_TOL)
			break;
		d = atan2(-(P[0][2] - P[1][2]), P[0][1] - P[1][1]);
		pose_from_euler(d, 0, 0, zero, &turn);
		P[0][2] -= heave;
		pose_apply(&turn, P[0], q);
		phi += d;
		heave = -q[2];
		pose_from_euler(phi, 0, 0, zero, &G);
		G.t[2] = heave;
	}
	row->body = G;
	for (int side = 0; side < 2; side++)
		pose_compose(&G, &a->carrier[side], &row->carrier[side]);
	if ((st = geo_axle_at(a->v, a->axle, &row->body, row->carrier, row->c, &row->axle, err)))
		return st;
	{
		double L, h;
		struct ks_err none;
		row->anti_ok = anti_lever(a->v, &L, &h, &none) == KS_OK;
		if (row->anti_ok)
			anti_axle(a->v, a->axle, row->c, L, h, &row->anti);
	}
	row->travel = s;
	row->side_travel[0] = a->travel[0];
	row->side_travel[1] = a->travel[1];
	row->roll = phi;
	row->heave = G.t[2];
	return KS_OK;
}

enum ks_status travel_at(const struct vehicle *v, int lead, enum travel_mode mode, double travel,
		struct travel_row *out, struct ks_err *err)
{
	struct axle_pos a;
	enum ks_status st;
	if (!isfinite(travel))
		return ks_fail(err, KS_EINPUT, "the wheel travel must be a finite number of mm");
	if ((st = axle_start(v, lead, mode, &a, err)) || (st = move_to(&a, travel, err)))
		return st;
	return make_row(&a, travel, out, err);
}

struct travel_emit {
	travel_row_fn fn;
	void *ctx;
};

static enum ks_status travel_go(void *pos, double s, void *row, struct ks_err *err)
{
	enum ks_status st = move_to(pos, s, err);
	return st ? st : make_row(pos, s, row, err);
}

static int travel_emit(void *ctx, const void *row)
{
	const struct travel_emit *e = ctx;
	return e->fn ? e->fn(e->ctx, row) : 0;
}

enum ks_status travel_sweep(const struct vehicle *v, int lead, enum travel_mode mode, int n, const double *travel,
		travel_row_fn fn, void *ctx, struct geo_sweep *out, struct ks_err *err)
{
	struct axle_pos a;
	struct travel_row row;
	struct travel_emit e = { fn, ctx };
	enum ks_status st;
	memset(out, 0, sizeof *out);
	if ((st = axle_start(v, lead, mode, &a, err)))
		return st;
	return geo_sweep_run("wheel travel", n, travel, &a, &row, travel_go, travel_emit, &e, out, err);
}
