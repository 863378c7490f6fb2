/* cmd_sens.c - `sens QUANTITY`: which hardpoint coordinate matters, the
 * derivative of a quantity by each coordinate of every axle (or left
 * corner) by central differences, ranked by magnitude, on copies of the
 * model (the live model is left as it was) and on every core. */
#include "mc_stats.h"
#include "study_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SENS_STEP 0.5   /* mm: the default step of sens */
#define SENS_TOP 20     /* rows sens shows by default */

/* the unit of a derivative of a quantity in unit u per mm */
static const char *per_mm(const char *u)
{
	static const struct { const char *u, *d; } t[] = {
		{ "deg", "deg/mm" }, { "mm", "mm/mm" }, { "N/mm", "N/mm per mm" }, { "deg/mm", "deg/mm per mm" },
		{ "deg/g", "deg/g per mm" }, { "%", "% per mm" }, { "N", "N/mm" }, { "N m/deg", "N m/deg per mm" },
		{ "deg/deg", "deg/deg per mm" }, { "Hz", "Hz/mm" },
	};
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
		if (u && !strcmp(u, t[i].u))
			return t[i].d;
	return "1/mm"; /* a ratio's (sens.sh checks that every other unit is in t) */
}

struct sens_job {
	const struct vehicle *v;
	const struct study_coord *c;
	int q;
	int parts;                 /* keep=parts: each moved corner assembled from its parts */
	struct qty_case qc;
	double h;
	double *d;                 /* derivative per coordinate */
	struct study_fail *fail;   /* per worker */
};

static void sens_one(void *ctx, int j, int w, struct cornering *work)
{
	struct sens_job *J = ctx;
	struct vehicle vv;
	struct ks_err e;
	double qp, qm, delta;
	enum ks_status st;
	enum ks_status (*apply)(const struct vehicle *, const struct study_coord *, const double *, int,
		struct vehicle *, struct ks_err *) = J->parts ? asm_study_apply : study_apply;
	delta = J->h;
	if ((st = apply(J->v, &J->c[j], &delta, 1, &vv, &e)) == KS_OK)
		st = qty_eval(&vv, &J->qc, &J->q, 1, &qp, work, &e);
	if (st == KS_OK) {
		delta = -J->h;
		if ((st = apply(J->v, &J->c[j], &delta, 1, &vv, &e)) == KS_OK)
			st = qty_eval(&vv, &J->qc, &J->q, 1, &qm, work, &e);
		if (st)
			ks_err_prefix(&e, "at -%g mm", J->h);
	} else {
		ks_err_prefix(&e, "at +%g mm", J->h);
	}
	if (st) {
		char name[64];
		ks_err_prefix(&e, "%s %c", study_point_name(J->v, &J->c[j], name, sizeof name), 'x' + J->c[j].axis);
		study_fail_note(&J->fail[w], j, &e);
		J->d[j] = NAN;
		return;
	}
	J->d[j] = (qp - qm) / (2 * J->h);
}

