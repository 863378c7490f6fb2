/* cmd_sweep.c - `sweep ay AY0 AY1 STEP`, `sweep ax AX0 AX1 [STEP]` and
 * `sweep POINT AXIS FROM TO STEP`: what-if tables against lateral or
 * longitudinal acceleration or one hardpoint coordinate,
 * on copies of the model (the live model is left as it was).  A sweep's
 * record is a chart record (chart_record.h), kept in the session for `plot sweep`
 * and `export sweep`.
 *
 * The AY of a point sweep (the "current AY"): ay=A if given, else the AY of
 * the last `corner`, else 3 m/s^2. */
#include "ay_sweep.h"
#include "model_edit.h"
#include "parallel.h"
#include "sweep_harness.h"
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

/* the first row of rows (abscissa x, "ay" or "ax") where a wheel lifts off
 * (its load load_C_N <= 0), said in r: lift_off_warning names the wheels
 * and the acceleration, lift_off_ay or lift_off_ax holds it (plot sweep
 * loads marks it) */
static void lift_off_note(struct rec *r, const struct rec *rows, const char *x)
{
	for (const struct rec *row = rows->first; row; row = row->next) {
		const char *off[KS_NCORNERS];
		char words[240], key[32];
		size_t used;
		int n = 0;
		double at = rec_get_num(row, x, 0);
		if (!rec_get(row, "lift_off") || !rec_get(row, "lift_off")->ival)
			continue;
		for (int i = 0; i < KS_NCORNERS; i++) {
			snprintf(key, sizeof key, "load_%s_N", ks_corner_names[i]);
			if (rec_get_num(row, key, 1) <= 0)
				off[n++] = ks_corner_names[i];
		}
		used = (size_t)snprintf(words, sizeof words, "wheel%s", n > 1 ? "s" : "");
		for (int i = 0; i < n && used < sizeof words; i++)
			used += (size_t)snprintf(words + used, sizeof words - used, "%s%s",
				i == 0 ? " " : i == n - 1 ? " and " : ", ", off[i]);
		if (used < sizeof words)
			snprintf(words + used, sizeof words - used, " lift%s off from %s = %g m/s^2 (load <= 0): beyond "
				"it the result is not physical", n > 1 ? "" : "s", !strcmp(x, "ax") ? "AX" : "AY", at);
		rec_label(rec_str(r, "lift_off_warning", words), "warning");
		snprintf(key, sizeof key, "lift_off_%s", x);
		rec_label(rec_num(r, key, at, "m/s^2"), "a wheel lifts off from");
		return;
	}
}

/* sweep ay AY0 AY1 STEP (the vehicle's own load case at each AY, as corner
 * AY solves it) and sweep ax AX0 AX1 [STEP] (the load case of the options
 * at each AX, with the constant AY of ay=) */
static enum ks_status sweep_lc(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	enum load_model model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	int along_ax = a->form->id == SWEEP_AX, stopped, n, columns = LCS_ROLL | LCS_PITCH | LCS_HEAVE | LCS_FORCES |
		LCS_WHEELS;
	char title[200], where[96];
	struct lc_sweep w;
	struct rec *r, *rows;
	enum ks_status st;
	if (along_ax) {
		double ay = args_num(a, A_AY, 0), ax0 = args_num(a, A_AX0, 0), ax1 = args_num(a, A_AX1, 0);
		memset(&w, 0, sizeof w);
		args_load_case(s, a, ay, 0.0, &w.lc);
		w.ax = (struct acc_range){ ax0, ax1, args_num(a, A_STEP, 0) };
		w.ay = (struct acc_range){ ay, ay, 1 };
		w.columns = LCS_AX | columns;
		snprintf(where, sizeof where, "Equilibrium against longitudinal acceleration at AY = %g m/s^2", ay);
		lc_sweep_title(&w, where, title, sizeof title);
		r = chart_record(a->cmd->name, title, "ax", "longitudinal acceleration AX (m/s^2, < 0 braking)");
	} else {
		lc_sweep_ay(&s->model.veh, args_num(a, A_AY0, 0), args_num(a, A_AY1, 0), args_num(a, A_STEP, 0), model,
			columns, &w);
		snprintf(title, sizeof title, "Cornering equilibrium against lateral acceleration, model %s",
			corn_model_names[model]);
		r = chart_record(a->cmd->name, title, "ay", "lateral acceleration AY (m/s^2)");
	}
	w.nthreads = args_has(a, A_THREADS) ? (int)args_num(a, A_THREADS, 1) : 0;
	rec_label(rec_str(r, a->cmd->name, gram_lead(a->form)), "swept");
	rec_label(rec_str(r, "model", corn_model_names[model]), "load model");
	if (along_ax) {
		rec_label(rec_num(r, "ay", w.ay.from, "m/s^2"), "lateral acceleration AY");
		rec_load_case(r, &w.lc);
	}
	rows = rec_label(rec_arr(r, "rows"), "data");
	if ((st = lc_sweep_rows(s, &w, &stopped, rows, err)) && !chart_stopped(r, rows, st, err)) {
		ks_err_prefix(err, "%s", a->cmd->name);
		rec_free(r);
		return st;
	}
	lift_off_note(r, rows, along_ax ? "ax" : "ay");
	if (stopped >= 0 && lc_sweep_steps(&w, &n, err) == KS_OK) {
		lc_sweep_where(&w, stopped, where, sizeof where);
		chart_stopped_note(r, where, stopped, n);
	}
	*out = r;
	return KS_OK;
}

