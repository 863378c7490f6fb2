/* rocker.c - a corner's spring acting through a rocker (see rocker.h). */
#include "rocker.h"

#include <math.h>
#include <string.h>

const char *const rocker_members[ROCKER_NMEMBERS] = { "lower_arm", "upper_arm", "carrier" };

/* a rocker point this close to its axis (mm) has no circle to turn on */
#define ON_AXIS 1e-6
/* a rod whose line is within this (the cosine) of normal to the rocker
 * point's path cannot turn the rocker: a toggle position */
#define TOGGLE 1e-6

/* The point p of the rocker turned by theta (its cosine c and sine s)
 * about the axis through A along the unit e: A + h e + c u + s (e x u), h
 * the axial, u the radial part of p - A. */
static void turn_point_cs(const vec3 A, const vec3 e, const vec3 p, double c, double s, vec3 out)
{
	vec3 d, u, w;
	double h;
	v3_sub(p, A, d);
	h = v3_dot(d, e);
	for (int i = 0; i < 3; i++)
		u[i] = d[i] - h * e[i];
	v3_cross(e, u, w);
	for (int i = 0; i < 3; i++)
		out[i] = A[i] + h * e[i] + c * u[i] + s * w[i];
}

static void turn_point(const vec3 A, const vec3 e, const vec3 p, double theta, vec3 out)
{
	turn_point_cs(A, e, p, cos(theta), sin(theta), out);
}

/* The rocker angle at which R (design point R0, turning about A, e, body
 * frame) lies at distance L from M (body frame): a cos + b sin = k on its
 * circle, the root of the design's branch (the sign of the rod's tangential
 * component at the design: sgn), as its cosine and sine.  With rho =
 * hypot(a, b), phi = atan2(b, a) and al = acos(k / rho) the root is
 * theta = phi - sg al (sg = +-1), whose cosine and sine are
 * (a k + sg b m) / rho^2 and (b k - sg a m) / rho^2, m = rho sin al =
 * sqrt(rho^2 - k^2).  0, or -1 when M is out of reach. */
static int close_angle(const vec3 A, const vec3 e, const vec3 R0, const vec3 M, double L, double sgn, double *c,
		double *s)
{
	vec3 d, u, w, C;
	double h, a, b, k, rho, rho2, m, sg = sgn >= 0 ? 1 : -1;
	v3_sub(R0, A, d);
	h = v3_dot(d, e);
	for (int i = 0; i < 3; i++) {
		u[i] = d[i] - h * e[i];
		C[i] = A[i] + h * e[i] - M[i];
	}
	v3_cross(e, u, w);
	a = 2 * v3_dot(C, u);
	b = 2 * v3_dot(C, w);
	k = L * L - v3_dot(C, C) - v3_dot(u, u);
	rho = hypot(a, b);
	if (!(rho > 0) || fabs(k) > rho * (1 + 1e-12))
		return -1;
	/* at theta = phi + s al the rod's tangential rate -a sin + b cos is
	 * -s rho sin al: the design's branch has the design's sign */
	k = fmax(-rho, fmin(rho, k));
	rho2 = rho * rho;
	m = sqrt(fmax(0.0, rho2 - k * k));
	*c = (a * k + sg * b * m) / rho2;
	*s = (b * k - sg * a * m) / rho2;
	return 0;
}

/* the sign of the rod's tangential component at the design: (R0 - M0).(e x (R0 - A)) */
static double design_branch(const struct susp_rocker *r, const vec3 e)
{
	vec3 d, t, s;
	v3_sub(r->rod[1], r->axis[0], d);
	v3_cross(e, d, t);
	v3_sub(r->rod[1], r->rod[0], s);
	return v3_dot(s, t);
}

int rocker_place(const struct susp_rocker *r, const struct pose *body, const vec3 M, struct rocker_pos *out)
{
	vec3 e, Mb, Rb, Qb;
	double L = v3_dist(r->rod[0], r->rod[1]), c, s;
	v3_sub(r->axis[1], r->axis[0], e);
	if (v3_normalize(e, e))
		return -1;
	/* in the body's frame (the design's): the axis, the rocker and N stay */
	pose_invert_apply(body, M, Mb);
	if (close_angle(r->axis[0], e, r->rod[1], Mb, L, design_branch(r, e), &c, &s))
		return -1;
	turn_point_cs(r->axis[0], e, r->rod[1], c, s, Rb);
	turn_point_cs(r->axis[0], e, r->spring[0], c, s, Qb);
	out->angle = atan2(s, c);
	out->turned = 0;
	v3_copy(e, out->eb);
	out->spring_length = v3_dist(Qb, r->spring[1]);
	v3_copy(M, out->M);
	pose_apply(body, Rb, out->R);
	pose_apply(body, Qb, out->Q);
	pose_apply(body, r->spring[1], out->N);
	pose_apply(body, r->axis[0], out->A);
	pose_rotate(body, e, out->e);
	return 0;
}

void rocker_point(const struct susp_rocker *r, const struct pose *body, double angle, const vec3 p, vec3 out)
{
	vec3 e, q;
	v3_sub(r->axis[1], r->axis[0], e);
	v3_normalize(e, e);
	turn_point(r->axis[0], e, p, angle, q);
	pose_apply(body, q, out);
}

