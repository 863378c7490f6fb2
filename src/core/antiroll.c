/* antiroll.c - an anti-roll bar's end: its arm's exact angle from the drop
 * link, the angle's rate, and the design checks. */
#include "antiroll.h"

#include "rocker.h"
#include "ulink.h"

#include <math.h>
#include <string.h>

double arb_rate_steel(double diameter, double active_length)
{
	double d2 = diameter * diameter;
	/* G J / L in N mm/rad, to N m/deg */
	return ARB_STEEL_G * M_PI * d2 * d2 / (32.0 * active_length) * (M_PI / 180.0) / 1000.0;
}

double arb_rate(const struct susp_bar *b)
{
	return b->diameter > 0 ? arb_rate_steel(b->diameter, b->active_length) : b->rate;
}

double arb_kt(const struct susp_bar *b)
{
	return arb_rate(b) * 1000.0 * 180.0 / M_PI;
}

void arb_link_place(const struct corner *c, const struct corner_state *st, vec3 out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	if (c->bar.link_rocker) {
		/* a point of the rocker, turned by the rocker's exact angle (NaN
		 * where the rocker's rod cannot close) */
		struct rocker_pos rp;
		if (!c->rocker.on || susp_rocker(c, st, NULL, &rp, NULL, NULL))
			v3_set(out, NAN, NAN, NAN);
		else
			rocker_pos_point(&c->rocker, &rp, &st->body, c->bar.link, out);
	} else if (c->bar.link_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0)
		susp_arm_place(c, L->lower_arm, c->bar.link, st, out);
	else if (c->bar.link_on == SPRING_ON_LINK && (unsigned)c->ulink.chain < (unsigned)L->nchains) {
		/* a point of the spring's link, carried by its universal joint
		 * (NaN where the joint cannot hold the link there) */
		if (ulink_place(c, &L->chain[c->ulink.chain], c->bar.link, st, out))
			v3_set(out, NAN, NAN, NAN);
	} else
		pose_apply(&st->carrier, c->bar.link, out);
}

/* The closure a cos(theta) + b sin(theta) = g for the drop link's lower end
 * at Tb (body coordinates); with Ry(theta) r = (rx c + rz s, ry, -rx s + rz c)
 * and d = pivot - Tb, |Ry r + d|^2 = L^2. */
static void closure(const struct susp_bar *b, const vec3 Tb, double *a, double *bb, double *g, double *mid)
{
	vec3 r, d;
	double L = v3_dist(b->arm, b->link);
	v3_sub(b->arm, b->pivot, r);
	v3_sub(b->pivot, Tb, d);
	*a = d[0] * r[0] + d[2] * r[2];
	*bb = d[0] * r[2] - d[2] * r[0];
	*mid = v3_dot(r, r) + v3_dot(d, d) + 2 * d[1] * r[1]; /* |A - T|^2 = mid + 2 (a c + b s) */
	*g = (L * L - *mid) / 2;
}

/* the design branch: theta = atan2(b, a) + sign acos(g / R) passes through 0 */
static double branch(const struct susp_bar *b)
{
	double a, bb, g, mid;
	closure(b, b->link, &a, &bb, &g, &mid);
	return bb > 0 ? -1.0 : 1.0;
}

/* the arm's end in body coordinates at theta */
static void arm_end(const struct susp_bar *b, double theta, vec3 out)
{
	double c = cos(theta), s = sin(theta);
	vec3 r;
	v3_sub(b->arm, b->pivot, r);
	v3_set(out, b->pivot[0] + r[0] * c + r[2] * s, b->pivot[1] + r[1], b->pivot[2] - r[0] * s + r[2] * c);
}

enum ks_status arb_angle(const struct corner *c, const struct corner_state *st, double *theta,
		struct ks_err *err)
{
	const struct susp_bar *b = &c->bar;
	vec3 T, Tb;
	double a, bb, g, mid, R;