/* one step of a point sweep, solved on any thread */
struct point_step {
	enum ks_status st;
	struct ks_err err;
	double K[2], ratio[2], roll, pitch, roll_eq, pitch_eq;
};

struct point_sweep {
	const struct vehicle *v;
	const struct garg *p;
	int cs[2], nc, axis, idx, equilibrium;
	double from, step, ay;
	enum load_model model;
	struct point_step *out;
};

static void point_step(void *ctx, int i, int worker, struct cornering *c)
{
	struct point_sweep *P = ctx;
	struct point_step *o = &P->out[i];
	double x = range_value(P->from, P->step, i), xyz[3];
	struct vehicle next;
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic kst;
	screw6 w6;
	(void)worker;
	memcpy(xyz, P->v->corner[P->cs[0]].pt[P->idx], sizeof xyz);
	xyz[P->axis] = x;
	if ((o->st = model_set_point(P->v, P->p->index, P->p->point, xyz, &next, &o->err)) ||
	    (o->st = veh_config_rest(&next, &cfg, &o->err)) || (o->st = veh_kinematics(&next, &cfg, &k, &o->err)) ||
	    (veh_cornering_wrench(&next, P->ay, w6), (o->st = veh_kinestatic(&k, w6, &kst, &o->err))) ||
	    (c && (o->st = corn_solve(&next, P->ay, P->model, c, &o->err))))
		return;
	for (int j = 0; j < P->nc; j++) {
		o->K[j] = k.c[P->cs[j]].K;
		o->ratio[j] = k.c[P->cs[j]].ratio;
	}
	o->roll = kst.Dr[3] * DEG;
	o->pitch = kst.Dr[4] * DEG;
	if (c) {
		o->roll_eq = c->final.roll * DEG;
		o->pitch_eq = c->final.pitch * DEG;
	}
}

static void point_what(void *ctx, int prefix, int done, char *buf, size_t n)
{
	struct point_sweep *P = ctx;
	(void)done;
	snprintf(buf, n, "what-if at %g mm", range_value(P->from, P->step, prefix));
}

