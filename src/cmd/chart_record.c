/* chart_record.c - chart records: their head, their numbers, and the notes
 * of rows that stopped short (see chart_record.h). */
#include "chart_record.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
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

struct session *chart_baseline_session(const struct session *s)
{
	struct session *b;
	if (!s->baseline || !(b = malloc(sizeof *b)))
		return NULL;
	*b = *s; /* (its hooks, flag and results; read only, never freed as a session) */
	b->model.veh = *s->baseline;
	b->sweep = NULL;
	b->mc = NULL;
	return b;
}

static int is_number(const struct rec *v)
{
	return v && (v->type == REC_NUM || v->type == REC_INT);
}

static double number(const struct rec *v)
{
	return !is_number(v) ? NAN : v->type == REC_INT ? (double)v->ival : v->num;
}

static const struct rec *member_of(const struct rec *row, const char *key)
{
	for (const struct rec *c = row ? row->first : NULL; c; c = c->next)
		if (c->key && !strcmp(c->key, key))
			return c;
	return NULL;
}

/* a column of the baseline's rows that is drawn: a number, not the
 * abscissa (nor the ordinate y of a grid) */
static int drawn_column(const struct rec *c, const char *x, const char *y)
{
	return c->key && strcmp(c->key, x) && strcmp(c->key, y) && is_number(c);
}

/* the member c of the baseline's row as baseline_KEY, "LABEL (baseline)" (NULL: a null) */
static void baseline_member(struct rec *row, const struct rec *c, const struct rec *v)
{
	char key[128], label[200];
	struct rec *m;
	snprintf(key, sizeof key, "%s%s", CHART_BASELINE_PREFIX, c->key);
	snprintf(label, sizeof label, "%s, baseline", c->label ? c->label : c->key);
	if (is_number(v)) {
		m = rec_num(row, key, number(v), c->unit);
	} else {
		m = rec_null(row, key);
		m->unit = c->unit;
	}
	rec_label(m, label);
}

/* the same abscissa (the grids of the two are one range) */
static int same_x(double a, double b)
{
	return a == b || fabs(a - b) <= 1e-9 * fmax(1.0, fmax(fabs(a), fabs(b)));
}

void chart_merge_baseline(struct rec *chart, const struct rec *base, const char *what)
{
	struct rec *rows = (struct rec *)rec_get(chart, "rows");
	const struct rec *brows = base ? rec_get(base, "rows") : NULL, *head;
	const char *x = rec_get_str(chart, "x", ""), *y = rec_get_str(chart, "y", "");
	int nb, *used;
	if (!rows || rows->type != REC_ARR || !brows || !brows->first || !(head = brows->first->first))
		return;
	nb = brows->n;
	if (!(used = calloc((size_t)nb, sizeof *used)))
		return;
	/* each row gets the baseline's values at its abscissa (null where the
	 * baseline has none: it stopped short) */
	for (struct rec *r = rows->first; r; r = r->next) {
		double xv = number(member_of(r, x)), yv = y[0] ? number(member_of(r, y)) : 0;
		const struct rec *match = NULL;
		int i = 0;
		for (const struct rec *b = brows->first; b && !match; b = b->next, i++)
			if (!used[i] && same_x(number(member_of(b, x)), xv) &&
			    (!y[0] || same_x(number(member_of(b, y)), yv))) {
				match = b;
				used[i] = 1;
			}
		for (const struct rec *c = head; c; c = c->next)
			if (drawn_column(c, x, y))
				baseline_member(r, c, match ? member_of(match, c->key) : NULL);
	}
	/* the baseline's rows beyond the live model's (the live one stopped
	 * short): its abscissa, the live columns null */
	{
		const struct rec *first = rows->first;
		int i = 0;
		for (const struct rec *b = brows->first; b && first; b = b->next, i++) {
			struct rec *r;
			if (used[i])
				continue;
			r = rec_obj(rows, NULL);
			for (const struct rec *c = first->first; c; c = c->next) {
				size_t np = strlen(CHART_BASELINE_PREFIX);
				if (!strcmp(c->key, x) || (y[0] && !strcmp(c->key, y))) {
					rec_clone(member_of(b, c->key), r);
				} else if (!strncmp(c->key, CHART_BASELINE_PREFIX, np)) {
					const struct rec *bc = member_of(b, c->key + np);
					struct rec *m = is_number(bc) ? rec_num(r, c->key, number(bc), c->unit) : rec_null(r, c->key);
					m->unit = c->unit;
					rec_label(m, c->label);
				} else {
					struct rec *m = rec_null(r, c->key);
					m->unit = c->unit;
					rec_label(m, c->label);
				}
			}
		}
	}
	free(used);
	rec_label(rec_str(chart, "baseline", what), "baseline (dashed)");
}

