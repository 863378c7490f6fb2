/* cmd_analysis.c - `analyze` (the paper's linear kinestatics) and `corner`
 * (steady-state cornering to equilibrium), and their records. */
#include "commands.h"
#include "roll_report.h"
#include "warnings.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


struct rec *rec_corners(struct rec *parent, const struct vehicle *v, const struct vehicle_kin *k)
{
	struct rec *cs = rec_label(rec_obj(parent, "corners"), "corners, eqs. 13-25");
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner_kin *c = &k->c[i];
		struct rec *o = rec_obj(cs, ks_corner_names[i]);
		rec_label(rec_vec(o, "rs", c->r_s, 6, NULL), "r_s  strut line");
		rec_label(rec_vec(o, "SH", c->S_H, 6, NULL), "S_H  instantaneous screw");
		rec_label(rec_vec(o, "rH", c->r_H, 6, NULL), "r_H  vertical line at P");
		rec_label(rec_int(o, "rank", c->rank), "rank of the 5 wrenches");
		rec_label(rec_num(o, "strut_length", c->strut_length, "mm"), "strut length");
		rec_label(rec_num(o, "ks", susp_rate(&v->corner[i]), "N/mm"), "ks  strut spring");
		rec_label(rec_num(o, "motion_ratio", c->ratio, NULL), "motion ratio");
		rec_label(rec_num(o, "K", c->K, "N/mm"), "K  wheel rate, eq. 25");
	}
	return cs;
}

static void add_columns(struct rec *parent, const char *key, const char *label, const screw6 *cols, int n)
{
	struct rec *m = rec_label(rec_arr(parent, key), label);
	for (int i = 0; i < n; i++)
		rec_vec(m, NULL, cols[i], 6, NULL);
}

enum ks_status cmd_analyze(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	return rec_analyze(&s->model.veh, args_num(a, A_AY, 0), out, err);
}

enum ks_status rec_analyze(const struct vehicle *v, double ay, struct rec **out, struct ks_err *err)
{
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	enum ks_status st;
	screw6 w;
	struct rec *r, *ax;

	if ((st = veh_config_rest(v, &cfg, err)) || (st = veh_kinematics(v, &cfg, &k, err)))
		return st;
	veh_cornering_wrench(v, ay, w);
	if ((st = veh_kinestatic(&k, w, &ks, err))) {
		ks_err_prefix(err, "at AY = %g m/s^2", ay);
		return st;
	}

	/* in the order of the paper's numerical example */
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "vehicle", v->name), "vehicle");
	rec_label(rec_num(r, "ay", ay, "m/s^2"), "lateral acceleration AY");
	rec_label(rec_vec(r, "wrench", w, 6, NULL), "w  cornering wrench on the body [f N; m N mm], eq. 12");
	add_columns(r, "Jp", "Jp = [r_H1 r_H2 r_H3], eq. 29 (a column a row: lines [s; r x s], r x s in mm)", k.Jp, 3);
	add_columns(r, "Jrp", "Jrp = [R_H1 R_H2 R_H3] (a column a row: twists [v; w], v in mm)", k.Jrp, 3);
	rec_label(rec_vec(r, "rR", k.rR, 3, "mm"), "r_Hi.R_Hi");
	rec_label(rec_vec(r, "lambda", ks.lambda, 3, "N"), "lambda  spring forces, eq. 31");
	rec_corners(r, v, &k);
	rec_label(rec_vec(r, "n", k.n, 3, NULL), "n  r_H4 = sum n_i r_Hi, eq. 27");
	{
		struct rec *m = rec_label(rec_arr(r, "stiffness"), "stiffness matrix, eq. 32");
		for (int i = 0; i < 3; i++)
			rec_vec(m, NULL, k.Kmat[i], 3, "N/mm");
	}
	rec_label(rec_vec(r, "dl", ks.dl, 3, "mm"), "dl  wheel travel at P, eq. 33");
	rec_label(rec_num(r, "dl_RR", ks.dl[3], "mm"), "dl of RR = r_H4.D_r");
	rec_label(rec_vec(r, "Dr", ks.Dr, 6, NULL), "D_r  body's motion [v mm; w rad], eq. 35");
	rec_label(rec_num(r, "roll_deg", ks.Dr[3] * DEG, "deg"), "roll q4");
	rec_label(rec_num(r, "pitch_deg", ks.Dr[4] * DEG, "deg"), "pitch q5");
	ax = rec_label(rec_obj(r, "roll_axis"), "S_r  roll axis");
	if (ks.axis_kind >= 0) {
		rec_label(rec_vec(ax, "direction", ks.axis_dir, 3, NULL), "direction");
		rec_label(rec_vec(ax, "point", ks.axis_point, 3, "mm"), "point nearest O");
		if (isfinite(ks.axis_pitch))
			rec_label(rec_num(ax, "pitch", ks.axis_pitch, "mm/rad"), "pitch");
		else
			rec_null(ax, "pitch");
	} else {
		rec_null(ax, "direction");
		rec_null(ax, "point");
		rec_null(ax, "pitch");
	}
	{ /* beyond the paper: the anti-roll bars, tyre rates and wheel loads
	   * (roll_report.h), so the result shows the roll stiffness a real car has */
		struct roll_report rr;
		struct ks_err why;
		rec_roll_sections(r, v, &rr, rrep_linear(v, &k, &ks, ay, &rr, &why), &why, 1);
	}
	rec_plausibility(r, v, &k);
	*out = r;
	return KS_OK;
}

