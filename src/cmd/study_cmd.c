/* study_cmd.c - what sens, mc, mc summary and doe share (see study_cmd.h):
 * their threads and quantities, coordinates named once, the first failure
 * of a run, the run of the items with progress and Ctrl-C, the ranking by
 * magnitude and the shards. */
#include "study_cmd.h"
#include "parallel.h"
#include "sweep_harness.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int study_threads(const struct cmd_args *a)
{
	return args_has(a, A_THREADS) ? (int)args_num(a, A_THREADS, 1) : par_online();
}

/* the quantities= list, or the default: roll, pitch, heave and each K */
enum ks_status study_quantities(struct session *s, const struct cmd_args *a, int *q, int *nq,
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

int study_needs_ay(const int *q, int nq)
{
	for (int i = 0; i < nq; i++)
		if (qty_table[q[i]].source == QTY_CORNER || qty_table[q[i]].source == QTY_LINEAR)
			return 1;
	return 0;
}

int study_needs_ax(const int *q, int nq)
{
	for (int i = 0; i < nq; i++)
		if (qty_table[q[i]].source == QTY_LONG)
			return 1;
	return 0;
}

/* a coordinate of x that c[0 .. n-1] moves already: refused, naming it */
enum ks_status study_coord_once(const struct cmd_args *a, const char *where, const struct vehicle *v,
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

void study_fail_note(struct study_fail *f, long item, const struct ks_err *e)
{
	if (f->item < 0 || item < f->item) {
		f->item = item;
		snprintf(f->msg, sizeof f->msg, "%s", e->msg);
	}
}

void study_fail_merge(struct study_fail *into, const struct study_fail *w, int n)
{
	into->item = -1;
	for (int i = 0; i < n; i++)
		if (w[i].item >= 0 && (into->item < 0 || w[i].item < into->item))
			*into = w[i];
}

/* the progress of a study: "N of M samples" */
struct items_what {
	const char *what;   /* "samples", "variants", "coordinates" */
	long n;
};

static void items_what(void *ctx, int prefix, int done, char *buf, size_t len)
{
	const struct items_what *w = ctx;
	(void)prefix;
	snprintf(buf, len, "%d of %ld %s", done, w->n, w->what);
}

long study_run_items(struct session *s, const char *cmd, const char *what, long m, int nt, int chunk,
		void (*job)(void *, int, int, struct cornering *), void *ctx, struct study_fail *fail,
		struct study_fail *ff, int *stopped, struct ks_err *err)
{
	struct items_what w = { what, m };
	struct harness h = { .s = s, .n = (int)m, .nthreads = nt, .chunk = chunk, .scratch = 1, .job = job, .ctx = ctx,
		.what = items_what, .what_ctx = &w };
	long done;
	for (int i = 0; i < nt; i++)
		fail[i].item = -1;
	done = harness_run(&h, err);
	*stopped = h.stopped;
	if (done < 0) {
		ks_err_prefix(err, "%s", cmd);
		return -1;
	}
	study_fail_merge(ff, fail, nt);
	return done;
}

int study_rank_cmp(const void *a, const void *b)
{
	const struct study_rank *x = a, *y = b;
	double ax = fabs(x->d), ay = fabs(y->d);
	return ax > ay ? -1 : ax < ay ? 1 : (x->j > y->j) - (x->j < y->j);
}


int study_row_failed(const double *q, int nq)
{
	for (int k = 0; k < nq; k++)
		if (isfinite(q[k]))
			return 0;
	return 1;
}

void study_shard(const struct session *s, long n, long *first, long *last)
{
	if (s->shard_n > 0)
		par_shard(n, s->shard_k, s->shard_n, first, last);
	else
		*first = 0, *last = n;
}

void study_rec_shard(struct rec *r, const struct session *s, long first, long last, const char *what)
{
	char t[64];
	if (s->shard_n <= 0)
		return;
	snprintf(t, sizeof t, "%d/%d", s->shard_k, s->shard_n);
	rec_label(rec_str(r, "shard", t), "shard");
	snprintf(t, sizeof t, "%ld..%ld", first + 1, last);
	rec_label(rec_str(r, "shard_items", t), what);
}

void study_rec_counts(struct rec *r, const struct session *s, const struct study_counts *c)
{
	char t[160];
	snprintf(t, sizeof t, "%s asked", c->noun);
	rec_label(rec_int(r, c->noun, c->asked), t);
	snprintf(t, sizeof t, "its %s", c->noun);
	study_rec_shard(r, s, c->first, c->last, t);
	snprintf(t, sizeof t, "%s done", c->noun);
	rec_label(rec_int(r, "done", c->done), t);
	rec_label(rec_int(r, "solved", c->done - c->failed), "solved");
	rec_label(rec_int(r, "failed", c->failed), c->failed_label);
	if (c->ff->item >= 0 && c->ff->item < c->first + c->done)
		rec_label(rec_str(r, "first_failure", c->ff->msg), "first failure");
	if (c->stopped) {
		snprintf(t, sizeof t, "after %ld of %ld %s (Ctrl-C): %s", c->done, c->of,
			c->noun, c->kept);
		rec_label(rec_str(r, "interrupted", t), "interrupted");
	}
}
