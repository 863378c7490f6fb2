/* cornering.c - the paper's iteration to equilibrium and its exact check. */
#include "cornering.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

_Static_assert(LOAD_NMODELS == KS_NLOAD_MODELS, "every load model has its name in names.c");
const char *const *const corn_model_names = ks_load_model_names;

/* the least change of a rocker's spring length (mm) between two iterates
 * that gives its secant (rocker_step_stiffness) */
#define SECANT_MIN_DS 1e-6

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

/* Close every corner for cfg->body, starting from cfg->carrier, each
 * contact point at z = -dz[i] (dz NULL: on z = 0). */
static enum ks_status close_all(const struct vehicle *v, struct vehicle_config *cfg, const double *dz,
		int it, struct ks_err *err)
{
	for (int i = 0; i < KS_NCORNERS; i++) {
		enum ks_status st = susp_close_ground(&v->corner[i], &cfg->body, dz ? -dz[i] : 0.0, &cfg->carrier[i], err);
		if (st) {
			ks_err_prefix(err, "iteration %d: %s", it, ks_corner_label(i));
			return st;
		}
	}
	return KS_OK;
}

/* The state of cfg in s.  With later set, the rockers' springs and the
 * bars, which the next veh_kinematics finds in cfg as it is (the same
 * closures, to the bit), are left to fill_from_kin. */
static enum ks_status fill_state_from(const struct vehicle *v, const struct vehicle_config *cfg,
		const double l0[KS_NCORNERS], const double dl_sum[KS_NCORNERS], const double *dz, int later,
		struct corn_state *s, struct ks_err *err)
{
	double yaw;
	pose_euler(&cfg->body, &s->roll, &s->pitch, &yaw);
	s->heave = cfg->body.t[2];
	veh_cg(v, cfg, s->cg);
	for (int i = 0; i < KS_NCORNERS; i++) {
		double l = later && v->corner[i].rocker.on ? l0[i] :
			strut_length(&v->corner[i], &cfg->body, &cfg->carrier[i]);
		s->strut_dl[i] = l - l0[i];
		s->force[i] = susp_rate(&v->corner[i]) * (l0[i] - l);
		s->dl[i] = dl_sum ? dl_sum[i] : 0.0;
		s->tyre_dz[i] = dz ? dz[i] : 0.0;
	}
	for (int a = 0; a < KS_NAXLES; a++) {
		double kt = veh_bar_kt(v, a), th[2];
		enum ks_status st;
		s->bar_twist[a] = s->bar_torque[a] = 0;
		if (kt <= 0 || later)
			continue;
		if ((st = veh_bar_angles(v, a, cfg, th, err)))
			return st;
		s->bar_twist[a] = th[0] - th[1];
		s->bar_torque[a] = kt * s->bar_twist[a];
	}
	return KS_OK;
}

static enum ks_status fill_state(const struct vehicle *v, const struct vehicle_config *cfg,
		const double l0[KS_NCORNERS], const double dl_sum[KS_NCORNERS], const double *dz,
		struct corn_state *s, struct ks_err *err)
{
	return fill_state_from(v, cfg, l0, dl_sum, dz, 0, s, err);
}

/* What fill_state_from left for later, from the kinematics k of its cfg. */
static void fill_from_kin(const struct vehicle *v, const struct vehicle_kin *k, const double l0[KS_NCORNERS],
		struct corn_state *s)
{
	for (int i = 0; i < KS_NCORNERS; i++)
		if (v->corner[i].rocker.on) {
			double l = k->c[i].strut_length;
			s->strut_dl[i] = l - l0[i];
			s->force[i] = susp_rate(&v->corner[i]) * (l0[i] - l);
		}
	for (int a = 0; a < KS_NAXLES; a++)
		if (k->bar_kt[a] > 0) {
			s->bar_twist[a] = k->bar_theta[ks_corner_at(a, 0)] - k->bar_theta[ks_corner_at(a, 1)];
			s->bar_torque[a] = k->bar_kt[a] * s->bar_twist[a];
		}
}

