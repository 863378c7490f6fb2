/* geometry.c - wheel geometry of a configuration (see geometry.h). */
#include "geometry.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const char *const geo_kingpin_names[3] = { "joints", "instant axis", "none" };

/* an instant centre farther than this from P is at infinity */
#define IC_FAR SUSP_MAX_COORD

/* ---- one corner --------------------------------------------------------------- */

static int all_finite(const double *x, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(x[i]))
			return 0;
	return 1;
}

/* velocity of the point p under the twist T */
static void point_velocity(const screw6 T, const vec3 p, vec3 out)
{
	v3_cross(T + 3, p, out);
	v3_add(out, T, out);
}

void geo_angle_rates(const vec3 a, const screw6 T, double *camber_rate, double *toe_rate)
{
	/* a' = w x a; camber = asin(-a_z), toe = atan2(a_x, |a_y|) */
	vec3 ad;
	double cg = sqrt(fmax(0.0, 1 - a[2] * a[2])), axy = a[0] * a[0] + a[1] * a[1];
	v3_cross(T + 3, a, ad);
	*camber_rate = cg > 0 ? -ad[2] / cg : 0;
	*toe_rate = axy > 0 ? (fabs(a[1]) * ad[0] - a[0] * (a[1] >= 0 ? 1 : -1) * ad[1]) / axy : 0;
}

/* the kingpin axis of the layout in st: direction (up) and a point */
static enum ks_status kingpin_axis(const struct corner *c, const struct corner_state *st, struct geo_corner *g,
		struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	double tilt;
	if (L->kingpin[0] != SUSP_NOPOINT) {
		const double *lo = st->pt[L->kingpin[0]], *up = st->pt[L->kingpin[1]];
		g->kingpin = GEO_KINGPIN_JOINTS;
		v3_sub(up, lo, g->k);
		if (v3_normalize(g->k, g->k))
			return ks_fail(err, KS_EINPUT, "kingpin: joints %s and %s coincide, so the kingpin axis is undefined",
				L->pt[L->kingpin[0]], L->pt[L->kingpin[1]]);
		v3_copy(lo, g->k_point);
		g->k_pitch = 0;
	} else if (L->tie_rod >= 0) {
		screw6 T;
		double pitch;
		const struct susp_chain *ch = &L->chain[L->tie_rod];
		g->kingpin = GEO_KINGPIN_INSTANT;
		if (susp_path_twist(c, st, HOLD_WHEEL_CENTRE, 1, 0, T))
			return ks_fail(err, KS_ESINGULAR, "kingpin: the linkage is singular when the tie rod %s-%s steers",
				L->pt[ch->a], L->pt[ch->b]);
		if (scr_twist_axis(T, g->k, g->k_point, &pitch) != 0)
			return ks_fail(err, KS_ESINGULAR, "kingpin: moving the tie rod's body joint %s translates the carrier "
				"without turning it: there is no steering axis", L->pt[ch->b]);
		g->k_pitch = pitch;
	} else {
		g->kingpin = GEO_KINGPIN_NONE;
		return KS_OK;
	}
	if (g->k[2] < 0)
		for (int j = 0; j < 3; j++)
			g->k[j] = -g->k[j];
	tilt = acos(fmin(1.0, g->k[2])) * 180 / M_PI;
	if (tilt > SUSP_KINGPIN_MAX_TILT) {
		char what[96];
		if (g->kingpin == GEO_KINGPIN_JOINTS)
			snprintf(what, sizeof what, "kingpin axis %s-%s", L->pt[L->kingpin[0]], L->pt[L->kingpin[1]]);
		else
			snprintf(what, sizeof what, "virtual kingpin axis (the carrier's turn as tie rod %s-%s steers)",
				L->pt[L->chain[L->tie_rod].a], L->pt[L->chain[L->tie_rod].b]);
		return ks_fail(err, KS_EINPUT, "%s: it is %.1f deg from the vertical, nearly parallel to the ground (at most "
			"%g deg), so it meets the ground far from the wheel", what, tilt, SUSP_KINGPIN_MAX_TILT);
	}
	return KS_OK;
}

/* the point of the axis (through p along unit k, k_z > 0) at height z */
static void axis_at_height(const vec3 p, const vec3 k, double z, vec3 out)
{
	double t = (z - p[2]) / k[2];
	for (int j = 0; j < 3; j++)
		out[j] = p[j] + t * k[j];
	out[2] = z;
}

/* The pole of the velocities of T in the plane x = X (axis 0) or y = Y
 * (axis 1): 1 and the point, or 0 when it lies farther than IC_FAR from p. */