void rocker_pos_turn(struct rocker_pos *p)
{
	/* the angle's own cosine and sine (rocker_point's, to the bit) */
	p->ca = cos(p->angle);
	p->sa = sin(p->angle);
	p->turned = 1;
}

void rocker_pos_point(const struct susp_rocker *r, const struct rocker_pos *p, const struct pose *body, const vec3 q,
		vec3 out)
{
	vec3 t;
	if (p->turned)
		turn_point_cs(r->axis[0], p->eb, q, p->ca, p->sa, t);
	else
		turn_point(r->axis[0], p->eb, q, p->angle, t);
	pose_apply(body, t, out);
}

void rocker_point_velocity(const struct rocker_pos *p, double turn, const vec3 q, vec3 out)
{
	vec3 d;
	v3_sub(q, p->A, d);
	v3_cross(p->e, d, out);
	v3_scale(out, turn, out);
}

int rocker_rates(const struct rocker_pos *p, const vec3 vm, double *turn, double *spring_rate)
{
	vec3 sp, sq, d, t;
	double den;
	v3_sub(p->R, p->M, sp);
	if (v3_normalize(sp, sp))
		return -1;
	v3_sub(p->R, p->A, d);
	v3_cross(p->e, d, t);
	den = v3_dot(sp, t);
	if (!(fabs(den) > TOGGLE * v3_norm(t)))
		return -1;
	*turn = v3_dot(sp, vm) / den;
	v3_sub(p->N, p->Q, sq);
	if (v3_normalize(sq, sq))
		return -1;
	v3_sub(p->Q, p->A, d);
	v3_cross(p->e, d, t);
	*spring_rate = -*turn * v3_dot(sq, t);
	return 0;
}

enum ks_status rocker_check(const struct susp_rocker *r, struct ks_err *err)
{
	static const char axes[] = "xyz";
	const struct { const char *name; const double *p; } pts[] = {
		{ "rocker.rod", r->rod[0] }, { "rocker.rod", r->rod[1] }, { "rocker.axis", r->axis[0] },
		{ "rocker.axis", r->axis[1] }, { "rocker.spring", r->spring[0] }, { "rocker.spring", r->spring[1] },
	};
	vec3 e, d, t;
	double rad;
	for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++)
		for (int j = 0; j < 3; j++)
			if (!isfinite(pts[k].p[j]) || fabs(pts[k].p[j]) > SUSP_MAX_COORD)
				return ks_fail(err, KS_EINPUT, "%s: coordinate %c of point %d is not a finite number within %g mm "
					"of O", pts[k].name, axes[j], (int)(k % 2) + 1, SUSP_MAX_COORD);
	if (v3_dist(r->rod[0], r->rod[1]) < 1e-6)
		return ks_fail(err, KS_EINPUT, "rocker.rod: the rod has zero length (its member point and its rocker point "
			"coincide)");
	v3_sub(r->axis[1], r->axis[0], e);
	if (v3_dist(r->axis[0], r->axis[1]) < 1e-6 || v3_normalize(e, e))
		return ks_fail(err, KS_EINPUT, "rocker.axis: its two points coincide, so the rocker's axis is undefined");
	for (int k = 0; k < 2; k++) {
		const double *p = k ? r->spring[0] : r->rod[1];
		v3_sub(p, r->axis[0], d);
		v3_cross(e, d, t);
		rad = v3_norm(t);
		if (rad < ON_AXIS)
			return ks_fail(err, KS_EINPUT, "%s: the rocker's point (%g, %g, %g) lies on the rocker's axis, so "
				"the rocker cannot move it", k ? "rocker.spring" : "rocker.rod", p[0], p[1], p[2]);
	}
	if (v3_dist(r->spring[0], r->spring[1]) < 1e-6)
		return ks_fail(err, KS_EINPUT, "rocker.spring: the spring has zero length (its rocker point and its body "
			"point coincide)");
	{
		vec3 s;
		v3_sub(r->rod[1], r->axis[0], d);
		v3_cross(e, d, t);
		v3_sub(r->rod[1], r->rod[0], s);
		v3_normalize(s, s);
		v3_normalize(t, t);
		if (fabs(v3_dot(s, t)) < TOGGLE)
			return ks_fail(err, KS_EINPUT, "rocker.rod: the rod is normal to its rocker point's path about the "
				"axis, so it cannot turn the rocker (a toggle position)");
	}
	return KS_OK;
}

void rocker_mirror(struct susp_rocker *r)
{
	for (int k = 0; k < 2; k++) {
		r->rod[k][1] = -r->rod[k][1];
		r->axis[k][1] = -r->axis[k][1];
		r->spring[k][1] = -r->spring[k][1];
	}
}

int rocker_equal(const struct susp_rocker *a, const struct susp_rocker *b)
{
	if (a->on != b->on)
		return 0;
	return !a->on || (a->rod_on == b->rod_on && !memcmp(a->rod, b->rod, sizeof a->rod) &&
			  !memcmp(a->axis, b->axis, sizeof a->axis) && !memcmp(a->spring, b->spring, sizeof a->spring));
}
