/* study_rows.c - the rows files of mc and doe (see study_rows.h): written
 * as CSV or JSON lines, and read back by mc summary. */
#include "study_rows.h"
#include "file_replace.h"

#include <json.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

enum rows_format rows_format_of(const char *path)
{
	size_t n = strlen(path);
	return n > 6 && !strcasecmp(path + n - 6, ".jsonl") ? ROWS_JSONL : ROWS_CSV;
}

/* the rows file named by rows= (A_ROWS): whether it may be written (before
 * the run: file_may_write), or its writing (write: fill with R) */
enum ks_status rows_file_write(struct session *s, const struct cmd_args *a, int (*fill)(FILE *, void *),
		void *R, struct ks_err *err)
{
	const char *path = args_word(a, A_ROWS, NULL);
	enum ks_status st = fill ? file_write_named(path, FILE_ROWS, s->model.path, fill, R, err)
		: file_may_write(path, FILE_ROWS, s->model.path, err);
	if (st)
		ks_err_prefix(err, "%s: %s", a->cmd->name, gram_opt_key(a->form, A_ROWS));
	return st;
}

int rows_put(FILE *f, void *ud)
{
	const struct rows_src *R = ud;
	struct sbuf b = { 0 };
	struct rows_out o = { &b, R->format, 0 };
	double *x = malloc((size_t)(R->nx > 0 ? R->nx : 1) * sizeof *x);
	if (!x)
		return errno = ENOMEM, -1;
	if (R->format == ROWS_CSV) {
		rows_key(&o, R->item_key);
		for (int j = 0; j < R->nq; j++)
			rows_key(&o, R->qkey[j]);
		for (int j = 0; j < R->nx; j++)
			rows_key(&o, R->xkey[j]);
		rows_end(&o);
		fwrite(b.s, 1, b.len, f);
		b.len = 0;
	}
	/* a line at a time: a file of a million rows is never whole in memory */
	for (long i = R->first; i < R->last && !ferror(f); i++) {
		const double *q = R->val + (i - R->first) * R->nq;
		R->get_x(R->ctx, i, x);
		rows_int(&o, R->item_key, i + 1);
		for (int j = 0; j < R->nq; j++)
			rows_num(&o, R->qkey[j], q[j], "%.17g");
		for (int j = 0; j < R->nx; j++)
			rows_num(&o, R->xkey[j], x[j], R->xfmt);
		rows_end(&o);
		fwrite(b.s, 1, b.len, f);
		b.len = 0;
	}
	free(b.s);
	free(x);
	return ferror(f) ? -1 : 0;
}

/* ---- reading (mc summary) ---------------------------------------------------- */

/* a column of key k (len bytes); -1 and why when it cannot be */
static int table_add_col(struct rows_table *t, const char *k, size_t len, char *why, size_t n)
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

static double *table_row(struct rows_table *t)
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
static int jsonl_row(struct json_tokener *tok, const char *line, size_t len, struct rows_table *t, double *row, int first,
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
enum ks_status rows_read(FILE *f, const char *path, const char *mc, struct rows_table *t, struct ks_err *err)
{
	char *line = malloc(ROWS_MAXLINE + 2), why[200] = "";
	size_t len;
	long lineno = 0;
	int jsonl = rows_format_of(path) == ROWS_JSONL;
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
