/* ay_sweep.c - cornering equilibrium against lateral acceleration, the
 * rows of sweep ay and of the AY charts, and the current AY of the
 * commands that take one (see ay_sweep.h). */
#include "ay_sweep.h"
#include "parallel.h"
#include "sweep_harness.h"
#include "range.h"
#include "roll_report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const force_key[KS_NCORNERS] = { "force_FL_N", "force_FR_N", "force_RL_N", "force_RR_N" };
static const char *const force_label[KS_NCORNERS] = { "strut force FL", "strut force FR",
	"strut force RL", "strut force RR" };

double ay_current(const struct session *s, const struct cmd_args *a)
{
	return args_has(a, A_AY) ? args_num(a, A_AY, 0) : s->cornering ? s->cornering->ay : AY_DEFAULT;
}

/* one AY of the rows, solved on any thread */
struct ay_step {
	enum ks_status st;
	struct ks_err err;
	struct corn_state final;
	int converged, iterations;
	struct roll_report rr;   /* AY_SWEEP_LOADS */
};

struct ay_rows {
	const struct vehicle *v;
	double a0, step;
	enum load_model model;
	int full;
	struct ay_step *out;
};

static void ay_step(void *ctx, int i, int worker, struct cornering *c)
{
	struct ay_rows *A = ctx;
	struct ay_step *o = &A->out[i];
	(void)worker;
	if ((o->st = corn_solve(A->v, range_value(A->a0, A->step, i), A->model, c, &o->err)))
		return;
	o->final = c->final;
	o->converged = c->converged;
	o->iterations = c->iterations;
	if (A->full == AY_SWEEP_LOADS && c->converged)
		o->st = rrep_cornering(A->v, c, &o->rr, &o->err);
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

static void ay_what(void *ctx, int prefix, int done, char *buf, size_t n)
{
	struct ay_rows *A = ctx;
	(void)done;
	snprintf(buf, n, "cornering at AY = %g m/s^2", range_value(A->a0, A->step, prefix));
}

enum ks_status ay_sweep_rows(struct session *s, double a0, double a1, double step, enum load_model model,
		int full, struct rec *rows, struct ks_err *err)
{
	return ay_sweep_rows_n(s, a0, a1, step, model, full, par_online(), NULL, rows, err);
}

enum ks_status ay_sweep_rows_n(struct session *s, double a0, double a1, double step, enum load_model model,
		int full, int nthreads, int *stopped, struct rec *rows, struct ks_err *err)
{
	struct ay_rows A;
	struct harness h;
	enum ks_status st = KS_OK;
	int n, done, upto;
	if ((st = range_steps(a0, a1, step, &n, err)))
		return st;
	memset(&A, 0, sizeof A);
	A.v = &s->model.veh;
	A.a0 = a0;
	A.step = step;
	A.model = model;
	A.full = full;
	if (!(A.out = calloc((size_t)n, sizeof *A.out)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	h = (struct harness){ .s = s, .n = n, .nthreads = nthreads, .scratch = 1, .job = ay_step, .ctx = &A,
		.what = ay_what };
	if ((done = harness_run(&h, err)) < 0)
		st = KS_ENOMEM;
	upto = done < 0 ? 0 : done;
	for (int i = 0; i < done && !st; i++) {
		double ay = range_value(a0, step, i);
		upto = i;
		const struct ay_step *o = &A.out[i];
		if ((st = o->st)) {
			*err = o->err;
			ks_err_prefix(err, "at AY = %g m/s^2", ay);
		} else if (!o->converged) {
			st = ks_fail(err, KS_ENOCONV, "at AY = %g m/s^2 the cornering did not converge in %d iterations",
				ay, o->iterations);
		}
	}
	if (!st)
		upto = done;
	if (stopped)
		*stopped = !st && h.stopped && done < n ? done : -1;
	if (!st && h.stopped && done < n && !stopped)
		st = ks_fail(err, KS_EINTR, "interrupted at AY = %g m/s^2 (%d of %d steps done); the model is "
			"unchanged", range_value(a0, step, done), done, n);
	/* the rows before a failure (or the interruption) stay */
	for (int i = 0; i < upto; i++) {
		const struct corn_state *f = &A.out[i].final;
		struct rec *row = rec_obj(rows, NULL);
		chart_num(row, "ay", range_value(a0, step, i), "m/s^2", "lateral acceleration AY");
		if (full == AY_SWEEP_LOADS) {
			load_columns(A.v, f->roll * DEG, &A.out[i].rr, row);
			continue;
		}
		chart_num(row, "roll_deg", f->roll * DEG, "deg", "roll");
		chart_num(row, "pitch_deg", f->pitch * DEG, "deg", "pitch");
		if (full == AY_SWEEP_FULL) {
			chart_num(row, "heave_mm", f->heave, "mm", "heave");
			for (int k = 0; k < KS_NCORNERS; k++)
				chart_num(row, force_key[k], f->force[k], "N", force_label[k]);
		}
	}
	free(A.out);
	return st;
}

