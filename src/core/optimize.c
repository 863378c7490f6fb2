/* optimize.c - strut-mount optimisation through NLopt (see optimize.h for
 * the objective and its gradient). */
#include "optimize.h"

#include "linalg.h"
#include "nlopt_loader.h"
#include "ulink.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* ---- K and its gradient --------------------------------------------------- */

/* The map of the strut's lower joint N1 from the design to its place at
 * rest (st, the carrier at `carrier`): the carrier's pose, or the lower
 * arm's turn about its pivot axis, or the link's turn on its universal
 * joint (affine maps too: read off at the origin and the three unit
 * points). */
static void rest_map(const struct corner *c, const struct pose *carrier, const struct corner_state *st,
		struct opt_kfun *f)
{
	const struct susp_layout *L = susp_layout(c->kind);
	if ((c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0) || c->spring_on == SPRING_ON_LINK) {
		vec3 o = { 0, 0, 0 }, p0;
		susp_strut_point(c, o, st, p0);
		for (int j = 0; j < 3; j++) {
			vec3 e = { j == 0, j == 1, j == 2 }, p;
			susp_strut_point(c, e, st, p);
			for (int i = 0; i < 3; i++)
				f->M[3 * i + j] = p[i] - p0[i];
		}
		v3_copy(p0, f->m);
	} else if (L->on_body[L->strut[0]]) {
		for (int i = 0; i < 9; i++)
			f->M[i] = i % 4 == 0;
		v3_set(f->m, 0, 0, 0);
	} else {
		memcpy(f->M, carrier->R, sizeof f->M);
		v3_copy(carrier->t, f->m);
	}
}

/* N1 at rest */
static void rest_N1(const struct opt_kfun *f, const vec3 N1, vec3 out)
{
	for (int i = 0; i < 3; i++)
		out[i] = f->M[3 * i] * N1[0] + f->M[3 * i + 1] * N1[1] + f->M[3 * i + 2] * N1[2] + f->m[i];
}

enum ks_status opt_kfun_init(const struct corner *c, struct opt_kfun *f, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct corner_state st;
	struct corner_kin kin;
	struct pose id, carrier;
	enum ks_status s;

	pose_identity(&id);
	if ((s = susp_rest(c, &carrier, err)))
		return s;
	susp_place(c, &id, &carrier, &st);
	if ((s = susp_kinematics_at(c, &st, susp_rest_contact(c), &kin, err)))
		return s;
	memset(f, 0, sizeof *f);
	scr_copy(kin.S_H, f->S_H);
	scr_copy(kin.S_H, f->T);
	rest_map(c, &carrier, &st, f);
	if (c->spring_on == SPRING_ON_LINK) {
		/* the link's turn Omega relative to the body (ulink.h), which
		 * does not depend on N1: the body's twist relative to the link
		 * [Omega x B; -Omega], B its joint's centre */
		const struct susp_chain *ch = &L->chain[c->ulink.chain];
		vec3 om;
		if (ulink_rate(c, ch, &st, kin.S_H, om))
			return ks_fail(err, KS_ESINGULAR, "spring_link: the universal joint of the link %s-%s cannot hold its "
				"turn about its own line at rest", L->pt[ch->a], L->pt[ch->b]);
		v3_cross(om, st.pt[ch->b], f->T);
		v3_scale(om, -1, f->T + 3);
	}
	if (c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0) {
		/* the arm's turn rate r from its ball joint's velocity (see
		 * susp_arm_velocity), and [r e x B; -r e] */
		const struct susp_chain *ch = &L->chain[L->lower_arm];
		const double *A = st.pt[ch->a], *B = st.pt[ch->b];
		vec3 e, vA, rA, t, exB;
		double r, tt;
		v3_sub(st.pt[ch->c], B, e);
		v3_normalize(e, e);
		v3_cross(kin.S_H + 3, A, vA);
		v3_add(vA, kin.S_H, vA);
		v3_sub(A, B, rA);
		v3_cross(e, rA, t);
		tt = v3_dot(t, t);
		r = tt > 0 ? -v3_dot(vA, t) / tt : 0;
		v3_cross(e, B, exB);
		for (int j = 0; j < 3; j++) {
			f->T[j] = r * exB[j];
			f->T[3 + j] = -r * e[j];
		}
	}
	f->rHS = scr_reciprocal(kin.r_H, kin.S_H);
	f->ks = susp_rate(c);
	f->full = L->strut_chain >= 0;
	if (f->full) {
		/* the twists reciprocal to the wrenches that do not move with the
		 * strut: a basis B of three (moments scaled as in suspension.c) */
		double A[6 * SUSP_NWRENCH], null[36];
		int m = 0;
		for (int k = 0; k < SUSP_NWRENCH; k++) {
			if (susp_wrench_chain(L, k, NULL) == &L->chain[L->strut_chain])
				continue;
			for (int j = 0; j < 6; j++)
				A[6 * m + j] = j < 3 ? kin.wrench[k][j] : kin.wrench[k][j] / 1000.0;
			m++;
		}
		if (m != 3 || la_nullspace(A, m, 6, 1e-9, null, NULL) != 3)
			return ks_fail(err, KS_ESINGULAR, "the %s's links other than the strut are singular", L->title);
		for (int b = 0; b < 3; b++)
			for (int j = 0; j < 6; j++)
				f->B[b][j] = j < 3 ? null[6 * b + j] : null[6 * b + j] / 1000.0;
		scr_copy(kin.r_H, f->r_H);
		if (c->rack != 0) {
			f->closed = 1;
			f->c = *c;
		}
	}
	return KS_OK;
}

