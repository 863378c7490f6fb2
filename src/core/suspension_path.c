/* suspension_path.c - a corner's closure along a path of rack travel and
 * held height, the end of its reach, and the rest pose of a steered corner
 * (see suspension.h). */
#include "suspension.h"

#include "linalg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* a converged closure whose carrier turned more than this in one step has
 * jumped to another assembly of the linkage: beyond its reach */
#define MAX_TURN_PER_STEP 0.1 /* rad */
#define REACH_BISECTIONS 30

/* the rows of the closure's Jacobian in st: the five constraint wrenches
 * and the held height's row, moments scaled by 1/SUSP_SCALE_L */
static int closure_rows(const struct corner *c, const struct corner_state *st, enum susp_hold hold, double J[36])
{
	screw6 w[SUSP_NWRENCH], row;
	if (susp_constraint_wrenches(c, st, w))
		return -1;
	susp_hold_row(c, st, hold, row);
	for (int j = 0; j < 6; j++) {
		for (int k = 0; k < SUSP_NWRENCH; k++)
			J[6 * k + j] = j < 3 ? w[k][j] : w[k][j] / SUSP_SCALE_L;
		J[30 + j] = j < 3 ? row[j] : row[j] / SUSP_SCALE_L;
	}
	return 0;
}

int susp_path_twist(const struct corner *c, const struct corner_state *st, enum susp_hold hold, double d_rack,
		double d_height, screw6 T)
{
	const struct susp_layout *L = susp_layout(c->kind);
	double J[36], b[6] = { 0, 0, 0, 0, 0, d_height };
	if (closure_rows(c, st, hold, J))
		return -1;
	if (d_rack != 0) {
		/* the tie rod a -> b keeps its length while b moves by db along the
		 * body's Y: w . T = s . db, s = (b - a)/|b - a| its wrench's direction */
		int k = 0;
		if (L->tie_rod < 0)
			return -1;
		for (int ch = 0; ch < L->tie_rod; ch++)
			k += susp_chain_nwrenches(L->chain[ch].kind);
		b[k] = d_rack * (J[6 * k] * st->body.R[1] + J[6 * k + 1] * st->body.R[4] + J[6 * k + 2] * st->body.R[7]);
	}
	if (la_solve_small(J, 6, b, 1e-10))
		return -1;
	for (int j = 0; j < 3; j++) {
		T[j] = b[j];
		T[3 + j] = b[3 + j] / SUSP_SCALE_L;
	}
	for (int j = 0; j < 6; j++)
		if (!isfinite(T[j]))
			return -1;
	return 0;
}

static double turn_between(const struct pose *p, const struct pose *q)
{
	/* the angle of R_q R_p^T from its trace */
	double tr = 0;
	for (int i = 0; i < 9; i++)
		tr += q->R[i] * p->R[i];
	return acos(fmax(-1.0, fmin(1.0, 0.5 * (tr - 1))));
}

/* One step from (k->rack, *p closed) to (rack, height): predicted, closed,
 * checked for a fold.  *p is the answer, unchanged on failure. */
static enum ks_status step_to(struct corner *k, const struct pose *body, enum susp_hold hold, double rack,
		double height, struct pose *p, struct ks_err *err)
{
	struct corner_state st;
	struct pose next = *p;
	screw6 T;
	enum ks_status s;
	susp_place(k, body, &next, &st);
	if (!susp_path_twist(k, &st, hold, rack - k->rack, height - susp_hold_height(k, &st, hold), T))
		pose_displace(&next, T);
	{
		double r0 = k->rack;
		k->rack = rack;
		s = susp_close_held(k, body, hold, height, &next, err);
		if (!s && turn_between(p, &next) > MAX_TURN_PER_STEP)
			s = ks_fail(err, KS_ECLOSE, "cannot close: the linkage folds over");
		if (s) {
			k->rack = r0;
			return s;
		}
	}
	*p = next;
	return KS_OK;
}