/* The wheel centre W of corner i in cfg (a point of the carrier). */
static void wheel_centre(const struct corner *c, const struct pose *carrier, vec3 W)
{
	pose_apply(carrier, c->pt[susp_layout(c->kind)->wheel_center], W);
}

/* The line of a force along +X through X: [x; X x x]. */
static void x_line(const vec3 X, screw6 l)
{
	screw6 x = { 1, 0, 0, 0, X[2], -X[1] };
	scr_copy(x, l);
}

/* The vertical force on the body along each corner's r_H, N: the wheel's
 * load (its change, without gravity).  The strut's force (with its
 * preload F0) through the motion ratio (eq. 20), the bar's through its
 * drop link (w_B of the paper's Appendix 1) and the part of the tyre's
 * forces on the carrier that the links turn into a vertical one (the
 * jacking force): the side force with model linkage, the longitudinal
 * force always, at P or (inboard brakes, drive shafts) at W.  P at
 * z = -dz[i]. */
static void wheel_forces(const struct vehicle *v, const struct vehicle_kin *k, const struct cornering *lc,
		const struct vehicle_config *cfg, const double l0[KS_NCORNERS], const double dz[KS_NCORNERS],
		double fh[KS_NCORNERS])
{
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner_kin *c = &k->c[i];
		double rHS = scr_reciprocal(c->r_H, c->S_H);
		double f = lc->F0[i] + susp_rate(&v->corner[i]) * (l0[i] - c->strut_length);
		fh[i] = f * c->ratio;  /* eq. 20 */
		if (lc->model == LOAD_LINKAGE) {
			/* the tyre force on the carrier reaches the body through the
			 * links: its power over S_H changes the vertical force */
			screw6 yP = { 0, 1, 0, dz[i], 0, -c->r_H[4] };
			fh[i] -= lc->tyre.fy[i] * scr_reciprocal(yP, c->S_H) / rHS;
		}
		if (lc->tyre.fx[i] != 0) {
			vec3 X = { -c->r_H[4], c->r_H[3], -dz[i] };
			screw6 xl;
			if (lc->tyre.at_w[i])
				wheel_centre(&v->corner[i], &cfg->carrier[i], X);
			x_line(X, xl);
			fh[i] -= lc->tyre.fx[i] * scr_reciprocal(xl, c->S_H) / rHS;
		}
	}
	for (int a = 0; a < KS_NAXLES; a++) {
		double tw = k->bar_theta[ks_corner_at(a, 0)] - k->bar_theta[ks_corner_at(a, 1)];
		fh[ks_corner_at(a, 0)] -= k->bar_kt[a] * tw * k->bar_gain[ks_corner_at(a, 0)];
		fh[ks_corner_at(a, 1)] += k->bar_kt[a] * tw * k->bar_gain[ks_corner_at(a, 1)];
		/* the heave spring's force (its exact length) through each rocker */
		for (int s = 0; s < 2; s++)
			fh[ks_corner_at(a, s)] -= k->heave_k[a] * k->heave_dlen[a] * k->heave_gain[ks_corner_at(a, s)];
	}
}

/* The vehicle the solvers work on.  Unsteered: v itself.  Steered (a corner
 * with a rack travel): the solvers start from the rest configuration
 * (veh_config_rest: the body in its design pose, each steered wheel held by
 * the road), every closure keeps the rack offset (susp_place), and the
 * paper's contact point, a point of the carrier (man/guide/cornering.md), becomes the
 * carrier's point at the steered wheel's contact point at rest (susp_wheel);
 * the strut lengths of the design stay the springs' free lengths, so the
 * steering's jacking loads the springs. */
static enum ks_status steered_vehicle(const struct vehicle *v, struct vehicle *work, const struct vehicle **use,
		struct vehicle_config *cfg, struct ks_err *err)
{
	enum ks_status st;
	int steered = 0;
	*use = v;
	veh_config_design(cfg);
	for (int i = 0; i < KS_NCORNERS; i++)
		steered |= v->corner[i].rack != 0;
	if (!steered)
		return KS_OK;
	if ((st = veh_config_rest(v, cfg, err)))
		return st;
	*work = *v;
	for (int i = 0; i < KS_NCORNERS; i++) {
		struct corner *c = &work->corner[i];
		struct corner_state cs;
		vec3 W, a, P;
		if (c->rack == 0)
			continue;
		susp_place(c, &cfg->body, &cfg->carrier[i], &cs);
		susp_wheel(c, &cs, W, a, P);
		pose_invert_apply(&cfg->carrier[i], P, c->pt[SUSP_CONTACT]);
		cfg->contact[i] = CONTACT_CARRIER; /* that point, which the closures hold on the ground */
	}
	*use = work;
	return KS_OK;
}

