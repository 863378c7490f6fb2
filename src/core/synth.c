/* synth.c - hardpoint synthesis through NLopt (see synth.h for the
 * variables, the objective and the search). */
#include "synth.h"

#include "nlopt_loader.h"
#include "optimize.h"
#include "parallel.h"
#include "steering.h"
#include "synth_grad.h"
#include "travel.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG_OF_RAD (180.0 / M_PI)

#define NSLOTS (SYNTH_MAXTARGETS + SYNTH_MAXKEEPS)
#define NCOORDS (SYNTH_MAXVARS * SYNTH_MAXCOUPLED)
#define FAILED_F 1e12        /* the objective where the moved vehicle cannot be solved */
#define RUN_MAXEVAL 400      /* evaluations of F per local run */
#define DEFAULT_STARTS 5     /* local runs at most: the coordinates as they are and 4 screened points */
#define NSCREEN_PER_VAR 12   /* screening points per variable (16 .. 96) */

double synth_unit_scale(const char *unit)
{
	static const struct { const char *u; double s; } t[] = {
		{ "deg/mm", 1e-3 }, { "mm", 1 }, { "deg", 0.1 }, { "N/mm", 1 }, { "deg/g", 0.1 }, { "%", 1 },
		{ "N", 10 }, { "N m/deg", 10 }, { "deg/deg", 0.01 }, { "Hz", 0.01 },
	};
	if (!unit)
		return 0.01; /* a ratio */
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
		if (!strcmp(unit, t[i].u))
			return t[i].s;
	return 1;
}

/* the axle a quantity belongs to (a corner's, or an axle's own), or -1 */
static int qty_axle(const struct qty_def *q)
{
	int axle_q = q->kind == QK_RC_HEIGHT || q->kind == QK_ANTI_BRAKING || q->kind == QK_ANTI_TRACTION;
	if (q->corner < 0)
		return -1;
	return axle_q ? q->corner : ks_axle_of(q->corner);
}

int synth_along(int qi, enum synth_over over)
{
	const struct qty_def *q = &qty_table[qi];
	switch (over) {
	case SYNTH_TRAVEL:
	case SYNTH_STEER:
		switch (q->kind) {
		case QK_CAMBER_GAIN: case QK_BUMP_STEER: case QK_CASTER: case QK_KPI: case QK_SCRUB:
		case QK_CAMBER: case QK_TOE: case QK_RC_HEIGHT: case QK_ROLL_STEER: case QK_ROLL_CAMBER:
		case QK_K: case QK_RATIO:
			return 1;
		case QK_ANTI_BRAKING: case QK_ANTI_TRACTION:
			return over == SYNTH_TRAVEL;
		default:
			return 0;
		}
	case SYNTH_AY:
		return q->source == QTY_CORNER || q->source == QTY_LINEAR;
	default:
		return 0;
	}
}

