/* cornering.c - the paper's iteration to equilibrium and its exact check. */
#include "cornering.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

const char *const corn_model_names[LOAD_NMODELS] = { "paper", "linkage" };

void corn_tyre_forces(const struct vehicle *v, double ay, double F[KS_NCORNERS])
{
	double Fc = v->mass * ay;
	double xf = 0.5 * (v->corner[KS_FL].pt[SUSP_CONTACT][0] + v->corner[KS_FR].pt[SUSP_CONTACT][0]);
	double xr = 0.5 * (v->corner[KS_RL].pt[SUSP_CONTACT][0] + v->corner[KS_RR].pt[SUSP_CONTACT][0]);
	double Ff = Fc * (-xr) / (xf - xr), Fr = Fc * xf / (xf - xr);
	F[KS_FL] = F[KS_FR] = 0.5 * Ff;
	F[KS_RL] = F[KS_RR] = 0.5 * Fr;
}

static void body_pose(const double q[3], struct pose *p)
{
	vec3 t = { 0, 0, q[0] };
	pose_from_euler(q[1], q[2], 0.0, t, p);
}

static double strut_length(const struct corner *c, const struct pose *body, const struct pose *carrier)
{
	return susp_strut_length(c, body, carrier);
}

static void design_lengths(const struct vehicle *v, double l0[KS_NCORNERS])
{
	struct pose id;
	pose_identity(&id);
	for (int i = 0; i < KS_NCORNERS; i++)
		l0[i] = strut_length(&v->corner[i], &id, &id);
}

/* Close every corner for cfg->body, starting from cfg->carrier. */
static enum ks_status close_all(const struct vehicle *v, struct vehicle_config *cfg, double ay,
		int it, struct ks_err *err)
{
	for (int i = 0; i < KS_NCORNERS; i++) {
		enum ks_status st = susp_close(&v->corner[i], &cfg->body, &cfg->carrier[i], err);
		if (st) {
			ks_err_prefix(err, "%s corner %s at AY = %g m/s^2, iteration %d",
				ks_axle_names[i / 2], ks_corner_names[i], ay, it);
			return st;
		}
	}
	return KS_OK;
}

static void fill_state(const struct vehicle *v, const struct vehicle_config *cfg, const double l0[KS_NCORNERS],
		const double dl_sum[KS_NCORNERS], struct corn_state *s)
{
	double yaw;
	pose_euler(&cfg->body, &s->roll, &s->pitch, &yaw);
	s->heave = cfg->body.t[2];
	veh_cg(v, cfg, s->cg);
	for (int i = 0; i < KS_NCORNERS; i++) {
		double l = strut_length(&v->corner[i], &cfg->body, &cfg->carrier[i]);
		s->strut_dl[i] = l - l0[i];
		s->force[i] = susp_rate(&v->corner[i]) * (l0[i] - l);
		s->dl[i] = dl_sum ? dl_sum[i] : 0.0;
	}
}

/* What both solvers start from: the design position, its strut lengths and
 * the tyre forces; hist[0] is the design position. */
static enum ks_status corn_begin(const struct vehicle *v, double ay, enum load_model model,
		struct cornering *out, double l0[KS_NCORNERS], double F[KS_NCORNERS],
		struct vehicle_config *cfg, struct ks_err *err)
{
	if (!isfinite(ay))
		return ks_fail(err, KS_EINPUT, "the lateral acceleration must be a finite number (m/s^2)");
	memset(out, 0, offsetof(struct cornering, hist));
	out->ay = ay;
	out->model = model;
	design_lengths(v, l0);
	corn_tyre_forces(v, ay, F);
	veh_config_design(cfg);
	fill_state(v, cfg, l0, NULL, &out->hist[0]);
	out->nhist = 1;
	return KS_OK;
}

enum ks_status corn_solve(const struct vehicle *v, double ay, enum load_model model,
		struct cornering *out, struct ks_err *err)
{
	return corn_solve_n(v, ay, model, CORN_MAXITER, out, err);
}

enum ks_status corn_solve_n(const struct vehicle *v, double ay, enum load_model model, int maxiter,
		struct cornering *out, struct ks_err *err)
{
	double l0[KS_NCORNERS], F[KS_NCORNERS], dl_sum[KS_NCORNERS] = { 0 }, q[3] = { 0, 0, 0 };
	double Fc = v->mass * ay;
	struct vehicle_config cfg;
	enum ks_status st;