/* What both solvers start from: the design position (or the steered rest),
 * its strut lengths, the load case's tyre forces and (gravity) the springs'
 * preloads; hist[0] is that position. */
static enum ks_status corn_begin(const struct vehicle *v0, const struct load_case *lc,
		struct cornering *out, double l0[KS_NCORNERS],
		struct vehicle_config *cfg, struct vehicle *work, const struct vehicle **use, struct ks_err *err)
{
	const struct vehicle *v;
	enum ks_status st;
	if ((st = corn_load_case_check(lc, err)) || (st = steered_vehicle(v0, work, use, cfg, err)))
		return st;
	v = *use;
	memset(out, 0, offsetof(struct cornering, hist));
	memset(out->fz, 0, sizeof out->fz);
	out->ay = lc->ay;
	out->ax = lc->ax;
	out->model = lc->model;
	out->lc = *lc;
	design_lengths(v, l0);
	corn_tyre_loads(v0, lc, &out->tyre);
	if (lc->gravity) {
		struct vehicle_kin k;
		if ((st = veh_kinematics(v, cfg, &k, err)) || (st = corn_preload(v, &k, out->F0, out->N0, err)))
			return st;
	}
	out->nhist = 1;
	return fill_state(v, cfg, l0, NULL, NULL, &out->hist[0], err);
}

/* the largest coordinate of the vehicle's points, mm: the scale of the
 * rounding of its closures */
static double vehicle_size(const struct vehicle *v)
{
	double size = 0;
	for (int i = 0; i < KS_NCORNERS; i++)
		for (int p = 0; p < SUSP_MAXPTS; p++)
			for (int j = 0; j < 3; j++)
				size = fmax(size, fabs(v->corner[i].pt[p][j]));
	return size;
}

/* The linear step's stiffness where a rocker's progression is in it.  The
 * wheel's force through corner i's spring is f ratio (eq. 20, f the
 * spring's force, compression +), so its stiffness against the virtual
 * spring's change dl is K - f d(ratio)/d(dl), and the bar's and the heave
 * spring's, through gains g, add kt twist dg/d(dl) and kh dlen dg/d(dl).
 * The paper's step (eq. 32) takes K alone, which for its struts and arms,
 * whose ratios change only as the linkage's angles do, costs nothing it
 * shows; a rocker is laid out to give a rising rate (its bell crank), and
 * there the missing term is some 10 % of K and costs iterations.  So the
 * term is added only through a rocker: its spring, a bar whose drop link
 * stands on it, its heave spring, and each derivative is the secant over
 * the spring's length s between this iterate and the last one,
 * d/d(dl) = ratio d/ds.  (The rocker's own closure differentiated twice
 * gives only half of it: the other half is the member's path curving, the
 * linkage's second order.  A central difference along the path gives what
 * the secant does in as many iterations, at two closures more per rocker
 * and iteration.)  The step only moves the iterate: the converged
 * position, where the wrench balances, is the same, and the paper's types'
 * steps are the paper's to the bit. */
struct rocker_secant {
	int have[KS_NCORNERS];
	double s[KS_NCORNERS], ratio[KS_NCORNERS], bar_gain[KS_NCORNERS], heave_gain[KS_NCORNERS];
};

