/* cmd_mc_summary.c - `mc summary FILE`: the statistics of mc of the rows
 * files of its runs (a shard's, or the shards' put together), as mc itself
 * gives them. */
#include "mc_stats.h"
#include "sbuf.h"
#include "study_rows.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct sum_ctx {
	const struct rows_table *t;
	const int *xcol;
};

static void sum_col(void *ctx, int j, const double *ok, double *col)
{
	const struct sum_ctx *S = ctx;
	for (long i = 0; i < S->t->nrow; i++)
		col[i] = isfinite(ok[i]) ? S->t->v[i * S->t->ncol + S->xcol[j]] : NAN;
}

enum ks_status mc_summary(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const char *path = args_word(a, A_FILE, "");
	char why[128];
	int fd = sb_open_read(path, why, sizeof why); /* (never waits on a FIFO) */
	FILE *f = fd < 0 ? NULL : fdopen(fd, "r");
	struct rows_table t = { 0 };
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
	st = rows_read(f, path, a->cmd->name, &t, err);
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
		    ((k[len - 4] >= 'x' && k[len - 4] <= 'z') || k[len - 4] == 'l')) {
			const char *u = strchr(k + 2, '_');
			if (!u || u > k + len - 5) {
				st = ks_fail(err, KS_EINPUT, "%s: column '%s' is no deviation d_CORNER_POINT_AXIS_mm",
					path, k);
				goto out;
			}
			snprintf(xpoint[nx], sizeof xpoint[nx], "%.*s.%.*s", (int)(u - k - 2), k + 2, (int)(k + len - 5 - u - 1),
				u + 1);
			xaxis[nx] = k[len - 4] == 'l' ? 3 : k[len - 4] - 'x'; /* l: a link's dimension */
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
		failed += study_row_failed(val + i * nq, nq);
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
		mc_keep(s, r, hist);
	}
	*out = r;
out:
	free(t.key), free(t.v), free(qcol), free(xcol), free(xaxis), free(qname), free(qunit), free(xpoint), free(val);
	return st;
}
