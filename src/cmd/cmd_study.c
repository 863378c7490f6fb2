/* cmd_study.c - `sens`, `mc` and `doe` (issue 13): which hardpoint
 * matters, how much a result scatters under the build tolerances, and
 * designs of experiments, on copies of the model (the live model is left
 * as it was), on every core (parallel.h) and in shards (kinestat --shard).
 *
 * Every sample and variant is an exact solve of its own vehicle; item i's
 * result is stored at i, so the rows come in item order whatever the
 * threads.  Progress and Ctrl-C go through the session from the calling
 * thread (par_run's poll).  A sample's deviations are a function of the
 * seed, its index and the coordinate's (study.h), so a shard computes
 * exactly the samples the whole run would. */
#include "ay_sweep.h"
#include "file_replace.h"
#include "lua_vehicle.h"
#include "parallel.h"
#include "quantities.h"
#include "range.h"
#include "sbuf.h"
#include "study.h"

_Static_assert(DESIGN_MAXQ >= QTY_COUNT, "a design file may list every quantity");

#include <json.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#define SENS_STEP 0.5   /* mm: the default step of sens */
#define SENS_TOP 20     /* rows sens shows by default */
#define MC_TOL 0.5      /* mm: the default tolerance of mc */
#define MC_TOPC 5       /* contributors shown per quantity */
#define MC_BINS 30      /* histogram bins */
#define DOE_MAXREC 10000 /* variants the record holds (more: rows= only) */
#define STUDY_MAXCOORDS (KS_NCORNERS * SUSP_MAXPTS * 3)
/* what mc summary reads: the columns mc writes at most (sample, every
 * quantity, every coordinate), and a line of them, each cell a key of 63
 * bytes and a number of 17 digits at most (JSON lines) with room to spare;
 * so a file of other columns, or a line without an end, cannot take the
 * memory: it is refused at the first line past the limit */
#define ROWS_MAXCOLS (1 + QTY_COUNT + STUDY_MAXCOORDS)
#define ROWS_MAXLINE (ROWS_MAXCOLS * 128)

/* ---- what the three share -------------------------------------------------- */

static int study_threads(const struct cmd_args *a)
{
	return args_has(a, A_THREADS) ? (int)args_num(a, A_THREADS, 1) : par_online();
}

/* the quantities= list, or the default: roll, pitch, heave and each K */
static enum ks_status study_quantities(struct session *s, const struct cmd_args *a, int *q, int *nq,
		struct ks_err *err)
{
	static const int dflt[] = { 0, 1, 2, 4, 6, 8, 10 }; /* qty_table: roll pitch heave K_FL K_FR K_RL K_RR */
	int n = args_list_count(a, A_QUANTITIES);
	*nq = 0;
	if (!n) {
		for (size_t i = 0; i < sizeof dflt / sizeof dflt[0]; i++)
			q[(*nq)++] = dflt[i];
		return KS_OK;
	}
	for (int k = 0; k < n && k < QTY_COUNT; k++) {
		struct garg g;
		double num;
		char buf[64];
		enum ks_status st = args_list_item(a, s, A_QUANTITIES, k, &g, &num, buf, sizeof buf, err);
		if (st)
			return st;
		for (int j = 0; j < *nq; j++)
			if (q[j] == g.index)
				return ks_fail(err, KS_EINPUT, "%s: %s: '%s' is given twice", a->cmd->name,
					gram_opt_key(a->form, A_QUANTITIES), buf);
		q[(*nq)++] = g.index;
	}
	return KS_OK;
}

static int needs_ay(const int *q, int nq)
{
	for (int i = 0; i < nq; i++)
		if (qty_table[q[i]].source == QTY_CORNER || qty_table[q[i]].source == QTY_LINEAR)
			return 1;
	return 0;
}

/* the unit of a derivative of a quantity in unit u per mm */
static const char *per_mm(const char *u)
{
	static const struct { const char *u, *d; } t[] = {
		{ "deg", "deg/mm" }, { "mm", "mm/mm" }, { "N/mm", "N/mm per mm" }, { "deg/mm", "deg/mm per mm" },
		{ "deg/g", "deg/g per mm" }, { "%", "% per mm" }, { "N", "N/mm" }, { "N m/deg", "N m/deg per mm" },
	};
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
		if (u && !strcmp(u, t[i].u))
			return t[i].d;
	return "1/mm"; /* a ratio's (sens.sh checks that every other unit is in t) */
}

/* A coordinate given twice (FL.N3.z twice, or front.N3.z and FL.N3.z: the
 * axle's coordinate moves its corners') would add its two offsets under
 * two labels of one value: refused, as "CMD: [WHERE: ]FL.N3[.z] is given
 * twice".  x is checked against c[0 .. n-1] (the same corner, point, and
 * axis unless whole: mc's points move all three); 0, or the status. */
static enum ks_status coord_once(const struct cmd_args *a, const char *where, const struct vehicle *v,
		const struct study_coord *c, int n, const struct study_coord *x, int whole, struct ks_err *err)
{
	for (int j = 0; j < n; j++) {
		if (c[j].pt != x->pt || (!whole && c[j].axis != x->axis))
			continue;
		for (int p = 0; p < c[j].ncorners; p++)
			for (int q = 0; q < x->ncorners; q++) {
				int k = x->corner[q];
				char axis[3] = { '.', (char)('x' + x->axis), 0 };
				if (c[j].corner[p] != k)
					continue;
				return ks_fail(err, KS_EINPUT, "%s: %s%s%s.%s%s is given twice", a->cmd->name, where ? where : "",
					where ? ": " : "", ks_corner_names[k], susp_layout(v->corner[k].kind)->pt[x->pt],
					whole ? "" : axis);
			}
	}
	return KS_OK;
}

/* each worker's cornering buffer */
static struct cornering *work_buffers(int n)
{
	return calloc((size_t)n, sizeof(struct cornering));
}

/* the first failure of a run: the lowest item, with its message (workers
 * write it under their own slot; merged after the run) */
struct first_fail {
	long item;        /* -1: none */
	char msg[sizeof ((struct ks_err *)0)->msg];
};

static void fail_note(struct first_fail *f, long item, const struct ks_err *e)
{
	if (f->item < 0 || item < f->item) {
		f->item = item;
		snprintf(f->msg, sizeof f->msg, "%s", e->msg);
	}
}

static void fail_merge(struct first_fail *into, const struct first_fail *w, int n)
{
	into->item = -1;
	for (int i = 0; i < n; i++)
		if (w[i].item >= 0 && (into->item < 0 || w[i].item < into->item))
			*into = w[i];
}