/* K at the mounts N1, N3 (design coordinates) of a steered corner whose
 * strut constrains the carrier: the corner with those mounts closed at rest
 * and its kinematics, as veh_config_rest and veh_kinematics give them once
 * the mounts are applied.  0 where it does not close or is singular. */
static double kfun_closed(const struct opt_kfun *f, const vec3 N1, const vec3 N3, double *ratio)
{
	const struct susp_layout *L = susp_layout(f->c.kind);
	struct corner c = f->c;
	struct corner_state st;
	struct corner_kin kin;
	struct pose id, carrier;
	if (ratio)
		*ratio = 0;
	v3_copy(N1, c.pt[L->strut[0]]);
	v3_copy(N3, c.pt[L->strut[1]]);
	pose_identity(&id);
	if (susp_rest(&c, &carrier, NULL))
		return 0;
	susp_place(&c, &id, &carrier, &st);
	if (susp_kinematics_at(&c, &st, susp_rest_contact(&c), &kin, NULL) || !isfinite(kin.K))
		return 0;
	if (ratio)
		*ratio = kin.ratio;
	return kin.K;
}

/* K of a corner whose strut constrains the carrier, exactly: S_H = B c is
 * reciprocal to the three fixed wrenches; the strut's two (forces through
 * N3 normal to u) ask that N3, as a point of the body, moves along u:
 * u x (M c) = 0, M the velocities of N3 under the B.  c is the null vector
 * of that rank-2 system.  0 where the linkage is singular (rank below five,
 * or a wheel that cannot move vertically). */
static double kfun_full(const struct opt_kfun *f, const vec3 N1, const vec3 N3, double *ratio)
{
	double Q[3][3], best = 0, scale = 0, g, h;
	vec3 u, c = { 0, 0, 0 }, vN1;
	screw6 S = { 0, 0, 0, 0, 0, 0 }, Sn;

	if (ratio)
		*ratio = 0;
	v3_sub(N3, N1, u);
	if (v3_normalize(u, u))
		return 0;
	for (int k = 0; k < 3; k++) {
		vec3 v, q;
		v3_cross(f->B[k] + 3, N3, v);
		v3_add(v, f->B[k], v);   /* N3's velocity under B_k */
		v3_cross(u, v, q);
		for (int r = 0; r < 3; r++)
			Q[r][k] = q[r];
		scale = fmax(scale, v3_norm(q));
	}
	/* the null vector of Q: the largest cross product of two of its rows */
	for (int r = 0; r < 3; r++) {
		vec3 x;
		v3_cross(Q[r], Q[(r + 1) % 3], x);
		if (v3_norm(x) > best) {
			best = v3_norm(x);
			v3_copy(x, c);
		}
	}
	if (!(best > 1e-9 * scale * scale))
		return 0;
	for (int k = 0; k < 3; k++)
		for (int j = 0; j < 6; j++)
			S[j] += c[k] * f->B[k][j];
	if (scr_twist_normalize(S, Sn))
		return 0;
	h = scr_reciprocal(f->r_H, Sn);
	if (!(fabs(h) >= 1e-6))
		return 0;
	v3_cross(Sn + 3, N1, vN1);
	v3_add(vN1, Sn, vN1);
	g = v3_dot(u, vN1);           /* r_s . S_H */
	if (ratio)
		*ratio = g / h; /* S_H taken with r_H.S_H > 0 */
	return f->ks * (g / h) * (g / h);
}

