/* screw.c - lines, twists, wrenches and rigid displacements. */
#include "screw.h"

#include <math.h>
#include <string.h>

void pose_identity(struct pose *p)
{
	memset(p, 0, sizeof *p);
	p->R[0] = p->R[4] = p->R[8] = 1.0;
}

void pose_invert_apply(const struct pose *p, const vec3 x, vec3 out)
{
	vec3 d, y;
	v3_sub(x, p->t, d);
	for (int i = 0; i < 3; i++)
		y[i] = p->R[i] * d[0] + p->R[3 + i] * d[1] + p->R[6 + i] * d[2];
	v3_copy(y, out);
}

static void mat3_mul(const double a[9], const double b[9], double out[9])
{
	double c[9];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
	memcpy(out, c, sizeof c);
}

void pose_compose(const struct pose *a, const struct pose *b, struct pose *out)
{
	struct pose c;
	mat3_mul(a->R, b->R, c.R);
	pose_apply(a, b->t, c.t);
	*out = c;
}

void pose_from_euler(double roll, double pitch, double yaw, const vec3 t, struct pose *out)
{
	double cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch);
	double cy = cos(yaw), sy = sin(yaw);
	double Rz[9] = { cy, -sy, 0, sy, cy, 0, 0, 0, 1 };
	double Ry[9] = { cp, 0, sp, 0, 1, 0, -sp, 0, cp };
	double Rx[9] = { 1, 0, 0, 0, cr, -sr, 0, sr, cr };
	double tmp[9];
	mat3_mul(Ry, Rx, tmp);
	mat3_mul(Rz, tmp, out->R);
	v3_copy(t, out->t);
}

void pose_euler(const struct pose *p, double *roll, double *pitch, double *yaw)
{
	const double *R = p->R;
	/* R = Rz Ry Rx: R20 = -sin(pitch), R21 = cos p sin r, R22 = cos p cos r,
	 * R10 = sin y cos p, R00 = cos y cos p. */
	*pitch = asin(fmax(-1.0, fmin(1.0, -R[6])));
	*roll = atan2(R[7], R[8]);
	*yaw = atan2(R[3], R[0]);
}

void rot_from_vector(const vec3 w, double R[9])
{
	double th = v3_norm(w);
	double k[3] = { 0, 0, 0 }, s, c, v;
	if (th < 1e-300) {
		memset(R, 0, 9 * sizeof(double));
		R[0] = R[4] = R[8] = 1.0;
		return;
	}
	v3_scale(w, 1.0 / th, k);
	s = sin(th);
	c = cos(th);
	v = 1.0 - c;
	R[0] = c + k[0] * k[0] * v;
	R[1] = k[0] * k[1] * v - k[2] * s;
	R[2] = k[0] * k[2] * v + k[1] * s;
	R[3] = k[1] * k[0] * v + k[2] * s;
	R[4] = c + k[1] * k[1] * v;
	R[5] = k[1] * k[2] * v - k[0] * s;
	R[6] = k[2] * k[0] * v - k[1] * s;
	R[7] = k[2] * k[1] * v + k[0] * s;
	R[8] = c + k[2] * k[2] * v;
}

void pose_displace(struct pose *p, const screw6 T)
{
	struct pose d;
	rot_from_vector(T + 3, d.R);
	v3_copy(T, d.t);
	pose_compose(&d, p, p);
}

void scr_copy(const screw6 a, screw6 out) { memmove(out, a, sizeof(screw6)); }

int scr_line(const vec3 r, const vec3 s, screw6 out)
{
	vec3 u;
	if (v3_normalize(s, u))
		return -1;
	v3_copy(u, out);
	v3_cross(r, u, out + 3);
	return 0;
}

int scr_line_through(const vec3 a, const vec3 b, screw6 out)
{
	vec3 d;
	v3_sub(b, a, d);
	return scr_line(a, d, out);
}

int scr_twist(const vec3 r, const vec3 s, double h, screw6 out)
{
	vec3 u, rs;
	if (v3_normalize(s, u))
		return -1;
	v3_cross(r, u, rs);
	for (int i = 0; i < 3; i++) {
		out[i] = rs[i] + h * u[i];
		out[3 + i] = u[i];
	}
	return 0;
}

int scr_twist_normalize(const screw6 T, screw6 out)
{
	double n = v3_norm(T + 3);
	if (n < 1e-12)
		n = v3_norm(T);
	if (n < 1e-300)
		return -1;
	for (int i = 0; i < 6; i++)
		out[i] = T[i] / n;
	return 0;
}

int scr_twist_axis(const screw6 T, vec3 dir, vec3 point, double *pitch)
{
	/* the axis is the twist's at any scale: first scaled by a power of two
	 * (exactly) to a largest component in [0.5, 1), so that w.w neither
	 * overflows nor underflows, whatever the twist's size (a load of
	 * 1e200 m/s^2); w counts as zero below 1e-12 of that component */
	screw6 S;
	double big = 0, ww;
	int e;
	for (int i = 0; i < 6; i++)
		if (fabs(T[i]) > big)
			big = fabs(T[i]);
	if (!(big > 0) || !isfinite(big))
		return -1;
	frexp(big, &e);
	for (int i = 0; i < 6; i++)
		S[i] = ldexp(T[i], -e);
	T = S;
	ww = v3_dot(T + 3, T + 3);
	if (ww < 1e-24) {
		if (v3_normalize(T, dir))
			return -1;
		v3_set(point, 0, 0, 0);
		*pitch = INFINITY;
		return 1;
	}
	/* T = [r x w + h w; w]: h = w.v / w.w, nearest point r = w x v / w.w */
	*pitch = v3_dot(T + 3, T) / ww;
	v3_cross(T + 3, T, point);
	v3_scale(point, 1.0 / ww, point);
	v3_scale(T + 3, 1.0 / sqrt(ww), dir);
	return 0;
}

double scr_wrench_pitch(const screw6 W)
{
	double ff = v3_dot(W, W);
	return ff > 0 ? v3_dot(W, W + 3) / ff : INFINITY;
}

void scr_twist_transform(const struct pose *p, const screw6 T, screw6 out)
{
	/* w' = R w, v' = R v + t x R w */
	vec3 w, v, tw;
	pose_rotate(p, T + 3, w);
	pose_rotate(p, T, v);
	v3_cross(p->t, w, tw);
	v3_add(v, tw, out);
	v3_copy(w, out + 3);
}

void scr_wrench_transform(const struct pose *p, const screw6 W, screw6 out)
{
	/* f' = R f, m' = R m + t x R f */
	vec3 f, m, tf;
	pose_rotate(p, W, f);
	pose_rotate(p, W + 3, m);
	v3_cross(p->t, f, tf);
	v3_copy(f, out);
	v3_add(m, tf, out + 3);
}

/* Reflection y -> -y: polar vectors (v, f) take M x, axial ones (w, m)
 * take det(M) M x = -M x. */
void scr_twist_mirror_y(const screw6 T, screw6 out)
{
	screw6 o = { T[0], -T[1], T[2], -T[3], T[4], -T[5] };
	scr_copy(o, out);
}

void scr_wrench_mirror_y(const screw6 W, screw6 out) { scr_twist_mirror_y(W, out); }

double scr_line_nearest(const vec3 point, const vec3 dir, const vec3 q, vec3 foot)
{
	vec3 d;
	double t;
	v3_sub(q, point, d);
	t = v3_dot(d, dir);
	for (int j = 0; j < 3; j++)
		foot[j] = point[j] + t * dir[j];
	return v3_dist(foot, q);
}
