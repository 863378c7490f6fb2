/* chart.c - chart records and the rows of cornering against AY (see
 * chart.h). */
#include "chart.h"
#include "range.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const force_key[KS_NCORNERS] = { "force_FL_N", "force_FR_N", "force_RL_N", "force_RR_N" };
static const char *const force_label[KS_NCORNERS] = { "strut force FL", "strut force FR",
	"strut force RL", "strut force RR" };

struct rec *chart_record(const char *name, const char *title, const char *x, const char *xlabel)
{
	struct rec *r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "chart", name), "chart");
	rec_label(rec_str(r, "title", title), "title");
	rec_label(rec_str(r, "x", x), "abscissa (row key)");
	rec_label(rec_str(r, "xlabel", xlabel), "abscissa");
	return r;
}

struct rec *chart_num(struct rec *row, const char *key, double v, const char *unit, const char *label)
{
	return rec_label(rec_num(row, key, v, unit), label);
}

enum ks_status chart_ay_rows(struct session *s, double a0, double a1, double step, enum load_model model,
		int full, struct rec *rows, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	struct cornering *c;
	enum ks_status st = KS_OK;
	int n;
	if ((st = range_steps(a0, a1, step, &n, err)))
		return st;
	if (!(c = malloc(sizeof *c)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	for (int i = 0; i < n; i++) {
		double ay = range_value(a0, step, i);
		char what[96];
		struct rec *row;
		if (session_interrupted(s)) {
			st = ks_fail(err, KS_EINTR, "interrupted at AY = %g m/s^2 (%d of %d steps done); the model is "
				"unchanged", ay, i, n);
			break;
		}
		snprintf(what, sizeof what, "cornering at AY = %g m/s^2", ay);
		session_progress(s, (double)i / n, what);
		if ((st = corn_solve(v, ay, model, c, err))) {
			ks_err_prefix(err, "at AY = %g m/s^2", ay);
			break;
		}
		if (!c->converged) {
			st = ks_fail(err, KS_ENOCONV, "at AY = %g m/s^2 the cornering did not converge in %d iterations",
				ay, c->iterations);
			break;
		}
		row = rec_obj(rows, NULL);
		chart_num(row, "ay", ay, "m/s^2", "lateral acceleration AY");
		chart_num(row, "roll_deg", c->final.roll * DEG, "deg", "roll");
		chart_num(row, "pitch_deg", c->final.pitch * DEG, "deg", "pitch");
		if (full) {
			chart_num(row, "heave_mm", c->final.heave, "mm", "heave");
			for (int k = 0; k < KS_NCORNERS; k++)
				chart_num(row, force_key[k], c->final.force[k], "N", force_label[k]);
		}
	}
	session_progress(s, 1.0, NULL);
	free(c);
	return st;
}

int chart_stopped(struct rec *chart, const struct rec *rows, enum ks_status st, const struct ks_err *err)
{
	char why[600];
	if (st == KS_OK || st == KS_EINTR || st == KS_ENOMEM || !rows || rows->n == 0)
		return 0;
	snprintf(why, sizeof why, "%s; the %d row%s before it %s kept", err->msg, rows->n, rows->n == 1 ? "" : "s",
		rows->n == 1 ? "is" : "are");
	rec_label(rec_bool(chart, "complete", 0), "complete");
	rec_label(rec_str(chart, "stopped", why), "stopped");
	return 1;
}