/* progress and Ctrl-C, from the calling thread */
struct poll_ctx {
	struct session *s;
	const char *what;   /* "samples", "variants", "coordinates" */
	long n;
	int stopped;
};

static int study_poll(void *ctx, int prefix, int done)
{
	struct poll_ctx *p = ctx;
	char what[96];
	(void)prefix;
	snprintf(what, sizeof what, "%d of %ld %s", done, p->n, p->what);
	return session_poll(p->s, &p->stopped, p->n ? (double)done / p->n : 1, what);
}

/* items 0 .. m-1 of a study on nt threads (chunk 0: par_run's choice),
 * progress and Ctrl-C through the session; the finished prefix, with the
 * first failure in *ff, or -1 and err when no thread could start */
static long run_items(struct session *s, const char *cmd, const char *what, long m, int nt, int chunk,
		void (*job)(void *, int, int), void *ctx, struct poll_ctx *poll, struct first_fail *fail,
		struct first_fail *ff, struct ks_err *err)
{
	struct par_run pr = { .n = (int)m, .nthreads = nt, .chunk = chunk, .job = job, .ctx = ctx, .poll = study_poll,
		.poll_ctx = poll };
	long done;
	for (int i = 0; i < nt; i++)
		fail[i].item = -1;
	*poll = (struct poll_ctx){ s, what, m, 0 };
	done = m > 0 ? par_run(&pr) : 0;
	session_progress(s, 1.0, NULL);
	if (done < 0) {
		ks_fail(err, KS_ENOMEM, "%s: cannot start a thread", cmd);
		return -1;
	}
	fail_merge(ff, fail, nt);
	return done;
}

/* ---- sens ------------------------------------------------------------------------ */

struct sens_job {
	const struct vehicle *v;
	const struct study_coord *c;
	int q;
	struct qty_case qc;
	double h;
	double *d;                 /* derivative per coordinate */
	struct cornering *work;
	struct first_fail *fail;   /* per worker */
	struct poll_ctx poll;
};

static void sens_one(void *ctx, int j, int w)
{
	struct sens_job *J = ctx;
	struct vehicle vv;
	struct ks_err e;
	double qp, qm, delta;
	enum ks_status st;
	delta = J->h;
	if ((st = study_apply(J->v, &J->c[j], &delta, 1, &vv, &e)) == KS_OK)
		st = qty_eval(&vv, &J->qc, &J->q, 1, &qp, &J->work[w], &e);
	if (st == KS_OK) {
		delta = -J->h;
		if ((st = study_apply(J->v, &J->c[j], &delta, 1, &vv, &e)) == KS_OK)
			st = qty_eval(&vv, &J->qc, &J->q, 1, &qm, &J->work[w], &e);
		if (st)
			ks_err_prefix(&e, "at -%g mm", J->h);
	} else {
		ks_err_prefix(&e, "at +%g mm", J->h);
	}
	if (st) {
		char name[64];
		ks_err_prefix(&e, "%s %c", study_point_name(J->v, &J->c[j], name, sizeof name), 'x' + J->c[j].axis);
		fail_note(&J->fail[w], j, &e);
		J->d[j] = NAN;
		return;
	}
	J->d[j] = (qp - qm) / (2 * J->h);
}

struct rank_item {
	int j;
	double d;
};

static int cmp_rank(const void *a, const void *b)
{
	const struct rank_item *x = a, *y = b;
	double ax = fabs(x->d), ay = fabs(y->d);
	return ax > ay ? -1 : ax < ay ? 1 : (x->j > y->j) - (x->j < y->j);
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
	struct first_fail ff;
	struct rank_item *rank;
	struct rec *r, *rows;
	enum ks_status st;
	int done;

	memset(&J, 0, sizeof J);
	J.qc.ay = ay_current(s, a);
	J.qc.model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	/* the coordinates: every point of every axle (mirrored) or left corner */
	for (int ax = 0; ax < KS_NAXLES; ax++) {
		int l = ks_corner_at(ax, 0), rt = ks_corner_at(ax, 1);
		const struct susp_layout *L = susp_layout(v->corner[l].kind);
		if (side == SIDE_BOTH && v->corner[l].kind != v->corner[rt].kind)
			return ks_fail(err, KS_EINPUT, "%s: the %s axle's corners are of two types: they cannot be moved as "
				"mirrors (%s=%s moves the left corner alone)", a->cmd->name, ks_axle_names[ax],
				gram_opt_key(a->form, A_SIDE), ks_side_names[SIDE_LEFT]);
		for (int p = 0; p < L->npts; p++)
			for (int k = 0; k < 3; k++) {
				struct study_coord *cc = &c[nc++];
				memset(cc, 0, sizeof *cc);
				cc->corner[0] = l;
				cc->corner[1] = rt;
				cc->ncorners = side == SIDE_BOTH ? 2 : 1;
				cc->pt = p;
				cc->axis = k;
			}
	}
	if ((st = qty_eval(v, &J.qc, &q, 1, &nominal, NULL, err))) {
		ks_err_prefix(err, "%s: %s of the model as it is", a->cmd->name, qd->name);
		return st;
	}
	J.v = v;
	J.c = c;
	J.q = q;
	J.h = h;
	J.d = calloc((size_t)nc, sizeof *J.d);
	J.work = work_buffers(nt);
	J.fail = calloc((size_t)nt, sizeof *J.fail);
	rank = calloc((size_t)nc, sizeof *rank);
	if (!J.d || !J.work || !J.fail || !rank) {
		free(J.d), free(J.work), free(J.fail), free(rank);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	done = (int)run_items(s, a->cmd->name, "coordinates", nc, nt, 1, sens_one, &J, &J.poll, J.fail, &ff, err);
	st = KS_OK;
	if (done < 0)
		st = KS_ENOMEM;
	else if (J.poll.stopped)
		st = ks_fail(err, KS_EINTR, "%s: interrupted after %d of %d coordinates; the model is unchanged",
			a->cmd->name, done, nc);
	else if (ff.item >= 0)
		st = ks_fail(err, KS_ECLOSE, "%s: %s", a->cmd->name, ff.msg);
	if (st) {
		free(J.d), free(J.work), free(J.fail), free(rank);
		return st;
	}
	for (int j = 0; j < nc; j++)
		rank[j] = (struct rank_item){ j, J.d[j] };
	qsort(rank, (size_t)nc, sizeof *rank, cmp_rank);

	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "quantity", qd->name), "quantity");
	rec_label(rec_str(r, "what", qd->label), "what it is");
	rec_label(rec_num(r, "value", nominal, qd->unit), "its value now");
	if (needs_ay(&q, 1)) {
		rec_label(rec_num(r, "ay", J.qc.ay, "m/s^2"), "lateral acceleration AY");
		rec_label(rec_str(r, "model", corn_model_names[J.qc.model]), "load model");
	}
	rec_label(rec_str(r, "side", ks_side_names[side]), "moved");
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
	free(J.d), free(J.work), free(J.fail), free(rank);
	*out = r;
	return KS_OK;
}