static void state_fields(struct rec *o, const struct corn_state *st, int with_dl)
{
	rec_label(rec_num(o, "roll_deg", st->roll * DEG, "deg"), "roll");
	rec_label(rec_num(o, "pitch_deg", st->pitch * DEG, "deg"), "pitch");
	rec_label(rec_num(o, "heave_mm", st->heave, "mm"), "heave");
	rec_label(rec_vec(o, "cg", st->cg, 3, "mm"), "CG");
	if (with_dl) {
		rec_vec(o, "dl", st->dl, 4, "mm");
		rec_vec(o, "force", st->force, 4, "N");
	}
}

struct rec *rec_cornering(const struct vehicle *v, const struct cornering *c)
{
	struct rec *r = rec_obj(NULL, NULL), *sp, *h;
	rec_label(rec_num(r, "ay", c->ay, "m/s^2"), "lateral acceleration AY");
	rec_label(rec_str(r, "model", corn_model_names[c->model]), "load model");
	state_fields(r, &c->final, 0);
	rec_label(rec_int(r, "iterations", c->iterations), "iterations");
	rec_label(rec_bool(r, "converged", c->converged), "converged");
	if (!c->converged) {
		char w[200];
		snprintf(w, sizeof w, "not converged after %d iteration%s: the largest virtual-spring change is %.3g mm; "
			"the state shown is where the iteration stopped", c->iterations, c->iterations == 1 ? "" : "s",
			c->residual);
		rec_label(rec_str(r, "warning", w), "warning");
	}
	sp = rec_label(rec_obj(r, "springs"), "struts");
	for (int i = 0; i < KS_NCORNERS; i++) {
		struct rec *o = rec_obj(sp, ks_corner_names[i]);
		rec_label(rec_num(o, "length_change_mm", c->final.strut_dl[i], "mm"), "length change");
		rec_label(rec_num(o, "force_N", c->final.force[i], "N"), "force (compression > 0)");
		rec_label(rec_bool(o, "on", !v->corner[i].spring_off), "spring on");
	}
	{ /* beyond the paper: the anti-roll bars, tyre rates and wheel loads
	   * (roll_report.h), so the result shows the roll stiffness a real car has */
		struct roll_report rr;
		struct ks_err why;
		rec_roll_sections(r, v, &rr, rrep_cornering(v, c, &rr, &why), &why, 1);
	}
	/* the iterations in the JSON and Lua; in a table only when asked for
	 * (corner AY history, show iterations), so the table stays short and
	 * the convergence can still be read when it is wanted */
	h = rec_table(rec_label(rec_arr(r, "history"), "iterations"), REC_T_HIDE);
	for (int i = 0; i < c->nhist; i++)
		state_fields(rec_obj(h, NULL), &c->hist[i], 1);
	return r;
}

/* "corner: at AY = 3 m/s^2: ..." */
static enum ks_status at_ay(const char *cmd, double ay, enum ks_status st, struct ks_err *err)
{
	ks_err_prefix(err, "%s: at AY = %g m/s^2", cmd, ay);
	return st;
}

enum ks_status need_cornering(const struct session *s, const struct cmd_args *a, const char *what,
		struct ks_err *err)
{
	char corner[64];
	if (s->cornering)
		return KS_OK;
	return ks_fail(err, KS_EINPUT, "%s %s: no cornering result yet (run %s first)", a->cmd->name, what,
		gram_say(a, KC_CORNER, 0, corner, sizeof corner));
}

enum ks_status cmd_corner(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	enum load_model model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	int check = args_has(a, A_CHECK), maxiter = (int)args_num(a, A_MAXITER, CORN_MAXITER);
	double ay = args_num(a, A_AY, 0);
	enum ks_status st;
	struct cornering *c, *x = NULL;

	c = malloc(sizeof *c);
	if (!c)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	if ((st = corn_solve_n(v, ay, model, maxiter, c, err))) {
		free(c);
		return at_ay(a->cmd->name, ay, st, err);
	}
	if (check) {
		x = malloc(sizeof *x);
		if (!x || (st = corn_check(v, ay, model, x, err))) {
			free(c);
			free(x);
			return x ? at_ay(a->cmd->name, ay, st, err) : ks_fail(err, KS_ENOMEM, "out of memory");
		}
	}
	*out = rec_cornering(v, c);
	if (args_has(a, A_HISTORY))
		rec_table((struct rec *)rec_get(*out, "history"), 0);
	if (check) {
		struct rec *ck = rec_label(rec_obj(*out, "check"), "exact check (Newton on the virtual work)");
		struct rec *d;
		state_fields(ck, &x->final, 0);
		rec_label(rec_int(ck, "iterations", x->iterations), "Newton steps");
		{
			struct roll_report rr;
			struct ks_err why;
			rec_roll_sections(ck, v, &rr, rrep_cornering(v, x, &rr, &why), &why, 0);
		}
		d = rec_label(rec_obj(*out, "difference"), "difference (paper - check)");
		rec_label(rec_num(d, "roll_deg", (c->final.roll - x->final.roll) * DEG, "deg"), "roll");
		rec_label(rec_num(d, "pitch_deg", (c->final.pitch - x->final.pitch) * DEG, "deg"), "pitch");
		rec_label(rec_num(d, "heave_mm", c->final.heave - x->final.heave, "mm"), "heave");
		{
			vec3 dc;
			v3_sub(c->final.cg, x->final.cg, dc);
			rec_label(rec_vec(d, "cg", dc, 3, "mm"), "CG");
		}
		free(x);
	}
	free(s->cornering);
	s->cornering = c;
	return KS_OK;
}
