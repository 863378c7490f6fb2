/* cmd_doe.c - `doe`: designs of experiments, a full factorial or a Latin
 * hypercube of hardpoint coordinates given as words or a design file
 * (lua_design.h), each variant an exact solve of its own vehicle, on
 * copies of the model (the live model is left as it was), on every core
 * and in shards (kinestat --shard).  With keep=parts (the default) a
 * factor on a body point moves the mount, one on a carrier point the point
 * on the carrier, and each corner is assembled from its parts at the design
 * wheel-centre height (assemble.h); keep=points moves the design's point. */
#include "assemble.h"
#include "lua_design.h"
#include "mc_stats.h"
#include "range.h"
#include "study_cmd.h"
#include "study_rows.h"

_Static_assert(DESIGN_MAXQ >= QTY_COUNT, "a design file may list every quantity");

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DOE_MAXREC 10000 /* variants the record holds (more: rows= only) */

struct factor {
	struct study_coord c;
	double from, to, step;
	int nvals;
	char point[64], key[64];
};

struct doe_job {
	const struct vehicle *v;
	struct factor *f;
	int nf;
	long lhs;                  /* 0: full factorial */
	int parts;                 /* keep=parts: the corners assembled from their parts */
	uint64_t seed;
	uint64_t *perm;            /* lhs: nf x lhs strata */
	const int *q;
	int nq;
	struct qty_case qc;
	long first;
	double *val;
	struct study_fail *fail;
};

/* the factor values of variant g */
static void doe_x(const struct doe_job *J, long g, double *x)
{
	if (J->lhs) {
		for (int j = 0; j < J->nf; j++) {
			const struct factor *f = &J->f[j];
			double u = study_uniform(J->seed ^ 0x6c68735fu, (uint64_t)g, (uint64_t)j);
			double t = (J->perm[(size_t)j * J->lhs + g] + u) / J->lhs;
			x[j] = round((f->from + t * (f->to - f->from)) * 1e6) / 1e6;
		}
		return;
	}
	/* mixed radix, the last factor fastest */
	for (int j = J->nf - 1; j >= 0; j--) {
		const struct factor *f = &J->f[j];
		x[j] = range_value(f->from, f->step, (int)(g % f->nvals));
		g /= f->nvals;
	}
}

static void doe_one(void *ctx, int i, int w, struct cornering *work)
{
	struct doe_job *J = ctx;
	double x[DESIGN_MAXFACTORS], d[DESIGN_MAXFACTORS];
	struct study_coord c[DESIGN_MAXFACTORS];
	struct vehicle vv;
	struct ks_err e;
	enum ks_status st;
	long g = J->first + i;
	doe_x(J, g, x);
	for (int j = 0; j < J->nf; j++) {
		c[j] = J->f[j].c;
		d[j] = x[j] - J->v->corner[c[j].corner[0]].pt[c[j].pt][c[j].axis];
	}
	/* set the factors' values: the left (or only) corner's coordinate is x */
	if ((st = (J->parts ? asm_study_apply : study_apply)(J->v, c, d, J->nf, &vv, &e)) == KS_OK)
		st = qty_eval(&vv, &J->qc, J->q, J->nq, J->val + (size_t)i * J->nq, work, &e);
	if (st) {
		for (int k = 0; k < J->nq; k++)
			J->val[(size_t)i * J->nq + k] = NAN;
		ks_err_prefix(&e, "variant %ld", g + 1);
		study_fail_note(&J->fail[w], g, &e);
	}
}

static void doe_row_x(void *ctx, long i, double *x)
{
	doe_x(ctx, i, x);
}

/* "doe: WHERE: what": the message's own "doe: " (the grammar's) after WHERE */
static void doe_prefix(const struct cmd_args *a, struct ks_err *err, const char *where)
{
	char m[sizeof err->msg];
	size_t n = strlen(a->cmd->name);
	int named = !strncmp(err->msg, a->cmd->name, n) && err->msg[n] == ':' && err->msg[n + 1] == ' ';
	snprintf(m, sizeof m, "%s", named ? err->msg + n + 2 : err->msg);
	snprintf(err->msg, sizeof err->msg, "%.32s: %.160s: %.300s", a->cmd->name, where, m);
}

/* st, with the command's usage after err's message ("...; usage: doe ...",
 * as the grammar writes it: gram_usage, not the table's cache, so that this
 * layer needs nothing of commands.o) */
static enum ks_status with_usage(const struct cmd_args *a, enum ks_status st, struct ks_err *err)
{
	char *u = gram_usage(a->cmd, -1);
	size_t n = strlen(err->msg);
	if (n < sizeof err->msg)
		snprintf(err->msg + n, sizeof err->msg - n, "; usage: %s", u ? u : a->cmd->name);
	free(u);
	return st;
}

