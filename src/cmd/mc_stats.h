/* mc_stats.h - the statistics of mc and of mc summary: each quantity's
 * mean, standard deviation, percentiles and histogram, and the coordinates
 * that contribute most (Spearman's rank correlation, on every core). */
#ifndef KS_MC_STATS_H
#define KS_MC_STATS_H

#include "study_cmd.h"

/* the rows of a run or of a rows file */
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

/* statistics, contributions and histograms (into hist) of the data into r;
 * the coordinates' rank correlations on D->nthreads threads */
enum ks_status mc_sections(struct rec *r, struct rec *hist, const struct mc_data *D, struct ks_err *err);
/* the last mc for plot mc: its record with the histograms (which the
 * record itself does not show) */
void mc_keep(struct session *s, const struct rec *r, struct rec *hist);
/* keep=parts of mc and doe: every corner the coordinates c[0..n-1] touch
 * can be assembled from its parts (assemble.h), else the refusal naming the
 * corner and keep=points */
enum ks_status keep_parts_check(const struct cmd_args *a, const struct vehicle *v, const struct study_coord *c,
		int n, struct ks_err *err);
/* mc summary FILE (cmd_mc_summary.c), mc's form */
enum ks_status mc_summary(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err);

#endif