/* the link that locks the linkage in st (see suspension.h) */
static void locking_link(const struct corner *c, const struct corner_state *st, enum susp_hold hold, char *buf,
		size_t n)
{
	double J[36], JT[36], V[36];
	int best = 0;
	snprintf(buf, n, "?");
	if (closure_rows(c, st, hold, J))
		return;
	for (int i = 0; i < 6; i++)
		for (int j = 0; j < 6; j++)
			JT[6 * j + i] = J[6 * i + j];
	/* rtol 2: every right singular vector of J^T, the smallest last */
	if (la_nullspace(JT, 6, 6, 2.0, V, NULL) != 0)
		return;
	for (int k = 1; k < SUSP_NWRENCH; k++)
		if (fabs(V[30 + k]) > fabs(V[30 + best]))
			best = k;
	susp_wrench_name(susp_layout(c->kind), best, buf, n);
}

enum ks_status susp_follow(const struct corner *c, const struct pose *body, enum susp_hold hold, double rack,
		double height, struct pose *carrier, double *reached, struct ks_err *err)
{
	struct corner k = *c;
	struct corner_state st;
	struct pose p = *carrier;
	double r0 = c->rack, h0, span, n;

	*reached = 0;
	if (!isfinite(rack) || !isfinite(height))
		return ks_fail(err, KS_EINPUT, "cannot close: the rack travel and the height must be finite numbers");
	susp_place(c, body, carrier, &st);
	h0 = susp_hold_height(c, &st, hold);
	span = fmax(fabs(rack - r0), fabs(height - h0));
	if (!isfinite(span))
		return ks_fail(err, KS_EINPUT, "cannot close: the path from here to the rack travel %g mm and the height %g mm "
			"is too long to compute", rack, height);
	/* the steps counted in a double: a path of 1e10 mm has more than an
	 * int holds, and the linkage's reach ends any path long before */
	n = ceil(span / SUSP_PATH_STEP - 1e-9);
	for (double j = 1; j <= n; j++) {
		double f = j / n;
		enum ks_status s = step_to(&k, body, hold, j == n ? rack : r0 + f * (rack - r0),
			j == n ? height : h0 + f * (height - h0), &p, err);
		if (s) {
			/* the end of the reach between (j - 1)/n and j/n */
			double lo = (j - 1) / n, hi = f;
			char link[48];
			for (int b = 0; b < REACH_BISECTIONS; b++) {
				double mid = 0.5 * (lo + hi);
				if (step_to(&k, body, hold, r0 + mid * (rack - r0), h0 + mid * (height - h0), &p, NULL))
					hi = mid;
				else
					lo = mid;
			}
			*reached = lo;
			susp_place(&k, body, &p, &st);
			locking_link(&k, &st, hold, link, sizeof link);
			return ks_fail(err, KS_ECLOSE, "link %s locks the linkage there", link);
		}
	}
	*carrier = p;
	*reached = 1;
	return KS_OK;
}

enum ks_status susp_rest(const struct corner *c, struct pose *carrier, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct corner k = *c;
	struct corner_state st;
	struct pose id, cp;
	double reached;
	enum ks_status s;

	pose_identity(carrier);
	if (c->rack == 0)
		return KS_OK;
	if (L->tie_rod < 0)
		return ks_fail(err, KS_EINPUT, "rack: a %s has no tie rod to steer", L->title);
	pose_identity(&id);
	pose_identity(&cp);
	k.rack = 0;
	susp_place(&k, &id, &id, &st);
	s = susp_follow(&k, &id, HOLD_WHEEL_CIRCLE, c->rack, susp_hold_height(&k, &st, HOLD_WHEEL_CIRCLE), &cp, &reached,
		err);
	if (s) {
		ks_err_prefix(err, "rack travel %g mm: beyond the linkage's reach, which ends at %.4g mm", c->rack,
			reached * c->rack);
		return s;
	}
	*carrier = cp;
	return KS_OK;
}

enum susp_contact susp_rest_contact(const struct corner *c)
{
	return c->rack != 0 ? CONTACT_WHEEL : CONTACT_CARRIER;
}
