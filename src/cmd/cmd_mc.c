/* cmd_mc.c - `mc N`: how much the quantities scatter under the build
 * tolerances, N samples each an exact solve of its own vehicle, on copies
 * of the model (the live model is left as it was), on every core and in
 * shards (kinestat --shard).  By default (keep=parts) a sample is a vehicle
 * as a plant builds it: the body's mounts, the wheel carrier's own points
 * and the links' dimensions deviate and each corner is assembled at the
 * design wheel-centre height (assemble.h); keep=points moves the design's
 * joints as given.  A sample's
 * deviations are a function of the seed, its index and the coordinate's
 * (study.h), so a shard computes exactly the samples the whole run would;
 * `mc summary FILE` (cmd_mc_summary.c) is a form of it. */
#include "assemble.h"
#include "mc_stats.h"
#include "study_rows.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MC_TOL 0.5      /* mm: the default tolerance of mc */

struct mc_job {
	const struct vehicle *v;
	const struct study_coord *c;
	int nc;
	const int *q;
	int nq;
	struct qty_case qc;
	enum study_dist dist;
	int parts;                 /* keep=parts: the corners assembled from their parts */
	uint64_t seed;
	long first;                /* the global index of item 0 */
	double *val;               /* per item: nq */
	struct study_fail *fail;
	long *failed;              /* per worker */
	long done;                 /* the samples finished: the statistics' rows */
};

static void mc_devs(const struct mc_job *J, long global, double *d)
{
	for (int j = 0; j < J->nc; j++)
		d[j] = study_deviation(J->dist, J->c[j].tol, J->seed, (uint64_t)global, (uint64_t)j);
}

static void mc_one(void *ctx, int i, int w, struct cornering *work)
{
	struct mc_job *J = ctx;
	double d[STUDY_MAXCOORDS];
	struct vehicle vv;
	struct ks_err e;
	enum ks_status st;
	long g = J->first + i;
	mc_devs(J, g, d);
	if ((st = (J->parts ? asm_study_apply : study_apply)(J->v, J->c, d, J->nc, &vv, &e)) == KS_OK)
		st = qty_eval(&vv, &J->qc, J->q, J->nq, J->val + (size_t)i * J->nq, work, &e);
	if (st) {
		for (int k = 0; k < J->nq; k++)
			J->val[(size_t)i * J->nq + k] = NAN;
		ks_err_prefix(&e, "sample %ld", g + 1);
		study_fail_note(&J->fail[w], g, &e);
		J->failed[w]++;
	}
}

static void mc_row_x(void *ctx, long i, double *x)
{
	mc_devs(ctx, i, x);
}

/* coordinate j of every sample: its deviations, NaN where the sample failed */
static void mc_col(void *ctx, int j, const double *ok, double *col)
{
	const struct mc_job *J = ctx;
	long n = J->done;
	for (long i = 0; i < n; i++)
		col[i] = isfinite(ok[i]) ? study_deviation(J->dist, J->c[j].tol, J->seed, (uint64_t)(J->first + i),
			(uint64_t)j) : NAN;
}

/* A coordinate's name and column key: a point's (study.h), or with
 * keep=parts a link dimension's: "FL.N6-N7", a rod's length or an arm's
 * ball joint to its first pivot, "FL.N8-N91-N92", an arm's ball joint from
 * its pivot axis, key "d_FL_N6-N7_l_mm" (axis l: a length); or a body
 * point's copy on the carrier, "RL.NA@carrier", key "d_RL_NA@carrier_x_mm". */
