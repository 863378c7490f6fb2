/* cmd_opt.c - `opt strut front|rear|both [objective=K|roll] [AY] [apply]`:
 * the strut mounts inside their boxes (paper eq. 36, Tables 5 and 6), and
 * its record.  The search is optimize.c's; this file parses, reports
 * progress, writes the optimum into the live model on `apply`. */
#include "commands.h"
#include "optimize.h"
#include "synth_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* (progress and Ctrl-C: opt_poll_session, synth_cmd.h) */

/* ---- records ---------------------------------------------------------------- */

static struct rec *axle_fields(struct rec *o, const struct opt_axle *a)
{
	char b[160];
	rec_label(rec_str(o, "axle", ks_axle_names[a->axle]), "axle (left side shown)");
	rec_label(rec_num(o, "K_before", a->K_before, "N/mm"), "K before (eq. 25)");
	rec_label(rec_num(o, "K_after", a->K_after, "N/mm"), "K after (eq. 36)");
	rec_label(rec_num(o, "gain_pct", a->gain_pct, "%"), "gain");
	rec_label(rec_vec(o, "N1_before", a->N1_before, 3, "mm"), "N1 before (strut lower joint)");
	rec_label(rec_vec(o, "N3_before", a->N3_before, 3, "mm"), "N3 before (body)");
	rec_label(rec_vec(o, "N1", a->N1, 3, "mm"), "N1 after");
	rec_label(rec_vec(o, "N3", a->N3, 3, "mm"), "N3 after");
	rec_label(rec_num(o, "motion_ratio_before", a->ratio_before, NULL), "motion ratio before");
	rec_label(rec_num(o, "motion_ratio_after", a->ratio_after, NULL), "motion ratio after");
	opt_bounds_text(a, b, sizeof b);
	rec_label(rec_str(o, "on_bounds", b), "coordinates on the box");
	rec_label(rec_bool(o, "full_kinematics", a->full_kinematics), "full kinematics");
	rec_label(rec_str(o, "K_from", a->full_kinematics ?
		"the full kinematics at each evaluation: the strut holds the carrier, so S_H moves with N1 and N3" :
		"eq. 36 with S_H and r_H fixed: the strut adds no constraint"), "K from");
	return o;
}

/* how the max-K search had its gradient */
static void gradient(struct rec *o, const struct opt_axle *a)
{
	rec_label(rec_str(o, "K_gradient", a->full_kinematics ? "central differences of K" : "analytic (eq. 36)"),
		"gradient of K");
}

static void roll_state(struct rec *o, const struct opt_roll_state *st, const int use[KS_NAXLES])
{
	rec_label(rec_num(o, "roll_deg", st->roll * DEG, "deg"), "roll");
	rec_label(rec_num(o, "pitch_deg", st->pitch * DEG, "deg"), "pitch");
	rec_label(rec_vec(o, "cg", st->cg, 3, "mm"), "CG");
	rec_label(rec_num(o, "K_front", st->K[KS_FRONT], "N/mm"), "K front");
	rec_label(rec_num(o, "K_rear", st->K[KS_REAR], "N/mm"), "K rear");
	for (int a = 0; a < KS_NAXLES; a++) {
		struct rec *m;
		if (!use[a])
			continue;
		m = rec_label(rec_obj(o, ks_axle_names[a]), ks_axle_names[a]);
		rec_label(rec_vec(m, "N1", st->N1[a], 3, "mm"), "N1");
		rec_label(rec_vec(m, "N3", st->N3[a], 3, "mm"), "N3");
	}
}

/* ---- the command ------------------------------------------------------------ */

static enum ks_status apply(struct session *s, const struct vehicle *next, const char *what, struct ks_err *err)
{
	return session_commit(s, next, what, err);
}

/* the core's failure, said with the command's words (cmd) */
static enum ks_status failed(enum ks_status st, const char *cmd, struct ks_err *err)
{
	ks_err_prefix(err, "%s", cmd);
	if (st == KS_EINTR && strlen(err->msg) + 40 < sizeof err->msg)
		strcat(err->msg, "; the model is unchanged");
	return st;
}