static int view_pole(const screw6 T, int axis, const vec3 p, vec3 out)
{
	const double *v = T, *w = T + 3;
	vec3 vp;
	double speed;
	point_velocity(T, p, vp);
	v3_set(out, 0, 0, 0);
	if (axis == 0) {
		speed = hypot(vp[1], vp[2]);
		if (!(fabs(w[0]) * IC_FAR > speed))
			return 0;
		v3_set(out, p[0], (w[1] * p[0] - v[2]) / w[0], (v[1] + w[2] * p[0]) / w[0]);
	} else {
		speed = hypot(vp[0], vp[2]);
		if (!(fabs(w[1]) * IC_FAR > speed))
			return 0;
		v3_set(out, (v[2] + w[0] * p[1]) / w[1], p[1], (w[2] * p[1] - v[0]) / w[1]);
	}
	return 1;
}

enum ks_status geo_corner(const struct corner *c, const struct corner_state *st, const struct corner_kin *kin,
		struct geo_corner *out, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct geo_corner g;
	double e = c->pt[L->wheel_center][1] >= 0 ? 1 : -1, tau;
	screw6 T, row;
	enum ks_status s;

	memset(&g, 0, sizeof g);
	if (susp_wheel(c, st, g.W, g.a, g.P))
		return ks_fail(err, KS_ESINGULAR, "spindle: the spin axis is vertical in this position, the wheel lies flat");
	g.tyre_radius = susp_tyre_radius(c);
	g.W_given = !!(c->given & (1u << L->wheel_center));
	g.S_given = !!(c->given & (1u << L->spindle));
	g.camber = asin(fmax(-1.0, fmin(1.0, -g.a[2])));
	g.toe = atan2(g.a[0], fabs(g.a[1]));
	g.wheel_travel = susp_hold_height(c, st, HOLD_WHEEL_CENTRE) - c->pt[L->wheel_center][2];

	/* the kingpin */
	if ((s = kingpin_axis(c, st, &g, err)))
		return s;
	if (g.kingpin != GEO_KINGPIN_NONE) {
		g.caster = atan2(-g.k[0], g.k[2]);
		g.kpi = atan2(-e * g.k[1], g.k[2]);
		axis_at_height(g.k_point, g.k, g.P[2], g.G);
		axis_at_height(g.k_point, g.k, g.W[2], g.H);
		g.scrub = e * (g.P[1] - g.G[1]);
		g.trail = g.G[0] - g.P[0];
		g.kingpin_offset = e * (g.W[1] - g.H[1]);
	}

	/* rates: S_H moves the wheel up; per mm of the wheel centre's travel */
	scr_copy(kin->S_H, g.S_H);
	susp_hold_row(c, st, HOLD_WHEEL_CENTRE, row);
	tau = scr_dot(row, kin->S_H);
	if (!(fabs(tau) > 1e-9))
		return ks_fail(err, KS_ESINGULAR, "wheel_center: the wheel centre cannot move vertically relative to the "
			"body in this position (its velocity under S_H is horizontal)");
	for (int j = 0; j < 6; j++)
		T[j] = kin->S_H[j] / tau;
	scr_copy(T, g.T);
	geo_angle_rates(g.a, T, &g.camber_gain, &g.bump_steer);
	point_velocity(T, g.P, g.P_rate);
	point_velocity(T, g.W, g.W_rate);
	g.track_rate = e * g.P_rate[1];
	susp_hold_row(c, st, HOLD_WHEEL_CIRCLE, row);
	g.contact_rise = scr_dot(row, T);
	if (!(fabs(g.P_rate[2]) > 1e-9) || !(fabs(g.W_rate[2]) > 1e-9))
		return ks_fail(err, KS_ESINGULAR, "%s: the carrier's point there moves horizontally as the wheel rises: "
			"its side-view slope is infinite", fabs(g.P_rate[2]) > 1e-9 ? "wheel_center" : L->pt[SUSP_CONTACT]);
	g.sv_slope_P = g.P_rate[0] / g.P_rate[2];
	g.sv_slope_W = g.W_rate[0] / g.W_rate[2];

	/* instant centres and swing arms */
	g.fv_finite = view_pole(T, 0, g.P, g.fv_ic);
	g.sv_finite = view_pole(T, 1, g.P, g.sv_ic);
	g.fvsa = g.fv_finite ? e * (g.P[1] - g.fv_ic[1]) : 0;
	g.svsa = g.sv_finite ? g.sv_ic[0] - g.P[0] : 0;

	g.motion_ratio = kin->ratio;
	g.K = kin->K;
	g.rocker = c->rocker.on;
	g.rocker_angle = kin->rocker_angle;
	g.rocker_rate = kin->rocker_rate;
	g.spring_length = kin->strut_length;
	{
		const struct { const double *x; size_t n; } f[] = {
			{ g.W, 3 }, { g.a, 3 }, { g.P, 3 }, { &g.tyre_radius, 1 }, { &g.camber, 1 }, { &g.toe, 1 },
			{ &g.wheel_travel, 1 }, { g.k, 3 }, { g.k_point, 3 }, { &g.k_pitch, 1 }, { &g.caster, 1 },
			{ &g.kpi, 1 }, { g.G, 3 }, { g.H, 3 }, { &g.scrub, 1 }, { &g.trail, 1 }, { &g.kingpin_offset, 1 },
			{ &g.camber_gain, 1 }, { &g.bump_steer, 1 }, { g.P_rate, 3 }, { g.W_rate, 3 }, { &g.track_rate, 1 },
			{ &g.contact_rise, 1 }, { &g.sv_slope_P, 1 }, { &g.sv_slope_W, 1 },
			{ g.fv_ic, 3 }, { g.sv_ic, 3 }, { &g.fvsa, 1 }, { &g.svsa, 1 }, { &g.motion_ratio, 1 },
			{ &g.K, 1 }, { g.S_H, 6 }, { g.T, 6 },
		};
		for (size_t k = 0; k < sizeof f / sizeof f[0]; k++)
			if (!all_finite(f[k].x, f[k].n))
				return ks_fail(err, KS_ESINGULAR, "the wheel geometry is not finite in this position");
	}
	*out = g;
	return KS_OK;
}