#define KFUN_FD_STEP 1e-3 /* mm: central differences of the full K */

/* K of the full kinematics at (N1, N3) in design coordinates */
static double kfun_moved(const struct opt_kfun *f, const vec3 N1, const vec3 N3, double *ratio)
{
	vec3 n1;
	if (f->closed)
		return kfun_closed(f, N1, N3, ratio);
	rest_N1(f, N1, n1);
	return kfun_full(f, n1, N3, ratio);
}

double opt_kfun_eval(const struct opt_kfun *f, const vec3 N1_design, const vec3 N3, double grad[6],
		double *ratio)
{
	const double *v = f->T, *w = f->T + 3;
	if (f->full) {
		if (grad)
			for (int j = 0; j < 6; j++) {
				vec3 p[2][2];
				double K[2];
				for (int s = 0; s < 2; s++) {
					v3_copy(N1_design, p[s][0]);
					v3_copy(N3, p[s][1]);
					p[s][j / 3][j % 3] += s ? -KFUN_FD_STEP : KFUN_FD_STEP;
					K[s] = kfun_moved(f, p[s][0], p[s][1], NULL);
				}
				grad[j] = (K[0] - K[1]) / (2 * KFUN_FD_STEP);
			}
		return kfun_moved(f, N1_design, N3, ratio);
	}
	vec3 N1, d, s, u, wx;
	double L, g, c2 = f->rHS * f->rHS;

	rest_N1(f, N1_design, N1);
	v3_sub(N3, N1, d);
	L = v3_norm(d);
	v3_scale(d, 1 / L, s);
	v3_cross(w, N1, wx);
	v3_add(v, wx, u);             /* u = v + w x N1: velocity of N1 under T */
	g = v3_dot(s, u);             /* r_s . S_H */
	if (ratio)
		*ratio = g / f->rHS;
	if (grad) {
		double k = 2 * f->ks * g / c2, su = v3_dot(s, u);
		vec3 Pu, sxw;
		for (int j = 0; j < 3; j++)
			Pu[j] = (u[j] - su * s[j]) / L;  /* (I - s s^T) u / L */
		v3_cross(s, w, sxw);
		for (int j = 0; j < 3; j++)
			grad[3 + j] = k * Pu[j];
		/* dK/dN1 = M^T dK/dN1_rest */
		for (int j = 0; j < 3; j++)
			grad[j] = k * (f->M[j] * (sxw[0] - Pu[0]) + f->M[3 + j] * (sxw[1] - Pu[1]) +
				f->M[6 + j] * (sxw[2] - Pu[2]));
	}
	return f->ks * g * g / c2;
}

/* ---- boxes ---------------------------------------------------------------- */

/* box coordinates <-> the unit cube the optimisers work in */
static void from_unit(const struct strut_box *b, const double *t, double x[6])
{
	for (int j = 0; j < 2; j++)
		for (int a = 0; a < 3; a++)
			x[3 * j + a] = b->lo[j][a] + t[3 * j + a] * (b->hi[j][a] - b->lo[j][a]);
}

static void to_unit(const struct strut_box *b, const vec3 N1, const vec3 N3, double t[6])
{
	for (int j = 0; j < 2; j++)
		for (int a = 0; a < 3; a++) {
			double span = b->hi[j][a] - b->lo[j][a], x = (j ? N3 : N1)[a];
			double u = span > 0 ? (x - b->lo[j][a]) / span : 0.5;
			t[3 * j + a] = u < 0 ? 0 : u > 1 ? 1 : u;
		}
}

void opt_apply(const struct vehicle *v, int axle, const vec3 N1, const vec3 N3, struct vehicle *out)
{
	struct vehicle next = *v;
	for (int side = 0; side < 2; side++) {
		struct corner *c = &next.corner[ks_corner_at(axle, side)];
		const struct susp_layout *L = susp_layout(c->kind);
		v3_copy(N1, c->pt[L->strut[0]]);
		v3_copy(N3, c->pt[L->strut[1]]);
		if (side) {
			c->pt[L->strut[0]][1] = -N1[1];
			c->pt[L->strut[1]][1] = -N3[1];
		}
	}
	*out = next;
}

