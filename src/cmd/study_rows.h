/* study_rows.h - the rows files of mc and doe (rows=FILE.csv or
 * FILE.jsonl): one row per sample or variant, written as the run ends and
 * read back by mc summary. */
#ifndef KS_STUDY_ROWS_H
#define KS_STUDY_ROWS_H

#include "rows_write.h"
#include "study_cmd.h"

#include <stdio.h>

/* what mc summary reads: the columns mc writes at most (sample, every
 * quantity, every coordinate), and a line of them, each cell a key of 63
 * bytes and a number of 17 digits at most (JSON lines) with room to spare;
 * so a file of other columns, or a line without an end, cannot take the
 * memory: it is refused at the first line past the limit */
#define ROWS_MAXCOLS (1 + QTY_COUNT + STUDY_MAXCOORDS)
#define ROWS_MAXLINE (ROWS_MAXCOLS * 128)

/* the format of a rows file by its name: .jsonl JSON lines, else CSV */
enum rows_format rows_format_of(const char *path);

/* the rows file named by rows= (A_ROWS): whether it may be written (before
 * the run, fill NULL: file_may_write), or its writing (fill with R) */
enum ks_status rows_file_write(struct session *s, const struct cmd_args *a, int (*fill)(FILE *, void *),
		void *R, struct ks_err *err);

/* what a rows file holds: items [first, last), each a row of nq quantities
 * (NaN: failed) and nx coordinates; get_x fills the coordinates of item i */
struct rows_src {
	enum rows_format format;
	const char *item_key;   /* "sample", "variant" */
	long first, last;
	int nq, nx;
	const char *const *qkey;
	char (*xkey)[64];
	const double *val;      /* (i - first) * nq */
	void (*get_x)(void *ctx, long i, double *x);
	void *ctx;
	const char *xfmt;       /* "%.6f" (mc's deviations, mm to 1e-6) or "%.17g" (doe's factors) */
};
/* rows_file_write's fill of a struct rows_src */
int rows_put(FILE *f, void *rows_src);

/* a rows file read back: its columns' keys and its rows' numbers */
struct rows_table {
	int ncol;
	char (*key)[64];
	long nrow, cap;
	double *v;      /* nrow x ncol, NaN: empty */
};
/* A CSV of mc (a header of keys, numbers or empty cells), or JSON lines of
 * flat objects of numbers and nulls (the keys of the first line), by the
 * name of path, from f into t (free t->key and t->v); mc: the command's
 * name, for the messages, which name the file and line at fault. */
enum ks_status rows_read(FILE *f, const char *path, const char *mc, struct rows_table *t, struct ks_err *err);

#endif