/* a factor from its words: POINT.AXIS FROM TO [STEP] */
static enum ks_status doe_factor(struct session *s, const struct cmd_args *a, const char *const w[4], int has_step,
		long lhs, struct factor *f, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	struct garg g;
	enum ks_status st;
	int cs[2], nc;
	memset(f, 0, sizeof *f);
	if ((st = gram_word(a->cmd, s, &ks_doe_factor[0], w[0], &g, err)))
		return st;
	nc = ks_target_corners(g.index, cs);
	if (nc == 2 && v->corner[cs[0]].kind != v->corner[cs[1]].kind)
		return ks_fail(err, KS_EINPUT, "%s: %s: the axle's corners are of two types; name a corner (FL.N3.z)",
			a->cmd->name, w[0]);
	f->c = (struct study_coord){ { cs[0], nc == 2 ? cs[1] : cs[0] }, nc, g.pt, g.axis, 0 };
	for (int k = 1; k < 3 + has_step; k++) {
		struct garg n;
		if ((st = gram_word(a->cmd, s, &ks_doe_factor[k], w[k], &n, err))) {
			doe_prefix(a, err, w[0]);
			return st;
		}
		*(k == 1 ? &f->from : k == 2 ? &f->to : &f->step) = n.num;
	}
	study_point_name(v, &f->c, f->point, sizeof f->point);
	study_coord_key(v, &f->c, "", f->key, sizeof f->key);
	if (lhs) {
		f->nvals = (int)lhs;
		if (!(f->to != f->from))
			return ks_fail(err, KS_EINPUT, "%s: %s: %s and %s must differ (%g)", a->cmd->name, w[0],
				ks_doe_factor[1].name, ks_doe_factor[2].name, f->from);
		return KS_OK;
	}
	if (!has_step)
		return with_usage(a, ks_fail(err, KS_EINPUT, "%s: %s: %s is missing (it may be left out with %s=N only)",
			a->cmd->name, w[0], ks_doe_factor[3].name, gram_opt_key(a->form, A_LHS)), err);
	if ((st = range_steps(f->from, f->to, f->step, &f->nvals, err)))
		ks_err_prefix(err, "%s: %s", a->cmd->name, w[0]);
	return st;
}

/* factor f[k] moves no coordinate that f[0 .. k-1] move */
static enum ks_status factor_once(struct session *s, const struct cmd_args *a, const char *where, const struct factor *f,
		int k, struct ks_err *err)
{
	struct study_coord c[DESIGN_MAXFACTORS];
	for (int j = 0; j < k; j++)
		c[j] = f[j].c;
	return study_coord_once(a, where, &s->model.veh, c, k, &f[k].c, 0, err);
}

/* the factors from the words (POINT.AXIS FROM TO STEP ...) or the file */
static enum ks_status doe_design(struct session *s, const struct cmd_args *a, struct factor *f, int *nf, long *lhs,
		double *seed, struct design_file *df, const char **file, struct ks_err *err)
{
	enum ks_status st;
	*nf = 0;
	*file = NULL;
	df->nq = 0;
	if (a->nrest == 0)
		return with_usage(a, ks_fail(err, KS_EINPUT, "%s: the design is missing", a->cmd->name), err);
	if (a->nrest == 1 && strlen(a->rest[0]) > 4 && !strcmp(a->rest[0] + strlen(a->rest[0]) - 4, ".lua")) {
		*file = a->rest[0];
		if ((st = design_file_load(*file, df, err))) {
			ks_err_prefix(err, "%s", a->cmd->name);
			return st;
		}
		if (!*lhs)
			*lhs = df->lhs;
		if (*seed < 0)
			*seed = df->seed;
		for (int j = 0; j < df->nfactors; j++) {
			char from[40], to[40], step[40];
			const char *w[4] = { df->factor[j].coord, from, to, step };
			snprintf(from, sizeof from, "%.17g", df->factor[j].from);
			snprintf(to, sizeof to, "%.17g", df->factor[j].to);
			snprintf(step, sizeof step, "%.17g", df->factor[j].step);
			char where[160];
			snprintf(where, sizeof where, "%s: factors[%d]", *file, j + 1);
			if ((st = doe_factor(s, a, w, df->factor[j].has_step, *lhs, &f[*nf], err))) {
				doe_prefix(a, err, where);
				return st;
			}
			if ((st = factor_once(s, a, where, f, (*nf)++, err)))
				return st;
		}
		return KS_OK;
	}
	for (int i = 0; i < a->nrest;) {
		const char *w[4] = { a->rest[i], NULL, NULL, NULL };
		int k = 1, has_step;
		if (*nf >= DESIGN_MAXFACTORS)
			return ks_fail(err, KS_EINPUT, "%s: at most %d factors", a->cmd->name, DESIGN_MAXFACTORS);
		/* FROM TO and STEP unless the next word is the next factor */
		while (k < 4 && i + k < a->nrest && (k < 3 || !strchr(a->rest[i + k], '.') ||
			strspn(a->rest[i + k], "+-0123456789.eE") == strlen(a->rest[i + k]))) {
			w[k] = a->rest[i + k];
			k++;
		}
		if (k < 3)
			return with_usage(a, ks_fail(err, KS_EINPUT, "%s: %s wants %s %s %s after it", a->cmd->name,
				a->rest[i],
				ks_doe_factor[1].name, ks_doe_factor[2].name, ks_doe_factor[3].name), err);
		has_step = k == 4;
		if ((st = doe_factor(s, a, w, has_step, *lhs, &f[*nf], err)) ||
		    (st = factor_once(s, a, NULL, f, (*nf)++, err)))
			return st;
		i += k;
	}
	return KS_OK;
}

