/* chart_record.c - chart records: their head, their numbers, and the notes
 * of rows that stopped short (see chart_record.h). */
#include "chart_record.h"

#include <stdio.h>
#include <string.h>

struct rec *chart_record(const char *name, const char *title, const char *x, const char *xlabel)
{
	struct rec *r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "chart", name), "chart");
	rec_label(rec_str(r, "title", title), "title");
	/* (the row key's name said in the table only where the axis's label
	 * does not already say it) */
	struct rec *key = rec_label(rec_str(r, "x", x), "abscissa (row key)");
	if (x && xlabel && !strcmp(x, xlabel))
		rec_table(key, REC_T_HIDE);
	rec_label(rec_str(r, "xlabel", xlabel), "abscissa");
	return r;
}

struct rec *chart_num(struct rec *row, const char *key, double v, const char *unit, const char *label)
{
	return rec_label(rec_num(row, key, v, unit), label);
}

void chart_stopped_note(struct rec *r, const char *where, long done, long n)
{
	char t[200];
	snprintf(t, sizeof t, "at %s, after %ld of %ld steps (Ctrl-C): the rows are the finished ones", where, done, n);
	rec_label(rec_str(r, "interrupted", t), "interrupted");
}

int chart_stopped(struct rec *chart, const struct rec *rows, enum ks_status st, const struct ks_err *err)
{
	char why[sizeof err->msg + 64];
	if (st == KS_OK || st == KS_EINTR || st == KS_ENOMEM || !rows || rows->n == 0)
		return 0;
	snprintf(why, sizeof why, "%s; the %d row%s before it %s kept", err->msg, rows->n, rows->n == 1 ? "" : "s",
		rows->n == 1 ? "is" : "are");
	rec_label(rec_bool(chart, "complete", 0), "complete");
	rec_label(rec_str(chart, "stopped", why), "stopped");
	return 1;
}