static void rocker_step_stiffness(const struct vehicle *v, const struct cornering *lc, const double l0[KS_NCORNERS],
		struct rocker_secant *sec, struct vehicle_kin *k)
{
	double Ks[4][4], Ktot[4][4], Kmat[3][3];
	struct ks_err err;
	int changed = 0;
	memcpy(Ks, k->Ks, sizeof Ks);
	memcpy(Ktot, k->Ktot, sizeof Ktot);
	memcpy(Kmat, k->Kmat, sizeof Kmat);
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner *cn = &v->corner[i];
		const struct corner_kin *c = &k->c[i];
		int a = ks_axle_of(i), l = ks_corner_at(a, 0);
		double ds = c->strut_length - sec->s[i], d = 0;
		if (!cn->rocker.on)
			continue;
		if (sec->have[i] && fabs(ds) > SECANT_MIN_DS) {
			double per = c->ratio / ds; /* d/d(dl) of a change over ds */
			double f = lc->F0[i] + susp_rate(cn) * (l0[i] - c->strut_length);
			d = -f * (c->ratio - sec->ratio[i]) * per;
			if (cn->bar.on && cn->bar.link_rocker) /* fh_L -= kt tw g_L, fh_R += kt tw g_R */
				d += (i == l ? 1 : -1) * k->bar_kt[a] * (k->bar_theta[l] - k->bar_theta[ks_corner_at(a, 1)]) *
					(k->bar_gain[i] - sec->bar_gain[i]) * per;
			d += k->heave_k[a] * k->heave_dlen[a] * (k->heave_gain[i] - sec->heave_gain[i]) * per;
			/* the step's rate stays positive, a tenth to twice the paper's
			 * (a secant across a step that turned back is no derivative) */
			d = fmax(-0.9 * k->Ks[i][i], fmin(k->Ks[i][i], d));
		}
		sec->have[i] = 1;
		sec->s[i] = c->strut_length;
		sec->ratio[i] = c->ratio;
		sec->bar_gain[i] = k->bar_gain[i];
		sec->heave_gain[i] = k->heave_gain[i];
		if (d != 0) {
			k->Ks[i][i] += d;
			changed = 1;
		}
	}
	if (changed && veh_springs_series(k, &err)) {
		/* singular with the term: the paper's step */
		memcpy(k->Ks, Ks, sizeof Ks);
		memcpy(k->Ktot, Ktot, sizeof Ktot);
		memcpy(k->Kmat, Kmat, sizeof Kmat);
	}
}

enum ks_status corn_solve(const struct vehicle *v, double ay, enum load_model model,
		struct cornering *out, struct ks_err *err)
{
	return corn_solve_n(v, ay, model, CORN_MAXITER, out, err);
}

enum ks_status corn_solve_n(const struct vehicle *v, double ay, enum load_model model, int maxiter,
		struct cornering *out, struct ks_err *err)
{
	struct load_case lc;
	corn_load_case(v, ay, 0.0, model, &lc);
	return corn_solve_lc(v, &lc, maxiter, out, err);
}

enum ks_status corn_solve_lc(const struct vehicle *v0, const struct load_case *lc, int maxiter,
		struct cornering *out, struct ks_err *err)
{
	double l0[KS_NCORNERS], dl_sum[KS_NCORNERS] = { 0 }, q[3] = { 0, 0, 0 };
	double dz[KS_NCORNERS] = { 0 }, fh[KS_NCORNERS];
	double m = v0->mass, Fc = m * lc->ay, Fa = m * lc->ax, mg = lc->gravity ? m * KS_G : 0.0;
	double tol = CORN_TOL_DL, round_floor;
	const double *F = out->tyre.fy, *Fx = out->tyre.fx;
	struct vehicle_config cfg;
	struct vehicle work;
	struct rocker_secant sec;
	const struct vehicle *v;
	enum ks_status st;