enum ks_status synth_check(const struct synth_problem *p, struct ks_err *err)
{
	if (p->nvar < 1 || p->nvar > SYNTH_MAXVARS)
		return ks_fail(err, KS_EINPUT, "points: between 1 and %d coordinates to move", SYNTH_MAXVARS);
	if (p->ntarget < 1 || p->ntarget > SYNTH_MAXTARGETS)
		return ks_fail(err, KS_EINPUT, "targets: between 1 and %d", SYNTH_MAXTARGETS);
	if (p->nkeep < 0 || p->nkeep > SYNTH_MAXKEEPS)
		return ks_fail(err, KS_EINPUT, "keep: at most %d", SYNTH_MAXKEEPS);
	for (int j = 0; j < p->nvar; j++) {
		const struct synth_var *x = &p->var[j];
		if (x->nc < 1 || x->nc > SYNTH_MAXCOUPLED)
			return ks_fail(err, KS_EINPUT, "points: variable %d moves %d coordinates (1 to %d)", j + 1, x->nc,
				SYNTH_MAXCOUPLED);
		if (!(isfinite(x->lo) && isfinite(x->hi) && x->lo <= x->hi))
			return ks_fail(err, KS_EINPUT, "points: variable %d: its box [%g, %g] is empty", j + 1, x->lo, x->hi);
	}
	for (int i = 0; i < p->ntarget + p->nkeep; i++) {
		const struct synth_target *t = i < p->ntarget ? &p->target[i] : &p->keep[i - p->ntarget];
		if (t->q < 0 || t->q >= qty_count)
			return ks_fail(err, KS_EINPUT, "no such quantity (%d)", t->q);
		if (!isfinite(t->value) || !(t->band >= 0) || !isfinite(t->band) || !(t->weight > 0) ||
				!isfinite(t->weight))
			return ks_fail(err, KS_EINPUT, "%s: the value, band and weight must be finite (weight > 0, band >= 0)",
				qty_table[t->q].name);
	}
	if (p->over != SYNTH_DESIGN && (p->nsteps < 1 || p->nsteps > SYNTH_MAXSTEPS))
		return ks_fail(err, KS_EINPUT, "the range: between 1 and %d values", SYNTH_MAXSTEPS);
	for (int k = 0; p->over != SYNTH_DESIGN && k < p->nsteps; k++)
		if (!isfinite(p->at[k]))
			return ks_fail(err, KS_EINPUT, "the range: its values must be finite");
	return KS_OK;
}

/* ---- one evaluation: the moved vehicle's quantities ------------------------- */

/* a quantity of a target (slot < ntarget) or of a keep */
struct slot {
	int q;
	int along;           /* its values are the range's (else one, at the design position) */
	int independent;     /* none of the coordinates can move it (synth_grad.h): its gradient is 0 */
	int n_exact, n_fd;   /* gradients taken exactly, by differences */
	int n;               /* its values: nsteps or 1 */
	double scale;
	const struct synth_target *t;
};

struct solver {
	const struct synth_problem *p;
	const struct nlopt_fns *nl;
	struct slot slot[NSLOTS];
	int nslots, nvals;   /* the values of all slots, in slot order */
	int off[NSLOTS];     /* slot s's first value */
	struct study_coord coord[NCOORDS];
	int ncoord, var_of[NCOORDS];
	int axles[KS_NAXLES]; /* an axle that the range moves a quantity of */
	/* the workers' own vehicles and cornering buffers */
	int nthreads;
	struct vehicle *vv;
	struct cornering *corn;
	/* the last point evaluated: its values and their derivatives */
	double last[SYNTH_MAXVARS];
	int have_last, have_grad, last_ok;
	double *val;         /* nvals */
	double *jac;         /* nvals x nvar */
	double *fd;          /* the differences' values: 2 nvar x nvals */
	int *fd_ok;
	int fd_var[2 * SYNTH_MAXVARS], nfd; /* the differences' jobs: the variables differenced */
	struct vehicle *gv;  /* the moved vehicle of the exact derivatives */
	/* the search */
	nlopt_opt opt;
	const struct opt_monitor *mon;
	int evals, run, nruns, run_evals, stopped;
	double best_F, best_d[SYNTH_MAXVARS];
	int have_best;
};

double synth_row_value(int qi, const struct geo_corner *c, const struct geo_axle *ax, const struct anti_axle *anti)
{
	const struct qty_def *q = &qty_table[qi];
	const struct geo_corner *g = q->corner >= 0 ? &c[ks_is_right(q->corner)] : NULL;
	switch (q->kind) {
	case QK_CAMBER_GAIN: return g->camber_gain * DEG_OF_RAD;
	case QK_BUMP_STEER: return g->bump_steer * DEG_OF_RAD;
	case QK_CASTER: return g->caster * DEG_OF_RAD;
	case QK_KPI: return g->kpi * DEG_OF_RAD;
	case QK_SCRUB: return g->scrub;
	case QK_CAMBER: return g->camber * DEG_OF_RAD;
	case QK_TOE: return g->toe * DEG_OF_RAD;
	case QK_K: return g->K;
	case QK_RATIO: return g->motion_ratio;
	case QK_RC_HEIGHT: return ax->rc_height;
	case QK_ROLL_STEER: return ax->roll_steer[ks_is_right(q->corner)];
	case QK_ROLL_CAMBER: return ax->roll_camber[ks_is_right(q->corner)];
	case QK_ANTI_BRAKING: return anti ? anti->braking_pct : NAN;
	case QK_ANTI_TRACTION: return anti ? anti->traction_pct : NAN;
	default: return NAN;
	}
}

