/* vehicle_springs.c - the four virtual springs with the anti-roll bars and
 * the tyres (man/guide/rollstiff.md): their 4x4 stiffness, its series form and the reduced
 * 3x3 matrix of the paper's linear kinestatics (vehicle.h).
 *
 * The virtual spring i has the length change dl_i = r_Hi.D_r (the body
 * moving up at the contact point P_i), and dl_4 = n.dl (eq. 27), so
 * dl_4x = T dl with T = [I; n^T].  The suspension (strut and bar) stretches
 * by e = dl_4x + dz, dz the tyres' deflections (P sinks by dz), and pushes
 * the body up by F = -Ks e; the tyres carry F = Kt dz.  Eliminating dz:
 * F = -Ktot dl_4x with Ktot = Ks (I + Ct Ks)^-1, Ct = diag(1/Kt) (0 for a
 * rigid tyre), and the body's stiffness is Kmat = T^T Ktot T.  Without bars
 * and tyres this is the paper's diag(K1, K2, K3) + n n^T K4. */
#include "vehicle.h"

#include "antiroll.h"
#include "linalg.h"
#include "rocker.h"

#include <math.h>
#include <string.h>

double veh_bar_kt(const struct vehicle *v, int axle)
{
	const struct corner *l = &v->corner[ks_corner_at(axle, 0)], *r = &v->corner[ks_corner_at(axle, 1)];
	return l->bar.on && r->bar.on ? arb_kt(&l->bar) : 0.0;
}

enum ks_status veh_bar_check(const struct vehicle *v, int axle, struct ks_err *err)
{
	const struct corner *l = &v->corner[ks_corner_at(axle, 0)], *r = &v->corner[ks_corner_at(axle, 1)];
	const char *ln = ks_corner_names[ks_corner_at(axle, 0)], *rn = ks_corner_names[ks_corner_at(axle, 1)];
	if (l->bar.on != r->bar.on)
		return ks_fail(err, KS_EINPUT, "%s axle: antiroll_bar: %s has a bar end and %s none (give the bar on "
			"the axle, or on both corners)", ks_axle_names[axle], l->bar.on ? ln : rn, l->bar.on ? rn : ln);
	if (l->bar.on && fabs(arb_rate(&l->bar) - arb_rate(&r->bar)) > 1e-9 * arb_rate(&l->bar))
		return ks_fail(err, KS_EINPUT, "%s axle: antiroll_bar: %s and %s give one bar two rates (%g and %g N m/deg)",
			ks_axle_names[axle], ln, rn, arb_rate(&l->bar), arb_rate(&r->bar));
	return KS_OK;
}

/* veh_bar_angles with the axle's two corners placed (st[s], left and right) */
static enum ks_status bar_angles_placed(const struct vehicle *v, int axle, const struct corner_state *const st[2],
		double theta[2], struct ks_err *err)
{
	for (int s = 0; s < 2; s++) {
		int i = ks_corner_at(axle, s);
		enum ks_status e;
		theta[s] = 0;
		if (!v->corner[i].bar.on)
			continue;
		if ((e = arb_angle(&v->corner[i], st[s], &theta[s], err))) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			return e;
		}
	}
	return KS_OK;
}

/* an axle's two corners placed in cfg (with `bars`, only those with a bar end) */
static void place_axle(const struct vehicle *v, int axle, const struct vehicle_config *cfg, int bars,
		struct corner_state st[2])
{
	for (int s = 0; s < 2; s++) {
		int i = ks_corner_at(axle, s);
		if (!bars || v->corner[i].bar.on)
			susp_place(&v->corner[i], &cfg->body, &cfg->carrier[i], &st[s]);
	}
}

enum ks_status veh_bar_angles(const struct vehicle *v, int axle, const struct vehicle_config *cfg,
		double theta[2], struct ks_err *err)
{
	struct corner_state st[2];
	const struct corner_state *const side[2] = { &st[0], &st[1] };
	place_axle(v, axle, cfg, 1, st);
	return bar_angles_placed(v, axle, side, theta, err);
}

double veh_heave_rate(const struct vehicle *v, int axle)
{
	const struct corner *l = &v->corner[ks_corner_at(axle, 0)];
	return l->heave.on ? l->heave.rate : 0.0;
}