static void strut_joints(const struct corner *c, vec3 N1, vec3 N3)
{
	const struct susp_layout *L = susp_layout(c->kind);
	v3_copy(c->pt[L->strut[0]], N1);
	v3_copy(c->pt[L->strut[1]], N3);
}

static void fill_axle(const struct opt_kfun *f, const struct strut_box *b, int axle, const struct corner *c,
		const vec3 N1, const vec3 N3, struct opt_axle *a)
{
	a->axle = axle;
	a->full_kinematics = f->full;
	strut_joints(c, a->N1_before, a->N3_before);
	v3_copy(N1, a->N1);
	v3_copy(N3, a->N3);
	/* a coordinate on the box is the bound itself (not 205.0000000000001
	 * for a min of 205: the JSON shows every digit) */
	for (int j = 0; j < 2; j++)
		for (int k = 0; k < 3; k++) {
			double *x = &(j ? a->N3 : a->N1)[k], tol = 1e-6 * (1 + fabs(*x));
			a->on_bound[j][k] = fabs(*x - b->lo[j][k]) <= tol ? -1 : fabs(*x - b->hi[j][k]) <= tol ? 1 : 0;
			if (a->on_bound[j][k])
				*x = a->on_bound[j][k] < 0 ? b->lo[j][k] : b->hi[j][k];
		}
	a->K_before = opt_kfun_eval(f, a->N1_before, a->N3_before, NULL, &a->ratio_before);
	a->K_after = opt_kfun_eval(f, a->N1, a->N3, NULL, &a->ratio_after);
	a->gain_pct = a->K_before > 0 ? 100 * (a->K_after - a->K_before) / a->K_before : NAN;
}

/* The axle's left corner, its K function and box, checked. */
static enum ks_status axle_setup(const struct vehicle *v, int axle, struct opt_kfun *f, struct ks_err *err)
{
	const struct corner *c;
	enum ks_status st;
	if (axle < 0 || axle >= KS_NAXLES)
		return ks_fail(err, KS_EINPUT, "unknown axle %d", axle);
	if (!v->box[axle].set)
		return ks_fail(err, KS_EINPUT, "%s: the vehicle gives no strut box for this axle", ks_axle_names[axle]);
	if ((st = veh_box_check(&v->box[axle], axle, err)))
		return st;
	c = &v->corner[ks_corner_at(axle, 0)];
	if (c->rocker.on)
		return ks_fail(err, KS_EINPUT, "%s: the spring acts through a rocker, so the strut N1-N3 is not the spring "
			"and moving it does not change K (opt strut places only a spring along N1-N3; the rocker's points are "
			"not optimised)", ks_axle_names[axle]);
	for (int side = 0; side < 2; side++) {
	}
	if (susp_rate(c) <= 0)
		return ks_fail(err, KS_EINPUT, "%s: the %s spring is off (rate 0), so K is 0 wherever the strut sits "
			"(switch it on first)", ks_axle_names[axle], ks_corner_names[ks_corner_at(axle, 0)]);
	if ((st = opt_kfun_init(c, f, err))) {
		ks_err_prefix(err, "%s", ks_corner_label(ks_corner_at(axle, 0)));
		return st;
	}
	return KS_OK;
}

/* ---- the optimum on its box ----------------------------------------------- */

void opt_bounds_text(const struct opt_axle *a, char *buf, size_t n)
{
	static const char *const joint[2] = { "N1", "N3" };
	size_t len = 0;
	buf[0] = 0;
	for (int j = 0; j < 2; j++)
		for (int k = 0; k < 3; k++)
			if (a->on_bound[j][k] && len + 16 < n)
				len += (size_t)snprintf(buf + len, n - len, "%s%s.%c=%s", len ? " " : "", joint[j], "xyz"[k],
					a->on_bound[j][k] < 0 ? "min" : "max");
	if (!len)
		snprintf(buf, n, "none");
}

/* ---- max K: multi-start SLSQP ------------------------------------------- */

#define NSCREEN 512      /* quasi-random screening points */
#define NSCREEN_STARTS 8 /* the best of them start a local run */

struct kdata {
	const struct opt_kfun *f;
	const struct strut_box *b;
	int evals;
};