/* whether the optimum was written, and else how to write it */
static void applied(struct rec *r, const char *what, int do_apply)
{
	rec_label(rec_bool(r, "applied", do_apply), "applied to the model");
	if (!do_apply) {
		char cmd[200];
		snprintf(cmd, sizeof cmd, "%s apply", what);
		rec_label(rec_str(r, "apply_with", cmd), "to apply it (undo takes it back)");
	}
}

static enum ks_status opt_K(struct session *s, const int use[KS_NAXLES], int both, int do_apply,
		const char *cmd, const char *what, struct rec **out, struct ks_err *err)
{
	struct opt_k_result res[KS_NAXLES];
	struct opt_poll_ctx pc = { s, cmd };
	struct opt_monitor mon = { opt_poll_session, &pc };
	struct vehicle next = s->model.veh;
	enum ks_status st = KS_OK;
	struct rec *r;
	int evals = 0;

	for (int a = 0; a < KS_NAXLES && !st; a++) {
		if (!use[a] || (st = opt_strut_K(&s->model.veh, a, &mon, &res[a], err)))
			continue;
		evals += res[a].evaluations;
		opt_apply(&next, a, res[a].a.N1, res[a].a.N3, &next);
	}
	/* the run's end, however it ended (done, stopped or failed): the
	 * front end clears its progress and the next run counts its polls
	 * from 1 */
	session_progress(s, 1.0, NULL);
	if (st)
		return failed(st, cmd, err);
	if (do_apply && (st = apply(s, &next, what, err)))
		return st;
	if (both) {
		r = rec_obj(NULL, NULL);
		rec_label(rec_str(r, "axle", ks_opt_axle_names[OPT_BOTH]), "axles");
		rec_label(rec_str(r, "objective", ks_objective_names[OBJ_K]), "objective: max K (eq. 36)");
		for (int a = 0; a < KS_NAXLES; a++) {
			struct rec *o = axle_fields(rec_label(rec_obj(r, ks_axle_names[a]), ks_axle_names[a]), &res[a].a);
			gradient(o, &res[a].a);
			rec_label(rec_int(o, "evaluations", res[a].evaluations), "evaluations of K");
		}
	} else {
		int a = use[KS_FRONT] ? KS_FRONT : KS_REAR;
		r = axle_fields(rec_obj(NULL, NULL), &res[a].a);
		gradient(r, &res[a].a);
		rec_label(rec_str(r, "objective", ks_objective_names[OBJ_K]), "objective: max K (eq. 36)");
		rec_label(rec_int(r, "starts", res[a].starts), "local runs (NLopt LD_SLSQP)");
	}
	rec_label(rec_int(r, "evaluations", evals), "evaluations of K");
	rec_label(rec_str(r, "method", "NLopt LD_SLSQP, multi-start (centre, 64 corners, best of 512 Halton points)"),
		"method");
	applied(r, what, do_apply);
	*out = r;
	return KS_OK;
}

static enum ks_status opt_roll(struct session *s, const int use[KS_NAXLES], int both, double ay,
		enum load_model model, int do_apply, const char *cmd, const char *what, struct rec **out,
		struct ks_err *err)
{
	struct opt_roll_result *res = malloc(sizeof *res);
	struct opt_poll_ctx pc = { s, cmd };
	struct opt_monitor mon = { opt_poll_session, &pc };
	struct vehicle next = s->model.veh;
	enum ks_status st;
	struct rec *r, *o;