/* ---- an axle ------------------------------------------------------------------- */

/* the design track: the contact points of the wheel circles, design pose */
static double design_track(const struct vehicle *v, int axle)
{
	double y[2];
	struct pose id;
	pose_identity(&id);
	for (int s = 0; s < 2; s++) {
		struct corner k = v->corner[ks_corner_at(axle, s)];
		struct corner_state st;
		vec3 W, a, P;
		k.rack = 0;
		susp_place(&k, &id, &id, &st);
		susp_wheel(&k, &st, W, a, P);
		y[s] = P[1];
	}
	return y[0] - y[1];
}

/* The roll centre's height and lateral place from the two contact points
 * and their velocities (front view).  0, or -1 for parallel lines. */
static int roll_centre(const vec3 PL, const vec3 vL, const vec3 PR, const vec3 vR, vec3 rc, double *height,
		double *lateral)
{
	/* the lines n . (q - P) = 0, n = (v_y, v_z) */
	double a = vL[1], b = vL[2], c = vR[1], d = vR[2];
	double r1 = a * PL[1] + b * PL[2], r2 = c * PR[1] + d * PR[2];
	double det = a * d - b * c, nL = hypot(a, b), nR = hypot(c, d);
	double gy = PL[1] - PR[1], gz = PL[2] - PR[2], gn = hypot(gy, gz), qy, qz;
	if (!(gn > 0) || !(nL > 0) || !(nR > 0))
		return -1;
	gy /= gn;
	gz /= gn;
	if (fabs(det) <= 1e-12 * nL * nR) {
		/* parallel: the same line only if it holds both contact points (the
		 * ground line itself): the centre on the ground at the middle */
		if (fabs(a * (PR[1] - PL[1]) + b * (PR[2] - PL[2])) > 1e-9 * nL * (1 + gn))
			return -1;
		qy = 0.5 * (PL[1] + PR[1]);
		qz = 0.5 * (PL[2] + PR[2]);
	} else {
		qy = (r1 * d - b * r2) / det;
		qz = (a * r2 - r1 * c) / det;
	}
	v3_set(rc, 0.5 * (PL[0] + PR[0]), qy, qz);
	*height = gy * (qz - PR[2]) - gz * (qy - PR[1]);
	*lateral = qy - 0.5 * (PL[1] + PR[1]);
	return 0;
}

/* Roll camber and roll steer (geometry.h): the wheels' opposite travel s
 * and -s with the car turned about X by rho to keep both contact points on
 * the ground, per rad of rho, each wheel's per rad of roll towards it (-rho
 * for the left).  0, or -1 when the roll does not move the body (both
 * contact points' rises cancel). */