static double k_objective(unsigned n, const double *t, double *grad, void *data)
{
	struct kdata *d = data;
	double x[6], gx[6], K;
	(void)n;
	from_unit(d->b, t, x);
	K = opt_kfun_eval(d->f, x, x + 3, grad ? gx : NULL, NULL);
	if (grad)
		for (int j = 0; j < 2; j++)
			for (int a = 0; a < 3; a++)
				grad[3 * j + a] = gx[3 * j + a] * (d->b->hi[j][a] - d->b->lo[j][a]);
	d->evals++;
	return K;
}

double opt_halton(int i, int k)
{
	static const int base[OPT_HALTON_DIMS] = { 2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53 };
	double f = 1, r = 0;
	for (int n = i + 1; n > 0; n /= base[k]) {
		f /= base[k];
		r += f * (n % base[k]);
	}
	return r;
}

enum ks_status opt_strut_K(const struct vehicle *v, int axle, const struct opt_monitor *mon,
		struct opt_k_result *out, struct ks_err *err)
{
	struct opt_kfun f;
	struct kdata d;
	const struct strut_box *b;
	double starts[1 + 64 + NSCREEN_STARTS][6], best[NSCREEN_STARTS], best_t[6], best_K = -1;
	double lb[6] = { 0, 0, 0, 0, 0, 0 }, ub[6] = { 1, 1, 1, 1, 1, 1 }, x[6];
	int nstart = 0, nbest = 0;
	enum ks_status st;
	nlopt_opt opt;
	const struct nlopt_fns *nl = nlopt_fns(err);

	if (!nl)
		return KS_EIO;
	if ((st = axle_setup(v, axle, &f, err)))
		return st;
	b = &v->box[axle];
	d.f = &f;
	d.b = b;
	d.evals = 0;

	/* the centre and the 64 corners of the box */
	for (int j = 0; j < 6; j++)
		starts[nstart][j] = 0.5;
	nstart++;
	for (int m = 0; m < 64; m++, nstart++)
		for (int j = 0; j < 6; j++)
			starts[nstart][j] = (m >> j) & 1;
	/* the best points of a quasi-random screening */
	for (int i = 0; i < NSCREEN; i++) {
		double t[6], K;
		int k;
		for (int j = 0; j < 6; j++)
			t[j] = opt_halton(i, j);
		K = k_objective(6, t, NULL, &d);
		if (nbest < NSCREEN_STARTS)
			k = nbest++;
		else if (K > best[nbest - 1])
			k = nbest - 1;
		else
			continue;
		/* insertion into the sorted list, largest first */
		for (; k > 0 && best[k - 1] < K; k--) {
			best[k] = best[k - 1];
			memcpy(starts[nstart + k], starts[nstart + k - 1], sizeof starts[0]);
		}
		best[k] = K;
		memcpy(starts[nstart + k], t, sizeof t);
	}
	nstart += nbest;

	opt = nl->create(NLOPT_LD_SLSQP, 6);
	if (!opt)
		return ks_fail(err, KS_ENOMEM, "out of memory for NLopt");
	nl->set_lower_bounds(opt, lb);
	nl->set_upper_bounds(opt, ub);
	nl->set_max_objective(opt, k_objective, &d);
	nl->set_xtol_abs1(opt, 1e-9);
	nl->set_ftol_rel(opt, 1e-13);
	nl->set_maxeval(opt, 500);
	for (int i = 0; i < nstart; i++) {
		double K;
		nlopt_result r;
		memcpy(x, starts[i], sizeof x);
		r = nl->optimize(opt, x, &K);
		if (r > 0 || r == NLOPT_ROUNDOFF_LIMITED) {
			/* the answer must lie in the box: clip round-off */
			for (int j = 0; j < 6; j++)
				x[j] = x[j] < 0 ? 0 : x[j] > 1 ? 1 : x[j];
			K = k_objective(6, x, NULL, &d);
			if (K > best_K) {
				best_K = K;
				memcpy(best_t, x, sizeof x);
			}
		}
		if (mon && mon->poll) {
			char what[64];
			snprintf(what, sizeof what, "%s axle, max K: local run %d of %d", ks_axle_names[axle], i + 1, nstart);
			if (mon->poll(mon->ctx, (i + 1.0) / nstart, what)) {
				nl->destroy(opt);
				return ks_fail(err, KS_EINTR, "%s axle: interrupted after %d evaluations", ks_axle_names[axle],
					d.evals);
			}
		}
	}
	nl->destroy(opt);
	if (best_K < 0)
		return ks_fail(err, KS_ENOCONV, "%s axle: NLopt found no optimum of K", ks_axle_names[axle]);
	from_unit(b, best_t, x);
	memset(out, 0, sizeof *out);
	fill_axle(&f, b, axle, &v->corner[ks_corner_at(axle, 0)], x, x + 3, &out->a);
	out->evaluations = d.evals;
	out->starts = nstart;
	return KS_OK;
}