static void mc_coord_names(const struct vehicle *v, const struct study_coord *c, char *name, size_t nn, char *key,
		size_t nk)
{
	const struct susp_layout *L = susp_layout(v->corner[c->corner[0]].kind);
	const char *who = ks_corner_names[c->corner[0]];
	char link[48] = "";
	if (c->axis >= ASM_ROCKER) {
		static const char *const mount[ASM_ROCKER_MOUNTS] = { "axis1", "axis2", "spring2" };
		int m = (c->axis - ASM_ROCKER) / 3;
		snprintf(name, nn, "%s.rocker.%s", who, mount[m]);
		snprintf(key, nk, "d_%s_rocker.%s_%c_mm", who, mount[m], 'x' + (c->axis - ASM_ROCKER) % 3);
		return;
	}
	if (c->axis == ASM_ROD_LENGTH) {
		snprintf(name, nn, "%s.rocker.rod", who);
		snprintf(key, nk, "d_%s_rocker.rod_l_mm", who);
		return;
	}
	if (c->axis >= ASM_ON_CARRIER) {
		snprintf(name, nn, "%s.%s@carrier", who, L->pt[c->pt]);
		snprintf(key, nk, "d_%s_%s@carrier_%c_mm", who, L->pt[c->pt], 'x' + c->axis - ASM_ON_CARRIER);
		return;
	}
	if (c->axis != ASM_LENGTH) {
		study_point_name(v, c, name, nn);
		study_coord_key(v, c, "d_", key, nk);
		return;
	}
	for (int k = 0, li = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		if (ch->kind != CHAIN_ROD && ch->kind != CHAIN_ARM)
			continue;
		if (li == c->pt)
			snprintf(link, sizeof link, "%s-%s", L->pt[ch->a], L->pt[ch->b]);
		else if (ch->kind == CHAIN_ARM && li + 1 == c->pt)
			snprintf(link, sizeof link, "%s-%s-%s", L->pt[ch->a], L->pt[ch->b], L->pt[ch->c]);
		li += ch->kind == CHAIN_ARM ? 2 : 1;
	}
	snprintf(name, nn, "%s.%s", who, link);
	snprintf(key, nk, "d_%s_%s_l_mm", who, link);
}

/* the coordinates of mc: points= (each corner apart; a point's own
 * tolerance after ':') or every joint of every corner; with the parts
 * kept also the wheel's points on the carrier and every link dimension */
static enum ks_status mc_coords(struct session *s, const struct cmd_args *a, double tol, int parts,
		struct study_coord *c, int *nc, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	int n = args_list_count(a, A_POINTS);
	*nc = 0;
	if (!n) {
		for (int i = 0; i < KS_NCORNERS; i++) {
			const struct susp_layout *L = susp_layout(v->corner[i].kind);
			unsigned char link[SUSP_NWRENCH][2];
			for (int p = 0; p < L->npts; p++) {
				if (p == SUSP_CONTACT || (!parts && (p == L->wheel_center || p == L->spindle)))
					continue;
				for (int k = 0; k < 3 && *nc < STUDY_MAXCOORDS; k++)
					c[(*nc)++] = (struct study_coord){ { i, i }, 1, p, k, tol };
			}
			for (int k = 0, nl = parts ? susp_links(L, link) : 0; k < nl && *nc < STUDY_MAXCOORDS; k++)
				c[(*nc)++] = (struct study_coord){ { i, i }, 1, k, ASM_LENGTH, tol };
			/* the carrier's own copies: a revolute arm's pivots on the arm, a strut's tube axis */
			for (int p = 0; p < L->npts && parts; p++)
				for (int k = 0; k < 3 && (asm_carrier_copies(&v->corner[i]) >> p & 1) &&
				     *nc < STUDY_MAXCOORDS; k++)
					c[(*nc)++] = (struct study_coord){ { i, i }, 1, p, ASM_ON_CARRIER + k, tol };
			/* the rod of a spring's rocker: a link of its length */
			if (parts && v->corner[i].rocker.on && *nc < STUDY_MAXCOORDS)
				c[(*nc)++] = (struct study_coord){ { i, i }, 1, 0, ASM_ROD_LENGTH, tol };
			/* the rocker's body mounts: its axis's two and the spring's */
			for (int k = 0; k < 3 * ASM_ROCKER_MOUNTS && parts && v->corner[i].rocker.on &&
			     *nc < STUDY_MAXCOORDS; k++)
				c[(*nc)++] = (struct study_coord){ { i, i }, 1, 0, ASM_ROCKER + k, tol };
		}
		return KS_OK;
	}
	for (int k = 0; k < n; k++) {
		struct garg g;
		double t;
		char buf[128];
		int cs[2], ncs;
		enum ks_status st = args_list_item(a, s, A_POINTS, k, &g, &t, buf, sizeof buf, err);
		if (st)
			return st;
		ncs = ks_target_corners(g.index, cs);
		for (int m = 0; m < ncs; m++) {
			struct study_coord x = { { cs[m], cs[m] }, 1, susp_point_index(v->corner[cs[m]].kind, g.point), 0,
				isfinite(t) ? t : tol };
			if ((st = study_coord_once(a, gram_opt_key(a->form, A_POINTS), v, c, *nc, &x, 1, err)))
				return st;
			for (x.axis = 0; x.axis < 3 && *nc < STUDY_MAXCOORDS; x.axis++)
				c[(*nc)++] = x;
		}
	}
	return KS_OK;
}