	*theta = 0;
	if (!b->on)
		return KS_OK;
	arb_link_place(c, st, T);
	if (!isfinite(T[0]))
		return ks_fail(err, KS_ECLOSE, b->link_rocker ? "antiroll_bar: the drop link's rocker cannot close in this "
			"position (its rod cannot reach it)" : "antiroll_bar: the universal joint of the drop link's link cannot "
			"hold the link in this position");
	pose_invert_apply(&st->body, T, Tb);
	closure(b, Tb, &a, &bb, &g, &mid);
	R = hypot(a, bb);
	if (!(R > 1e-9) || !(fabs(g) <= R * (1 + 1e-12))) {
		const struct susp_layout *L = susp_layout(c->kind);
		vec3 W;
		double travel;
		pose_invert_apply(&st->body, st->pt[L->wheel_center], W);
		travel = W[2] - c->pt[L->wheel_center][2];
		return ks_fail(err, KS_ECLOSE,
			"antiroll_bar: the drop link arm-link (%.1f mm) cannot close at wheel travel %+.1f mm "
			"(+ bump): the arm's end stays between %.1f and %.1f mm of the link's lower end",
			v3_dist(b->arm, b->link), travel, sqrt(fmax(0.0, mid - 2 * R)), sqrt(fmax(0.0, mid + 2 * R)));
	}
	*theta = remainder(atan2(bb, a) + branch(b) * acos(fmax(-1.0, fmin(1.0, g / R))), 2 * M_PI);
	return KS_OK;
}

/* Where the drop link meets the arm (placed): the arm's end A, the link's
 * unit vector u (T -> A), the arm's direction of motion t = e x (A - pivot)
 * per unit turn; and u.t. */
static double link_geometry(const struct corner *c, const struct corner_state *st, double theta, vec3 T,
		vec3 u, vec3 t)
{
	static const vec3 ey = { 0, 1, 0 };
	vec3 Ab, A, p, e, rA;
	arm_end(&c->bar, theta, Ab);
	pose_apply(&st->body, Ab, A);
	pose_apply(&st->body, c->bar.pivot, p);
	pose_rotate(&st->body, ey, e);
	arb_link_place(c, st, T);
	v3_sub(A, T, u);
	v3_normalize(u, u);
	v3_sub(A, p, rA);
	v3_cross(e, rA, t);
	return v3_dot(u, t);
}

/* velocity of the drop link's lower end relative to the body when the
 * body moves by S, the carrier held */
static void link_velocity(const struct corner *c, const struct corner_state *st, const vec3 T, const screw6 S,
		vec3 out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	vec3 vb, va = { 0, 0, 0 };
	if (c->bar.link_rocker) {
		/* the rocker's turn under S (relative to the body) carries the point */
		struct rocker_pos rp;
		double turn, rate;
		if (susp_rocker(c, st, S, &rp, &turn, &rate))
			v3_set(out, NAN, NAN, NAN);
		else
			rocker_point_velocity(&rp, turn, T, out);
		return;
	}
	v3_cross(S + 3, T, vb);
	v3_add(vb, S, vb);
	if (c->bar.link_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0)
		susp_arm_velocity(c, L->lower_arm, T, st, S, va);
	else if (c->bar.link_on == SPRING_ON_LINK && (unsigned)c->ulink.chain < (unsigned)L->nchains &&
	    ulink_velocity(c, &L->chain[c->ulink.chain], T, st, S, va)) {
		v3_set(out, NAN, NAN, NAN);
		return;
	}
	v3_sub(va, vb, out);
}

double arb_gain(const struct corner *c, const struct corner_state *st, const struct corner_kin *kin,
		double theta)
{
	vec3 T, u, t, vrel;
	double den, rHS;
	if (!c->bar.on)
		return 0;
	den = link_geometry(c, st, theta, T, u, t);
	if (c->bar.link_rocker) {
		/* the rocker's turn under S_H, which the kinematics found */
		struct rocker_pos rp;
		if (susp_rocker(c, st, NULL, &rp, NULL, NULL))
			v3_set(vrel, NAN, NAN, NAN);
		else
			rocker_point_velocity(&rp, kin->rocker_turn, T, vrel);
	} else
		link_velocity(c, st, T, kin->S_H, vrel);
	rHS = scr_reciprocal(kin->r_H, kin->S_H);
	/* the link keeps its length: u.(theta' t - vrel) = 0 */
	return v3_dot(u, vrel) / den / rHS;
}

void arb_carrier_row(const struct corner *c, const struct corner_state *st, double theta, screw6 out)
{
	vec3 T, u, t;
	double den;
	memset(out, 0, sizeof(screw6));
	if (!c->bar.on)
		return;
	den = link_geometry(c, st, theta, T, u, t);
	/* the carrier's twist T relative to the body is the body's -T relative
	 * to the carrier: d theta = -u.vrel(e_j) / den for each unit twist */
	for (int j = 0; j < 6; j++) {
		screw6 e = { 0, 0, 0, 0, 0, 0 };
		vec3 vrel;
		e[j] = 1;
		link_velocity(c, st, T, e, vrel);
		out[j] = -v3_dot(u, vrel) / den;
	}
}