struct row_ctx {
	const struct solver *S;
	int axle, k;
	double *val;
};

static void store_row(struct row_ctx *r, const struct geo_corner c[2], const struct geo_axle *ax,
		const struct anti_axle *anti)
{
	const struct solver *S = r->S;
	for (int s = 0; s < S->nslots; s++) {
		if (S->slot[s].along && qty_axle(&qty_table[S->slot[s].q]) == r->axle)
			r->val[S->off[s] + r->k] = synth_row_value(S->slot[s].q, c, ax, anti);
	}
	r->k++;
}

static int travel_row(void *ctx, const struct travel_row *row)
{
	store_row(ctx, row->c, &row->axle, row->anti_ok ? &row->anti : NULL);
	return 0;
}

static int steer_row(void *ctx, const struct steer_row *row)
{
	store_row(ctx, row->c, &row->axle, NULL);
	return 0;
}

/* the values of every slot with the offsets d, on worker w's buffers */
static enum ks_status evaluate(const struct solver *S, int w, const double *d, double *val, struct ks_err *err)
{
	const struct synth_problem *p = S->p;
	struct vehicle *vv = &S->vv[w];
	double delta[NCOORDS], out[NSLOTS];
	int idx[NSLOTS], n = 0;
	enum ks_status st;

	for (int i = 0; i < S->ncoord; i++)
		delta[i] = d[S->var_of[i]];
	study_move(p->v, S->coord, delta, S->ncoord, vv);
	/* the quantities at the design position, in one call (their solves shared) */
	for (int s = 0; s < S->nslots; s++)
		if (!S->slot[s].along)
			idx[n++] = S->slot[s].q;
	if (n && (st = qty_eval(vv, &p->qc, idx, n, out, &S->corn[w], err)))
		return st;
	n = 0;
	for (int s = 0; s < S->nslots; s++)
		if (!S->slot[s].along)
			val[S->off[s]] = out[n++];
	/* along the range */
	if (p->over == SYNTH_AY) {
		for (int k = 0; k < p->nsteps; k++) {
			struct qty_case qc = p->qc;
			qc.ay = p->at[k];
			n = 0;
			for (int s = 0; s < S->nslots; s++)
				if (S->slot[s].along)
					idx[n++] = S->slot[s].q;
			if (!n)
				break;
			if ((st = qty_eval(vv, &qc, idx, n, out, &S->corn[w], err))) {
				ks_err_prefix(err, "at AY = %g m/s^2", p->at[k]);
				return st;
			}
			n = 0;
			for (int s = 0; s < S->nslots; s++)
				if (S->slot[s].along)
					val[S->off[s] + k] = out[n++];
		}
	} else if (p->over == SYNTH_TRAVEL || p->over == SYNTH_STEER) {
		for (int a = 0; a < KS_NAXLES; a++) {
			struct row_ctx rc = { S, a, 0, val };
			struct geo_sweep gs;
			if (!S->axles[a])
				continue;
			st = p->over == SYNTH_TRAVEL
				? travel_sweep(vv, ks_corner_at(a, 0), TRAVEL_BUMP, p->nsteps, p->at, travel_row, &rc, &gs, err)
				: steer_sweep(vv, a, p->nsteps, p->at, steer_row, &rc, &gs, err);
			if (st)
				return st;
			if (gs.stopped || rc.k < p->nsteps)
				return ks_fail(err, KS_ECLOSE, "%s", gs.note[0] ? gs.note : "the range is beyond the linkage's reach");
		}
	}
	for (int i = 0; i < S->nvals; i++)
		if (!isfinite(val[i]))
			return ks_fail(err, KS_ESINGULAR, "not a finite number");
	return KS_OK;
}

