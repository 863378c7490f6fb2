/* steering.c - steering by the rack (see steering.h). */
#include "steering.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* An axle being steered: the vehicle with its rack travel, the carriers
 * (the body in its design pose) and the wheels' design heights. */
struct rack_pos {
	struct vehicle v;
	int axle;
	struct pose carrier[2];
	double ground[2];  /* the height of each wheel's contact point in the design */
	double toe0[2];    /* design toe */
};

static enum ks_status rack_start(const struct vehicle *v, int axle, struct rack_pos *r, struct ks_err *err)
{
	struct pose id;
	if (axle < 0 || axle >= KS_NAXLES)
		return ks_fail(err, KS_EINPUT, "unknown axle %d (front, rear)", axle);
	r->v = *v;
	r->axle = axle;
	pose_identity(&id);
	for (int side = 0; side < 2; side++) {
		int i = ks_corner_at(axle, side);
		struct corner k = v->corner[i];
		const struct susp_layout *L = susp_layout(k.kind);
		struct corner_state st;
		enum ks_status s;
		vec3 W, a, P;
		if (L->tie_rod < 0)
			return ks_fail(err, KS_EINPUT, "%s: a %s has no tie rod to steer", ks_corner_label(i), L->title);
		if ((s = susp_rest(&k, &r->carrier[side], err))) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			return s;
		}
		k.rack = 0;
		susp_place(&k, &id, &id, &st);
		susp_wheel(&k, &st, W, a, P);
		r->ground[side] = P[2];
		r->toe0[side] = atan2(a[0], fabs(a[1]));
	}
	return KS_OK;
}

/* Move both racks to `rack`, each carrier following its path
 * (susp_follow); on failure the axle stays where it was and err names the
 * rack travel where the reach ends and the link. */
static enum ks_status move_rack(struct rack_pos *r, double rack, struct ks_err *err)
{
	struct pose id, next[2];
	pose_identity(&id);
	for (int side = 0; side < 2; side++) {
		int i = 2 * r->axle + side;
		const struct corner *c = &r->v.corner[i];
		double reached;
		enum ks_status st;
		next[side] = r->carrier[side];
		st = susp_follow(c, &id, HOLD_WHEEL_CIRCLE, rack, r->ground[side], &next[side], &reached, err);
		if (st) {
			ks_err_prefix(err, "%s rack travel %g mm: beyond the linkage's reach, which ends at %.4g mm: %s",
				ks_axle_names[r->axle], rack, c->rack + reached * (rack - c->rack), ks_corner_label(i));
			return st;
		}
	}
	for (int side = 0; side < 2; side++) {
		r->carrier[side] = next[side];
		r->v.corner[2 * r->axle + side].rack = rack;
	}
	return KS_OK;
}

static double wheelbase(const struct vehicle *v)
{
	return 0.5 * (v->corner[KS_FL].pt[SUSP_CONTACT][0] + v->corner[KS_FR].pt[SUSP_CONTACT][0]) -
	       0.5 * (v->corner[KS_RL].pt[SUSP_CONTACT][0] + v->corner[KS_RR].pt[SUSP_CONTACT][0]);
}

