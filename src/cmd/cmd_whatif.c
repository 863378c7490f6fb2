/* cmd_whatif.c - the what-if commands: `baseline` pins the design
 * as it is, `compare` shows every named result (quantities.h) of the
 * baseline beside the live model's, with their change, and what was moved
 * or changed between them.  Both leave the model alone. */
#include "ay_sweep.h"
#include "quantities.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* the baseline as it is (NULL: none) pinned: what baseline and a load's undo share */
static void baseline_pin(struct session *s, const struct vehicle *v, const char *what, const char *file)
{
	s->baseline_gen++;
	if (!v) {
		free(s->baseline);
		s->baseline = NULL;
		return;
	}
	if (!s->baseline && !(s->baseline = malloc(sizeof *s->baseline)))
		return;
	*s->baseline = *v;
	snprintf(s->baseline_what, sizeof s->baseline_what, "%s", what);
	snprintf(s->baseline_file, sizeof s->baseline_file, "%s", file);
}

void session_set_baseline(struct session *s, const struct vehicle *v, const char *what)
{
	free(s->cleared); /* (a baseline pinned or cleared by hand: no load's undo brings the old one back) */
	s->cleared = NULL;
	baseline_pin(s, v, what, s->model.path);
}

void session_baseline_undone(struct session *s, struct rec *r)
{
	char note[400];
	if (!s->cleared)
		return;
	if (!s->baseline && s->model.gen == s->cleared_before) {
		baseline_pin(s, s->cleared, s->cleared_what, s->cleared_file);
		snprintf(note, sizeof note, "pinned again (%s): the load that cleared it undone", s->baseline_what);
	} else if (s->baseline && s->model.gen == s->cleared_after &&
		   !memcmp(s->baseline, s->cleared, sizeof *s->baseline)) {
		baseline_pin(s, NULL, NULL, NULL);
		snprintf(note, sizeof note, "cleared again: it was %s, another vehicle's design", s->cleared_what);
	} else {
		return;
	}
	rec_label(rec_str(r, "baseline", note), "baseline");
}