/* a target's deviation from its value (band), v a value of it */
static double deviation(const struct synth_target *t, double v)
{
	if (v > t->value + t->band)
		return v - (t->value + t->band);
	if (v < t->value - t->band)
		return v - (t->value - t->band);
	return 0;
}

/* a keep's value as a constraint: <= 0 when it holds */
static double keep_g(const struct synth_target *t, double v)
{
	return t->goal == SYNTH_GE ? t->value - v : v - t->value;
}

/* ---- the differences, on every core ----------------------------------------- */

struct fd_ctx {
	struct solver *S;
};

static void fd_job(void *ctx, int i, int w)
{
	struct solver *S = ((struct fd_ctx *)ctx)->S;
	double d[SYNTH_MAXVARS];
	struct ks_err e;
	memcpy(d, S->last, sizeof d);
	d[S->fd_var[i / 2]] += i % 2 ? -SYNTH_FD_STEP : SYNTH_FD_STEP;
	S->fd_ok[i] = evaluate(S, w, d, S->fd + (size_t)i * S->nvals, &e) == KS_OK;
}

/* The derivatives of the values at the last point: exact where synth_grad
 * has them (the design position's quantities), 0 for a quantity that none
 * of the coordinates can move, else central differences of the closure,
 * for the variables that such a quantity can depend on. */
static void gradients(struct solver *S)
{
	const struct synth_problem *p = S->p;
	const int nv = p->nvar;
	int idx[NSLOTS], slot_of[NSLOTS], n = 0, ok[NSLOTS], exact[NSLOTS] = { 0 }, need[SYNTH_MAXVARS] = { 0 };
	double g[NSLOTS * SYNTH_MAXVARS];

	memset(S->jac, 0, sizeof *S->jac * (size_t)S->nvals * (size_t)nv);
	for (int s = 0; s < S->nslots; s++)
		if (!S->slot[s].along && !S->slot[s].independent) {
			slot_of[n] = s;
			idx[n++] = S->slot[s].q;
		}
	if (n) {
		double delta[NCOORDS];
		for (int i = 0; i < S->ncoord; i++)
			delta[i] = S->last[S->var_of[i]];
		study_move(p->v, S->coord, delta, S->ncoord, S->gv);
		sgrad_eval(S->gv, S->coord, S->var_of, S->ncoord, nv, idx, n, g, ok);
		for (int k = 0; k < n; k++) {
			int s = slot_of[k];
			if (!(exact[s] = ok[k]))
				continue;
			memcpy(S->jac + (size_t)S->off[s] * nv, g + (size_t)k * nv, sizeof *g * (size_t)nv);
			S->slot[s].n_exact++;
		}
	}
	/* the variables a quantity without exact derivatives may depend on */
	for (int s = 0; s < S->nslots; s++) {
		if (exact[s] || S->slot[s].independent)
			continue;
		S->slot[s].n_fd++;
		for (int j = 0; j < nv; j++) {
			struct study_coord c[SYNTH_MAXCOUPLED];
			int m = 0;
			for (int i = 0; i < S->ncoord; i++)
				if (S->var_of[i] == j)
					c[m++] = S->coord[i];
			need[j] |= sgrad_depends(S->slot[s].q, c, m);
		}
	}
	S->nfd = 0;
	for (int j = 0; j < nv; j++)
		if (need[j])
			S->fd_var[S->nfd++] = j;
	if (S->nfd) {
		struct fd_ctx c = { S };
		struct par_run r = { 2 * S->nfd, S->nthreads, 1, fd_job, &c, NULL, NULL };
		if (r.nthreads < 2 || par_run(&r) < 0) {
			for (int i = 0; i < 2 * S->nfd; i++)
				fd_job(&c, i, 0);
		}
		S->evals += 2 * S->nfd;
		for (int f = 0; f < S->nfd; f++) {
			int j = S->fd_var[f], ok2 = S->fd_ok[2 * f] && S->fd_ok[2 * f + 1];
			const double *vp = S->fd + (size_t)(2 * f) * S->nvals, *vm = vp + S->nvals;
			for (int s = 0; s < S->nslots; s++) {
				if (exact[s] || S->slot[s].independent)
					continue;
				for (int k = 0; k < S->slot[s].n; k++) {
					int i = S->off[s] + k;
					S->jac[(size_t)i * nv + j] = ok2 ? (vp[i] - vm[i]) / (2 * SYNTH_FD_STEP) : 0;
				}
			}
		}
	}
}

