/* cmd_sweep.c - `sweep ay AY0 AY1 STEP` and `sweep POINT AXIS FROM TO STEP`:
 * what-if tables against lateral acceleration or one hardpoint coordinate,
 * on copies of the model (the live model is left as it was).  A sweep's
 * record is a chart record (rows.h), kept in the session for `plot sweep`
 * and `export sweep`.
 *
 * The AY of a point sweep (the "current AY"): ay=A if given, else the AY of
 * the last `corner`, else 3 m/s^2. */
#include "commands.h"
#include "rows.h"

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

static enum ks_status sweep_ay(struct session *s, struct rows_opts *o, struct rec **out, struct ks_err *err)
{
	static const char usage[] = "usage: sweep ay AY0 AY1 STEP [model=paper|linkage] (m/s^2)";
	double a0, a1, step;
	char title[160];
	struct rec *r, *rows;
	enum ks_status st;
	if (o->npos != 4 || o->have_ay || o->equilibrium)
		return ks_fail(err, KS_EINPUT, "%s", usage);
	if ((st = arg_number("sweep", "AY0 (m/s^2)", o->pos[1], &a0, err)) ||
	    (st = arg_number("sweep", "AY1 (m/s^2)", o->pos[2], &a1, err)) ||
	    (st = arg_number("sweep", "STEP (m/s^2)", o->pos[3], &step, err)))
		return st;
	snprintf(title, sizeof title, "Cornering equilibrium against lateral acceleration, model %s",
		corn_model_names[o->model]);
	r = rows_chart("sweep", title, "ay", "lateral acceleration AY (m/s^2)");
	rec_label(rec_str(r, "sweep", "ay"), "swept");
	rec_label(rec_str(r, "model", corn_model_names[o->model]), "load model");
	rows = rec_label(rec_arr(r, "rows"), "data");
	if ((st = rows_ay(s, "sweep", a0, a1, step, o->model, 1, rows, err))) {
		rec_free(r);
		return st;
	}
	*out = r;
	return KS_OK;
}

static enum ks_status sweep_point(struct session *s, struct rows_opts *o, struct rec **out, struct ks_err *err)
{
	static const char usage[] = "usage: sweep POINT AXIS FROM TO STEP [ay=AY] [model=paper|linkage] [corner]"
		" (POINT as in set: front.N3, FL.N51, ...; AXIS x, y or z; mm)";
	const struct vehicle *v = &s->model.veh;
	char target[32], title[200], xlabel[96], *dot;
	const char *point;
	int cs[2], nc, axis, n, idx;
	double from, to, step, ay;
	enum load_model model = o->model;
	struct cornering *c = NULL;
	struct rec *r, *rows;
	struct rows_pace pace;
	enum ks_status st = KS_OK;

	if (o->npos != 5)
		return ks_fail(err, KS_EINPUT, "%s", usage);
	dot = strchr(o->pos[0], '.');
	if (!dot || dot == o->pos[0] || (size_t)(dot - o->pos[0]) >= sizeof target)
		return ks_fail(err, KS_EINPUT, "sweep: POINT must be AXLE_OR_CORNER.POINT (e.g. front.N3), not '%s'; "
			"or sweep ay AY0 AY1 STEP", o->pos[0]);
	snprintf(target, sizeof target, "%.*s", (int)(dot - o->pos[0]), o->pos[0]);
	point = dot + 1;
	if (!(nc = model_target(target, cs)))
		return ks_fail(err, KS_EINPUT, "sweep: unknown axle or corner '%s' (accepted: front, rear, FL, FR, "
			"RL, RR)", target);
	if ((idx = susp_point_index(v->corner[cs[0]].kind, point)) < 0) {
		struct vehicle tmp;
		vec3 z = { 0, 0, 0 };
		st = model_set_point(v, target, point, z, &tmp, err); /* its message names the points */
		ks_err_prefix(err, "sweep");
		return st ? st : KS_EINPUT;
	}
	if (strlen(o->pos[1]) != 1 || !strchr("xyz", o->pos[1][0]))
		return ks_fail(err, KS_EINPUT, "sweep: AXIS must be x, y or z, not '%s'", o->pos[1]);
	axis = o->pos[1][0] - 'x';
	if ((st = arg_number("sweep", "FROM (mm)", o->pos[2], &from, err)) ||
	    (st = arg_number("sweep", "TO (mm)", o->pos[3], &to, err)) ||
	    (st = arg_number("sweep", "STEP (mm)", o->pos[4], &step, err)))
		return st;
	if ((st = rows_steps("sweep", from, to, step, &n, err)))
		return st;
	ay = o->have_ay ? o->ay : s->corner ? s->corner->ay : ROWS_DEFAULT_AY;
	if (o->equilibrium && !(c = malloc(sizeof *c)))
		return ks_fail(err, KS_ENOMEM, "out of memory");

