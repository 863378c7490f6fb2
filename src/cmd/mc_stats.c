/* mc_stats.c - the statistics of mc and of mc summary (see mc_stats.h). */
#include "mc_stats.h"

#include "assemble.h"
#include "parallel.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MC_TOPC 5       /* contributors shown per quantity */
#define MC_BINS 30      /* histogram bins */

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
enum ks_status mc_sections(struct rec *r, struct rec *hist, const struct mc_data *D, struct ks_err *err)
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
		struct study_rank *ri = malloc((size_t)(D->nx + 1) * sizeof *ri);
		if (!ri)
			abort();
		for (int j = 0; j < D->nx; j++)
			ri[j] = (struct study_rank){ j, C.corr[(size_t)j * D->nq + k] };
		qsort(ri, (size_t)D->nx, sizeof *ri, study_rank_cmp);
		/* a coordinate whose correlation is 0 (a quantity that did not
		 * vary: static camber while only the joints scatter) contributes
		 * nothing and is not listed */
		for (int i = 0; i < D->nx && i < MC_TOPC && ri[i].d != 0; i++) {
			struct rec *row = rec_obj(list, NULL);
			/* axis 3: a link's dimension (keep=parts) */
			char axis[2] = { (char)('x' + D->xaxis[ri[i].j]), 0 };
			rec_str(row, "point", D->xpoint[ri[i].j]);
			rec_str(row, "axis", D->xaxis[ri[i].j] == 3 ? "length" : axis);
			rec_num(row, "rank_corr", ri[i].d, NULL);
		}
		free(ri);
	}
	for (int t = 0; t < nt; t++)
		free(C.col[t]), free(C.rank[t]), free(C.scratch[t]);
	free(C.col), free(C.rank), free(C.scratch), free(C.qrank), free(C.ok), free(C.corr), free(col), free(scratch);
	return KS_OK;
}

void mc_keep(struct session *s, const struct rec *r, struct rec *hist)
{
	rec_free(s->mc);
	s->mc = rec_clone(r, NULL);
	s->mc_gen = s->model.gen;
	rec_move_members(rec_obj(s->mc, "histograms"), hist);
}

enum ks_status keep_parts_check(const struct cmd_args *a, const struct vehicle *v, const struct study_coord *c,
		int n, struct ks_err *err)
{
	enum ks_status st = asm_study_check(v, c, n, err);
	if (st) {
		char m[sizeof err->msg];
		snprintf(m, sizeof m, "%s", err->msg);
		ks_fail(err, st, "%s: %.700s; %s=%s moves the design's points as given", a->cmd->name, m,
			gram_opt_key(a->form, A_KEEP), ks_keep_names[KEEP_POINTS]);
	}
	return st;
}