	if ((st = corn_begin(v, ay, model, out, l0, F, &cfg, err)))
		return st;
	for (int it = 0;; it++) {
		struct vehicle_kin k;
		struct kinestatic ks;
		screw6 w;
		vec3 cg;
		double worst = 0;

		if ((st = veh_kinematics(v, &cfg, &k, err))) {
			ks_err_prefix(err, "at AY = %g m/s^2, iteration %d", ay, it);
			return st;
		}
		/* eq. 12 in the current configuration */
		veh_cg(v, &cfg, cg);
		memset(w, 0, sizeof w);
		w[3] = Fc * cg[2];
		w[5] = -Fc * cg[0];
		for (int i = 0; i < KS_NCORNERS; i++) {
			const struct corner_kin *c = &k.c[i];
			double Px = -c->r_H[4], Py = c->r_H[3];
			double rHS = scr_reciprocal(c->r_H, c->S_H);
			double l = c->strut_length, f = susp_rate(&v->corner[i]) * (l0[i] - l);
			double FH = f * c->ratio;  /* vertical force on the body, eq. 20 */
			(void)Py;
			w[5] += Px * F[i];
			if (model == LOAD_LINKAGE) {
				/* the tyre force on the carrier reaches the body through the
				 * links: its power over S_H changes the vertical force */
				screw6 yP = { 0, 1, 0, 0, 0, Px };
				FH -= F[i] * scr_reciprocal(yP, c->S_H) / rHS;
			}
			for (int j = 0; j < 6; j++)
				w[j] += FH * c->r_H[j];
		}
		/* x, y and yaw are held: the constraint that keeps yaw (of
		 * R = Rz Ry Rx) at zero reacts the moment about Z with a moment
		 * along (tan(pitch), 0, 1), since d(yaw) = w_z + tan(pitch) w_x. */
		w[3] -= tan(q[2]) * w[5];
		w[5] = 0;
		if ((st = veh_kinestatic(&k, w, &ks, err))) {
			ks_err_prefix(err, "at AY = %g m/s^2, iteration %d", ay, it);
			return st;
		}
		for (int i = 0; i < KS_NCORNERS; i++)
			worst = fmax(worst, fabs(ks.dl[i]));
		out->residual = worst;
		if (worst < CORN_TOL_DL) {
			out->converged = 1;
			out->iterations = it;
			break;
		}
		if (it >= maxiter || it >= CORN_MAXITER || !isfinite(worst))
			return ks_fail(err, KS_ENOCONV,
				"no convergence at AY = %g m/s^2 after %d iterations (largest virtual-spring change %.3g mm)",
				ay, it, worst);
		q[0] += ks.Dr[2];
		q[1] += ks.Dr[3];
		q[2] += ks.Dr[4];
		for (int i = 0; i < KS_NCORNERS; i++) {
			/* warm start: each carrier to first order, D_r less its
			 * corner's travel along S_H that keeps P on the ground */
			const struct corner_kin *c = &k.c[i];
			double t = ks.dl[i] / scr_reciprocal(c->r_H, c->S_H);
			screw6 T;
			for (int j = 0; j < 6; j++)
				T[j] = ks.Dr[j] - t * c->S_H[j];
			/* (a step as modest as susp_close's own, else none) */
			if (v3_norm(T) < 200.0 && v3_norm(T + 3) < 0.2)
				pose_displace(&cfg.carrier[i], T);
			dl_sum[i] += ks.dl[i];
		}
		body_pose(q, &cfg.body);
		if ((st = close_all(v, &cfg, ay, it + 1, err)))
			return st;
		fill_state(v, &cfg, l0, dl_sum, &out->hist[out->nhist++]);
	}
	out->final = out->hist[out->nhist - 1];
	out->cfg = cfg;
	return KS_OK;
}

/* ---- the exact check ---------------------------------------------------- */

struct vw_ctx {
	const struct vehicle *v;
	enum load_model model;
	double ay, Fc, l0[KS_NCORNERS], F[KS_NCORNERS];
	struct vehicle_config cfg; /* last closed configuration (warm start) */
	int it;
};

/* Virtual work of springs and loads for unit virtual heave, roll and pitch
 * (the generalised coordinates q, yaw held at zero) at body position q. */
static enum ks_status vw_residual(struct vw_ctx *c, const double q[3], double r[3], struct ks_err *err)
{
	static const double eps[3] = { 1e-3, 1e-6, 1e-6 };
	struct vehicle_config base = c->cfg;
	enum ks_status st;
	double f[KS_NCORNERS];
	vec3 Pb[KS_NCORNERS]; /* body points that coincide with the contact points */