/* a and b name one file */
static int same_file(const char *a, const char *b)
{
	struct stat sa, sb;
	return *a && *b && stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void session_vehicle_replaced(struct session *s, const char *file, const char *pin, struct rec *r)
{
	char q[1400], note[1400];
	if (!s->baseline)
		return;
	if (same_file(file, s->baseline_file) || same_file(file, s->model.path)) {
		snprintf(note, sizeof note, "kept (%s): %s loaded again", s->baseline_what,
			same_file(file, s->baseline_file) ? "the file it was pinned on" : "the live model's file");
	} else {
		snprintf(q, sizeof q, "a baseline is pinned (%s): keep it to compare %s, another vehicle, against it? (y/n)",
			s->baseline_what, file);
		if (s->confirm && s->confirm(s, q)) {
			snprintf(note, sizeof note, "kept (%s), as asked: the changes are against another vehicle's design",
				s->baseline_what);
		} else {
			snprintf(note, sizeof note, "cleared: it was %s, another vehicle's design (%s pins this one's; "
				"undo brings it back)", s->baseline_what, pin);
			free(s->cleared);
			s->cleared = s->baseline; /* (kept for the load's undo: the model's previous state is the last step) */
			snprintf(s->cleared_what, sizeof s->cleared_what, "%s", s->baseline_what);
			snprintf(s->cleared_file, sizeof s->cleared_file, "%s", s->baseline_file);
			s->cleared_before = s->model.nundo > 0 ? s->model.undo[s->model.nundo - 1].gen : 0;
			s->cleared_after = s->model.gen;
			s->baseline = NULL;
			s->baseline_gen++;
		}
	}
	rec_label(rec_str(r, "baseline", note), "baseline");
}

/* what the model is: after its last change, else as loaded */
static void describe(const struct session *s, char *buf, size_t n)
{
	if (s->model.nundo > 0)
		snprintf(buf, n, "after %.127s", s->model.undo[s->model.nundo - 1].what);
	else
		snprintf(buf, n, "as loaded from %.120s", s->model.path[0] ? s->model.path : "its file");
}

enum ks_status cmd_baseline(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	char what[160], then[96];
	*out = rec_obj(NULL, NULL);
	rec_bool(*out, "ok", 1);
	if (args_has(a, A_BASELINE_CLEAR)) {
		session_set_baseline(s, NULL, NULL);
		rec_label(rec_bool(*out, "pinned", 0), "baseline pinned");
		return KS_OK;
	}
	describe(s, what, sizeof what);
	session_set_baseline(s, &s->model.veh, what);
	if (!s->baseline)
		return ks_fail(err, KS_ENOMEM, "%s: out of memory", a->cmd->name);
	rec_label(rec_bool(*out, "pinned", 1), "baseline pinned");
	rec_label(rec_str(*out, "design", s->baseline_what), "the design");
	snprintf(then, sizeof then, "%s shows every result beside it; the dashboard its changes",
		gram_command_name(a, KC_COMPARE));
	rec_label(rec_str(*out, "then", then), "then");
	return KS_OK;
}

/* every named quantity of v, NAN where one cannot be computed (all at once,
 * else one by one so that one failure does not hide the others) */
static void evaluate(const struct vehicle *v, const struct qty_case *qc, double *val, struct cornering *work)
{
	int *idx = calloc((size_t)qty_count, sizeof *idx);
	struct ks_err e;
	if (!idx) {
		for (int i = 0; i < qty_count; i++)
			val[i] = NAN;
		return;
	}
	for (int i = 0; i < qty_count; i++)
		idx[i] = i;
	if (qty_eval(v, qc, idx, qty_count, val, work, &e))
		for (int i = 0; i < qty_count; i++)
			if (qty_eval(v, qc, &idx[i], 1, &val[i], work, &e))
				val[i] = NAN;
	free(idx);
}

/* a result, or null where it could not be computed (the table says
 * "unknown") */
static void num_or_null(struct rec *o, const char *key, double x, const char *unit)
{
	if (isfinite(x))
		rec_num(o, key, x, unit);
	else
		rec_null_words(o, key, "unknown", NULL);
}

/* the record's "changed" object, made at the first change */
static struct rec *changed(struct rec *r, struct rec **moved)
{
	if (!*moved)
		*moved = rec_label(rec_obj(r, "changed"), "changed since the baseline");
	return *moved;
}

/* the hardpoints, rates and springs that differ between b (baseline) and v */
static void changes(struct rec *r, const struct vehicle *b, const struct vehicle *v)
{
	struct rec *moved = NULL;
	char key[64];
	for (int i = 0; i < KS_NCORNERS; i++) {
		const struct corner *cb = &b->corner[i], *cv = &v->corner[i];
		const struct susp_layout *L = susp_layout(cv->kind);
		if (cb->kind != cv->kind) {
			snprintf(key, sizeof key, "%s.type", ks_corner_names[i]);
			rec_str(changed(r, &moved), key, L->name);
			continue;
		}
		for (int k = 0; k < L->npts; k++) {
			vec3 d;
			v3_sub(cv->pt[k], cb->pt[k], d);
			if (d[0] == 0 && d[1] == 0 && d[2] == 0)
				continue;
			snprintf(key, sizeof key, "%s.%s", ks_corner_names[i], L->pt[k]);
			rec_vec(changed(r, &moved), key, d, 3, "mm");
		}
		if (susp_rate(cb) != susp_rate(cv)) {
			snprintf(key, sizeof key, "%s.spring", ks_corner_names[i]);
			rec_num(changed(r, &moved), key, susp_rate(cv) - susp_rate(cb), "N/mm");
		}
	}
	if (b->mass != v->mass || memcmp(b->cg, v->cg, sizeof b->cg)) {
		struct rec *c = changed(r, &moved);
		vec3 d;
		v3_sub(v->cg, b->cg, d);
		if (b->mass != v->mass)
			rec_num(c, "mass", v->mass - b->mass, "kg");
		if (memcmp(b->cg, v->cg, sizeof b->cg))
			rec_vec(c, "cg", d, 3, "mm");
	}
	if (!moved)
		rec_label(rec_str(r, "changed", "nothing: the design is the baseline's"), "changed since the baseline");
}

enum ks_status cmd_compare(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	struct qty_case qc;
	double *base, *now;
	struct cornering *work;
	struct rec *r, *res;
	int only_changed = args_has(a, A_CHANGED), unchanged = 0;
	if (!s->baseline)
		return ks_fail(err, KS_EINPUT, "%s: no baseline yet (%s pins the design as it is; change it, then %s)",
			a->cmd->name, gram_command_name(a, KC_BASELINE), a->cmd->name);
	qc.ay = ay_current(s, a);
	qc.ax = ax_current(s, a);
	qc.model = (enum load_model)args_index(a, A_MODEL, s->cornering && !args_has(a, A_AY) ?
		(int)s->cornering->model : LOAD_PAPER);
	base = malloc(2 * (size_t)qty_count * sizeof *base);
	work = malloc(sizeof *work);
	if (!base || !work) {
		free(base);
		free(work);
		return ks_fail(err, KS_ENOMEM, "%s: out of memory", a->cmd->name);
	}
	now = base + qty_count;
	evaluate(s->baseline, &qc, base, work);
	evaluate(&s->model.veh, &qc, now, work);
	free(work);

	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "baseline", s->baseline_what), "baseline");
	rec_label(rec_num(r, "ay", qc.ay, "m/s^2"), "lateral acceleration AY");
	rec_label(rec_str(r, "model", corn_model_names[qc.model]), "load model");
	res = rec_table(rec_label(rec_obj(r, "results"), "result"), REC_T_ROWS);
	for (int i = 0; i < qty_count; i++) {
		const struct qty_def *q = &qty_table[i];
		struct rec *o;
		/* changed: the same to 1e-9 of its size is unchanged (a move and
		 * its undo leave rounding behind); one that could not be computed
		 * (an AY beyond the equilibrium) is listed, as unknown */
		if (only_changed && isfinite(now[i]) && isfinite(base[i]) &&
		    fabs(now[i] - base[i]) <= 1e-9 * fmax(1, fabs(base[i]))) {
			unchanged++;
			continue;
		}
		o = rec_label(rec_obj(res, q->name), q->label);
		num_or_null(o, "baseline", base[i], q->unit);
		num_or_null(o, "now", now[i], q->unit);
		num_or_null(o, "change", now[i] - base[i], q->unit);
	}
	/* (after the results: the AX of their last rows, those of braking or traction) */
	rec_label(rec_num(r, "ax", qc.ax, "m/s^2"), "AX of the results at AX");
	if (only_changed)
		rec_label(rec_int(r, "unchanged", unchanged), "results the same (not listed)");
	changes(r, s->baseline, &s->model.veh);
	free(base);
	*out = r;
	return KS_OK;
}