static int roll_rates(const struct geo_corner *c[2], double track, struct geo_axle *a)
{
	const screw6 turn = { 0, 0, 0, 1, 0, 0 }; /* the car's roll about X, per rad */
	double sum = c[0]->contact_rise + c[1]->contact_rise, s_per_rho;
	if (!(fabs(sum) > 1e-9) || !(fabs(track) > 1e-9))
		return -1;
	s_per_rho = -track / sum;
	for (int side = 0; side < 2; side++) {
		double s = side ? -s_per_rho : s_per_rho, towards = side ? 1 : -1, dc, dt;
		geo_angle_rates(c[side]->a, turn, &dc, &dt);
		a->roll_camber[side] = towards * (c[side]->camber_gain * s + dc);
		a->roll_steer[side] = towards * (c[side]->bump_steer * s + dt);
	}
	a->roll_steer_axle = 0.5 * (a->roll_steer[0] + a->roll_steer[1]);
	return 0;
}

enum ks_status geo_axle(const struct vehicle *v, int axle, const struct geo_corner *left,
		const struct geo_corner *right, struct geo_axle *out, struct ks_err *err)
{
	const struct geo_corner *c[2] = { left, right };
	struct geo_axle a;
	memset(&a, 0, sizeof a);
	if (roll_centre(left->P, left->P_rate, right->P, right->P_rate, a.rc, &a.rc_height, &a.rc_lateral))
		return ks_fail(err, KS_ESINGULAR, "%s axle: the front-view lines through the contact points, normal to their "
			"velocities, are parallel: the roll centre is at infinity", ks_axle_names[axle]);
	a.track = left->P[1] - right->P[1];
	a.track_change = a.track - design_track(v, axle);
	if (roll_rates(c, a.track, &a))
		return ks_fail(err, KS_ESINGULAR, "%s axle: opposite wheel travel does not roll the body in this position "
			"(the contact points' rises cancel)", ks_axle_names[axle]);
	for (int side = 0; side < 2; side++)
		a.wheelbase_rate[side] = (axle == KS_FRONT ? 1 : -1) * c[side]->W_rate[0];
	if (!all_finite(a.rc, 3) || !all_finite(&a.rc_height, 5))
		return ks_fail(err, KS_ESINGULAR, "%s axle: the roll centre is not finite in this position", ks_axle_names[axle]);
	if (!all_finite(a.roll_camber, 2) || !all_finite(a.roll_steer, 2) || !all_finite(&a.roll_steer_axle, 1) ||
	    !all_finite(a.wheelbase_rate, 2))
		return ks_fail(err, KS_ESINGULAR, "%s axle: the roll camber and roll steer are not finite in this position",
			ks_axle_names[axle]);
	*out = a;
	return KS_OK;
}

enum ks_status geo_rc_migration(const struct vehicle *v, int axle, const struct vehicle_config *cfg,
		double *out, struct ks_err *err)
{
	double h[2];
	for (int s = 0; s < 2; s++) {
		double d = s ? -GEO_MIGRATION_STEP : GEO_MIGRATION_STEP;
		vec3 P[2], vP[2];
		for (int side = 0; side < 2; side++) {
			int i = ks_corner_at(axle, side);
			const struct corner *c = &v->corner[i];
			struct corner_state st;
			struct pose carrier = cfg->carrier[i];
			screw6 T;
			vec3 W, a;
			susp_place(c, &cfg->body, &carrier, &st);
			if (susp_path_twist(c, &st, HOLD_WHEEL_CENTRE, 0, 1, T))
				goto singular;
			for (int j = 0; j < 6; j++)
				T[j] *= d;
			pose_displace(&carrier, T);
			susp_place(c, &cfg->body, &carrier, &st);
			if (susp_path_twist(c, &st, HOLD_WHEEL_CENTRE, 0, 1, T))
				goto singular;
			susp_wheel(c, &st, W, a, P[side]);
			point_velocity(T, P[side], vP[side]);
		}
		{
			vec3 rc;
			double lat;
			if (roll_centre(P[0], vP[0], P[1], vP[1], rc, &h[s], &lat))
				return ks_fail(err, KS_ESINGULAR, "%s axle: the roll centre is at infinity near this position",
					ks_axle_names[axle]);
		}
	}
	*out = (h[0] - h[1]) / (2 * GEO_MIGRATION_STEP);
	if (!isfinite(*out))
		return ks_fail(err, KS_ESINGULAR, "%s axle: the roll centre's migration is not finite", ks_axle_names[axle]);
	return KS_OK;
singular:
	return ks_fail(err, KS_ESINGULAR, "%s axle: the linkage is singular near this position", ks_axle_names[axle]);
}

/* ---- the vehicle ---------------------------------------------------------------- */