/* a row of nq quantities that has none: its sample or variant failed (a
 * solved one may leave a quantity unknown, never all) */
static int row_failed(const double *q, int nq)
{
	for (int k = 0; k < nq; k++)
		if (isfinite(q[k]))
			return 0;
	return 1;
}

/* ---- the rows files of mc and doe --------------------------------------------- */

/* one column of a rows file */
struct column {
	char key[64];
	int kind;            /* 0 the item, 1 a quantity, 2 a coordinate (mc's deviation, doe's factor) */
};

enum { ROWS_CSV, ROWS_JSONL };

static int rows_format(const char *path)
{
	size_t n = strlen(path);
	return n > 6 && !strcasecmp(path + n - 6, ".jsonl") ? ROWS_JSONL : ROWS_CSV;
}

/* the rows file named by rows= (A_ROWS): whether it may be written (before
 * the run: file_may_write), or its writing (write: fill with R) */
static enum ks_status rows_file_write(struct session *s, const struct cmd_args *a, int (*fill)(FILE *, void *),
		void *R, struct ks_err *err)
{
	const char *path = args_word(a, A_ROWS, NULL);
	enum ks_status st = fill ? file_write_named(path, FILE_ROWS, s->model.path, fill, R, err)
		: file_may_write(path, FILE_ROWS, s->model.path, err);
	if (st)
		ks_err_prefix(err, "%s: %s", a->cmd->name, gram_opt_key(a->form, A_ROWS));
	return st;
}

/* what a rows file holds: items [first, last), each a row of nq quantities
 * (NaN: failed) and nx coordinates; get_x fills the coordinates of item i */
struct rows_src {
	int format;
	const char *item_key;   /* "sample", "variant" */
	long first, last;
	int nq, nx;
	const char *const *qkey;
	char (*xkey)[64];
	const double *val;      /* (i - first) * nq */
	void (*get_x)(void *ctx, long i, double *x);
	void *ctx;
	const char *xfmt;       /* "%.6f" (deviations) or "%.17g" */
};

static int put_rows(FILE *f, void *ud)
{
	const struct rows_src *R = ud;
	double *x = malloc((size_t)(R->nx > 0 ? R->nx : 1) * sizeof *x);
	if (!x)
		return errno = ENOMEM, -1;
	if (R->format == ROWS_CSV) {
		fputs(R->item_key, f);
		for (int j = 0; j < R->nq; j++)
			fprintf(f, ",%s", R->qkey[j]);
		for (int j = 0; j < R->nx; j++)
			fprintf(f, ",%s", R->xkey[j]);
		fputc('\n', f);
	}
	for (long i = R->first; i < R->last && !ferror(f); i++) {
		const double *q = R->val + (i - R->first) * R->nq;
		R->get_x(R->ctx, i, x);
		if (R->format == ROWS_CSV) {
			fprintf(f, "%ld", i + 1);
			for (int j = 0; j < R->nq; j++)
				if (isfinite(q[j]))
					fprintf(f, ",%.17g", q[j]);
				else
					fputc(',', f);
			for (int j = 0; j < R->nx; j++) {
				fputc(',', f);
				fprintf(f, R->xfmt, x[j]);
			}
			fputc('\n', f);
		} else {
			fprintf(f, "{\"%s\":%ld", R->item_key, i + 1);
			for (int j = 0; j < R->nq; j++)
				if (isfinite(q[j]))
					fprintf(f, ",\"%s\":%.17g", R->qkey[j], q[j]);
				else
					fprintf(f, ",\"%s\":null", R->qkey[j]);
			for (int j = 0; j < R->nx; j++) {
				fprintf(f, ",\"%s\":", R->xkey[j]);
				fprintf(f, R->xfmt, x[j]);
			}
			fputs("}\n", f);
		}
	}
	free(x);
	return ferror(f) ? -1 : 0;
}

/* ---- the statistics of mc (and of mc summary) ------------------------------------ */

struct mc_data {
	long n;                 /* rows (samples) */
	int nq, nx;
	const char *const *qname;   /* quantity names ("roll") */
	const char *const *qunit;
	const double *val;          /* n x nq, NaN: failed */
	char (*xpoint)[64];         /* "FL.N3" */
	const int *xaxis;
	void (*get_col)(void *ctx, int j, const double *ok, double *col); /* coordinate j of every row (NaN where !ok) */
	void *ctx;
	int nthreads;
};

struct corr_job {
	const struct mc_data *D;
	double *qrank;              /* nq x n */
	double *ok;                 /* per row: 1 solved, NaN failed */
	double *corr;               /* nx x nq */
	double **col, **rank;       /* per worker: n each */
	int **scratch;
};

static void corr_one(void *ctx, int j, int w)
{
	struct corr_job *C = ctx;
	const struct mc_data *D = C->D;
	D->get_col(D->ctx, j, C->ok, C->col[w]);
	study_ranks(C->col[w], (int)D->n, C->rank[w], C->scratch[w]);
	for (int k = 0; k < D->nq; k++)
		C->corr[(size_t)j * D->nq + k] = study_rank_corr(C->rank[w], C->qrank + (size_t)k * D->n, (int)D->n);
}

/* statistics, contributions and histograms of the data into r; the
 * coordinates' rank correlations on nthreads threads */
