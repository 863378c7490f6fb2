/* ay_sweep.c - steady load cases against the accelerations, the rows of
 * sweep ay, sweep ax and of the load-case charts, and the current AY and AX of
 * the commands that take one (see ay_sweep.h). */
#include "ay_sweep.h"
#include "link_forces.h"
#include "parallel.h"
#include "sweep_harness.h"
#include "range.h"
#include "roll_report.h"
#include "wheel_loads.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const force_key[KS_NCORNERS] = { "force_FL_N", "force_FR_N", "force_RL_N", "force_RR_N" };
static const char *const force_label[KS_NCORNERS] = { "strut force FL", "strut force FR",
	"strut force RL", "strut force RR" };
static const char *const wheel_key[KS_NCORNERS] = { "load_FL_N", "load_FR_N", "load_RL_N", "load_RR_N" };
static const char *const wheel_label[KS_NCORNERS] = { "wheel load FL", "wheel load FR", "wheel load RL",
	"wheel load RR" };

double ay_current(const struct session *s, const struct cmd_args *a)
{
	/* (a load case of braking or traction alone, AY 0 and AX not: the cornering quantities are not its) */
	return args_has(a, A_AY) ? args_num(a, A_AY, 0)
		: s->cornering && !(s->cornering->ay == 0 && s->cornering->ax != 0) ? s->cornering->ay : AY_DEFAULT;
}

double ax_current(const struct session *s, const struct cmd_args *a)
{
	return args_has(a, A_AX) ? args_num(a, A_AX, 0) : s->cornering && s->cornering->ax != 0 ? s->cornering->ax
		: AX_DEFAULT;
}

void lc_sweep_ay(const struct vehicle *v, double ay0, double ay1, double step, enum load_model model,
		int columns, struct lc_sweep *w)
{
	memset(w, 0, sizeof *w);
	corn_load_case(v, 0.0, 0.0, model, &w->lc);
	w->ax = (struct acc_range){ 0, 0, 1 };
	w->ay = (struct acc_range){ ay0, ay1, step };
	w->columns = columns | LCS_AY;
}

/* the values of each range */
static enum ks_status counts(const struct lc_sweep *w, int *nax, int *nay, struct ks_err *err)
{
	enum ks_status st;
	if ((st = range_steps(w->ax.from, w->ax.to, w->ax.step, nax, err)) ||
	    (st = range_steps(w->ay.from, w->ay.to, w->ay.step, nay, err)))
		return st;
	return KS_OK;
}

enum ks_status lc_sweep_steps(const struct lc_sweep *w, int *n, struct ks_err *err)
{
	int nax, nay;
	enum ks_status st;
	if ((st = counts(w, &nax, &nay, err)))
		return st;
	if ((double)nax * nay > RANGE_MAXSTEPS)
		return ks_fail(err, KS_EINPUT, "%d AX by %d AY is %.0f steps; at most %d", nax, nay, (double)nax * nay,
			RANGE_MAXSTEPS);
	*n = nax * nay;
	return KS_OK;
}

/* step i's accelerations (nay: the AY of each AX) */
static void step_acc(const struct lc_sweep *w, int nay, int i, double *ax, double *ay)
{
	*ax = range_value(w->ax.from, w->ax.step, i / nay);
	*ay = range_value(w->ay.from, w->ay.step, i % nay);
}

static int ay_count(const struct lc_sweep *w)
{
	int nax, nay;
	struct ks_err e;
	return counts(w, &nax, &nay, &e) ? 1 : nay;
}

void lc_sweep_where(const struct lc_sweep *w, int i, char *buf, size_t n)
{
	double ax, ay;
	step_acc(w, ay_count(w), i, &ax, &ay);
	if ((w->columns & LCS_AX) && (w->columns & LCS_AY))
		snprintf(buf, n, "AX = %g, AY = %g m/s^2", ax, ay);
	else if (w->columns & LCS_AX)
		snprintf(buf, n, "AX = %g m/s^2", ax);
	else
		snprintf(buf, n, "AY = %g m/s^2", ay);
}