	body_pose(q, &base.body);
	if ((st = close_all(c->v, &base, c->ay, c->it, err)))
		return st;
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner *cn = &c->v->corner[i];
		vec3 P;
		f[i] = susp_rate(cn) * (c->l0[i] - strut_length(cn, &base.body, &base.carrier[i]));
		pose_apply(&base.carrier[i], cn->pt[SUSP_CONTACT], P);
		pose_invert_apply(&base.body, P, Pb[i]);
	}
	for (int j = 0; j < 3; j++) {
		double l[2][KS_NCORNERS], cgy[2], py[2][KS_NCORNERS];
		for (int s = 0; s < 2; s++) {
			struct vehicle_config d = base;
			double qq[3] = { q[0], q[1], q[2] };
			vec3 cg, p;
			qq[j] += s ? -eps[j] : eps[j];
			body_pose(qq, &d.body);
			if ((st = close_all(c->v, &d, c->ay, c->it, err)))
				return st;
			veh_cg(c->v, &d, cg);
			cgy[s] = cg[1];
			for (int i = 0; i < KS_NCORNERS; i++) {
				const struct corner *cn = &c->v->corner[i];
				l[s][i] = strut_length(cn, &d.body, &d.carrier[i]);
				if (c->model == LOAD_PAPER)
					pose_apply(&d.body, Pb[i], p);
				else
					pose_apply(&d.carrier[i], cn->pt[SUSP_CONTACT], p);
				py[s][i] = p[1];
			}
		}
		r[j] = -c->Fc * (cgy[0] - cgy[1]) / (2 * eps[j]);
		for (int i = 0; i < KS_NCORNERS; i++)
			r[j] += f[i] * (l[0][i] - l[1][i]) / (2 * eps[j]) +
				c->F[i] * (py[0][i] - py[1][i]) / (2 * eps[j]);
	}
	c->cfg = base;
	return KS_OK;
}

static double rnorm(const double r[3])
{
	/* N for heave, N mm for the rotations: weigh moments by 1/1000 mm */
	return hypot(r[0], hypot(r[1] / 1000.0, r[2] / 1000.0));
}

enum ks_status corn_check(const struct vehicle *v, double ay, enum load_model model,
		struct cornering *out, struct ks_err *err)
{
	static const double h[3] = { 1e-2, 1e-5, 1e-5 };
	struct vw_ctx c = { .v = v, .model = model, .ay = ay, .Fc = v->mass * ay };
	double q[3] = { 0, 0, 0 }, r[3];
	enum ks_status st;

	if ((st = corn_begin(v, ay, model, out, c.l0, c.F, &c.cfg, err)))
		return st;
	if ((st = vw_residual(&c, q, r, err)))
		return st;
	for (c.it = 1; c.it <= 60; c.it++) {
		double J[9], dq[3], r0 = rnorm(r), lam = 1.0, stepn;
		struct vehicle_config keep = c.cfg;
		for (int k = 0; k < 3; k++) {
			double qp[3], qm[3], rp[3], rm[3];
			memcpy(qp, q, sizeof qp);
			memcpy(qm, q, sizeof qm);
			qp[k] += h[k];
			qm[k] -= h[k];
			if ((st = vw_residual(&c, qp, rp, err)) || (st = vw_residual(&c, qm, rm, err)))
				return st;
			for (int j = 0; j < 3; j++)
				J[3 * j + k] = (rp[j] - rm[j]) / (2 * h[k]);
		}
		for (int j = 0; j < 3; j++)
			dq[j] = -r[j];
		if (la_solve(J, 3, dq, 1e-14))
			return ks_fail(err, KS_ESINGULAR,
				"exact check: the stiffness is singular at AY = %g m/s^2, iteration %d", ay, c.it);
		for (int tries = 0;; tries++) {
			double qn[3], rn[3];
			for (int j = 0; j < 3; j++)
				qn[j] = q[j] + lam * dq[j];
			c.cfg = keep;
			st = vw_residual(&c, qn, rn, err);
			if (!st && (rnorm(rn) <= r0 || tries >= 12)) {
				memcpy(q, qn, sizeof q);
				memcpy(r, rn, sizeof r);
				break;
			}
			if (st && tries >= 12)
				return st;
			lam *= 0.5;
		}
		fill_state(v, &c.cfg, c.l0, NULL, &out->hist[out->nhist++]);
		stepn = fabs(lam * dq[0]) + 1000.0 * (fabs(lam * dq[1]) + fabs(lam * dq[2]));
		out->residual = stepn;
		if (stepn < 1e-9) {
			out->converged = 1;
			out->iterations = c.it;
			out->final = out->hist[out->nhist - 1];
			out->cfg = c.cfg;
			return KS_OK;
		}
	}
	return ks_fail(err, KS_ENOCONV, "exact check: no convergence at AY = %g m/s^2 after 60 Newton steps", ay);
}