enum ks_status cmd_sens(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	struct study_coord c[STUDY_MAXCOORDS];
	int nc = 0, q = args_index(a, A_QUANTITY, 0), side = args_index(a, A_SIDE, SIDE_BOTH);
	int nt = study_threads(a), top = (int)args_num(a, A_TOP, SENS_TOP);
	double h = args_num(a, A_STEP, SENS_STEP), nominal;
	const struct qty_def *qd = &qty_table[q];
	struct sens_job J;
	struct study_fail ff;
	struct study_rank *rank;
	struct rec *r, *rows;
	enum ks_status st;
	int done, stopped = 0;

	memset(&J, 0, sizeof J);
	J.qc.ay = ay_current(s, a);
	J.qc.ax = ax_current(s, a);
	J.qc.model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	J.parts = args_index(a, A_KEEP, KEEP_POINTS) == KEEP_PARTS;
	/* the coordinates: every point of every axle (mirrored) or left corner */
	for (int ax = 0; ax < KS_NAXLES; ax++) {
		int l = ks_corner_at(ax, 0), rt = ks_corner_at(ax, 1);
		const struct susp_layout *L = susp_layout(v->corner[l].kind);
		if (side == SIDE_BOTH && v->corner[l].kind != v->corner[rt].kind)
			return ks_fail(err, KS_EINPUT, "%s: the %s axle's corners are of two types: they cannot be moved as "
				"mirrors (%s=%s moves the left corner alone)", a->cmd->name, ks_axle_names[ax],
				gram_opt_key(a->form, A_SIDE), ks_side_names[SIDE_LEFT]);
		for (int p = 0; p < L->npts; p++)
			for (int k = 0; k < 3 && !(J.parts && p == SUSP_CONTACT); k++) {
				struct study_coord *cc = &c[nc++];
				memset(cc, 0, sizeof *cc);
				cc->corner[0] = l;
				cc->corner[1] = rt;
				cc->ncorners = side == SIDE_BOTH ? 2 : 1;
				cc->pt = p;
				cc->axis = k;
			}
	}
	if (J.parts && (st = keep_parts_check(a, v, c, nc, err)))
		return st;
	if ((st = qty_eval(v, &J.qc, &q, 1, &nominal, NULL, err))) {
		ks_err_prefix(err, "%s: %s of the model as it is", a->cmd->name, qd->name);
		return st;
	}
	J.v = v;
	J.c = c;
	J.q = q;
	J.h = h;
	J.d = calloc((size_t)nc, sizeof *J.d);
	J.fail = calloc((size_t)nt, sizeof *J.fail);
	rank = calloc((size_t)nc, sizeof *rank);
	if (!J.d || !J.fail || !rank) {
		free(J.d), free(J.fail), free(rank);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	done = (int)study_run_items(s, a->cmd->name, "coordinates", nc, nt, 1, sens_one, &J, J.fail, &ff, &stopped, err);
	st = KS_OK;
	if (done < 0)
		st = KS_ENOMEM;
	else if (stopped)
		st = ks_fail(err, KS_EINTR, "%s: interrupted after %d of %d coordinates; the model is unchanged",
			a->cmd->name, done, nc);
	else if (ff.item >= 0)
		st = ks_fail(err, KS_ECLOSE, "%s: %s", a->cmd->name, ff.msg);
	if (st) {
		free(J.d), free(J.fail), free(rank);
		return st;
	}
	for (int j = 0; j < nc; j++)
		rank[j] = (struct study_rank){ j, J.d[j] };
	qsort(rank, (size_t)nc, sizeof *rank, study_rank_cmp);

	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "quantity", qd->name), "quantity");
	rec_label(rec_str(r, "what", qd->label), "what it is");
	rec_label(rec_num(r, "value", nominal, qd->unit), "its value now");
	if (study_needs_ay(&q, 1)) {
		rec_label(rec_num(r, "ay", J.qc.ay, "m/s^2"), "lateral acceleration AY");
		rec_label(rec_str(r, "model", corn_model_names[J.qc.model]), "load model");
	}
	if (study_needs_ax(&q, 1))
		rec_label(rec_num(r, "ax", J.qc.ax, "m/s^2"), "longitudinal acceleration AX");
	rec_label(rec_str(r, "side", ks_side_names[side]), "moved");
	rec_label(rec_str(r, "keep", ks_keep_names[J.parts ? KEEP_PARTS : KEEP_POINTS]), "kept");
	rec_label(rec_num(r, "step", h, "mm"), "central-difference step");
	rec_label(rec_int(r, "coordinates", nc), "coordinates");
	rec_label(rec_str(r, "unit", per_mm(qd->unit)), "derivative unit");
	rows = rec_label(rec_arr(r, "rows"), "ranked by |derivative|");
	for (int i = 0; i < nc && i < top; i++) {
		char name[64];
		const struct study_coord *cc = &c[rank[i].j];
		struct rec *row = rec_obj(rows, NULL);
		char axis[2] = { (char)('x' + cc->axis), 0 };
		rec_str(row, "point", study_point_name(v, cc, name, sizeof name));
		rec_str(row, "axis", axis);
		rec_num(row, "derivative", rank[i].d, NULL);
		rec_str(row, "unit", per_mm(qd->unit));
	}
	free(J.d), free(J.fail), free(rank);
	*out = r;
	return KS_OK;
}