	if ((st = corn_begin(v0, lc, out, l0, &cfg, &work, &v, err)))
		return st;
	memset(&sec, 0, sizeof sec);
	round_floor = CORN_TOL_ROUND * vehicle_size(v);
	for (int it = 0;; it++) {
		struct vehicle_kin k;
		struct kinestatic ks;
		screw6 w;
		vec3 cg;
		double worst = 0, rho[KS_NCORNERS];

		if ((st = veh_kinematics(v, &cfg, &k, err))) {
			ks_err_prefix(err, "iteration %d", it);
			return st;
		}
		if (it > 0)
			fill_from_kin(v, &k, l0, &out->hist[out->nhist - 1]);
		/* eq. 12 in the current configuration: the d'Alembert force
		 * -m (AX, AY, 0) and the weight -m g z at the CG */
		veh_cg(v, &cfg, cg);
		memset(w, 0, sizeof w);
		w[2] = -mg;
		w[3] = Fc * cg[2] - mg * cg[1];
		w[4] = -Fa * cg[2] + mg * cg[0];
		w[5] = -Fc * cg[0] + Fa * cg[1];
		wheel_forces(v, &k, out, &cfg, l0, dz, fh);
		rocker_step_stiffness(v, out, l0, &sec, &k);
		for (int i = 0; i < KS_NCORNERS; i++) {
			const struct corner_kin *c = &k.c[i];
			/* the side force F along +Y and the longitudinal Fx along
			 * +X at P = (Px, Py, -dz): on the body whole, whether
			 * through the links or (inboard) partly through the shaft */
			w[3] += dz[i] * F[i];
			w[5] += -c->r_H[4] * F[i];
			w[4] += -dz[i] * Fx[i];
			w[5] += -c->r_H[3] * Fx[i];
			for (int j = 0; j < 6; j++)
				w[j] += fh[i] * c->r_H[j];
			/* what the tyre does not yet carry (of the change from static) */
			rho[i] = k.Kt[i] > 0 ? fh[i] - out->N0[i] - k.Kt[i] * dz[i] : 0.0;
		}
		/* x, y and yaw are held: the constraint that keeps yaw (of
		 * R = Rz Ry Rx) at zero reacts the moment about Z with a moment
		 * along (tan(pitch), 0, 1), since d(yaw) = w_z + tan(pitch) w_x. */
		w[3] -= tan(q[2]) * w[5];
		w[5] = 0;
		if ((st = veh_kinestatic_tyres(&k, w, rho, &ks, err))) {
			ks_err_prefix(err, "iteration %d", it);
			return st;
		}
		for (int i = 0; i < KS_NCORNERS; i++)
			worst = fmax(worst, fmax(fabs(ks.dl[i]), fabs(ks.tyre_dz[i])));
		out->residual = worst;
		/* converged when every spring moves less than CORN_TOL_DL, or
		 * than that share of the first step for a load that small, but
		 * never finer than the rounding of closing the linkage (a load
		 * of 1e-12 m/s^2 would otherwise chase it to maxiter); the
		 * first step is always taken unless there is no load at all */
		if (it == 0)
			tol = fmax(CORN_TOL_DL * fmin(1.0, worst), round_floor);
		if (it == 0 ? worst == 0 : worst <= tol) {
			out->converged = 1;
			out->iterations = it;
			break;
		}
		if (!isfinite(worst))
			return ks_fail(err, KS_ENOCONV,
				"no convergence after %d iterations (the virtual-spring changes are not finite)", it);
		if (it >= maxiter || it >= CORN_MAXITER) {
			/* the unconverged state, marked so */
			out->iterations = it;
			break;
		}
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
			dz[i] += ks.tyre_dz[i];
		}
		body_pose(q, &cfg.body);
		if ((st = close_all(v, &cfg, dz, it + 1, err)))
			return st;
		if ((st = fill_state_from(v, &cfg, l0, dl_sum, dz, 1, &out->hist[out->nhist++], err))) {
			ks_err_prefix(err, "iteration %d", it + 1);
			return st;
		}
	}
	out->final = out->hist[out->nhist - 1];
	out->cfg = cfg;
	for (int i = 0; i < KS_NCORNERS; i++)
		out->fz[i] = fh[i] - out->N0[i];
	return KS_OK;
}

/* ---- the exact check ---------------------------------------------------- */

#define VW_MAX (3 + KS_NCORNERS) /* heave, roll, pitch and the elastic tyres' deflections */

struct vw_ctx {
	const struct vehicle *v;
	const struct cornering *lc; /* the load case, its tyre forces and preloads */
	enum load_model model;
	double Fc, Fa, mg, l0[KS_NCORNERS];
	int n, tyre[KS_NCORNERS];  /* unknowns; x[3 + t] is the deflection of corner tyre[t] */
	double kt[KS_NAXLES];      /* bar rates, N mm/rad */
	double kh[KS_NAXLES], h0[KS_NAXLES]; /* heave springs' rates, N/mm, and design lengths, mm */
	struct vehicle_config cfg; /* last closed configuration (warm start) */
	int it;
};