enum ks_status cmd_doe(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	struct factor f[DESIGN_MAXFACTORS];
	struct design_file df;
	const char *file, *rows_file = args_word(a, A_ROWS, NULL);
	int nf, q[QTY_COUNT], nq, nt = study_threads(a);
	long lhs = (long)args_num(a, A_LHS, 0), total = 1, first, last, m, done, nfailed = 0;
	double seed = args_has(a, A_SEED) ? args_num(a, A_SEED, 1) : -1;
	struct doe_job J;
	struct study_fail ff;
	struct rec *r, *rows, *fs;
	enum ks_status st;
	const char *qkey[QTY_COUNT];
	char (*xkey)[64] = NULL;
	int stopped = 0;

	memset(&J, 0, sizeof J);
	if ((st = doe_design(s, a, f, &nf, &lhs, &seed, &df, &file, err)) ||
	    (rows_file && (st = rows_file_write(s, a, NULL, NULL, err))))
		return st;
	if (seed < 0)
		seed = 1;
	if (args_has(a, A_QUANTITIES) || !df.nq || !file) {
		if ((st = study_quantities(s, a, q, &nq, err)))
			return st;
	} else {
		nq = 0;
		for (int k = 0; k < df.nq; k++) {
			if ((q[nq] = qty_find(df.quantity[k])) < 0)
				return ks_fail(err, KS_EINPUT, "%s: %s: %s: unknown quantity '%s' (%s %s lists them)",
					a->cmd->name, file, gram_opt_key(a->form, A_QUANTITIES), df.quantity[k],
					gram_command_name(a, KC_HELP), gram_command_name(a, KC_MC));
			nq++;
		}
	}
	if (lhs) {
		total = lhs;
	} else {
		for (int j = 0; j < nf; j++) {
			if (total > 10000000 / f[j].nvals)
				return ks_fail(err, KS_EINPUT, "%s: the full factorial has more than 10000000 "
					"variants; fewer values, or %s=N", a->cmd->name, gram_opt_key(a->form, A_LHS));
			total *= f[j].nvals;
		}
	}
	study_shard(s, total, &first, &last);
	m = last - first;
	if (m > DOE_MAXREC && !rows_file)
		return ks_fail(err, KS_EINPUT, "%s: %ld variants: give %s=FILE.csv (the record holds at most %d)",
			a->cmd->name, m, gram_opt_key(a->form, A_ROWS), DOE_MAXREC);
	J.v = v;
	J.f = f;
	J.nf = nf;
	J.lhs = lhs;
	J.parts = args_index(a, A_KEEP, KEEP_PARTS) == KEEP_PARTS;
	if (J.parts) {
		struct study_coord c[DESIGN_MAXFACTORS];
		for (int j = 0; j < nf; j++)
			c[j] = f[j].c;
		if ((st = keep_parts_check(a, v, c, nf, err)))
			return st;
	}
	J.seed = (uint64_t)seed;
	J.q = q;
	J.nq = nq;
	J.qc.ay = ay_current(s, a);
	J.qc.ax = ax_current(s, a);
	J.qc.model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	J.first = first;
	J.val = malloc((size_t)(m > 0 ? m : 1) * (size_t)nq * sizeof *J.val);
	J.fail = calloc((size_t)nt, sizeof *J.fail);
	xkey = calloc((size_t)nf + 1, sizeof *xkey);
	if (lhs)
		J.perm = malloc((size_t)nf * (size_t)lhs * sizeof *J.perm);
	if (!J.val || !J.fail || !xkey || (lhs && !J.perm)) {
		st = ks_fail(err, KS_ENOMEM, "%s: out of memory", a->cmd->name);
		goto out;
	}
	/* a Latin hypercube: each factor's N strata in a random order (Fisher-Yates
	 * on the counter's numbers: the same for every shard) */
	for (int j = 0; j < nf && lhs; j++) {
		uint64_t *p = J.perm + (size_t)j * lhs;
		for (long i = 0; i < lhs; i++)
			p[i] = (uint64_t)i;
		for (long i = lhs - 1; i > 0; i--) {
			long k = (long)(study_uniform(J.seed, (uint64_t)j, (uint64_t)i) * (double)(i + 1));
			uint64_t t = p[i];
			p[i] = p[k > i ? i : k];
			p[k > i ? i : k] = t;
		}
	}
	if ((done = study_run_items(s, a->cmd->name, "variants", m, nt, 0, doe_one, &J, J.fail, &ff, &stopped, err)) < 0) {
		st = KS_ENOMEM;
		goto out;
	}
	for (long i = 0; i < done; i++)
		nfailed += study_row_failed(J.val + (size_t)i * nq, nq);
	if (done > 0 && nfailed == done) {
		st = ks_fail(err, KS_ECLOSE, "%s: every one of the %ld variants failed (the first: %s)", a->cmd->name, done,
			ff.msg);
		goto out;
	}
	if (done == 0 && stopped) {
		st = ks_fail(err, KS_EINTR, "%s: interrupted before a variant was finished; the model is unchanged",
			a->cmd->name);
		goto out;
	}
	for (int k = 0; k < nq; k++)
		qkey[k] = qty_table[q[k]].key;
	for (int j = 0; j < nf; j++)
		snprintf(xkey[j], sizeof xkey[j], "%s", f[j].key);
	if (rows_file) {
		struct rows_src R = { rows_format_of(rows_file), "variant", first, first + done, nq, nf, qkey, xkey, J.val,
			doe_row_x, &J, "%.17g" };
		if ((st = rows_file_write(s, a, rows_put, &R, err)))
			goto out;
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "design", lhs ? "latin hypercube" : "full factorial"), "design");
	if (file)
		rec_label(rec_str(r, "file", file), "design file");
	{
		struct study_counts C = { "variants", "failed", "the rows are the finished ones", total, first, last,
			done, nfailed, m, stopped, &ff };
		study_rec_counts(r, s, &C);
	}
	if (lhs)
		rec_label(rec_int(r, "seed", (long long)J.seed), "seed");
	rec_label(rec_str(r, "keep", ks_keep_names[J.parts ? KEEP_PARTS : KEEP_POINTS]), "kept");
	if (study_needs_ay(q, nq)) {
		rec_label(rec_num(r, "ay", J.qc.ay, "m/s^2"), "lateral acceleration AY");
		rec_label(rec_str(r, "model", corn_model_names[J.qc.model]), "load model");
	}
	if (study_needs_ax(q, nq))
		rec_label(rec_num(r, "ax", J.qc.ax, "m/s^2"), "longitudinal acceleration AX");
	if (rows_file)
		rec_label(rec_str(r, "rows_file", rows_file), "rows written to");
	fs = rec_label(rec_obj(r, "factors"), "factors");
	for (int j = 0; j < nf; j++) {
		char axis[2] = { (char)('x' + f[j].c.axis), 0 };
		struct rec *o = rec_obj(fs, f[j].key);
		rec_str(o, "point", f[j].point);
		rec_str(o, "axis", axis);
		rec_num(o, "from", f[j].from, "mm");
		rec_num(o, "to", f[j].to, "mm");
		if (!lhs)
			rec_num(o, "step", f[j].step, "mm");
		rec_int(o, "values", f[j].nvals);
	}
	if (!rows_file || done <= DOE_MAXREC) {
		rows = rec_label(rec_arr(r, "rows"), "variants");
		for (long i = 0; i < done; i++) {
			double x[DESIGN_MAXFACTORS];
			struct rec *row = rec_obj(rows, NULL);
			doe_x(&J, first + i, x);
			rec_int(row, "variant", first + i + 1);
			for (int j = 0; j < nf; j++)
				rec_num(row, f[j].key, x[j], "mm");
			for (int k = 0; k < nq; k++) {
				double y = J.val[(size_t)i * nq + k];
				if (isfinite(y))
					rec_num(row, qkey[k], y, qty_table[q[k]].unit);
				else
					rec_null(row, qkey[k]);
			}
		}
	}
	rec_label(rec_int(r, "threads", nt), "threads");
	*out = r;
out:
	free(J.val), free(J.fail), free(J.perm), free(xkey);
	return st;
}