#define HEAVE_MAX_RATE 1e6 /* N/mm */

enum ks_status veh_heave_check(const struct vehicle *v, int axle, struct ks_err *err)
{
	const struct corner *c[2] = { &v->corner[ks_corner_at(axle, 0)], &v->corner[ks_corner_at(axle, 1)] };
	const struct susp_heave *h = &c[0]->heave;
	const char *an = ks_axle_names[axle];
	enum ks_status st;
	if (c[0]->heave.on != c[1]->heave.on || (h->on && (h->rate != c[1]->heave.rate ||
	    memcmp(h->left, c[1]->heave.left, sizeof(vec3)) || memcmp(h->right, c[1]->heave.right, sizeof(vec3)))))
		return ks_fail(err, KS_EINPUT, "%s axle: heave_spring: %s and %s give different heave springs (give it on "
			"the axle)", an, ks_corner_names[ks_corner_at(axle, 0)], ks_corner_names[ks_corner_at(axle, 1)]);
	if (!h->on)
		return KS_OK;
	if ((st = susp_rate_check("heave_spring.rate", h->rate, "N/mm", HEAVE_MAX_RATE, err))) {
		ks_err_prefix(err, "%s axle", an);
		return st;
	}
	if (!(h->rate > 0))
		return ks_fail(err, KS_EINPUT, "%s axle: heave_spring.rate: expected a rate > 0 N/mm (got %g)", an, h->rate);
	for (int s = 0; s < 2; s++) {
		const double *p = s ? h->right : h->left;
		const struct susp_rocker *r = &c[s]->rocker;
		vec3 e, d, t;
		for (int j = 0; j < 3; j++)
			if (!isfinite(p[j]) || fabs(p[j]) > SUSP_MAX_COORD)
				return ks_fail(err, KS_EINPUT, "%s axle: heave_spring.%s: coordinate %c is not a finite number "
					"within %g mm of O", an, s ? "right" : "left", "xyz"[j], SUSP_MAX_COORD);
		if (!r->on)
			return ks_fail(err, KS_EINPUT, "%s axle: heave_spring: %s has no rocker (the heave spring joins the "
				"axle's two rockers: give rocker = {...})", an, ks_corner_names[ks_corner_at(axle, s)]);
		v3_sub(r->axis[1], r->axis[0], e);
		v3_normalize(e, e);
		v3_sub(p, r->axis[0], d);
		v3_cross(e, d, t);
		if (v3_norm(t) < 1e-6)
			return ks_fail(err, KS_EINPUT, "%s axle: heave_spring.%s: the point (%g, %g, %g) lies on %s's rocker "
				"axis, so the rocker cannot move it", an, s ? "right" : "left", p[0], p[1], p[2],
				ks_corner_names[ks_corner_at(axle, s)]);
	}
	if (v3_dist(h->left, h->right) < 1e-6)
		return ks_fail(err, KS_EINPUT, "%s axle: heave_spring: its two points coincide (zero length)", an);
	return KS_OK;
}

/* veh_heave_length with the axle's two corners placed (st[s], left and right) */
static enum ks_status heave_length_placed(const struct vehicle *v, int axle, const struct corner_state *const st[2],
		const struct vehicle_kin *kin, double *len, double gain[2], struct ks_err *err)
{
	vec3 p[2], vel[2], u;
	struct rocker_pos rp[2];
	double turn[2] = { 0, 0 };
	for (int s = 0; s < 2; s++) {
		int i = ks_corner_at(axle, s);
		const struct corner *c = &v->corner[i];
		if (susp_rocker(c, st[s], NULL, &rp[s], NULL, NULL))
			return ks_fail(err, KS_ECLOSE, "%s: heave_spring: the rocker cannot close (its rod cannot reach it) "
				"in this position", ks_corner_label(i));
		/* its turn under S_H, which the kinematics found (a rocker that
		 * locks there fails them first) */
		if (kin)
			turn[s] = kin->c[i].rocker_turn;
		rocker_pos_point(&c->rocker, &rp[s], &st[s]->body, s ? c->heave.right : c->heave.left, p[s]);
	}
	v3_sub(p[1], p[0], u);
	*len = v3_norm(u);
	if (!kin)
		return KS_OK;
	v3_normalize(u, u);
	for (int s = 0; s < 2; s++) {
		int i = ks_corner_at(axle, s);
		double rHS = scr_reciprocal(kin->c[i].r_H, kin->c[i].S_H);
		/* per mm of the virtual spring: the rocker turns turn / rHS */
		rocker_point_velocity(&rp[s], turn[s] / rHS, p[s], vel[s]);
		gain[s] = (s ? 1 : -1) * v3_dot(u, vel[s]);
	}
	return KS_OK;
}

