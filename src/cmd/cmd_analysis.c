/* cmd_analysis.c - `analyze` (the paper's linear kinestatics) and its
 * record; the load cases to equilibrium are cmd_loadcase.c. */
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
	int rockers = 0, heave = 0;
	for (int i = 0; i < KS_NCORNERS; i++) {
		rockers |= v->corner[i].rocker.on;
		heave |= v->corner[i].heave.on;
	}
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner_kin *c = &k->c[i];
		struct rec *o = rec_obj(cs, ks_corner_names[i]);
		rec_label(rec_vec(o, "rs", c->r_s, 6, NULL), "r_s  strut line");
		rec_label(rec_vec(o, "SH", c->S_H, 6, NULL), "S_H  instantaneous screw");
		rec_label(rec_vec(o, "rH", c->r_H, 6, NULL), "r_H  vertical line at P");
		rec_label(rec_int(o, "rank", c->rank), "rank of the 5 wrenches");
		if (rockers) /* a rocker's spring is not the strut N1-N3: length, ratio and K are the spring's */
			rec_label(rec_str(o, "spring", v->corner[i].rocker.on ? "rocker" : "strut"),
				"spring acts through");
		rec_label(rec_num(o, "strut_length", c->strut_length, "mm"), rockers ? "spring length" : "strut length");
		rec_label(rec_num(o, "ks", susp_rate(&v->corner[i]), "N/mm"), "ks  strut spring");
		rec_label(rec_num(o, "motion_ratio", c->ratio, NULL), "motion ratio");
		rec_label(rec_num(o, "K", c->K, "N/mm"), "K  wheel rate, eq. 25");
		if (heave) /* the axle's heave spring between its two rockers */
			rec_label(v->corner[i].heave.on ? rec_num(o, "heave_spring", v->corner[i].heave.rate, "N/mm")
				: rec_null_words(o, "heave_spring", "none", "N/mm"), "heave spring");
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