static void unknowns(const struct vw_ctx *c, const double *x, double q[3], double dz[KS_NCORNERS])
{
	memcpy(q, x, 3 * sizeof(double));
	memset(dz, 0, KS_NCORNERS * sizeof(double));
	for (int t = 0; t < c->n - 3; t++)
		dz[c->tyre[t]] = x[3 + t];
}

/* the bars' twists in cfg, and the heave springs' length changes hl */
static enum ks_status twists(const struct vw_ctx *c, const struct vehicle_config *cfg, double tw[KS_NAXLES],
		double hl[KS_NAXLES], struct ks_err *err)
{
	for (int a = 0; a < KS_NAXLES; a++) {
		double th[2] = { 0, 0 };
		enum ks_status st;
		if (c->kt[a] > 0 && (st = veh_bar_angles(c->v, a, cfg, th, err)))
			return st;
		tw[a] = th[0] - th[1];
		hl[a] = 0;
		if (c->kh[a] > 0) {
			if ((st = veh_heave_length(c->v, a, cfg, NULL, &hl[a], NULL, err)))
				return st;
			hl[a] -= c->h0[a];
		}
	}
	return KS_OK;
}

/* The body's small rotation from pose b to pose a, rad: the axial vector
 * of R_a R_b^T - I (its antisymmetric part). */
static void rotation_between(const struct pose *a, const struct pose *b, vec3 th)
{
	double M[9];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			M[3 * i + j] = a->R[3 * i] * b->R[3 * j] + a->R[3 * i + 1] * b->R[3 * j + 1] +
				       a->R[3 * i + 2] * b->R[3 * j + 2];
	th[0] = 0.5 * (M[7] - M[5]);
	th[1] = 0.5 * (M[2] - M[6]);
	th[2] = 0.5 * (M[3] - M[1]);
}

/* Virtual work of springs, bars, tyres and loads for unit virtual heave,
 * roll and pitch (the generalised coordinates q, yaw held at zero) and
 * deflection of each elastic tyre, at x = (q, dz).  Every work is a
 * central difference of positions: the strut lengths, the CG, the points
 * where the tyre forces act (P, or W for a longitudinal force through a
 * shaft, whose moment (P - W) x F works on the body's turn). */
static enum ks_status vw_residual(struct vw_ctx *c, const double *x, double *r, struct ks_err *err)
{
	static const double eps[3] = { 1e-3, 1e-6, 1e-6 }, eps_dz = 1e-3;
	const struct tyre_forces *tf = &c->lc->tyre;
	struct vehicle_config base = c->cfg;
	enum ks_status st;
	double f[KS_NCORNERS], q[3], dz[KS_NCORNERS], tw[KS_NAXLES], hl[KS_NAXLES];
	vec3 Pb[KS_NCORNERS]; /* body points that coincide with the contact points */
	vec3 Ms[KS_NCORNERS]; /* the shafts' moments on the body, N mm */