static enum ks_status mc_sections(struct rec *r, struct rec *hist, const struct mc_data *D, struct ks_err *err)
{
	struct rec *stats, *contrib;
	double *col = malloc((size_t)(D->n > 0 ? D->n : 1) * sizeof *col);
	struct corr_job C;
	int nt = D->nthreads < 1 ? 1 : D->nthreads;
	int *scratch = malloc((size_t)(D->n > 0 ? D->n : 1) * sizeof *scratch);
	memset(&C, 0, sizeof C);
	C.D = D;
	C.qrank = malloc((size_t)(D->n * D->nq + 1) * sizeof *C.qrank);
	C.ok = malloc((size_t)(D->n + 1) * sizeof *C.ok);
	C.corr = calloc((size_t)(D->nx * D->nq + 1), sizeof *C.corr);
	C.col = calloc((size_t)nt, sizeof *C.col);
	C.rank = calloc((size_t)nt, sizeof *C.rank);
	C.scratch = calloc((size_t)nt, sizeof *C.scratch);
	if (!col || !scratch || !C.qrank || !C.ok || !C.corr || !C.col || !C.rank || !C.scratch)
		abort();
	/* a row counts for the correlations when each quantity that has a
	 * value anywhere has one in it (a quantity unknown in every row would
	 * leave none) */
	for (long i = 0; i < D->n; i++)
		C.ok[i] = 1;
	for (int k = 0; k < D->nq; k++) {
		long known = 0;
		for (long i = 0; i < D->n; i++)
			known += isfinite(D->val[i * D->nq + k]) != 0;
		for (long i = 0; i < D->n && known; i++)
			if (!isfinite(D->val[i * D->nq + k]))
				C.ok[i] = NAN;
	}
	stats = rec_label(rec_obj(r, "statistics"), "statistics");
	for (int k = 0; k < D->nq; k++) {
		static const char *const key[] = { "mean", "sd", "p1", "p5", "p50", "p95", "p99", "min", "max" };
		static const char *const label[] = { "mean", "standard deviation", "1 %", "5 %", "50 % (median)", "95 %",
			"99 %", "min", "max" };
		struct study_stats S;
		struct rec *o, *h;
		double x[9];
		for (long i = 0; i < D->n; i++)
			col[i] = D->val[i * D->nq + k];
		study_stats(col, (int)D->n, &S);
		x[0] = S.mean, x[1] = S.sd, x[7] = S.min, x[8] = S.max;
		memcpy(x + 2, S.p, sizeof S.p);
		o = rec_obj(stats, D->qname[k]);
		rec_label(rec_str(o, "unit", D->qunit[k] ? D->qunit[k] : "-"), "unit");
		/* no value in any row: each statistic unknown (null), not 0 */
		for (int j = 0; j < 9; j++)
			rec_label(S.n ? rec_num(o, key[j], x[j], NULL) : rec_null_words(o, key[j], "unknown", NULL), label[j]);
		/* the histogram: MC_BINS bins from min to max (one bin when they
		 * meet; none without a value) */
		h = hist ? rec_arr(hist, D->qname[k]) : NULL;
		if (h && S.n) {
			int nb = S.max > S.min ? MC_BINS : 1;
			long count[MC_BINS] = { 0 };
			/* (in halves when max - min is beyond a double: 1e308 and -1e308) */
			double half = isfinite(S.max - S.min) ? 1 : 0.5, w = nb > 1 ? (S.max * half - S.min * half) / nb : 1;
			for (long i = 0; i < D->n; i++)
				if (isfinite(col[i])) {
					double t = nb > 1 ? (col[i] * half - S.min * half) / w : 0;
					count[t >= nb ? nb - 1 : t > 0 ? (int)t : 0]++;
				}
			for (int b = 0; b < nb; b++) {
				struct rec *row = rec_obj(h, NULL);
				rec_num(row, "x", nb > 1 ? (S.min * half + (b + 0.5) * w) / half : S.min, D->qunit[k]);
				rec_int(row, "count", count[b]);
			}
		}
		study_ranks(col, (int)D->n, C.qrank + (size_t)k * D->n, scratch);
	}
	/* Spearman's rank correlation of each coordinate with each quantity */
	for (int t = 0; t < nt; t++) {
		C.col[t] = malloc((size_t)(D->n + 1) * sizeof **C.col);
		C.rank[t] = malloc((size_t)(D->n + 1) * sizeof **C.rank);
		C.scratch[t] = malloc((size_t)(D->n + 1) * sizeof **C.scratch);
		if (!C.col[t] || !C.rank[t] || !C.scratch[t])
			abort();
	}
	if (D->nx > 0) {
		struct par_run pr = { .n = D->nx, .nthreads = nt, .chunk = 1, .job = corr_one, .ctx = &C };
		if (par_run(&pr) < 0)
			return ks_fail(err, KS_ENOMEM, "cannot start a thread");
	}
	contrib = rec_label(rec_obj(r, "contributions"), "most contributing coordinates (Spearman's rank correlation)");
	for (int k = 0; k < D->nq; k++) {
		struct rec *list = rec_arr(contrib, D->qname[k]);
		struct rank_item *ri = malloc((size_t)(D->nx + 1) * sizeof *ri);
		if (!ri)
			abort();
		for (int j = 0; j < D->nx; j++)
			ri[j] = (struct rank_item){ j, C.corr[(size_t)j * D->nq + k] };
		qsort(ri, (size_t)D->nx, sizeof *ri, cmp_rank);
		/* a coordinate whose correlation is 0 (a quantity that did not
		 * vary: static camber while only the joints scatter) contributes
		 * nothing and is not listed */
		for (int i = 0; i < D->nx && i < MC_TOPC && ri[i].d != 0; i++) {
			struct rec *row = rec_obj(list, NULL);
			char axis[2] = { (char)('x' + D->xaxis[ri[i].j]), 0 };
			rec_str(row, "point", D->xpoint[ri[i].j]);
			rec_str(row, "axis", axis);
			rec_num(row, "rank_corr", ri[i].d, NULL);
		}
		free(ri);
	}
	for (int t = 0; t < nt; t++)
		free(C.col[t]), free(C.rank[t]), free(C.scratch[t]);
	free(C.col), free(C.rank), free(C.scratch), free(C.qrank), free(C.ok), free(C.corr), free(col), free(scratch);
	return KS_OK;
}

/* ---- mc ------------------------------------------------------------------------------ */

struct mc_job {
	const struct vehicle *v;
	const struct study_coord *c;
	int nc;
	const int *q;
	int nq;
	struct qty_case qc;
	enum study_dist dist;
	uint64_t seed;
	long first;                /* the global index of item 0 */
	double *val;               /* per item: nq */
	struct cornering *work;
	struct first_fail *fail;
	long *failed;              /* per worker */
	struct poll_ctx poll;
};

static void mc_devs(const struct mc_job *J, long global, double *d)
{
	for (int j = 0; j < J->nc; j++)
		d[j] = study_deviation(J->dist, J->c[j].tol, J->seed, (uint64_t)global, (uint64_t)j);
}