void lc_sweep_title(const struct lc_sweep *w, const char *what, char *buf, size_t n)
{
	snprintf(buf, n, "%s, model %s, brake bias %g, traction's front share %g%s", what,
		corn_model_names[w->lc.model], w->lc.bias, w->lc.drive_front, w->lc.gravity ? ", with gravity" : "");
}

/* one step of the rows, solved on any thread */
struct lc_step {
	enum ks_status st;
	struct ks_err err;
	struct corn_state final;
	int converged, iterations;
	struct roll_report rr;   /* LCS_LOADS */
	struct lf_case lf;       /* LCS_LINKS */
	struct wheel_loads wl;   /* LCS_WHEELS */
};

struct lc_rows {
	const struct vehicle *v;
	const struct lc_sweep *w;
	int nay;
	struct lc_step *out;
};

static void lc_step(void *ctx, int i, int worker, struct cornering *c)
{
	struct lc_rows *A = ctx;
	struct lc_step *o = &A->out[i];
	struct load_case lc = A->w->lc;
	(void)worker;
	step_acc(A->w, A->nay, i, &lc.ax, &lc.ay);
	if ((o->st = corn_solve_lc(A->v, &lc, CORN_MAXITER, c, &o->err)))
		return;
	o->final = c->final;
	o->converged = c->converged;
	o->iterations = c->iterations;
	if ((A->w->columns & LCS_LOADS) && c->converged)
		o->st = rrep_cornering(A->v, c, &o->rr, &o->err);
	if ((A->w->columns & LCS_WHEELS) && c->converged && !o->st)
		o->st = wload_fill(A->v, c->fz, &o->wl, &o->err);
	if ((A->w->columns & LCS_LINKS) && c->converged && (o->st = lf_load_case(A->v, c, A->w->corner, &o->lf, &o->err)))
		ks_err_prefix(&o->err, "%s", ks_corner_label(A->w->corner));
}

static const char *const stiffness_key[KS_NAXLES] = { "k_front_Nm_per_deg", "k_rear_Nm_per_deg" };
static const char *const stiffness_label[KS_NAXLES] = { "roll stiffness front", "roll stiffness rear" };
static const char *const transfer_key[KS_NAXLES] = { "transfer_front_N", "transfer_rear_N" };
static const char *const transfer_label[KS_NAXLES] = { "load transfer front", "load transfer rear" };

/* each axle's roll stiffness and load transfer in the equilibrium of roll
 * roll_deg and report rr: the columns of plot loads */
static void load_columns(const struct vehicle *v, double roll_deg, const struct roll_report *rr, struct rec *row)
{
	for (int a = 0; a < KS_NAXLES; a++) {
		double m = 0; /* N m: the roll moment of the axle's wheels */
		for (int j = 0; j < 2; j++) {
			int i = ks_corner_at(a, j);
			m -= rr->loads.change_N[i] * v->corner[i].pt[SUSP_CONTACT][1] * 1e-3;
		}
		chart_num(row, stiffness_key[a], fabs(roll_deg) > 1e-9 ? m / roll_deg :
			rr->stiffness.axle[a].total_Nm_per_deg, "N m/deg", stiffness_label[a]);
	}
	for (int a = 0; a < KS_NAXLES; a++)
		chart_num(row, transfer_key[a], rr->loads.transfer_N[a], "N", transfer_label[a]);
	rec_label(rec_bool(row, "lift_off", rr->loads.lifted > 0), "a wheel lifts off");
}

static void lc_what(void *ctx, int prefix, int done, char *buf, size_t n)
{
	struct lc_rows *A = ctx;
	char where[64];
	(void)done;
	lc_sweep_where(A->w, prefix, where, sizeof where);
	snprintf(buf, n, "%s at %s", A->w->columns & LCS_AX ? "load case" : "cornering", where);
}