static enum ks_status make_row(const struct rack_pos *r, struct steer_row *row, struct ks_err *err)
{
	struct pose id;
	enum ks_status st;
	int left_turn;
	pose_identity(&id);
	memset(row, 0, sizeof *row);
	row->rack = r->v.corner[2 * r->axle].rack;
	if ((st = geo_axle_at(&r->v, r->axle, &id, r->carrier, row->c, &row->axle, err)))
		return st;
	for (int side = 0; side < 2; side++) {
		const struct corner *c = &r->v.corner[2 * r->axle + side];
		double e = side ? -1 : 1, cr, tr;
		struct corner_state cs;
		screw6 T;
		row->carrier[side] = r->carrier[side];
		row->angle[side] = -e * (row->c[side].toe - r->toe0[side]);
		susp_place(c, &id, &r->carrier[side], &cs);
		if (susp_path_twist(c, &cs, HOLD_WHEEL_CIRCLE, 1, 0, T))
			return ks_fail(err, KS_ESINGULAR, "%s: the linkage is singular at rack travel %g mm",
				ks_corner_label(2 * r->axle + side), row->rack);
		geo_angle_rates(row->c[side].a, T, &cr, &tr);
		row->ratio[side] = -e * tr;
	}
	row->ratio_mean = 0.5 * (row->ratio[0] + row->ratio[1]);
	left_turn = row->angle[0] + row->angle[1] >= 0;
	row->inner = fabs(row->angle[left_turn ? 0 : 1]);
	row->outer = fabs(row->angle[left_turn ? 1 : 0]);
	if (row->inner >= STEER_ACKERMANN_MIN) {
		double L = wheelbase(&r->v), t = row->axle.track - row->axle.track_change;
		double oA = atan(1 / (1 / tan(row->inner) + t / fabs(L)));
		if (row->inner - oA > 0 && isfinite(oA)) {
			row->ackermann = 100 * (row->inner - row->outer) / (row->inner - oA);
			row->ackermann_defined = 1;
		}
	}
	if (!isfinite(row->ackermann) || !isfinite(row->ratio_mean) || !isfinite(row->angle[0]) ||
	    !isfinite(row->angle[1]))
		return ks_fail(err, KS_ESINGULAR, "%s axle: the steering figures are not finite at rack travel %g mm",
			ks_axle_names[r->axle], row->rack);
	return KS_OK;
}

enum ks_status steer_set(const struct vehicle *v, int axle, double delta, struct vehicle *out, struct ks_err *err)
{
	struct vehicle next;
	enum ks_status st;
	if (axle < 0 || axle >= KS_NAXLES)
		return ks_fail(err, KS_EINPUT, "unknown axle %d (front, rear)", axle);
	if (!isfinite(delta))
		return ks_fail(err, KS_EINPUT, "%s axle: the rack's move must be a finite number of mm", ks_axle_names[axle]);
	next = *v;
	for (int side = 0; side < 2; side++) {
		int i = ks_corner_at(axle, side);
		const struct susp_layout *L = susp_layout(next.corner[i].kind);
		if (L->tie_rod < 0)
			return ks_fail(err, KS_EINPUT, "%s: a %s has no tie rod to steer", ks_corner_label(i), L->title);
		next.corner[i].rack += delta;
	}
	if ((st = veh_validate(&next, err)))
		return st;
	*out = next;
	return KS_OK;
}

enum ks_status steer_at(const struct vehicle *v, int axle, double rack, struct steer_row *out, struct ks_err *err)
{
	struct rack_pos r;
	enum ks_status st;
	if (!isfinite(rack))
		return ks_fail(err, KS_EINPUT, "the rack travel must be a finite number of mm");
	if ((st = rack_start(v, axle, &r, err)) || (st = move_rack(&r, rack, err)))
		return st;
	return make_row(&r, out, err);
}

struct steer_emit {
	steer_row_fn fn;
	void *ctx;
};

static enum ks_status steer_go(void *pos, double rack, void *row, struct ks_err *err)
{
	enum ks_status st = move_rack(pos, rack, err);
	return st ? st : make_row(pos, row, err);
}

static int steer_emit(void *ctx, const void *row)
{
	const struct steer_emit *e = ctx;
	return e->fn ? e->fn(e->ctx, row) : 0;
}

enum ks_status steer_sweep(const struct vehicle *v, int axle, int n, const double *rack, steer_row_fn fn,
		void *ctx, struct geo_sweep *out, struct ks_err *err)
{
	struct rack_pos r;
	struct steer_row row;
	struct steer_emit e = { fn, ctx };
	enum ks_status st;
	memset(out, 0, sizeof *out);
	if ((st = rack_start(v, axle, &r, err)))
		return st;
	return geo_sweep_run("rack travel", n, rack, &r, &row, steer_go, steer_emit, &e, out, err);
}