static void mc_one(void *ctx, int i, int w)
{
	struct mc_job *J = ctx;
	double d[STUDY_MAXCOORDS];
	struct vehicle vv;
	struct ks_err e;
	enum ks_status st;
	long g = J->first + i;
	mc_devs(J, g, d);
	if ((st = study_apply(J->v, J->c, d, J->nc, &vv, &e)) == KS_OK)
		st = qty_eval(&vv, &J->qc, J->q, J->nq, J->val + (size_t)i * J->nq, &J->work[w], &e);
	if (st) {
		for (int k = 0; k < J->nq; k++)
			J->val[(size_t)i * J->nq + k] = NAN;
		ks_err_prefix(&e, "sample %ld", g + 1);
		fail_note(&J->fail[w], g, &e);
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
	long n = J->poll.n;
	for (long i = 0; i < n; i++)
		col[i] = isfinite(ok[i]) ? study_deviation(J->dist, J->c[j].tol, J->seed, (uint64_t)(J->first + i),
			(uint64_t)j) : NAN;
}

/* the coordinates of mc: points= (each corner apart; a point's own
 * tolerance after ':') or every joint of every corner */
static enum ks_status mc_coords(struct session *s, const struct cmd_args *a, double tol, struct study_coord *c,
		int *nc, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	int n = args_list_count(a, A_POINTS);
	*nc = 0;
	if (!n) {
		for (int i = 0; i < KS_NCORNERS; i++) {
			const struct susp_layout *L = susp_layout(v->corner[i].kind);
			for (int p = 0; p < L->npts; p++) {
				if (p == SUSP_CONTACT || p == L->wheel_center || p == L->spindle)
					continue;
				for (int k = 0; k < 3; k++)
					c[(*nc)++] = (struct study_coord){ { i, i }, 1, p, k, tol };
			}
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
			if ((st = coord_once(a, gram_opt_key(a->form, A_POINTS), v, c, *nc, &x, 1, err)))
				return st;
			for (x.axis = 0; x.axis < 3 && *nc < STUDY_MAXCOORDS; x.axis++)
				c[(*nc)++] = x;
		}
	}
	return KS_OK;
}

static void shard_of(const struct session *s, long n, long *first, long *last)
{
	if (s->shard_n > 0)
		par_shard(n, s->shard_k, s->shard_n, first, last);
	else
		*first = 0, *last = n;
}

static void rec_shard(struct rec *r, const struct session *s, long first, long last, const char *what)
{
	char t[64];
	if (s->shard_n <= 0)
		return;
	snprintf(t, sizeof t, "%d/%d", s->shard_k, s->shard_n);
	rec_label(rec_str(r, "shard", t), "shard");
	snprintf(t, sizeof t, "%ld..%ld", first + 1, last);
	rec_label(rec_str(r, "shard_items", t), what);
}

static enum ks_status mc_summary(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err);

/* the last mc for plot mc: its record with the histograms (which the
 * record itself does not show) */
static void keep_mc(struct session *s, const struct rec *r, struct rec *hist)
{
	rec_free(s->mc);
	s->mc = rec_clone(r, NULL);
	rec_move_members(rec_obj(s->mc, "histograms"), hist);
}

enum ks_status cmd_mc(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	struct study_coord c[STUDY_MAXCOORDS];
	int nc, q[QTY_COUNT], nq, nt = study_threads(a);
	long n = (long)args_num(a, A_COUNT, 0), first, last, m, solved, nfailed = 0;
	double tol = args_num(a, A_TOL, MC_TOL);
	const char *rows_file = args_word(a, A_ROWS, NULL);
	struct mc_job J;
	struct first_fail ff;
	struct rec *r;
	enum ks_status st;
	char (*xpoint)[64] = NULL, (*xkey)[64] = NULL;
	int *xaxis = NULL;
	const char *qname[QTY_COUNT], *qunit[QTY_COUNT], *qkey[QTY_COUNT];
	long done;

	if (a->form->id == MC_SUMMARY) /* (its messages named "mc summary") */
		return gram_named(a, mc_summary(s, a, out, err), err);
	if ((st = study_quantities(s, a, q, &nq, err)) || (st = mc_coords(s, a, tol, c, &nc, err)) ||
	    (rows_file && (st = rows_file_write(s, a, NULL, NULL, err))))
		return st;
	shard_of(s, n, &first, &last);
	m = last - first;
	memset(&J, 0, sizeof J);
	J.v = v;
	J.c = c;
	J.nc = nc;
	J.q = q;
	J.nq = nq;
	J.qc.ay = ay_current(s, a);
	J.qc.model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	J.dist = args_index(a, A_DIST, DIST_NORMAL) == DIST_UNIFORM ? STUDY_UNIFORM : STUDY_NORMAL;
	J.seed = (uint64_t)args_num(a, A_SEED, 1);
	J.first = first;
	J.val = malloc((size_t)(m > 0 ? m : 1) * (size_t)nq * sizeof *J.val);
	J.work = work_buffers(nt);
	J.fail = calloc((size_t)nt, sizeof *J.fail);
	J.failed = calloc((size_t)nt, sizeof *J.failed);
	xpoint = calloc((size_t)nc + 1, sizeof *xpoint);
	xkey = calloc((size_t)nc + 1, sizeof *xkey);
	xaxis = calloc((size_t)nc + 1, sizeof *xaxis);
	if (!J.val || !J.work || !J.fail || !J.failed || !xpoint || !xkey || !xaxis) {
		st = ks_fail(err, KS_ENOMEM, "%s: out of memory for %ld samples", a->cmd->name, n);
		goto out;
	}
	if ((done = run_items(s, a->cmd->name, "samples", m, nt, 0, mc_one, &J, &J.poll, J.fail, &ff, err)) < 0) {
		st = KS_ENOMEM;
		goto out;
	}
	/* the finished prefix counts (Ctrl-C); its failures */
	J.poll.n = done;
	for (long i = 0; i < done; i++)
		nfailed += row_failed(J.val + (size_t)i * nq, nq);
	solved = done - nfailed;
	if (done > 0 && solved == 0) {
		st = ks_fail(err, KS_ECLOSE, "%s: every one of the %ld samples failed (the first: %s); a smaller %s= may "
			"keep the linkage sound", a->cmd->name, done, ff.msg, gram_opt_key(a->form, A_TOL));
		goto out;
	}
	if (done == 0 && J.poll.stopped) {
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
		study_point_name(v, &c[j], xpoint[j], sizeof xpoint[j]);
		study_coord_key(v, &c[j], "d_", xkey[j], sizeof xkey[j]);
		xaxis[j] = c[j].axis;
	}
	if (rows_file) {
		struct rows_src R = { rows_format(rows_file), "sample", first, first + done, nq, nc, qkey, xkey, J.val,
			mc_row_x, &J, "%.6f" };
		if ((st = rows_file_write(s, a, put_rows, &R, err)))
			goto out;
	}
	r = rec_obj(NULL, NULL);
	/* the samples asked, and those done (solved + failed: what the
	 * statistics are of; fewer after Ctrl-C) */
	rec_label(rec_int(r, "samples", n), "samples asked");
	rec_shard(r, s, first, last, "its samples");
	rec_label(rec_int(r, "done", done), "samples done");
	rec_label(rec_int(r, "solved", solved), "solved");
	rec_label(rec_int(r, "failed", nfailed), "failed (left out)");
	if (ff.item >= 0 && ff.item < first + done)
		rec_label(rec_str(r, "first_failure", ff.msg), "first failure");
	if (J.poll.stopped) {
		char t[160];
		snprintf(t, sizeof t, "after %ld of %ld samples (Ctrl-C): the statistics are of the finished ones", done, m);
		rec_label(rec_str(r, "interrupted", t), "interrupted");
	}
	rec_label(rec_num(r, "tol", tol, "mm"), J.dist == STUDY_UNIFORM ? "tolerance (half-width)" :
		"tolerance (3 sigma)");
	rec_label(rec_str(r, "dist", ks_dist_names[J.dist == STUDY_UNIFORM]), "distribution");
	rec_label(rec_int(r, "seed", (long long)J.seed), "seed");
	rec_label(rec_int(r, "coordinates", nc), "coordinates scattered");
	if (needs_ay(q, nq)) {
		rec_label(rec_num(r, "ay", J.qc.ay, "m/s^2"), "lateral acceleration AY");
		rec_label(rec_str(r, "model", corn_model_names[J.qc.model]), "load model");
	}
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
		keep_mc(s, r, hist);
	}
	*out = r;
out:
	free(J.val), free(J.work), free(J.fail), free(J.failed), free(xpoint), free(xkey), free(xaxis);
	return st;
}