void arb_link_force(const struct corner *c, const struct corner_state *st, double theta, double mb, vec3 T,
		vec3 D)
{
	vec3 u, t;
	double den = link_geometry(c, st, theta, T, u, t);
	v3_scale(u, mb / den, D);
}

enum ks_status arb_validate(const struct corner *c, struct ks_err *err)
{
	const struct susp_bar *b = &c->bar;
	const struct susp_layout *L = susp_layout(c->kind);
	const double *pts[3] = { b->pivot, b->arm, b->link };
	static const char *const names[3] = { "pivot", "arm", "link" };
	struct corner_state st;
	struct pose id;
	vec3 T, u, t, r;
	double theta, den;
	enum ks_status s;

	if (!b->on)
		return KS_OK;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			if (!isfinite(pts[i][j]) || fabs(pts[i][j]) > SUSP_MAX_COORD)
				return ks_fail(err, KS_EINPUT, "antiroll_bar.%s: coordinate %c is not a finite number "
					"within %g mm of O", names[i], "xyz"[j], SUSP_MAX_COORD);
	if (b->diameter != 0 || b->active_length != 0) {
		if (!isfinite(b->diameter) || !(b->diameter > 0) || !isfinite(b->active_length) || !(b->active_length > 0))
			return ks_fail(err, KS_EINPUT, "antiroll_bar: a steel bar needs a diameter and an active_length "
				"> 0 mm (got %g and %g)", b->diameter, b->active_length);
	} else if ((s = susp_rate_check("antiroll_bar.rate", b->rate, "N m/deg", ARB_MAX_RATE, err))) {
		return s;
	}
	if (!(arb_rate(b) <= ARB_MAX_RATE))
		return ks_fail(err, KS_EINPUT, "antiroll_bar: a rate of %g N m/deg is beyond %g N m/deg",
			arb_rate(b), ARB_MAX_RATE);
	if ((unsigned)b->link_on >= SPRING_NMOUNTS || (b->link_on == SPRING_ON_LOWER_ARM && L->lower_arm < 0))
		return ks_fail(err, KS_EINPUT, "antiroll_bar.link_on: a %s has no lower arm to carry the drop link "
			"(accepted: %s)", L->title, susp_spring_mounts[SPRING_ON_CARRIER]);
	if (b->link_rocker && !c->rocker.on)
		return ks_fail(err, KS_EINPUT, "antiroll_bar.link_on: \"rocker\", but this corner has no rocker to carry "
			"the drop link (give rocker = {...}, or link_on \"carrier\")");
	if (b->link_rocker) {
		vec3 e, d, t2;
		v3_sub(c->rocker.axis[1], c->rocker.axis[0], e);
		v3_normalize(e, e);
		v3_sub(b->link, c->rocker.axis[0], d);
		v3_cross(e, d, t2);
		if (v3_norm(t2) < 1e-6)
			return ks_fail(err, KS_EINPUT, "antiroll_bar.link: the drop link's rocker point (%g, %g, %g) lies on "
				"the rocker's axis, so the rocker cannot move it", b->link[0], b->link[1], b->link[2]);
	}
	v3_sub(b->arm, b->pivot, r);
	if (hypot(r[0], r[2]) < 1e-3)
		return ks_fail(err, KS_EINPUT, "antiroll_bar: the pivot lies on the arm's end (pivot -> arm has no "
			"length normal to the bar's axis Y, so the arm cannot twist the bar)");
	if (v3_dist(b->arm, b->link) < 1e-6)
		return ks_fail(err, KS_EINPUT, "antiroll_bar: the drop link arm-link has zero length");
	pose_identity(&id);
	susp_place(c, &id, &id, &st);
	if ((s = arb_angle(c, &st, &theta, err)))
		return s;
	den = link_geometry(c, &st, theta, T, u, t);
	if (!(fabs(den) >= 0.1 * v3_norm(t))) /* within 5.7 deg of the arm's line */
		return ks_fail(err, KS_EINPUT, "antiroll_bar: the drop link arm-link is in line with the arm "
			"(%.1f deg off the arm's line), so it cannot turn the bar", asin(fmin(1.0, fabs(den) / v3_norm(t))) * 180 / M_PI);
	return KS_OK;
}