static enum ks_status sweep_point(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	const struct garg *p = args_get(a, A_POINT);
	char title[200], xlabel[96], from[96];
	int n, done, upto;
	double to = args_num(a, A_TO, 0);
	int nt = args_has(a, A_THREADS) ? (int)args_num(a, A_THREADS, 1) : par_online();
	struct point_sweep P;
	struct harness h;
	struct rec *r, *rows;
	enum ks_status st = KS_OK;

	memset(&P, 0, sizeof P);
	P.v = v;
	P.p = p;
	P.nc = ks_target_corners(p->index, P.cs);
	P.axis = args_index(a, A_AXIS, 0);
	P.idx = p->pt;
	P.from = args_num(a, A_FROM, 0);
	P.step = args_num(a, A_STEP, 0);
	P.model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	P.equilibrium = args_has(a, A_EQUILIBRIUM);
	if ((st = range_steps(P.from, to, P.step, &n, err))) {
		ks_err_prefix(err, "%s", a->cmd->name);
		return st;
	}
	P.ay = ay_current(s, a);
	if (!(P.out = calloc((size_t)n, sizeof *P.out)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	h = (struct harness){ .s = s, .n = n, .nthreads = nt, .scratch = P.equilibrium, .job = point_step, .ctx = &P,
		.what = point_what };
	if ((done = harness_run(&h, err)) < 0) {
		free(P.out);
		ks_err_prefix(err, "%s", a->cmd->name);
		return KS_ENOMEM;
	}
	/* the first step that failed, in order, among those finished */
	upto = done;
	for (int i = 0; i < done && !st; i++)
		if ((st = P.out[i].st)) {
			*err = P.out[i].err;
			ks_err_prefix(err, "at %s %c = %g mm", p->word, 'x' + P.axis, range_value(P.from, P.step, i));
			upto = i;
		}
	if (st && upto == 0) {
		free(P.out);
		ks_err_prefix(err, "%s", a->cmd->name);
		return st;
	}
	snprintf(title, sizeof title, "K, motion ratio and roll at AY = %g m/s^2 against %s %c", P.ay, p->word,
		'x' + P.axis);
	snprintf(xlabel, sizeof xlabel, "%s %c (mm)", p->word, 'x' + P.axis);
	r = chart_record(a->cmd->name, title, axis_key[P.axis], xlabel);
	rec_label(rec_str(r, a->cmd->name, "point"), "swept");
	rec_label(rec_str(r, "point", p->word), "hardpoint");
	rec_label(rec_str(r, "axis", args_word(a, A_AXIS, "")), "coordinate");
	rec_label(rec_num(r, "ay", P.ay, "m/s^2"), "AY of the roll");
	if (P.equilibrium)
		snprintf(from, sizeof from, "linear (as %s AY) and equilibrium (as %s AY)",
			gram_command_name(a, KC_ANALYZE), gram_command_name(a, KC_CORNER));
	else
		snprintf(from, sizeof from, "linear kinestatics (as %s AY)", gram_command_name(a, KC_ANALYZE));
	rec_label(rec_str(r, "roll", from), "roll from");
	if (P.equilibrium)
		rec_label(rec_str(r, "model", corn_model_names[P.model]), "load model");
	rows = rec_label(rec_arr(r, "rows"), "data");
	/* the steps finished in order: all, unless a step failed (those before
	 * it) or Ctrl-C stopped it (those done) */
	for (int i = 0; i < upto; i++) {
		const struct point_step *o = &P.out[i];
		struct rec *row = rec_obj(rows, NULL);
		chart_num(row, axis_key[P.axis], range_value(P.from, P.step, i), "mm", "coordinate");
		for (int j = 0; j < P.nc; j++) {
			chart_num(row, k_key[P.cs[j]], o->K[j], "N/mm", k_label[P.cs[j]]);
			chart_num(row, ratio_key[P.cs[j]], o->ratio[j], NULL, ratio_label[P.cs[j]]);
		}
		chart_num(row, "roll_deg", o->roll, "deg", "roll (linear)");
		chart_num(row, "pitch_deg", o->pitch, "deg", "pitch (linear)");
		if (P.equilibrium) {
			chart_num(row, "roll_eq_deg", o->roll_eq, "deg", "roll (equilibrium)");
			chart_num(row, "pitch_eq_deg", o->pitch_eq, "deg", "pitch (equilibrium)");
		}
	}
	if (!st && h.stopped && done < n) {
		char where[96];
		snprintf(where, sizeof where, "%s %c = %g mm", p->word, 'x' + P.axis, range_value(P.from, P.step, done));
		chart_stopped_note(r, where, done, n);
	}
	free(P.out);
	/* the rows before a failing step stay (complete: false, stopped: why) */
	if (st && !chart_stopped(r, rows, st, err)) {
		ks_err_prefix(err, "%s", a->cmd->name);
		rec_free(r);
		return st;
	}
	*out = r;
	return KS_OK;
}

enum ks_status cmd_sweep(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	struct rec *r = NULL;
	enum ks_status st = a->form->id == SWEEP_POINT ? sweep_point(s, a, &r, err) : sweep_lc(s, a, &r, err);
	if (st)
		return st;
	rec_free(s->sweep);
	s->sweep = rec_clone(r, NULL);
	if (s->baseline && !rec_get(r, "interrupted")) { /* the baseline's too, for plot sweep to draw beside it */
		struct session *b = chart_baseline_session(s);
		struct rec *br = NULL;
		struct ks_err e = { "" };
		if (b && (a->form->id == SWEEP_POINT ? sweep_point(b, a, &br, &e) : sweep_lc(b, a, &br, &e)) == KS_OK) {
			struct rec *k = rec_table(rec_obj(s->sweep, CHART_BASELINE_SWEEP), REC_T_HIDE);
			rec_int(k, "baseline_gen", (long long)s->baseline_gen);
			rec_move_members(k, br);
		}
		free(b);
	}
	*out = r;
	return KS_OK;
}