/* step i's row */
static void lc_row(const struct lc_rows *A, int i, struct rec *rows)
{
	const struct corn_state *f = &A->out[i].final;
	int col = A->w->columns;
	double ax, ay;
	struct rec *row = rec_obj(rows, NULL);
	step_acc(A->w, A->nay, i, &ax, &ay);
	if (col & LCS_AX)
		chart_num(row, "ax", ax, "m/s^2", "longitudinal acceleration AX");
	if (col & LCS_AY)
		chart_num(row, "ay", ay, "m/s^2", "lateral acceleration AY");
	if (col & LCS_LOADS)
		load_columns(A->v, f->roll * DEG, &A->out[i].rr, row);
	if (col & LCS_ROLL)
		chart_num(row, "roll_deg", f->roll * DEG, "deg", "roll");
	if (col & LCS_PITCH)
		chart_num(row, "pitch_deg", f->pitch * DEG, "deg", "pitch");
	if (col & LCS_HEAVE)
		chart_num(row, "heave_mm", f->heave, "mm", "heave");
	for (int k = 0; (col & LCS_FORCES) && k < KS_NCORNERS; k++)
		chart_num(row, force_key[k], f->force[k], "N", force_label[k]);
	for (int k = 0; (col & LCS_WHEELS) && k < KS_NCORNERS; k++)
		chart_num(row, wheel_key[k], A->out[i].wl.load_N[k], "N", wheel_label[k]);
	if ((col & LCS_WHEELS) && !(col & LCS_LOADS))
		rec_label(rec_bool(row, "lift_off", A->out[i].wl.lifted > 0), "a wheel lifts off");
	if (col & LCS_LINKS) {
		const struct lf_corner *lf = &A->out[i].lf.f;
		const struct susp_layout *L = susp_layout(A->v->corner[A->w->corner].kind);
		char link[48], key[64];
		for (int k = 0; k < lf->nlinks; k++) {
			if (!lf->two_force[k])
				continue;
			snprintf(link, sizeof link, "%s-%s", L->pt[lf->link[k][0]], L->pt[lf->link[k][1]]);
			snprintf(key, sizeof key, "%s_N", link);
			chart_num(row, key, lf->force[k], "N", link);
		}
		chart_num(row, "spring_N", lf->spring, "N", "spring");
	}
}

enum ks_status lc_sweep_rows(struct session *s, const struct lc_sweep *w, int *stopped, struct rec *rows,
		struct ks_err *err)
{
	struct lc_rows A;
	struct harness h;
	enum ks_status st = KS_OK;
	int n, done, upto, nax;
	char where[64];
	if ((st = lc_sweep_steps(w, &n, err)) || (st = counts(w, &nax, &A.nay, err)))
		return st;
	A.v = &s->model.veh;
	A.w = w;
	if (!(A.out = calloc((size_t)n, sizeof *A.out)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	h = (struct harness){ .s = s, .n = n, .nthreads = w->nthreads > 0 ? w->nthreads : par_online(), .scratch = 1,
		.job = lc_step, .ctx = &A, .what = lc_what };
	if ((done = harness_run(&h, err)) < 0)
		st = KS_ENOMEM;
	upto = done < 0 ? 0 : done;
	for (int i = 0; i < done && !st; i++) {
		const struct lc_step *o = &A.out[i];
		upto = i;
		if (o->st || !o->converged)
			lc_sweep_where(w, i, where, sizeof where);
		if ((st = o->st)) {
			*err = o->err;
			ks_err_prefix(err, "at %s", where);
		} else if (!o->converged) {
			st = ks_fail(err, KS_ENOCONV, "at %s the %s did not converge in %d iterations", where,
				w->columns & LCS_AX ? "load case" : "cornering", o->iterations);
		}
	}
	if (!st)
		upto = done;
	if (stopped)
		*stopped = !st && h.stopped && done < n ? done : -1;
	if (!st && h.stopped && done < n && !stopped) {
		lc_sweep_where(w, done, where, sizeof where);
		st = ks_fail(err, KS_EINTR, "interrupted at %s (%d of %d steps done); the model is unchanged", where,
			done, n);
	}
	/* the rows before a failure (or the interruption) stay */
	for (int i = 0; i < upto; i++)
		lc_row(&A, i, rows);
	free(A.out);
	return st;
}