/* the values at d (and their derivatives when grad), once per point */
static int ensure(struct solver *S, const double *d, int grad)
{
	const int nv = S->p->nvar;
	struct ks_err e;
	if (!(S->have_last && !memcmp(S->last, d, sizeof(double) * (size_t)nv))) {
		memcpy(S->last, d, sizeof(double) * (size_t)nv);
		S->have_last = 1;
		S->have_grad = 0;
		S->last_ok = evaluate(S, 0, d, S->val, &e) == KS_OK;
		S->evals++;
	}
	if (grad && !S->have_grad && S->last_ok) {
		gradients(S);
		S->have_grad = 1;
	}
	return S->last_ok;
}

/* F at the values of the last point, its gradient into grad (may be NULL) */
static double objective_of(const struct solver *S, double *grad)
{
	const int nv = S->p->nvar;
	double F = 0;
	if (grad)
		memset(grad, 0, sizeof(double) * (size_t)nv);
	for (int s = 0; s < S->p->ntarget; s++) {
		const struct slot *sl = &S->slot[s];
		double c = sl->t->weight / (sl->n * sl->scale * sl->scale);
		for (int k = 0; k < sl->n; k++) {
			int i = S->off[s] + k;
			double e = deviation(sl->t, S->val[i]);
			F += c * e * e;
			if (grad && e != 0)
				for (int j = 0; j < nv; j++)
					grad[j] += 2 * c * e * S->jac[(size_t)i * nv + j];
		}
	}
	return F;
}

/* the keeps hold at the last point (to a millionth of their unit's tolerance) */
static int feasible(const struct solver *S)
{
	for (int s = S->p->ntarget; s < S->nslots; s++)
		for (int k = 0; k < S->slot[s].n; k++)
			if (keep_g(S->slot[s].t, S->val[S->off[s] + k]) > 1e-6 * S->slot[s].scale)
				return 0;
	return 1;
}

static double norm2(const double *d, int n)
{
	double x = 0;
	for (int j = 0; j < n; j++)
		x += d[j] * d[j];
	return x;
}

/* d is better than the best so far: a lower objective (of equal ones, to
 * round-off, the smaller move) */
static void note_best(struct solver *S, const double *d, double F)
{
	const int nv = S->p->nvar;
	double tie = 1e-14 + 1e-9 * fabs(S->best_F);
	if (!S->have_best || F < S->best_F - tie ||
			(fabs(F - S->best_F) <= tie && norm2(d, nv) < norm2(S->best_d, nv))) {
		S->best_F = F;
		memcpy(S->best_d, d, sizeof(double) * (size_t)nv);
		S->have_best = 1;
	}
}

static void poll(struct solver *S, double F)
{
	char what[128];
	double frac;
	if (!S->mon || !S->mon->poll || S->stopped)
		return;
	frac = (S->run + fmin(1.0, S->run_evals / 40.0)) / S->nruns;
	snprintf(what, sizeof what, "local run %d of %d, %d solves, objective %.3g", S->run + 1, S->nruns, S->evals, F);
	if (S->mon->poll(S->mon->ctx, fmin(frac, 1.0), what)) {
		S->stopped = 1;
		if (S->opt)
			S->nl->force_stop(S->opt);
	}
}

static double f_nlopt(unsigned n, const double *d, double *grad, void *data)
{
	struct solver *S = data;
	double F;
	(void)n;
	if (!ensure(S, d, grad != NULL)) {
		if (grad)
			memset(grad, 0, sizeof(double) * (size_t)S->p->nvar);
		F = FAILED_F;
	} else {
		F = objective_of(S, grad);
		if (feasible(S))
			note_best(S, d, F);
	}
	S->run_evals++;
	poll(S, F);
	return F;
}