/* ---- mc summary FILE --------------------------------------------------------------- */

struct table {
	int ncol;
	char (*key)[64];
	long nrow, cap;
	double *v;      /* nrow x ncol, NaN: empty */
};

/* a column of key k (len bytes); -1 and why when it cannot be */
static int table_add_col(struct table *t, const char *k, size_t len, char *why, size_t n)
{
	char (*nk)[64];
	if (len >= sizeof nk[0])
		return snprintf(why, n, "a key of more than 63 bytes"), -1;
	for (int j = 0; j < t->ncol; j++)
		if (!strncmp(t->key[j], k, len) && !t->key[j][len])
			return snprintf(why, n, "the column '%s' is given twice", t->key[j]), -1;
	if (t->ncol >= ROWS_MAXCOLS)
		return snprintf(why, n, "more than %d columns: mc writes at most %d (sample, %d quantities, %d "
			"coordinates)", ROWS_MAXCOLS, ROWS_MAXCOLS, QTY_COUNT, STUDY_MAXCOORDS), -1;
	if (!(nk = realloc(t->key, (size_t)(t->ncol + 1) * sizeof *nk)))
		return snprintf(why, n, "out of memory"), -1;
	t->key = nk;
	memcpy(t->key[t->ncol], k, len);
	t->key[t->ncol][len] = 0;
	return t->ncol++;
}

static double *table_row(struct table *t)
{
	if (t->nrow == t->cap) {
		long cap = t->cap ? 2 * t->cap : 1024;
		double *nv = realloc(t->v, (size_t)cap * (size_t)t->ncol * sizeof *nv);
		if (!nv)
			return NULL;
		t->v = nv;
		t->cap = cap;
	}
	for (int j = 0; j < t->ncol; j++)
		t->v[t->nrow * t->ncol + j] = NAN;
	return t->v + t->nrow++ * t->ncol;
}

/* the row of a CSV line of mc: numbers or empty cells, as many as the header's */
static int csv_row(char *p, double *row, int ncol)
{
	for (int j = 0; j < ncol; j++) {
		char *end = p;
		if (*p != ',' && *p) {
			row[j] = strtod(p, &end);
			if (end == p)
				return -1;
		}
		p = end;
		if (*p != (j + 1 < ncol ? ',' : 0))
			return -1;
		if (*p)
			p++;
	}
	return 0;
}

/* the row of a JSON line (json-c): one object of numbers and nulls, the keys
 * of the first line (the columns) in any order; a line that is not JSON
 * says where json-c stopped; why says what is wrong */
static int jsonl_row(struct json_tokener *tok, const char *line, size_t len, struct table *t, double *row, int first,
		char *why, size_t n)
{
	json_object *o, *v;
	enum json_tokener_error je;
	int st = -1;
	json_tokener_reset(tok);
	o = json_tokener_parse_ex(tok, line, (int)len);
	je = json_tokener_get_error(tok);
	if (!o || je != json_tokener_success || json_tokener_get_parse_end(tok) < len) {
		snprintf(why, n, "not JSON at column %zu: %s", json_tokener_get_parse_end(tok) + 1,
			je == json_tokener_success ? "more text after the object" : json_tokener_error_desc(je));
		goto out;
	}
	if (!json_object_is_type(o, json_type_object)) {
		snprintf(why, n, "not a JSON object");
		goto out;
	}
	if (first) {
		json_object_object_foreach(o, key, val) {
			(void)val;
			if (table_add_col(t, key, strlen(key), why, n) < 0)
				goto out;
		}
		st = 0;
		goto out;
	}
	if ((int)json_object_object_length(o) != t->ncol) {
		json_object_object_foreach(o, key, val) {
			(void)val;
			int known = 0;
			for (int j = 0; j < t->ncol && !known; j++)
				known = !strcmp(t->key[j], key);
			if (!known) {
				snprintf(why, n, "the key \"%.60s\" is not one of the first line's", key);
				goto out;
			}
		}
	}
	for (int j = 0; j < t->ncol; j++) {
		if (!json_object_object_get_ex(o, t->key[j], &v)) {
			snprintf(why, n, "no \"%s\" (every line has the first line's keys)", t->key[j]);
			goto out;
		}
		if (json_object_is_type(v, json_type_double) || json_object_is_type(v, json_type_int))
			row[j] = json_object_get_double(v);
		else if (!json_object_is_type(v, json_type_null)) {
			snprintf(why, n, "\"%s\" is %s, not a number or null", t->key[j],
				json_object_is_type(v, json_type_string) ? "a string" : "neither a number nor null");
			goto out;
		}
	}
	st = 0;
out:
	json_object_put(o);
	return st;
}

