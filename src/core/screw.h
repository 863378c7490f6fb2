/* screw.h - lines, twists and wrenches in Plücker coordinates.
 *
 * A screw is six doubles (screw6).  The ordering, once for the project
 * (the paper's own):
 *   twists  T = [v; w]  axis coordinates: w the angular velocity, v the
 *                       velocity of the body point at the origin O;
 *                       a unit twist about a line through r along s with
 *                       pitch h is [r x s + h s; s] (paper: S);
 *   wrenches W = [f; m] ray coordinates: f the force, m its moment about O;
 *                       a unit line through r along s is [s; r x s]
 *                       (paper: s-hat, r-hat).
 * The reciprocal product (virtual power) is then the plain dot product
 * W . T = f.v + m.w.  (Modern Robotics orders twists [w; v]: not here.)
 */
#ifndef KS_SCREW_H
#define KS_SCREW_H

#include <math.h>
#include <string.h>

typedef double vec3[3];
typedef double screw6[6];

/* A rigid displacement x -> R x + t (R row-major). */
struct pose {
	double R[9];
	double t[3];
};

/* vectors (inline: the core's innermost loops call them) */
static inline void v3_set(vec3 out, double x, double y, double z) { out[0] = x; out[1] = y; out[2] = z; }
static inline void v3_copy(const vec3 a, vec3 out) { memmove(out, a, sizeof(vec3)); }
static inline void v3_add(const vec3 a, const vec3 b, vec3 out) { for (int i = 0; i < 3; i++) out[i] = a[i] + b[i]; }
static inline void v3_sub(const vec3 a, const vec3 b, vec3 out) { for (int i = 0; i < 3; i++) out[i] = a[i] - b[i]; }
static inline void v3_scale(const vec3 a, double k, vec3 out) { for (int i = 0; i < 3; i++) out[i] = a[i] * k; }
static inline double v3_dot(const vec3 a, const vec3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static inline double v3_norm(const vec3 a) { return sqrt(v3_dot(a, a)); }
static inline void v3_cross(const vec3 a, const vec3 b, vec3 out)
{
	vec3 c = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
	v3_copy(c, out);
}
static inline double v3_dist(const vec3 a, const vec3 b)
{
	vec3 d;
	v3_sub(a, b, d);
	return v3_norm(d);
}
/* 0, or -1 for a zero vector */
static inline int v3_normalize(const vec3 a, vec3 out)
{
	double n = v3_norm(a);
	if (!(n > 1e-12))
		return -1;
	v3_scale(a, 1.0 / n, out);
	return 0;
}

/* poses */
void pose_identity(struct pose *p);
static inline void pose_rotate(const struct pose *p, const vec3 x, vec3 out) /* R x */
{
	vec3 y;
	for (int i = 0; i < 3; i++)
		y[i] = p->R[3 * i] * x[0] + p->R[3 * i + 1] * x[1] + p->R[3 * i + 2] * x[2];
	v3_copy(y, out);
}
static inline void pose_apply(const struct pose *p, const vec3 x, vec3 out) /* R x + t */
{
	vec3 y;
	for (int i = 0; i < 3; i++)
		y[i] = p->R[3 * i] * x[0] + p->R[3 * i + 1] * x[1] + p->R[3 * i + 2] * x[2] + p->t[i];
	v3_copy(y, out);
}
void pose_invert_apply(const struct pose *p, const vec3 x, vec3 out); /* R^T (x - t) */
void pose_compose(const struct pose *a, const struct pose *b, struct pose *out); /* a after b */
/* R = Rz(yaw) Ry(pitch) Rx(roll), t as given. */
void pose_from_euler(double roll, double pitch, double yaw, const vec3 t, struct pose *out);
void pose_euler(const struct pose *p, double *roll, double *pitch, double *yaw);
/* Rotation by the rotation vector w (Rodrigues), row-major. */
void rot_from_vector(const vec3 w, double R[9]);
/* Apply the finite displacement of twist T for unit time to p, to first
 * order exact: x -> Rot(w) x + v. */
void pose_displace(struct pose *p, const screw6 T);

/* screws */
void   scr_copy(const screw6 a, screw6 out);
static inline double scr_dot(const screw6 a, const screw6 b)
{
	double s = 0;
	for (int i = 0; i < 6; i++)
		s += a[i] * b[i];
	return s;
}
static inline double scr_reciprocal(const screw6 wrench, const screw6 twist) { return scr_dot(wrench, twist); }
/* Unit line (wrench, ray coordinates) through point r along direction s. */
int    scr_line(const vec3 r, const vec3 s, screw6 out);
/* Unit line through a along a->b; -1 if a and b coincide. */
int    scr_line_through(const vec3 a, const vec3 b, screw6 out);
/* Unit twist about the line through r along s with pitch h. */
int    scr_twist(const vec3 r, const vec3 s, double h, screw6 out);
/* Scale a twist to |w| = 1 (|v| = 1 for a pure translation); -1 if zero. */
int    scr_twist_normalize(const screw6 T, screw6 out);
/* Axis of a twist: unit direction, the point on it nearest O, pitch.
 * Returns 1 for a pure translation (pitch infinite; point = O), 0 otherwise,
 * -1 for a zero twist. */
int    scr_twist_axis(const screw6 T, vec3 dir, vec3 point, double *pitch);
/* The point of the line through point along the unit dir nearest q (into
 * foot); returns its distance from q. */
double scr_line_nearest(const vec3 point, const vec3 dir, const vec3 q, vec3 foot);
/* Pitch of a wrench f.m / f.f (a line has pitch 0). */
double scr_wrench_pitch(const screw6 W);
/* Transform by a rigid displacement. */
void   scr_twist_transform(const struct pose *p, const screw6 T, screw6 out);
void   scr_wrench_transform(const struct pose *p, const screw6 W, screw6 out);
/* Mirror y -> -y (the right corner from the left). */
void   scr_twist_mirror_y(const screw6 T, screw6 out);
void   scr_wrench_mirror_y(const screw6 W, screw6 out);

#endif