enum ks_status veh_heave_length(const struct vehicle *v, int axle, const struct vehicle_config *cfg,
		const struct vehicle_kin *kin, double *len, double gain[2], struct ks_err *err)
{
	struct corner_state st[2];
	const struct corner_state *const side[2] = { &st[0], &st[1] };
	place_axle(v, axle, cfg, 0, st);
	return heave_length_placed(v, axle, side, kin, len, gain, err);
}

/* y = (I + Ct Ks)^-1 x; -1 if singular */
static int tyre_solve(const struct vehicle_kin *k, const double x[4], double y[4])
{
	double B[16];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			B[4 * i + j] = (i == j) + (k->Kt[i] > 0 ? k->Ks[i][j] / k->Kt[i] : 0.0);
	memcpy(y, x, 4 * sizeof(double));
	return la_solve(B, 4, y, 1e-14);
}

enum ks_status veh_springs(const struct vehicle *v, const struct corner_state st[KS_NCORNERS], struct vehicle_kin *k,
		struct ks_err *err)
{
	memset(k->Ks, 0, sizeof k->Ks);
	k->elastic = 0;
	for (int i = 0; i < KS_NCORNERS; i++) {
		k->Ks[i][i] = k->c[i].K;
		k->Kt[i] = v->corner[i].tyre_rate;
		k->bar_theta[i] = k->bar_gain[i] = 0;
		if (k->Kt[i] > 0)
			k->elastic = 1;
	}
	for (int a = 0; a < KS_NAXLES; a++) {
		double kt = k->bar_kt[a] = veh_bar_kt(v, a);
		int l = ks_corner_at(a, 0), r = l + 1;
		const struct corner_state *const side[2] = { &st[l], &st[r] };
		enum ks_status e;
		if (kt <= 0)
			continue;
		k->elastic = 1;
		if ((e = bar_angles_placed(v, a, side, &k->bar_theta[l], err)))
			return e;
		for (int i = l; i <= r; i++)
			k->bar_gain[i] = arb_gain(&v->corner[i], &st[i], &k->c[i], k->bar_theta[i]);
		k->Ks[l][l] += kt * k->bar_gain[l] * k->bar_gain[l];
		k->Ks[r][r] += kt * k->bar_gain[r] * k->bar_gain[r];
		k->Ks[l][r] = k->Ks[r][l] = -kt * k->bar_gain[l] * k->bar_gain[r];
	}
	for (int a = 0; a < KS_NAXLES; a++) {
		/* the heave spring: 1/2 kh (g_L e_L + g_R e_R)^2, the bar's
		 * coupling with the opposite sign: it resists heave, not roll */
		double kh = k->heave_k[a] = veh_heave_rate(v, a), len, g[2];
		int l = ks_corner_at(a, 0), r = l + 1;
		const struct corner_state *const side[2] = { &st[l], &st[r] };
		enum ks_status e;
		k->heave_dlen[a] = k->heave_gain[l] = k->heave_gain[r] = 0;
		if (kh <= 0)
			continue;
		k->elastic = 1;
		if ((e = heave_length_placed(v, a, side, k, &len, g, err)))
			return e;
		k->heave_dlen[a] = len - v3_dist(v->corner[l].heave.left, v->corner[l].heave.right);
		k->heave_gain[l] = g[0];
		k->heave_gain[r] = g[1];
		k->Ks[l][l] += kh * g[0] * g[0];
		k->Ks[r][r] += kh * g[1] * g[1];
		k->Ks[l][r] += kh * g[0] * g[1];
		k->Ks[r][l] += kh * g[0] * g[1];
	}
	memcpy(k->Ktot, k->Ks, sizeof k->Ks);
	if (!k->elastic)
		return KS_OK;
	return veh_springs_series(k, err);
}