/* the string member key of row ("" when none) */
static const char *str_of(const struct rec *row, const char *key)
{
	const struct rec *m = member_of(row, key);
	return m && m->type == REC_STR && m->str ? m->str : "";
}

/* the same place of a picture: every text member of a (its element,
 * corner and point by name) the same in b */
static int same_place(const struct rec *a, const struct rec *b)
{
	for (const struct rec *c = a->first; c; c = c->next)
		if (c->key && c->type == REC_STR && strcmp(c->str ? c->str : "", str_of(b, c->key)))
			return 0;
	return 1;
}

/* the numbers of row key of the baseline's row b (NULL: nulls) into r */
static void place_numbers(struct rec *r, const struct rec *like, const struct rec *b, const char *const *keys,
		int nk, int baseline)
{
	for (int k = 0; k < nk; k++) {
		const struct rec *c = member_of(like, keys[k]), *v = b ? member_of(b, keys[k]) : NULL;
		char key[64], label[96];
		struct rec *m;
		snprintf(key, sizeof key, "%s%s", baseline ? CHART_BASELINE_PREFIX : "", keys[k]);
		snprintf(label, sizeof label, "%s%s", c && c->label ? c->label : keys[k], baseline ? ", baseline" : "");
		m = is_number(v) ? rec_num(r, key, number(v), c ? c->unit : NULL) : rec_null(r, key);
		if (c)
			m->unit = c->unit;
		rec_label(m, label);
	}
}

void chart_merge_points(struct rec *chart, const struct rec *base, const char *what)
{
	static const char *const xyz[] = { "x_mm", "y_mm", "z_mm" };
	struct rec *rows = (struct rec *)rec_get(chart, "rows");
	const struct rec *brows = base ? rec_get(base, "rows") : NULL, *first;
	int nb, nl, *used;
	if (!rows || rows->type != REC_ARR || !(first = rows->first) || !brows || !brows->first)
		return;
	nb = brows->n;
	nl = rows->n;
	if (!(used = calloc((size_t)nb, sizeof *used)))
		return;
	/* each row: the baseline's row of its place, the k-th of it for the k-th */
	for (struct rec *r = rows->first; r; r = r->next) {
		const struct rec *match = NULL;
		int i = 0;
		for (const struct rec *b = brows->first; b && !match; b = b->next, i++)
			if (!used[i] && same_place(r, b)) {
				match = b;
				used[i] = 1;
			}
		place_numbers(r, first, match, xyz, 3, 1);
	}
	/* the baseline's rows of no live one (an axis drawn in one and an arrow
	 * in the other): the live coordinates null, its segments numbered apart */
	{
		int i = 0;
		for (const struct rec *b = brows->first; b; b = b->next, i++) {
			const struct rec *sg = member_of(b, "segment");
			struct rec *r;
			if (used[i])
				continue;
			r = rec_obj(rows, NULL);
			for (const struct rec *c = b->first; c; c = c->next)
				if (c->type == REC_STR)
					rec_clone(c, r);
			rec_int(r, "segment", (long long)nl + (sg && sg->type == REC_INT ? sg->ival : 0));
			place_numbers(r, first, NULL, xyz, 3, 0);
			place_numbers(r, first, b, xyz, 3, 1);
		}
	}
	free(used);
	rec_label(rec_str(chart, "baseline", what), "baseline (dashed)");
}