enum ks_status cmd_mc(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	struct study_coord c[STUDY_MAXCOORDS];
	int nc, q[QTY_COUNT], nq, nt = study_threads(a);
	long n = (long)args_num(a, A_COUNT, 0), first, last, m, solved, nfailed = 0;
	double tol = args_num(a, A_TOL, MC_TOL);
	int parts = args_index(a, A_KEEP, KEEP_PARTS) == KEEP_PARTS;
	const char *rows_file = args_word(a, A_ROWS, NULL);
	struct mc_job J;
	struct study_fail ff;
	struct rec *r;
	enum ks_status st;
	char (*xpoint)[64] = NULL, (*xkey)[64] = NULL;
	int *xaxis = NULL;
	const char *qname[QTY_COUNT], *qunit[QTY_COUNT], *qkey[QTY_COUNT];
	long done;
	int stopped = 0;

	if (a->form->id == MC_SUMMARY) /* (its messages named "mc summary") */
		return gram_named(a, mc_summary(s, a, out, err), err);
	if ((st = study_quantities(s, a, q, &nq, err)) || (st = mc_coords(s, a, tol, parts, c, &nc, err)) ||
	    (parts && (st = keep_parts_check(a, v, c, nc, err))) ||
	    (rows_file && (st = rows_file_write(s, a, NULL, NULL, err))))
		return st;
	study_shard(s, n, &first, &last);
	m = last - first;
	memset(&J, 0, sizeof J);
	J.v = v;
	J.c = c;
	J.nc = nc;
	J.q = q;
	J.nq = nq;
	J.qc.ay = ay_current(s, a);
	J.qc.ax = ax_current(s, a);
	J.qc.model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	J.dist = args_index(a, A_DIST, DIST_NORMAL) == DIST_UNIFORM ? STUDY_UNIFORM : STUDY_NORMAL;
	J.parts = parts;
	J.seed = (uint64_t)args_num(a, A_SEED, 1);
	J.first = first;
	J.val = malloc((size_t)(m > 0 ? m : 1) * (size_t)nq * sizeof *J.val);
	J.fail = calloc((size_t)nt, sizeof *J.fail);
	J.failed = calloc((size_t)nt, sizeof *J.failed);
	xpoint = calloc((size_t)nc + 1, sizeof *xpoint);
	xkey = calloc((size_t)nc + 1, sizeof *xkey);
	xaxis = calloc((size_t)nc + 1, sizeof *xaxis);
	if (!J.val || !J.fail || !J.failed || !xpoint || !xkey || !xaxis) {
		st = ks_fail(err, KS_ENOMEM, "%s: out of memory for %ld samples", a->cmd->name, n);
		goto out;
	}
	if ((done = study_run_items(s, a->cmd->name, "samples", m, nt, 0, mc_one, &J, J.fail, &ff, &stopped, err)) < 0) {
		st = KS_ENOMEM;
		goto out;
	}
	/* the finished prefix counts (Ctrl-C); its failures */
	J.done = done;
	for (long i = 0; i < done; i++)
		nfailed += study_row_failed(J.val + (size_t)i * nq, nq);
	solved = done - nfailed;
	if (done > 0 && solved == 0) {
		st = ks_fail(err, KS_ECLOSE, "%s: every one of the %ld samples failed (the first: %s); a smaller %s= may "
			"keep the linkage sound", a->cmd->name, done, ff.msg, gram_opt_key(a->form, A_TOL));
		goto out;
	}
	if (done == 0 && stopped) {
		st = ks_fail(err, KS_EINTR, "%s: interrupted before a sample was finished; the model is unchanged",
			a->cmd->name);
		goto out;
	}
	for (int k = 0; k < nq; k++) {
		qname[k] = qty_table[q[k]].name;
		qunit[k] = qty_table[q[k]].unit;
		qkey[k] = qty_table[q[k]].key;
	}
	for (int j = 0; j < nc; j++) {
		mc_coord_names(v, &c[j], xpoint[j], sizeof xpoint[j], xkey[j], sizeof xkey[j]);
		xaxis[j] = c[j].axis >= ASM_ROCKER ? (c[j].axis - ASM_ROCKER) % 3
			: c[j].axis == ASM_ROD_LENGTH ? ASM_LENGTH
			: c[j].axis >= ASM_ON_CARRIER ? c[j].axis - ASM_ON_CARRIER : c[j].axis;
	}
	if (rows_file) {
		struct rows_src R = { rows_format_of(rows_file), "sample", first, first + done, nq, nc, qkey, xkey, J.val,
			mc_row_x, &J, "%.6f" };
		if ((st = rows_file_write(s, a, rows_put, &R, err)))
			goto out;
	}
	r = rec_obj(NULL, NULL);
	{
		struct study_counts C = { "samples", "failed (left out)", "the statistics are of the finished ones", n,
			first, last, done, nfailed, m, stopped, &ff };
		study_rec_counts(r, s, &C);
	}
	rec_label(rec_num(r, "tol", tol, "mm"), J.dist == STUDY_UNIFORM ? "tolerance (half-width)" :
		"tolerance (3 sigma)");
	rec_label(rec_str(r, "dist", ks_dist_names[J.dist == STUDY_UNIFORM]), "distribution");
	rec_label(rec_int(r, "seed", (long long)J.seed), "seed");
	rec_label(rec_int(r, "coordinates", nc), "coordinates scattered");
	rec_label(rec_str(r, "keep", ks_keep_names[parts ? KEEP_PARTS : KEEP_POINTS]), "kept");
	if (study_needs_ay(q, nq)) {
		rec_label(rec_num(r, "ay", J.qc.ay, "m/s^2"), "lateral acceleration AY");
		rec_label(rec_str(r, "model", corn_model_names[J.qc.model]), "load model");
	}
	if (study_needs_ax(q, nq))
		rec_label(rec_num(r, "ax", J.qc.ax, "m/s^2"), "longitudinal acceleration AX");
	if (rows_file)
		rec_label(rec_str(r, "rows", rows_file), "rows written to");
	{
		struct mc_data D = { done, nq, nc, qname, qunit, J.val, xpoint, xaxis, mc_col, &J, nt };
		struct rec *hist = rec_obj(NULL, NULL);
		if ((st = mc_sections(r, hist, &D, err))) {
			rec_free(r);
			rec_free(hist);
			goto out;
		}
		rec_label(rec_int(r, "threads", nt), "threads");
		mc_keep(s, r, hist);
	}
	*out = r;
out:
	free(J.val), free(J.fail), free(J.failed), free(xpoint), free(xkey), free(xaxis);
	return st;
}
