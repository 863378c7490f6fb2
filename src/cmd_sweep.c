/* cmd_sweep.c - `sweep ay AY0 AY1 STEP` and `sweep POINT AXIS FROM TO STEP`:
 * what-if tables against lateral acceleration or one hardpoint coordinate,
 * on copies of the model (the live model is left as it was).  A sweep's
 * record is a chart record (rows.h), kept in the session for `plot sweep`
 * and `export sweep`.
 *
 * The AY of a point sweep (the "current AY"): ay=A if given, else the AY of
 * the last `corner`, else 3 m/s^2. */
#include "chart.h"
#include "range.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const k_key[KS_NCORNERS] = { "K_FL_N_per_mm", "K_FR_N_per_mm", "K_RL_N_per_mm", "K_RR_N_per_mm" };
static const char *const k_label[KS_NCORNERS] = { "K FL", "K FR", "K RL", "K RR" };
static const char *const ratio_key[KS_NCORNERS] = { "ratio_FL", "ratio_FR", "ratio_RL", "ratio_RR" };
static const char *const ratio_label[KS_NCORNERS] = { "motion ratio FL", "motion ratio FR",
	"motion ratio RL", "motion ratio RR" };
static const char *const axis_key[3] = { "x_mm", "y_mm", "z_mm" };

static enum ks_status sweep_ay(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	enum load_model model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	char title[160];
	struct rec *r, *rows;
	enum ks_status st;
	snprintf(title, sizeof title, "Cornering equilibrium against lateral acceleration, model %s",
		corn_model_names[model]);
	r = chart_record(a->cmd->name, title, "ay", "lateral acceleration AY (m/s^2)");
	rec_label(rec_str(r, "sweep", "ay"), "swept");
	rec_label(rec_str(r, "model", corn_model_names[model]), "load model");
	rows = rec_label(rec_arr(r, "rows"), "data");
	if ((st = chart_ay_rows(s, args_num(a, A_AY0, 0), args_num(a, A_AY1, 0), args_num(a, A_STEP, 0), model, 1,
			rows, err)) && !chart_stopped(r, rows, st, err)) {
		ks_err_prefix(err, "sweep");
		rec_free(r);
		return st;
	}
	*out = r;
	return KS_OK;
}

static enum ks_status sweep_point(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	const struct garg *p = args_get(a, A_POINT);
	char title[200], xlabel[96], what[96];
	int cs[2], nc = ks_target_corners(p->index, cs), axis = args_index(a, A_AXIS, 0), n, idx = p->pt;
	double from = args_num(a, A_FROM, 0), to = args_num(a, A_TO, 0), step = args_num(a, A_STEP, 0), ay;
	enum load_model model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	int equilibrium = args_has(a, A_EQUILIBRIUM);
	struct cornering *c = NULL;
	struct rec *r, *rows;
	enum ks_status st = KS_OK;

	if ((st = range_steps(from, to, step, &n, err))) {
		ks_err_prefix(err, "sweep");
		return st;
	}
	ay = args_has(a, A_AY) ? args_num(a, A_AY, 0) : s->cornering ? s->cornering->ay : CHART_DEFAULT_AY;
	if (equilibrium && !(c = malloc(sizeof *c)))
		return ks_fail(err, KS_ENOMEM, "out of memory");

	snprintf(title, sizeof title, "K, motion ratio and roll at AY = %g m/s^2 against %s %c", ay, p->word,
		'x' + axis);
	snprintf(xlabel, sizeof xlabel, "%s %c (mm)", p->word, 'x' + axis);
	r = chart_record(a->cmd->name, title, axis_key[axis], xlabel);
	rec_label(rec_str(r, "sweep", "point"), "swept");
	rec_label(rec_str(r, "point", p->word), "hardpoint");
	rec_label(rec_str(r, "axis", args_word(a, A_AXIS, "")), "coordinate");
	rec_label(rec_num(r, "ay", ay, "m/s^2"), "AY of the roll");
	rec_label(rec_str(r, "roll", equilibrium ? "linear (as analyze AY) and equilibrium (as corner AY)" :
		"linear kinestatics (as analyze AY)"), "roll from");
	if (equilibrium)
		rec_label(rec_str(r, "model", corn_model_names[model]), "load model");
	rows = rec_label(rec_arr(r, "rows"), "data");
	for (int i = 0; i < n; i++) {
		double x = range_value(from, step, i);
		double xyz[3];
		struct vehicle next;
		struct vehicle_config cfg;
		struct vehicle_kin k;
		struct kinestatic kst;
		screw6 w;
		struct rec *row;
		if (session_interrupted(s)) {
			st = ks_fail(err, KS_EINTR, "interrupted at %s %c = %g mm (%d of %d steps done); the "
				"model is unchanged", p->word, 'x' + axis, x, i, n);
			break;
		}
		snprintf(what, sizeof what, "what-if at %g mm", x);
		session_progress(s, (double)i / n, what);
		memcpy(xyz, v->corner[cs[0]].pt[idx], sizeof xyz);
		xyz[axis] = x;
		if ((st = model_set_point(v, p->index, p->point, xyz, &next, err)) ||
		    (st = veh_config_rest(&next, &cfg, err)) || (st = veh_kinematics(&next, &cfg, &k, err)) ||
		    (veh_cornering_wrench(&next, ay, w), (st = veh_kinestatic(&k, w, &kst, err))) ||
		    (c && (st = corn_solve(&next, ay, model, c, err)))) {
			ks_err_prefix(err, "at %s %c = %g mm", p->word, 'x' + axis, x);
			break;
		}
		row = rec_obj(rows, NULL);
		chart_num(row, axis_key[axis], x, "mm", "coordinate");
		for (int j = 0; j < nc; j++) {
			chart_num(row, k_key[cs[j]], k.c[cs[j]].K, "N/mm", k_label[cs[j]]);
			chart_num(row, ratio_key[cs[j]], k.c[cs[j]].ratio, NULL, ratio_label[cs[j]]);
		}
		chart_num(row, "roll_deg", kst.Dr[3] * DEG, "deg", "roll (linear)");
		chart_num(row, "pitch_deg", kst.Dr[4] * DEG, "deg", "pitch (linear)");
		if (c) {
			chart_num(row, "roll_eq_deg", c->final.roll * DEG, "deg", "roll (equilibrium)");
			chart_num(row, "pitch_eq_deg", c->final.pitch * DEG, "deg", "pitch (equilibrium)");
		}
	}
	session_progress(s, 1.0, NULL);
	free(c);
	if (st && !chart_stopped(r, rows, st, err)) {
		ks_err_prefix(err, "sweep");
		rec_free(r);
		return st;
	}
	*out = r;
	return KS_OK;
}

enum ks_status cmd_sweep(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	struct rec *r = NULL;
	enum ks_status st = a->form->id == SWEEP_AY ? sweep_ay(s, a, &r, err) : sweep_point(s, a, &r, err);
	if (st)
		return st;
	rec_free(s->sweep);
	s->sweep = rec_clone(r, NULL);
	*out = r;
	return KS_OK;
}