	unknowns(c, x, q, dz);
	body_pose(q, &base.body);
	if ((st = close_all(c->v, &base, dz, c->it, err)) || (st = twists(c, &base, tw, hl, err)))
		return st;
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner *cn = &c->v->corner[i];
		vec3 P, W, PW, F = { tf->fx[i], 0, 0 };
		f[i] = c->lc->F0[i] + susp_rate(cn) * (c->l0[i] - strut_length(cn, &base.body, &base.carrier[i]));
		pose_apply(&base.carrier[i], cn->pt[SUSP_CONTACT], P);
		pose_invert_apply(&base.body, P, Pb[i]);
		wheel_centre(cn, &base.carrier[i], W);
		v3_sub(P, W, PW);
		v3_cross(PW, F, Ms[i]);
	}
	for (int j = 0; j < c->n; j++) {
		double l[2][KS_NCORNERS], cgp[2][3], py[2][KS_NCORNERS], px[2][KS_NCORNERS], tws[2][KS_NAXLES];
		double hls[2][KS_NAXLES];
		struct pose bp[2];
		int tc = j < 3 ? -1 : c->tyre[j - 3]; /* the corner whose deflection varies */
		double e = j < 3 ? eps[j] : eps_dz;
		vec3 th;
		for (int s = 0; s < 2; s++) {
			struct vehicle_config d = base;
			vec3 p;
			if (tc < 0) {
				double qq[3] = { q[0], q[1], q[2] };
				qq[j] += s ? -e : e;
				body_pose(qq, &d.body);
				if ((st = close_all(c->v, &d, dz, c->it, err)))
					return st;
			} else if ((st = susp_close_ground(&c->v->corner[tc], &d.body, -(dz[tc] + (s ? -e : e)),
					&d.carrier[tc], err))) {
				ks_err_prefix(err, "iteration %d: %s", c->it, ks_corner_label(tc));
				return st;
			}
			if ((st = twists(c, &d, tws[s], hls[s], err)))
				return st;
			veh_cg(c->v, &d, cgp[s]);
			bp[s] = d.body;
			for (int i = 0; i < KS_NCORNERS; i++) {
				const struct corner *cn = &c->v->corner[i];
				l[s][i] = strut_length(cn, &d.body, &d.carrier[i]);
				if (c->model == LOAD_PAPER)
					pose_apply(&d.body, Pb[i], p);
				else
					pose_apply(&d.carrier[i], cn->pt[SUSP_CONTACT], p);
				py[s][i] = p[1];
				if (tf->at_w[i])
					wheel_centre(cn, &d.carrier[i], p);
				else
					pose_apply(&d.carrier[i], cn->pt[SUSP_CONTACT], p);
				px[s][i] = p[0];
			}
		}
		rotation_between(&bp[0], &bp[1], th);
		r[j] = (-c->Fc * (cgp[0][1] - cgp[1][1]) - c->Fa * (cgp[0][0] - cgp[1][0]) -
			c->mg * (cgp[0][2] - cgp[1][2])) / (2 * e);
		for (int i = 0; i < KS_NCORNERS; i++) {
			r[j] += (f[i] * (l[0][i] - l[1][i]) + tf->fy[i] * (py[0][i] - py[1][i]) +
				 tf->fx[i] * (px[0][i] - px[1][i])) / (2 * e);
			if (tf->at_w[i])
				r[j] += v3_dot(Ms[i], th) / (2 * e);
		}
		for (int a = 0; a < KS_NAXLES; a++)
			r[j] -= (c->kt[a] * tw[a] * (tws[0][a] - tws[1][a]) + c->kh[a] * hl[a] * (hls[0][a] - hls[1][a])) /
				(2 * e);
		if (tc >= 0)
			r[j] -= c->lc->N0[tc] + c->v->corner[tc].tyre_rate * dz[tc];
	}
	c->cfg = base;
	return KS_OK;
}

static double rnorm(const double *r, int n)
{
	/* N for heave and the tyres, N mm for the rotations: weigh moments by 1/1000 mm */
	double s = hypot(r[0], hypot(r[1] / 1000.0, r[2] / 1000.0));
	for (int j = 3; j < n; j++)
		s = hypot(s, r[j]);
	return s;
}

/* The wheels' vertical loads in the closed configuration cfg (as corn_solve
 * has them at its last step), the change from static. */
static enum ks_status final_forces(const struct vehicle *v, const struct vehicle_config *cfg,
		const struct cornering *lc, const double l0[KS_NCORNERS], const double dz[KS_NCORNERS],
		double fh[KS_NCORNERS], struct ks_err *err)
{
	struct vehicle_kin k;
	enum ks_status st = veh_kinematics(v, cfg, &k, err);
	if (st)
		return st;
	wheel_forces(v, &k, lc, cfg, l0, dz, fh);
	for (int i = 0; i < KS_NCORNERS; i++)
		fh[i] -= lc->N0[i];
	return KS_OK;
}