/* one corner placed, its kinematics and geometry; err names the corner */
static enum ks_status corner_at(const struct vehicle *v, int i, const struct pose *body, const struct pose *carrier,
		struct geo_corner *out, struct ks_err *err)
{
	const struct corner *c = &v->corner[i];
	struct corner_state st;
	struct corner_kin kin;
	enum ks_status s;
	screw6 T;
	/* S_H by a small solve (the unit-travel twist), not an SVD */
	susp_place(c, body, carrier, &st);
	if (susp_path_twist(c, &st, HOLD_WHEEL_CENTRE, 0, 1, T))
		s = ks_fail(err, KS_ESINGULAR, "singular linkage in this position: the links and the wheel centre's "
			"travel are dependent");
	else if (!(s = susp_kinematics_twist(c, &st, T, CONTACT_WHEEL, &kin, err)))
		s = geo_corner(c, &st, &kin, out, err);
	if (s)
		ks_err_prefix(err, "%s", ks_corner_label(i));
	return s;
}

enum ks_status geo_axle_at(const struct vehicle *v, int axle, const struct pose *body, const struct pose carrier[2],
		struct geo_corner c[2], struct geo_axle *out, struct ks_err *err)
{
	enum ks_status s;
	for (int side = 0; side < 2; side++)
		if ((s = corner_at(v, ks_corner_at(axle, side), body, &carrier[side], &c[side], err)))
			return s;
	return geo_axle(v, axle, &c[0], &c[1], out, err);
}

enum ks_status geo_vehicle(const struct vehicle *v, const struct vehicle_config *cfg, struct geo_vehicle *out,
		struct ks_err *err)
{
	struct geo_vehicle g;
	enum ks_status s;
	memset(&g, 0, sizeof g);
	for (int a = 0; a < KS_NAXLES; a++)
		if ((s = geo_axle_at(v, a, &cfg->body, &cfg->carrier[ks_corner_at(a, 0)], &g.c[ks_corner_at(a, 0)], &g.axle[a], err)) ||
		    (s = geo_rc_migration(v, a, cfg, &g.axle[a].rc_migration, err)))
			return s;
	{
		const struct geo_axle *f = &g.axle[KS_FRONT], *r = &g.axle[KS_REAR];
		double dx = f->rc[0] - r->rc[0];
		vec3 cg, d;
		if (!(fabs(dx) > 1e-6))
			return ks_fail(err, KS_EINPUT, "the front and rear roll centres lie at the same x: no roll axis");
		v3_sub(f->rc, r->rc, d);
		v3_normalize(d, g.roll_axis_dir);
		v3_copy(f->rc, g.roll_axis_point);
		g.roll_axis_incl = atan2(f->rc_height - r->rc_height, dx);
		veh_cg(v, cfg, cg);
		g.roll_axis_height_cg = r->rc_height + (f->rc_height - r->rc_height) * (cg[0] - r->rc[0]) / dx;
		if (!isfinite(g.roll_axis_height_cg))
			return ks_fail(err, KS_ESINGULAR, "the roll axis is not finite");
	}
	*out = g;
	return KS_OK;
}

enum ks_status geo_vehicle_rest(const struct vehicle *v, struct geo_vehicle *out, struct ks_err *err)
{
	struct vehicle_config cfg;
	enum ks_status s = veh_config_rest(v, &cfg, err);
	return s ? s : geo_vehicle(v, &cfg, out, err);
}

/* ---- rows along a path ------------------------------------------------------------ */

enum ks_status geo_sweep_run(const char *what, int n, const double *x, void *pos, void *row,
		enum ks_status (*go)(void *pos, double x, void *row, struct ks_err *err),
		int (*emit)(void *ctx, const void *row), void *ctx, struct geo_sweep *out, struct ks_err *err)
{
	struct ks_err local;
	memset(out, 0, sizeof *out);
	if (!err)
		err = &local; /* the note needs the message */
	if (n < 1 || !x)
		return ks_fail(err, KS_EINPUT, "%s: no value to go to", what);
	for (int k = 0; k < n; k++)
		if (!isfinite(x[k]))
			return ks_fail(err, KS_EINPUT, "%s: every value must be a finite number of mm", what);
	for (int k = 0; k < n; k++) {
		enum ks_status st = go(pos, x[k], row, err);
		if (st) {
			if (!out->nrows)
				return st;
			out->stopped = 1;
			out->stop_at = x[k];
			snprintf(out->note, sizeof out->note, "%s", err->msg);
			return KS_OK;
		}
		if (emit && emit(ctx, row))
			return ks_fail(err, KS_EINTR, "%s: interrupted after %d rows", what, out->nrows);
		out->nrows++;
	}
	return KS_OK;
}