/* a CSV of mc (a header of keys, numbers or empty cells), or JSON lines of
 * flat objects of numbers and nulls (the keys of the first line); mc: the
 * command's name, for the messages */
static enum ks_status read_rows(FILE *f, const char *path, const char *mc, struct table *t, struct ks_err *err)
{
	char *line = malloc(ROWS_MAXLINE + 2), why[200] = "";
	size_t len;
	long lineno = 0;
	int jsonl = rows_format(path) == ROWS_JSONL;
	struct json_tokener *tok = jsonl ? json_tokener_new() : NULL;
	enum ks_status st = KS_OK;
	if ((jsonl && !tok) || !line) {
		free(line);
		if (tok)
			json_tokener_free(tok);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	/* a line at most ROWS_MAXLINE bytes and its end */
	while (!st && fgets(line, ROWS_MAXLINE + 2, f)) {
		double *row;
		lineno++;
		len = strlen(line);
		if (len > ROWS_MAXLINE) {
			snprintf(why, sizeof why, "a line of more than %d bytes: mc writes shorter ones", ROWS_MAXLINE);
			st = KS_EINPUT;
			break;
		}
		while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
			line[--len] = 0;
		if (!len)
			continue;
		if (!jsonl && lineno == 1) {
			for (char *p = line, *e; ; p = e + 1) {
				e = strchr(p, ',');
				if (table_add_col(t, p, e ? (size_t)(e - p) : strlen(p), why, sizeof why) < 0) {
					st = KS_EINPUT;
					break;
				}
				if (!e)
					break;
			}
			continue;
		}
		if (jsonl && t->ncol == 0 && jsonl_row(tok, line, (size_t)len, t, NULL, 1, why, sizeof why) < 0) {
			st = KS_EINPUT;
			break;
		}
		if (!(row = table_row(t))) {
			st = KS_ENOMEM;
			break;
		}
		if (jsonl ? jsonl_row(tok, line, (size_t)len, t, row, 0, why, sizeof why) < 0 : csv_row(line, row, t->ncol) < 0)
			st = KS_EINPUT;
	}
	free(line);
	if (tok)
		json_tokener_free(tok);
	if (st == KS_ENOMEM)
		return ks_fail(err, KS_ENOMEM, "out of memory");
	if (st)
		return ks_fail(err, KS_EINPUT, "%s:%ld: not a row of %s's rows file (%s)", path, lineno, mc,
			why[0] ? why : "numbers or empty cells, as many as the header's");
	if (ferror(f))
		return ks_fail(err, KS_EIO, "%s: cannot read: %s", path, strerror(errno));
	if (t->ncol == 0)
		return ks_fail(err, KS_EINPUT, "%s: empty: not a rows file of %s (a header and a row per sample)", path, mc);
	if (t->ncol < 2 || strcmp(t->key[0], "sample"))
		return ks_fail(err, KS_EINPUT, "%s: not a rows file of %s (its first column is not 'sample')", path, mc);
	if (t->nrow == 0)
		return ks_fail(err, KS_EINPUT, "%s: a header and no rows: no sample to summarise", path);
	return KS_OK;
}

struct sum_ctx {
	const struct table *t;
	const int *xcol;
};

static void sum_col(void *ctx, int j, const double *ok, double *col)
{
	const struct sum_ctx *S = ctx;
	for (long i = 0; i < S->t->nrow; i++)
		col[i] = isfinite(ok[i]) ? S->t->v[i * S->t->ncol + S->xcol[j]] : NAN;
}

static enum ks_status mc_summary(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const char *path = args_word(a, A_FILE, "");
	char why[128];
	int fd = sb_open_read(path, why, sizeof why); /* (never waits on a FIFO) */
	FILE *f = fd < 0 ? NULL : fdopen(fd, "r");
	struct table t = { 0 };
	enum ks_status st;
	int nq = 0, nx = 0, *qcol = NULL, *xcol = NULL, *xaxis = NULL;
	const char **qname = NULL, **qunit = NULL;
	char (*xpoint)[64] = NULL;
	double *val = NULL;
	long failed = 0;
	struct rec *r;
	(void)s;
	if (!f) {
		if (fd >= 0) {
			snprintf(why, sizeof why, "%s", strerror(errno));
			close(fd);
		}
		return ks_fail(err, KS_EIO, "%s: cannot open: %s", path, why);
	}
	st = read_rows(f, path, a->cmd->name, &t, err);
	fclose(f);
	if (st)
		goto out;
	qcol = calloc((size_t)t.ncol, sizeof *qcol);
	xcol = calloc((size_t)t.ncol, sizeof *xcol);
	xaxis = calloc((size_t)t.ncol, sizeof *xaxis);
	qname = calloc((size_t)t.ncol, sizeof *qname);
	qunit = calloc((size_t)t.ncol, sizeof *qunit);
	xpoint = calloc((size_t)t.ncol, sizeof *xpoint);
	val = malloc((size_t)(t.nrow + 1) * (size_t)t.ncol * sizeof *val);
	if (!qcol || !xcol || !xaxis || !qname || !qunit || !xpoint || !val) {
		st = ks_fail(err, KS_ENOMEM, "out of memory");
		goto out;
	}
	/* the columns: sample, the quantities (their keys), the deviations d_WHO_POINT_AXIS_mm */
	for (int j = 1; j < t.ncol; j++) {
		const char *k = t.key[j];
		size_t len = strlen(k);
		if (!strncmp(k, "d_", 2) && len > 7 && !strcmp(k + len - 3, "_mm") && k[len - 5] == '_' &&
		    k[len - 4] >= 'x' && k[len - 4] <= 'z') {
			const char *u = strchr(k + 2, '_');
			if (!u || u > k + len - 5) {
				st = ks_fail(err, KS_EINPUT, "%s: column '%s' is no deviation d_CORNER_POINT_AXIS_mm",
					path, k);
				goto out;
			}
			snprintf(xpoint[nx], sizeof xpoint[nx], "%.*s.%.*s", (int)(u - k - 2), k + 2, (int)(k + len - 5 - u - 1),
				u + 1);
			xaxis[nx] = k[len - 4] - 'x';
			xcol[nx++] = j;
		} else {
			int qi = -1;
			for (int i = 0; i < qty_count; i++)
				if (!strcmp(qty_table[i].key, k))
					qi = i;
			qname[nq] = qi >= 0 ? qty_table[qi].name : t.key[j];
			qunit[nq] = qi >= 0 ? qty_table[qi].unit : NULL;
			qcol[nq++] = j;
		}
	}
	if (!nq) {
		st = ks_fail(err, KS_EINPUT, "%s: no quantity column", path);
		goto out;
	}
	for (long i = 0; i < t.nrow; i++) {
		for (int k = 0; k < nq; k++)
			val[i * nq + k] = t.v[i * t.ncol + qcol[k]];
		failed += row_failed(val + i * nq, nq);
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "file", path), "rows of");
	rec_label(rec_int(r, "samples", t.nrow), "samples");
	rec_label(rec_int(r, "solved", t.nrow - failed), "solved");
	rec_label(rec_int(r, "failed", failed), "failed (left out)");
	{
		struct sum_ctx C = { &t, xcol };
		struct mc_data D = { t.nrow, nq, nx, qname, qunit, val, xpoint, xaxis, sum_col, &C, study_threads(a) };
		struct rec *hist = rec_obj(NULL, NULL);
		if ((st = mc_sections(r, hist, &D, err))) {
			rec_free(r);
			rec_free(hist);
			goto out;
		}
		keep_mc(s, r, hist);
	}
	*out = r;
out:
	free(t.key), free(t.v), free(qcol), free(xcol), free(xaxis), free(qname), free(qunit), free(xpoint), free(val);
	return st;
}