enum ks_status corn_check(const struct vehicle *v, double ay, enum load_model model,
		struct cornering *out, struct ks_err *err)
{
	struct load_case lc;
	corn_load_case(v, ay, 0.0, model, &lc);
	return corn_check_lc(v, &lc, out, err);
}

enum ks_status corn_check_lc(const struct vehicle *v, const struct load_case *lc,
		struct cornering *out, struct ks_err *err)
{
	static const double h[3] = { 1e-2, 1e-5, 1e-5 }, h_dz = 1e-2;
	struct vw_ctx c = { .v = v, .lc = out, .model = lc->model, .Fc = v->mass * lc->ay, .Fa = v->mass * lc->ax,
		.mg = lc->gravity ? v->mass * KS_G : 0.0, .n = 3 };
	double x[VW_MAX] = { 0 }, r[VW_MAX];
	struct vehicle work;
	enum ks_status st;

	if ((st = corn_begin(v, lc, out, c.l0, &c.cfg, &work, &c.v, err)))
		return st;
	v = c.v;
	for (int i = 0; i < KS_NCORNERS; i++)
		if (v->corner[i].tyre_rate > 0)
			c.tyre[c.n++ - 3] = i;
	for (int a = 0; a < KS_NAXLES; a++) {
		const struct susp_heave *hv = &v->corner[ks_corner_at(a, 0)].heave;
		c.kt[a] = veh_bar_kt(v, a);
		c.kh[a] = veh_heave_rate(v, a);
		c.h0[a] = hv->on ? v3_dist(hv->left, hv->right) : 0.0;
	}
	if ((st = vw_residual(&c, x, r, err)))
		return st;
	for (c.it = 1; c.it <= 60; c.it++) {
		double J[VW_MAX * VW_MAX], dx[VW_MAX], r0 = rnorm(r, c.n), lam = 1.0, stepn, q[3], dz[KS_NCORNERS];
		struct vehicle_config keep = c.cfg;
		for (int k = 0; k < c.n; k++) {
			double xp[VW_MAX], xm[VW_MAX], rp[VW_MAX], rm[VW_MAX], hk = k < 3 ? h[k] : h_dz;
			memcpy(xp, x, sizeof xp);
			memcpy(xm, x, sizeof xm);
			xp[k] += hk;
			xm[k] -= hk;
			if ((st = vw_residual(&c, xp, rp, err)) || (st = vw_residual(&c, xm, rm, err)))
				return st;
			for (int j = 0; j < c.n; j++)
				J[c.n * j + k] = (rp[j] - rm[j]) / (2 * hk);
		}
		for (int j = 0; j < c.n; j++)
			dx[j] = -r[j];
		if (la_solve(J, c.n, dx, 1e-14))
			return ks_fail(err, KS_ESINGULAR,
				"exact check: the stiffness is singular at Newton step %d", c.it);
		for (int tries = 0;; tries++) {
			double xn[VW_MAX], rn[VW_MAX];
			for (int j = 0; j < c.n; j++)
				xn[j] = x[j] + lam * dx[j];
			c.cfg = keep;
			st = vw_residual(&c, xn, rn, err);
			if (!st && (rnorm(rn, c.n) <= r0 || tries >= 12)) {
				memcpy(x, xn, sizeof x);
				memcpy(r, rn, sizeof r);
				break;
			}
			if (st && tries >= 12)
				return st;
			lam *= 0.5;
		}
		unknowns(&c, x, q, dz);
		if ((st = fill_state(v, &c.cfg, c.l0, NULL, dz, &out->hist[out->nhist++], err)))
			return st;
		stepn = fabs(lam * dx[0]) + 1000.0 * (fabs(lam * dx[1]) + fabs(lam * dx[2]));
		for (int j = 3; j < c.n; j++)
			stepn += fabs(lam * dx[j]);
		out->residual = stepn;
		if (stepn < 1e-9) {
			out->converged = 1;
			out->iterations = c.it;
			out->final = out->hist[out->nhist - 1];
			out->cfg = c.cfg;
			return final_forces(v, &c.cfg, out, c.l0, dz, out->fz, err);
		}
	}
	return ks_fail(err, KS_ENOCONV, "exact check: no convergence after 60 Newton steps");
}