enum ks_status veh_springs_series(struct vehicle_kin *k, struct ks_err *err)
{
	int tyres = 0;
	for (int i = 0; i < 4; i++)
		tyres |= k->Kt[i] > 0;
	/* rigid tyres (Ct = 0): Ktot = Ks, which the solves below give to the bit */
	memcpy(k->Ktot, k->Ks, sizeof k->Ks);
	/* Ktot = Ks (I + Ct Ks)^-1 is symmetric: Ktot = (I + Ks Ct)^-1 Ks, a
	 * column of Ks at a time through the transpose B^T = I + Ks Ct */
	for (int j = 0; j < 4 && tyres; j++) {
		double B[16], col[4];
		for (int r = 0; r < 4; r++) {
			col[r] = k->Ks[r][j];
			for (int c = 0; c < 4; c++)
				B[4 * r + c] = (r == c) + (k->Kt[c] > 0 ? k->Ks[r][c] / k->Kt[c] : 0.0);
		}
		if (la_solve(B, 4, col, 1e-14))
			return ks_fail(err, KS_ESINGULAR, "the suspension in series with the tyres is singular");
		for (int r = 0; r < 4; r++)
			k->Ktot[r][j] = col[r];
	}
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 3; c++) {
			/* (T^T Ktot T)[r][c], T = [I; n^T]: the sum over i, j of
			 * T[i][r] Ktot[i][j] T[j][c] in that order, less its terms
			 * with a zero of I (each +-0, which leaves a sum from +0
			 * as it is, to the bit) */
			const double *n = k->n;
			double s = 0;
			s += k->Ktot[r][c];
			s += k->Ktot[r][3] * n[c];
			s += n[r] * k->Ktot[3][c];
			s += n[r] * k->Ktot[3][3] * n[c];
			if (!isfinite(s))
				return ks_fail(err, KS_ESINGULAR, "the stiffness with the bars and tyres is not finite");
			k->Kmat[r][c] = s;
		}
	return KS_OK;
}

void veh_tyre_load(const struct vehicle_kin *k, const double rho[4], double dl[3])
{
	double y[4], z[4];
	if (!k->elastic)
		return;
	for (int i = 0; i < 4; i++)
		y[i] = k->Kt[i] > 0 ? rho[i] / k->Kt[i] : 0.0;
	for (int i = 0; i < 4; i++) {
		z[i] = 0;
		for (int j = 0; j < 4; j++)
			z[i] += k->Ktot[i][j] * y[j];
	}
	for (int r = 0; r < 3; r++)
		dl[r] -= z[r] + k->n[r] * z[3];
}

int veh_spring_step(const struct vehicle_kin *k, const double rho[4], struct kinestatic *out)
{
	double x[4], e[4];
	for (int i = 0; i < 4; i++) {
		/* Ct (rho - Ks dl) */
		double s = rho ? rho[i] : 0.0;
		for (int j = 0; j < 4; j++)
			s -= k->Ks[i][j] * out->dl[j];
		x[i] = k->Kt[i] > 0 ? s / k->Kt[i] : 0.0;
	}
	if (k->elastic && tyre_solve(k, x, out->tyre_dz))
		return -1;
	for (int i = 0; i < 4; i++)
		e[i] = out->dl[i] + out->tyre_dz[i];
	for (int i = 0; i < 4; i++) {
		out->force[i] = 0;
		for (int j = 0; j < 4; j++)
			out->force[i] -= k->Ks[i][j] * e[j];
	}
	for (int a = 0; a < KS_NAXLES; a++) {
		out->bar_twist[a] = k->bar_gain[ks_corner_at(a, 0)] * e[ks_corner_at(a, 0)] - k->bar_gain[ks_corner_at(a, 1)] * e[ks_corner_at(a, 1)];
		out->bar_torque[a] = k->bar_kt[a] * out->bar_twist[a];
	}
	for (int i = 0; i < 4; i++)
		if (!isfinite(out->force[i]) || !isfinite(out->tyre_dz[i]))
			return -1;
	return 0;
}
