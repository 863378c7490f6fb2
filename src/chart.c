/* chart.c - chart records and the rows of cornering against AY (see
 * chart.h). */
#include "chart.h"
#include "range.h"
#include "roll_report.h"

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

static const char *const stiffness_key[KS_NAXLES] = { "k_front_Nm_per_deg", "k_rear_Nm_per_deg" };
static const char *const stiffness_label[KS_NAXLES] = { "roll stiffness front", "roll stiffness rear" };
static const char *const transfer_key[KS_NAXLES] = { "transfer_front_N", "transfer_rear_N" };
static const char *const transfer_label[KS_NAXLES] = { "load transfer front", "load transfer rear" };

/* each axle's roll stiffness and load transfer in the equilibrium c */
static enum ks_status load_columns(const struct vehicle *v, const struct cornering *c, struct rec *row,
		struct ks_err *err)
{
	struct roll_report rr;
	enum ks_status st = rrep_cornering(v, c, &rr, err);
	double roll_deg = c->final.roll * DEG;
	if (st)
		return st;
	for (int a = 0; a < KS_NAXLES; a++) {
		double m = 0; /* N m: the roll moment of the axle's wheels */
		for (int j = 0; j < 2; j++) {
			int i = ks_corner_at(a, j);
			m -= rr.loads.change_N[i] * v->corner[i].pt[SUSP_CONTACT][1] * 1e-3;
		}
		chart_num(row, stiffness_key[a], fabs(roll_deg) > 1e-9 ? m / roll_deg :
			rr.stiffness.axle[a].total_Nm_per_deg, "N m/deg", stiffness_label[a]);
	}
	for (int a = 0; a < KS_NAXLES; a++)
		chart_num(row, transfer_key[a], rr.loads.transfer_N[a], "N", transfer_label[a]);
	rec_label(rec_bool(row, "lift_off", rr.loads.lifted > 0), "a wheel lifts off");
	return KS_OK;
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
		if (full == CHART_AY_LOADS) {
			if ((st = load_columns(v, c, row, err))) {
				ks_err_prefix(err, "at AY = %g m/s^2", ay);
				break;
			}
			continue;
		}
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