/* ---- doe ------------------------------------------------------------------------------ */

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
	uint64_t seed;
	uint64_t *perm;            /* lhs: nf x lhs strata */
	const int *q;
	int nq;
	struct qty_case qc;
	long first;
	double *val;
	struct cornering *work;
	struct first_fail *fail;
	struct poll_ctx poll;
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

static void doe_one(void *ctx, int i, int w)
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
	if ((st = study_apply(J->v, c, d, J->nf, &vv, &e)) == KS_OK)
		st = qty_eval(&vv, &J->qc, J->q, J->nq, J->val + (size_t)i * J->nq, &J->work[w], &e);
	if (st) {
		for (int k = 0; k < J->nq; k++)
			J->val[(size_t)i * J->nq + k] = NAN;
		ks_err_prefix(&e, "variant %ld", g + 1);
		fail_note(&J->fail[w], g, &e);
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
	return coord_once(a, where, &s->model.veh, c, k, &f[k].c, 0, err);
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
		if ((st = vfile_load_design(*file, df, err))) {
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
	struct first_fail ff;
	struct rec *r, *rows, *fs;
	enum ks_status st;
	const char *qkey[QTY_COUNT];
	char (*xkey)[64] = NULL;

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
	shard_of(s, total, &first, &last);
	m = last - first;
	if (m > DOE_MAXREC && !rows_file)
		return ks_fail(err, KS_EINPUT, "%s: %ld variants: give %s=FILE.csv (the record holds at most %d)",
			a->cmd->name, m, gram_opt_key(a->form, A_ROWS), DOE_MAXREC);
	J.v = v;
	J.f = f;
	J.nf = nf;
	J.lhs = lhs;
	J.seed = (uint64_t)seed;
	J.q = q;
	J.nq = nq;
	J.qc.ay = ay_current(s, a);
	J.qc.model = (enum load_model)args_index(a, A_MODEL, LOAD_PAPER);
	J.first = first;
	J.val = malloc((size_t)(m > 0 ? m : 1) * (size_t)nq * sizeof *J.val);
	J.work = work_buffers(nt);
	J.fail = calloc((size_t)nt, sizeof *J.fail);
	xkey = calloc((size_t)nf + 1, sizeof *xkey);
	if (lhs)
		J.perm = malloc((size_t)nf * (size_t)lhs * sizeof *J.perm);
	if (!J.val || !J.work || !J.fail || !xkey || (lhs && !J.perm)) {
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
	if ((done = run_items(s, a->cmd->name, "variants", m, nt, 0, doe_one, &J, &J.poll, J.fail, &ff, err)) < 0) {
		st = KS_ENOMEM;
		goto out;
	}
	for (long i = 0; i < done; i++)
		nfailed += row_failed(J.val + (size_t)i * nq, nq);
	if (done > 0 && nfailed == done) {
		st = ks_fail(err, KS_ECLOSE, "%s: every one of the %ld variants failed (the first: %s)", a->cmd->name, done,
			ff.msg);
		goto out;
	}
	if (done == 0 && J.poll.stopped) {
		st = ks_fail(err, KS_EINTR, "%s: interrupted before a variant was finished; the model is unchanged",
			a->cmd->name);
		goto out;
	}
	for (int k = 0; k < nq; k++)
		qkey[k] = qty_table[q[k]].key;
	for (int j = 0; j < nf; j++)
		snprintf(xkey[j], sizeof xkey[j], "%s", f[j].key);
	if (rows_file) {
		struct rows_src R = { rows_format(rows_file), "variant", first, first + done, nq, nf, qkey, xkey, J.val,
			doe_row_x, &J, "%.17g" };
		if ((st = rows_file_write(s, a, put_rows, &R, err)))
			goto out;
	}
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "design", lhs ? "latin hypercube" : "full factorial"), "design");
	if (file)
		rec_label(rec_str(r, "file", file), "design file");
	rec_label(rec_int(r, "variants", total), "variants asked");
	rec_shard(r, s, first, last, "its variants");
	rec_label(rec_int(r, "done", done), "variants done");
	rec_label(rec_int(r, "solved", done - nfailed), "solved");
	rec_label(rec_int(r, "failed", nfailed), "failed");
	if (ff.item >= 0 && ff.item < first + done)
		rec_label(rec_str(r, "first_failure", ff.msg), "first failure");
	if (J.poll.stopped) {
		char t[160];
		snprintf(t, sizeof t, "after %ld of %ld variants (Ctrl-C): the rows are the finished ones", done, m);
		rec_label(rec_str(r, "interrupted", t), "interrupted");
	}
	if (lhs)
		rec_label(rec_int(r, "seed", (long long)J.seed), "seed");
	if (needs_ay(q, nq)) {
		rec_label(rec_num(r, "ay", J.qc.ay, "m/s^2"), "lateral acceleration AY");
		rec_label(rec_str(r, "model", corn_model_names[J.qc.model]), "load model");
	}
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
	free(J.val), free(J.work), free(J.fail), free(J.perm), free(xkey);
	return st;
}