	if (!res)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	st = opt_strut_roll(&s->model.veh, use, ay, model, &mon, res, err);
	session_progress(s, 1.0, NULL); /* the run's end, however it ended (opt_K) */
	if (st) {
		free(res);
		return failed(st, cmd, err);
	}
	for (int a = 0; a < KS_NAXLES; a++)
		if (use[a])
			opt_apply(&next, a, res->a[a].N1, res->a[a].N3, &next);
	if (do_apply && (st = apply(s, &next, what, err))) {
		free(res);
		return st;
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "axle", ks_opt_axle_names[both ? OPT_BOTH : use[KS_FRONT] ? KS_FRONT : KS_REAR]), "axles");
	rec_label(rec_str(r, "objective", ks_objective_names[OBJ_ROLL]), "objective: min cornering roll");
	rec_label(rec_num(r, "ay", ay, "m/s^2"), "lateral acceleration AY");
	rec_label(rec_str(r, "model", corn_model_names[model]), "load model");
	rec_label(rec_num(r, "roll_deg", res->best.roll * DEG, "deg"), "roll at the min-roll optimum");
	rec_label(rec_num(r, "pitch_deg", res->best.pitch * DEG, "deg"), "pitch at the min-roll optimum");
	rec_label(rec_num(r, "roll_before_deg", res->before.roll * DEG, "deg"), "roll before");
	rec_label(rec_num(r, "pitch_before_deg", res->before.pitch * DEG, "deg"), "pitch before");
	rec_label(rec_num(r, "roll_reduction_pct", 100 * (1 - res->best.roll / res->before.roll), "%"),
		"roll reduction");
	for (int a = 0; a < KS_NAXLES; a++)
		if (use[a])
			axle_fields(rec_label(rec_obj(r, ks_axle_names[a]), ks_axle_names[a]), &res->a[a]);
	o = rec_label(rec_obj(r, "max_K"), "at the max-K optimum (eq. 36), for comparison");
	roll_state(o, &res->max_K, use);
	o = rec_label(rec_obj(r, "min_roll"), "at the min-roll optimum");
	roll_state(o, &res->best, use);
	rec_label(rec_int(r, "evaluations", res->evaluations), "cornering solves");
	rec_label(rec_int(r, "evaluations_K", res->evaluations_K), "evaluations of K (max-K start)");
	rec_label(rec_str(r, "method", "NLopt LN_BOBYQA from the max-K optimum and from the current mounts"),
		"method");
	applied(r, what, do_apply);
	free(res);
	*out = r;
	return KS_OK;
}

enum ks_status cmd_opt(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	int axle = args_index(a, A_AXLE, KS_FRONT), use[KS_NAXLES] = { 0 }, both = axle == OPT_BOTH;
	int roll = args_index(a, A_OBJECTIVE, OBJ_K) == OBJ_ROLL, do_apply = args_has(a, A_APPLY);
	int have_ay = args_has(a, A_AY);
	double ay = args_num(a, A_AY, 3.0);
	enum load_model model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	const char *objective = gram_opt_key(a->form, A_OBJECTIVE), *model_key = gram_opt_key(a->form, A_MODEL);
	char cmd[96], what[160];
	int len;

	if (a->form->id == OPT_SYNTH)
		return cmd_opt_synth(s, a, out, err);
	/* the command's words, for its messages ("opt strut front objective=roll") */
	len = snprintf(cmd, sizeof cmd, "%s %s %s", a->cmd->name, gram_lead(a->form), args_word(a, A_AXLE, ""));
	if (roll)
		snprintf(cmd + len, sizeof cmd - (size_t)len, " %s=%s", objective, ks_objective_names[OBJ_ROLL]);
	for (int k = 0; k < KS_NAXLES; k++) {
		use[k] = both || axle == k;
		if (use[k] && !s->model.veh.box[k].set)
			return ks_fail(err, KS_EINPUT, "%s: %s: the vehicle file gives no strut_box for this axle "
				"(add strut_box = { N1 = {{xmin, xmax}, {ymin, ymax}, {zmin, zmax}}, N3 = {...} } to its "
				"suspension)", cmd, ks_axle_names[k]);
	}
	if (!roll && (have_ay || args_has(a, A_MODEL))) {
		char *u = gram_usage(a->cmd, 0);
		ks_fail(err, KS_EINPUT, "%s: AY and %s= go with %s=%s; usage: %s", cmd, model_key, objective,
			ks_objective_names[OBJ_ROLL], u);
		free(u);
		return KS_EINPUT;
	}
	if (roll && ay == 0)
		return ks_fail(err, KS_EINPUT, "%s: AY must not be 0 (no roll to minimise)", cmd);

	/* what the undo history calls this change */
	if (roll)
		snprintf(what, sizeof what, "%s %g %s=%s", cmd, ay, model_key, corn_model_names[model]);
	else
		snprintf(what, sizeof what, "%s", cmd);
	if (roll)
		return opt_roll(s, use, both, ay, model, do_apply, cmd, what, out, err);
	return opt_K(s, use, both, do_apply, cmd, what, out, err);
}