	snprintf(title, sizeof title, "K, motion ratio and roll at AY = %g m/s^2 against %s.%s %c", ay, target,
		point, 'x' + axis);
	snprintf(xlabel, sizeof xlabel, "%s.%s %c (mm)", target, point, 'x' + axis);
	r = rows_chart("sweep", title, axis_key[axis], xlabel);
	rec_label(rec_str(r, "sweep", "point"), "swept");
	rec_label(rec_str(r, "point", o->pos[0]), "hardpoint");
	rec_label(rec_str(r, "axis", o->pos[1]), "coordinate");
	rec_label(rec_num(r, "ay", ay, "m/s^2"), "AY of the roll");
	rec_label(rec_str(r, "roll", o->equilibrium ? "linear (as analyze AY) and equilibrium (as corner AY)" :
		"linear kinestatics (as analyze AY)"), "roll from");
	if (o->equilibrium)
		rec_label(rec_str(r, "model", corn_model_names[model]), "load model");
	rows = rec_label(rec_arr(r, "rows"), "data");
	rows_pace_start(&pace, s);
	for (int i = 0; i < n; i++) {
		double x = rows_step_value(from, step, i);
		double xyz[3];
		struct vehicle next;
		struct vehicle_config cfg;
		struct vehicle_kin k;
		struct kinestatic kst;
		screw6 w;
		struct rec *row;
		if (session_interrupted(s)) {
			st = ks_fail(err, KS_EINTR, "sweep: interrupted at %s %c = %g mm (%d of %d steps done); the "
				"model is unchanged", o->pos[0], 'x' + axis, x, i, n);
			break;
		}
		rows_pace_step(&pace, (double)i / n, "what-if at %g mm", x);
		memcpy(xyz, v->corner[cs[0]].pt[idx], sizeof xyz);
		xyz[axis] = x;
		if ((st = model_set_point(v, target, point, xyz, &next, err))) {
			ks_err_prefix(err, "sweep: at %s %c = %g mm", o->pos[0], 'x' + axis, x);
			break;
		}
		veh_config_design(&cfg);
		if ((st = veh_kinematics(&next, &cfg, &k, err))) {
			ks_err_prefix(err, "sweep: at %s %c = %g mm", o->pos[0], 'x' + axis, x);
			break;
		}
		veh_cornering_wrench(&next, ay, w);
		if ((st = veh_kinestatic(&k, w, &kst, err))) {
			ks_err_prefix(err, "sweep: at %s %c = %g mm", o->pos[0], 'x' + axis, x);
			break;
		}
		row = rec_obj(rows, NULL);
		rows_num(row, axis_key[axis], x, "mm", "coordinate");
		for (int j = 0; j < nc; j++) {
			rows_num(row, k_key[cs[j]], k.c[cs[j]].K, "N/mm", k_label[cs[j]]);
			rows_num(row, ratio_key[cs[j]], k.c[cs[j]].ratio, NULL, ratio_label[cs[j]]);
		}
		rows_num(row, "roll_deg", kst.Dr[3] * DEG, "deg", "roll (linear)");
		rows_num(row, "pitch_deg", kst.Dr[4] * DEG, "deg", "pitch (linear)");
		if (c) {
			if ((st = corn_solve(&next, ay, model, c, err))) {
				ks_err_prefix(err, "sweep: at %s %c = %g mm", o->pos[0], 'x' + axis, x);
				break;
			}
			rows_num(row, "roll_eq_deg", c->final.roll * DEG, "deg", "roll (equilibrium)");
			rows_num(row, "pitch_eq_deg", c->final.pitch * DEG, "deg", "pitch (equilibrium)");
		}
	}
	rows_pace_done(&pace);
	free(c);
	if (st) {
		rec_free(r);
		return st;
	}
	*out = r;
	return KS_OK;
}

enum ks_status cmd_sweep(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	static const char usage[] = "usage: sweep ay AY0 AY1 STEP [model=paper|linkage] | sweep POINT AXIS FROM "
		"TO STEP [ay=AY] [corner] (e.g. sweep front.N3 z 600 750 10)";
	struct rows_opts o;
	struct rec *r = NULL;
	enum ks_status st;
	if ((st = rows_options("sweep", usage, argc - 1, argv + 1, &o, err)))
		return st;
	if (o.npos < 1)
		return ks_fail(err, KS_EINPUT, "%s", usage);
	st = !strcmp(o.pos[0], "ay") ? sweep_ay(s, &o, &r, err) : sweep_point(s, &o, &r, err);
	if (st)
		return st;
	rec_free(s->sweep);
	s->sweep = rec_clone(r, NULL);
	*out = r;
	return KS_OK;
}