/* ---- min roll: BOBYQA over the cornering equilibrium --------------------- */

#define ROLL_MAXEVAL 1500   /* per local run */
#define ROLL_PENALTY 1.0    /* rad: a configuration the solver cannot take */

struct rolldata {
	const struct vehicle *v;
	struct vehicle work;
	const int *use;
	int nvar;
	double ay;
	enum load_model model;
	struct cornering *c;
	const struct opt_monitor *mon;
	const struct nlopt_fns *nl;
	nlopt_opt opt;
	int evals, run, nruns, run_evals, stopped;
};

/* the vehicle with the mounts of the unit-cube point t */
static void roll_vehicle(struct rolldata *d, const double *t, struct vehicle *out)
{
	struct vehicle next = *d->v;
	int k = 0;
	for (int a = 0; a < KS_NAXLES; a++) {
		double x[6];
		if (!d->use[a])
			continue;
		from_unit(&d->v->box[a], t + 6 * k++, x);
		opt_apply(&next, a, x, x + 3, &next);
	}
	*out = next;
}

static enum ks_status roll_state(struct rolldata *d, const struct vehicle *v, struct opt_roll_state *s,
		struct ks_err *err)
{
	enum ks_status st = corn_solve(v, d->ay, d->model, d->c, err);
	d->evals++;
	if (st)
		return st;
	if (!d->c->converged)
		return ks_fail(err, KS_ENOCONV, "the cornering did not converge in %d iterations", d->c->iterations);
	s->roll = d->c->final.roll;
	s->pitch = d->c->final.pitch;
	v3_copy(d->c->final.cg, s->cg);
	for (int a = 0; a < KS_NAXLES; a++) {
		struct opt_kfun f;
		strut_joints(&v->corner[ks_corner_at(a, 0)], s->N1[a], s->N3[a]);
		if ((st = opt_kfun_init(&v->corner[ks_corner_at(a, 0)], &f, err)))
			return st;
		s->K[a] = opt_kfun_eval(&f, s->N1[a], s->N3[a], NULL, NULL);
	}
	return KS_OK;
}

static double roll_objective(unsigned n, const double *t, double *grad, void *data)
{
	struct rolldata *d = data;
	double r;
	(void)n;
	(void)grad; /* derivative-free */
	roll_vehicle(d, t, &d->work);
	r = corn_solve(&d->work, d->ay, d->model, d->c, NULL) || !d->c->converged ? ROLL_PENALTY
		: fabs(d->c->final.roll);
	d->evals++;
	d->run_evals++;
	if (d->mon && d->mon->poll) {
		char what[96];
		double frac = (d->run + fmin(1.0, (double)d->run_evals / (ROLL_MAXEVAL / 4))) / d->nruns;
		snprintf(what, sizeof what, "min roll: run %d of %d, %d cornering solves, roll %.3f deg",
			d->run + 1, d->nruns, d->evals, r * 180 / M_PI);
		if (d->mon->poll(d->mon->ctx, fmin(frac, 1.0), what)) {
			d->stopped = 1;
			d->nl->force_stop(d->opt);
		}
	}
	return r;
}

enum ks_status opt_strut_roll(const struct vehicle *v, const int use[KS_NAXLES], double ay,
		enum load_model model, const struct opt_monitor *mon, struct opt_roll_result *out,
		struct ks_err *err)
{
	struct rolldata d;
	struct opt_k_result kr[KS_NAXLES];
	struct vehicle vmax;
	double t0[2][12], lb[12], ub[12], step[12], best_t[12], best_r = INFINITY, x[12];
	int nvar = 0, k = 0;
	enum ks_status st;