struct cons {
	struct solver *S;
	int s, k;
};

static double g_nlopt(unsigned n, const double *d, double *grad, void *data)
{
	const struct cons *c = data;
	struct solver *S = c->S;
	const struct slot *sl = &S->slot[c->s];
	int i = S->off[c->s] + c->k, nv = (int)n;
	if (!ensure(S, d, grad != NULL)) {
		if (grad)
			memset(grad, 0, sizeof(double) * n);
		return 1; /* violated: the vehicle cannot be solved here */
	}
	if (grad)
		for (int j = 0; j < nv; j++)
			grad[j] = (sl->t->goal == SYNTH_GE ? -1 : 1) * S->jac[(size_t)i * nv + j] / sl->scale;
	return keep_g(sl->t, S->val[i]) / sl->scale;
}

/* the curves of the last point into after (or before) */
static void fill_curves(const struct solver *S, struct synth_result *out, int after)
{
	for (int s = 0; s < S->nslots; s++) {
		const struct slot *sl = &S->slot[s];
		int keep = s >= S->p->ntarget;
		struct synth_curve *c = keep ? &out->keep[s - S->p->ntarget] : &out->target[s];
		double ss = 0, worst = 0;
		c->nsteps = sl->n;
		for (int k = 0; k < sl->n; k++) {
			double v = S->val[S->off[s] + k], e = keep ? fmax(0, keep_g(sl->t, v)) : deviation(sl->t, v);
			(after ? c->after : c->before)[k] = v;
			ss += e * e;
			worst = fmax(worst, fabs(e));
		}
		if (after) {
			c->rms_after = sqrt(ss / sl->n);
			c->worst_after = worst;
			c->met = keep ? worst <= 1e-6 * sl->scale : worst <= SYNTH_MET * sl->scale;
		} else {
			c->rms_before = sqrt(ss / sl->n);
			c->worst_before = worst;
		}
	}
}

static void solver_free(struct solver *S)
{
	free(S->vv);
	free(S->corn);
	free(S->val);
	free(S->jac);
	free(S->fd);
	free(S->fd_ok);
	free(S->gv);
}

enum ks_status synth_solve(const struct synth_problem *p, const struct opt_monitor *mon,
		struct synth_result *out, struct ks_err *err)
{
	struct solver *S;
	struct cons cons[SYNTH_MAXKEEPS * SYNTH_MAXSTEPS];
	double lb[SYNTH_MAXVARS], ub[SYNTH_MAXVARS], d[SYNTH_MAXVARS], zero[SYNTH_MAXVARS] = { 0 };
	int nv = p->nvar, ncons = 0, nscreen, nstarts;
	double (*starts)[SYNTH_MAXVARS];
	enum ks_status st;