	memset(out, 0, sizeof *out);
	memset(&d, 0, sizeof d);
	if (!isfinite(ay))
		return ks_fail(err, KS_EINPUT, "min roll: AY must be a finite number");
	for (int a = 0; a < KS_NAXLES; a++) {
		out->use[a] = use[a] != 0;
		nvar += 6 * out->use[a];
	}
	if (!nvar)
		return ks_fail(err, KS_EINPUT, "min roll: no axle chosen");
	if (!(d.nl = nlopt_fns(err)))
		return KS_EIO;
	out->ay = ay;
	out->model = model;

	/* the max-K optimum of each axle: a start, and the comparison */
	vmax = *v;
	for (int a = 0; a < KS_NAXLES; a++) {
		if (!out->use[a])
			continue;
		if ((st = opt_strut_K(v, a, NULL, &kr[a], err)))
			return st;
		out->evaluations_K += kr[a].evaluations;
		opt_apply(&vmax, a, kr[a].a.N1, kr[a].a.N3, &vmax);
		to_unit(&v->box[a], kr[a].a.N1, kr[a].a.N3, t0[0] + 6 * k);
		to_unit(&v->box[a], kr[a].a.N1_before, kr[a].a.N3_before, t0[1] + 6 * k);
		k++;
	}

	d.v = v;
	d.use = out->use;
	d.nvar = nvar;
	d.ay = ay;
	d.model = model;
	d.mon = mon;
	d.nruns = 2;
	d.c = malloc(sizeof *d.c);
	if (!d.c)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	if ((st = roll_state(&d, v, &out->before, err))) {
		free(d.c);
		ks_err_prefix(err, "min roll: the cornering at AY = %g m/s^2 with the current mounts", ay);
		return st;
	}
	if ((st = roll_state(&d, &vmax, &out->max_K, err))) {
		free(d.c);
		ks_err_prefix(err, "min roll: the cornering at AY = %g m/s^2 with the max-K mounts", ay);
		return st;
	}

	d.opt = d.nl->create(NLOPT_LN_BOBYQA, (unsigned)nvar);
	if (!d.opt) {
		free(d.c);
		return ks_fail(err, KS_ENOMEM, "out of memory for NLopt");
	}
	for (int j = 0; j < nvar; j++) {
		lb[j] = 0;
		ub[j] = 1;
		step[j] = 0.05;
	}
	d.nl->set_lower_bounds(d.opt, lb);
	d.nl->set_upper_bounds(d.opt, ub);
	d.nl->set_min_objective(d.opt, roll_objective, &d);
	d.nl->set_initial_step(d.opt, step);
	d.nl->set_xtol_abs1(d.opt, 1e-6);
	d.nl->set_ftol_abs(d.opt, 1e-12);
	d.nl->set_maxeval(d.opt, ROLL_MAXEVAL);
	/* from the max-K optimum, then from the current mounts */
	for (d.run = 0; d.run < d.nruns; d.run++) {
		double r;
		nlopt_result res;
		memcpy(x, t0[d.run], sizeof x);
		d.run_evals = 0;
		res = d.nl->optimize(d.opt, x, &r);
		if (d.stopped) {
			int n = d.evals;
			d.nl->destroy(d.opt);
			free(d.c);
			return ks_fail(err, KS_EINTR, "min roll: interrupted after %d cornering solves", n);
		}
		if ((res > 0 || res == NLOPT_ROUNDOFF_LIMITED) && r < best_r) {
			best_r = r;
			memcpy(best_t, x, sizeof x);
		}
	}
	d.nl->destroy(d.opt);
	/* never worse than the max-K optimum */
	if (!(best_r <= fabs(out->max_K.roll)))
		memcpy(best_t, t0[0], sizeof best_t);
	roll_vehicle(&d, best_t, &d.work);
	if ((st = roll_state(&d, &d.work, &out->best, err))) {
		free(d.c);
		ks_err_prefix(err, "min roll: the cornering at AY = %g m/s^2 with the min-roll mounts", ay);
		return st;
	}
	free(d.c);
	for (int a = 0; a < KS_NAXLES; a++) {
		struct opt_kfun f;
		if (!out->use[a])
			continue;
		if ((st = axle_setup(v, a, &f, err)))
			return st;
		fill_axle(&f, &v->box[a], a, &v->corner[ks_corner_at(a, 0)], out->best.N1[a], out->best.N3[a], &out->a[a]);
	}
	out->evaluations = d.evals;
	return KS_OK;
}