	memset(out, 0, sizeof *out);
	if ((st = synth_check(p, err)))
		return st;
	if (!(S = calloc(1, sizeof *S)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	S->p = p;
	S->mon = mon;
	if (!(S->nl = nlopt_fns(err))) {
		free(S);
		return KS_EIO;
	}
	/* the slots: the targets, then the keeps */
	for (int s = 0; s < p->ntarget + p->nkeep; s++) {
		struct slot *sl = &S->slot[s];
		sl->t = s < p->ntarget ? &p->target[s] : &p->keep[s - p->ntarget];
		sl->q = sl->t->q;
		sl->along = p->over != SYNTH_DESIGN && synth_along(sl->q, p->over);
		sl->n = sl->along ? p->nsteps : 1;
		sl->scale = synth_unit_scale(qty_table[sl->q].unit);
		S->off[s] = S->nvals;
		S->nvals += sl->n;
		sl->independent = 1;
		for (int j = 0; j < nv; j++)
			sl->independent &= !sgrad_depends(sl->q, p->var[j].c, p->var[j].nc);
		if (sl->along && p->over != SYNTH_AY)
			S->axles[qty_axle(&qty_table[sl->q])] = 1;
	}
	S->nslots = p->ntarget + p->nkeep;
	for (int j = 0; j < nv; j++)
		for (int c = 0; c < p->var[j].nc; c++) {
			S->coord[S->ncoord] = p->var[j].c[c];
			S->var_of[S->ncoord++] = j;
		}
	S->nthreads = par_online() < 2 * nv ? par_online() : 2 * nv;
	if (S->nthreads > 8)
		S->nthreads = 8;
	S->vv = malloc(sizeof *S->vv * (size_t)S->nthreads);
	S->corn = malloc(sizeof *S->corn * (size_t)S->nthreads);
	S->val = malloc(sizeof *S->val * (size_t)S->nvals);
	S->jac = malloc(sizeof *S->jac * (size_t)S->nvals * (size_t)nv);
	S->fd = malloc(sizeof *S->fd * (size_t)S->nvals * 2 * (size_t)nv);
	S->fd_ok = malloc(sizeof *S->fd_ok * 2 * (size_t)nv);
	S->gv = malloc(sizeof *S->gv);
	nscreen = NSCREEN_PER_VAR * nv < 16 ? 16 : NSCREEN_PER_VAR * nv;
	starts = malloc(sizeof *starts * (size_t)(nscreen + 1));
	if (!S->vv || !S->corn || !S->val || !S->jac || !S->fd || !S->fd_ok || !S->gv || !starts) {
		free(starts);
		solver_free(S);
		free(S);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}

	/* before: the model as it is (a failure here is the call's) */
	if ((st = evaluate(S, 0, zero, S->val, err))) {
		ks_err_prefix(err, "the model as it is");
		free(starts);
		solver_free(S);
		free(S);
		return st;
	}
	S->evals++;
	fill_curves(S, out, 0);
	memcpy(S->last, zero, sizeof zero); /* (the values of the point evaluated last) */
	S->have_last = S->last_ok = 1;
	out->F_before = objective_of(S, NULL);

	for (int j = 0; j < nv; j++) {
		lb[j] = p->var[j].lo;
		ub[j] = p->var[j].hi;
	}
	S->opt = S->nl->create(NLOPT_LD_SLSQP, (unsigned)nv);
	if (!S->opt) {
		free(starts);
		solver_free(S);
		free(S);
		return ks_fail(err, KS_ENOMEM, "out of memory for NLopt");
	}
	S->nl->set_lower_bounds(S->opt, lb);
	S->nl->set_upper_bounds(S->opt, ub);
	S->nl->set_min_objective(S->opt, f_nlopt, S);
	S->nl->set_xtol_abs1(S->opt, 1e-6);
	S->nl->set_ftol_rel(S->opt, 1e-10);
	S->nl->set_ftol_abs(S->opt, 1e-24);
	S->nl->set_maxeval(S->opt, RUN_MAXEVAL);
	for (int s = p->ntarget; s < S->nslots; s++)
		for (int k = 0; k < S->slot[s].n; k++) {
			cons[ncons] = (struct cons){ S, s, k };
			S->nl->add_inequality_constraint(S->opt, g_nlopt, &cons[ncons++], 1e-9);
		}

	/* the first start: the coordinates as they are (clipped into the box) */
	nstarts = p->maxstarts > 0 ? p->maxstarts : DEFAULT_STARTS;
	S->nruns = nstarts;
	for (int j = 0; j < nv; j++)
		starts[0][j] = fmin(fmax(0, lb[j]), ub[j]);
	/* no target that any coordinate can move, the boxes hold the points as
	 * they are and so do the keeps: the points stay */
	{
		int all_ind = !memcmp(starts[0], zero, sizeof(double) * (size_t)nv);
		for (int s = 0; s < p->ntarget; s++)
			all_ind &= S->slot[s].independent;
		if (all_ind && feasible(S)) {
			note_best(S, starts[0], out->F_before);
			nstarts = 0;
		}
	}
	for (S->run = 0; S->run < nstarts && !S->stopped; S->run++) {
		double F;
		memcpy(d, starts[S->run], sizeof d);
		S->run_evals = 0;
		S->nl->optimize(S->opt, d, &F);
		out->starts++;
		if (S->stopped)
			break;
		/* the optimum itself, clipped into the box against round-off */
		for (int j = 0; j < nv; j++)
			d[j] = fmin(fmax(d[j], lb[j]), ub[j]);
		if (ensure(S, d, 0) && feasible(S))
			note_best(S, d, objective_of(S, NULL));
		if (S->run == 0) {
			/* every target met from the coordinates as they are: the nearest solution */
			if (S->have_best) {
				ensure(S, S->best_d, 0);
				fill_curves(S, out, 1);
				int met = 1;
				for (int s = 0; s < p->ntarget; s++)
					met &= out->target[s].met || S->slot[s].independent; /* (no move meets those) */
				if (met)
					break;
			}
			/* else screen the box for the other starts */
			{
				double Fs[nscreen];
				int order[nscreen], m = 0;
				for (int i = 0; i < nscreen && !S->stopped; i++) {
					double t[SYNTH_MAXVARS];
					for (int j = 0; j < nv; j++)
						t[j] = lb[j] + opt_halton(i, j) * (ub[j] - lb[j]);
					Fs[i] = f_nlopt((unsigned)nv, t, NULL, S);
					if (!feasible(S))
						Fs[i] += FAILED_F;
					memcpy(starts[1 + i], t, sizeof t);
					order[m++] = i;
				}
				if (S->stopped)
					break;
				/* the best screened points, in order */
				for (int a = 1; a < m; a++)
					for (int b = a; b > 0 && Fs[order[b]] < Fs[order[b - 1]]; b--) {
						int x = order[b];
						order[b] = order[b - 1];
						order[b - 1] = x;
					}
				{
					double (*tmp)[SYNTH_MAXVARS] = malloc(sizeof *tmp * (size_t)m);
					if (tmp) {
						for (int i = 0; i < m; i++)
							memcpy(tmp[i], starts[1 + order[i]], sizeof tmp[i]);
						memcpy(starts + 1, tmp, sizeof *tmp * (size_t)m);
						free(tmp);
					}
				}
				if (nstarts > 1 + m)
					nstarts = 1 + m;
				S->nruns = nstarts;
			}
		}
	}
	S->nl->destroy(S->opt);
	S->opt = NULL;
	out->stopped = S->stopped;
	out->evaluations = S->evals;
	if (!S->have_best) {
		int stopped = S->stopped;
		free(starts);
		solver_free(S);
		free(S);
		return stopped ? ks_fail(err, KS_EINTR, "interrupted before a point that keeps the constraints")
			: ks_fail(err, KS_ENOCONV, "no point in the boxes keeps the constraints");
	}
	/* the optimum: on its box a coordinate is the bound itself */
	memcpy(d, S->best_d, sizeof d);
	for (int j = 0; j < nv; j++) {
		double tol = 1e-6 * (1 + fabs(d[j]));
		out->on_bound[j] = fabs(d[j] - lb[j]) <= tol ? -1 : fabs(d[j] - ub[j]) <= tol ? 1 : 0;
		if (out->on_bound[j])
			d[j] = out->on_bound[j] < 0 ? lb[j] : ub[j];
		out->d[j] = d[j];
	}
	S->have_last = 0;
	ensure(S, d, 0);
	out->F_after = objective_of(S, NULL);
	fill_curves(S, out, 1);
	out->all_met = 1;
	for (int s = 0; s < p->ntarget; s++)
		out->all_met &= out->target[s].met;
	for (int s = 0; s < p->ntarget; s++) {
		out->independent[s] = (signed char)S->slot[s].independent;
		out->exact_grads[s] = S->slot[s].n_exact;
		out->fd_grads[s] = S->slot[s].n_fd;
	}
	out->keeps_hold = 1;
	for (int s = 0; s < p->nkeep; s++)
		out->keeps_hold &= out->keep[s].met;
	out->evaluations = S->evals;
	{
		double delta[NCOORDS];
		for (int i = 0; i < S->ncoord; i++)
			delta[i] = d[S->var_of[i]];
		st = study_apply(p->v, S->coord, delta, S->ncoord, &out->after, err);
	}
	free(starts);
	solver_free(S);
	free(S);
	return st;
}
