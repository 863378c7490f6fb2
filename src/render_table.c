/* render_table.c - result record -> readable text tables.
 *
 * Generic layout rules, so that every command's record reads alike:
 *   a scalar            label ......... value unit
 *   a vector            label   v1 v2 ... unit
 *   a matrix            label, then one indented row per inner array
 *   an object of alike objects (the corners, the springs): one column per
 *                       member, one row per key, a vector over several rows
 *                       (the paper's 6 x 4 screw matrices)
 *   an array of objects (a history): one row per element
 *   any other object    an indented section */
#include "render.h"
#include "sbuf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LABEL_W 32

static const char *name_of(const struct rec *r)
{
	return r->label ? r->label : r->key ? r->key : "";
}

static int is_scalar(const struct rec *r)
{
	return r->type != REC_ARR && r->type != REC_OBJ;
}

static int is_numvec(const struct rec *r)
{
	if (r->type != REC_ARR || !r->first)
		return 0;
	for (const struct rec *c = r->first; c; c = c->next)
		if (c->type != REC_NUM && c->type != REC_INT)
			return 0;
	return 1;
}

static int is_matrix(const struct rec *r)
{
	if (r->type != REC_ARR || !r->first)
		return 0;
	for (const struct rec *c = r->first; c; c = c->next)
		if (!is_numvec(c))
			return 0;
	return 1;
}

/* a number as the table shows it: 4 decimals (or 4 of an exponent form);
 * digits > 0: that many significant digits instead */
static void num_text(char *buf, size_t n, double x, int digits)
{
	if (!isfinite(x))
		snprintf(buf, n, "-");
	else if (digits > 0)
		snprintf(buf, n, "%.*g", digits, x);
	else if (fabs(x) < 1e-9)
		snprintf(buf, n, "%.4f", 0.0);
	else if (fabs(x) >= 1e6 || fabs(x) < 1e-3)
		snprintf(buf, n, "%.4e", x);
	else
		snprintf(buf, n, "%.4f", x);
}

static void num(struct sbuf *b, double x, int width)
{
	char t[40];
	num_text(t, sizeof t, x, 0);
	sb_printf(b, "%*s", width, t);
}

/* The digits of a chart's abscissa, the first column of its rows (xkey,
 * the chart's row key): 0, the usual 4 decimals, when they tell every two
 * neighbouring rows of different values apart, else the fewest significant
 * digits that do (sweep ay 3 3.000000000001 1e-13: 3, 3.0000000000001...). */
static int key_digits(const struct rec *r, const char *xkey)
{
	if (!xkey || !r->first->first || !r->first->first->key || strcmp(r->first->first->key, xkey))
		return 0;
	for (int digits = 0; digits <= 17; digits = digits ? digits + 1 : 5) {
		const struct rec *prev = NULL;
		int apart = 1;
		for (const struct rec *e = r->first; e && apart; e = e->next) {
			const struct rec *v = e->first;
			if (!v || v->type != REC_NUM)
				return 0;
			if (prev && prev->num != v->num) {
				char a[40], b[40];
				num_text(a, sizeof a, prev->num, digits);
				num_text(b, sizeof b, v->num, digits);
				apart = strcmp(a, b) != 0;
			}
			prev = v;
		}
		if (apart)
			return digits;
	}
	return 17;
}

/* a string as the table shows it: escaped (sb_put_visible), unless verbatim */
static void text(struct sbuf *b, const struct rec *r, int width)
{
	struct sbuf t = { 0 };
	char *v;
	if (r->verbatim) {
		sb_printf(b, "%*s", width, r->str);
		return;
	}
	sb_put_visible(&t, r->str, 0);
	v = sb_take(&t);
	sb_printf(b, "%*s", width, v);
	free(v);
}

static void scalar(struct sbuf *b, const struct rec *r, int width)
{
	switch (r->type) {
	case REC_NUM: num(b, r->num, width); break;
	case REC_INT: sb_printf(b, "%*lld", width, r->ival); break;
	case REC_BOOL: sb_printf(b, "%*s", width, r->ival ? "yes" : "no"); break;
	case REC_STR: text(b, r, width); break;
	default: sb_printf(b, "%*s", width, "-"); break;
	}
}

static void label(struct sbuf *b, int indent, const char *text)
{
	sb_printf(b, "%*s%-*s", indent, "", LABEL_W - indent, text);
}

static const char *unit_of(const struct rec *r)
{
	if (r->unit)
		return r->unit;
	if (r->type == REC_ARR && r->first && r->first->unit)
		return r->first->unit;
	return NULL;
}

static void unit(struct sbuf *b, const struct rec *r)
{
	const char *u = unit_of(r);
	if (u && *u)
		sb_printf(b, "  %s", u);
	sb_putc(b, '\n');
}

/* members all objects with the same keys in the same order */
static int alike_objects(const struct rec *r)
{
	const struct rec *f = r->first;
	if (r->type != REC_OBJ || !f || r->n < 2)
		return 0;
	for (const struct rec *c = f; c; c = c->next) {
		const struct rec *a, *k;
		if (c->type != REC_OBJ || c->n != f->n)
			return 0;
		for (a = c->first, k = f->first; a && k; a = a->next, k = k->next)
			if (strcmp(a->key, k->key) || a->type != k->type ||
			    (a->type == REC_ARR && a->n != k->n))
				return 0;
	}
	return 1;
}

static const struct rec *nth(const struct rec *r, int i)
{
	const struct rec *c = r->first;
	while (c && i-- > 0)
		c = c->next;
	return c;
}

/* the column width: 12, or the longest string value of the members */
static int column_width(const struct rec *r)
{
	int w = 12;
	for (const struct rec *c = r->first; c; c = c->next)
		for (const struct rec *v = c->first; v; v = v->next)
			if (v->type == REC_STR && (int)strlen(v->str) > w)
				w = (int)strlen(v->str);
	return w;
}

static void columns(struct sbuf *b, const struct rec *r, int indent)
{
	const struct rec *f = r->first;
	int w = column_width(r);
	label(b, indent, name_of(r));
	for (const struct rec *c = f; c; c = c->next)
		sb_printf(b, " %*s", w, c->key);
	sb_putc(b, '\n');
	for (int k = 0; k < f->n; k++) {
		const struct rec *key = nth(f, k);
		int rows = key->type == REC_ARR ? key->n : 1;
		if (key->type == REC_OBJ)
			continue;
		for (int row = 0; row < rows; row++) {
			label(b, indent + 2, row == 0 ? name_of(key) : "");
			for (const struct rec *c = f; c; c = c->next) {
				const struct rec *v = nth(c, k);
				if (v->type == REC_ARR)
					v = nth(v, row);
				sb_putc(b, ' ');
				if (v && is_scalar(v))
					scalar(b, v, w);
				else
					sb_printf(b, "%*s", w, "");
			}
			unit(b, key);
		}
	}
}

static void history(struct sbuf *b, const struct rec *r, int indent, const char *xkey)
{
	const struct rec *f = r->first;
	int kd = key_digits(r, xkey), kw = 11;
	if (kd) /* the key column as wide as its widest number */
		for (const struct rec *e = r->first; e; e = e->next) {
			char t[40];
			num_text(t, sizeof t, e->first->num, kd);
			if ((int)strlen(t) > kw)
				kw = (int)strlen(t);
		}
	sb_printf(b, "%*s%s\n%*s", indent, "", name_of(r), indent + 2, "");
	for (const struct rec *k = f->first; k; k = k->next) {
		if (k->type == REC_ARR)
			for (int i = 0; i < k->n; i++) {
				char h[40];
				snprintf(h, sizeof h, "%s[%d]", k->key, i);
				sb_printf(b, " %11s", h);
			}
		else
			sb_printf(b, " %*s", k == f->first ? kw : 11, k->key);
	}
	sb_putc(b, '\n');
	for (const struct rec *e = f; e; e = e->next) {
		sb_printf(b, "%*s", indent + 2, "");
		for (const struct rec *v = e->first; v; v = v->next) {
			if (v == e->first && kd) {
				char t[40];
				num_text(t, sizeof t, v->num, kd);
				sb_printf(b, " %*s", kw, t);
			} else if (v->type == REC_ARR)
				for (const struct rec *x = v->first; x; x = x->next) {
					sb_putc(b, ' ');
					scalar(b, x, 11);
				}
			else {
				sb_putc(b, ' ');
				scalar(b, v, 11);
			}
		}
		sb_putc(b, '\n');
	}
}

/* xkey: the row key of the chart whose member r is (its rows), or NULL */
static void node(struct sbuf *b, const struct rec *r, int indent, const char *xkey)
{
	if (is_scalar(r)) {
		label(b, indent, name_of(r));
		sb_putc(b, ' ');
		if (r->type == REC_STR)
			text(b, r, 0);
		else
			scalar(b, r, 12);
		unit(b, r);
	} else if (is_numvec(r)) {
		label(b, indent, name_of(r));
		for (const struct rec *c = r->first; c; c = c->next) {
			sb_putc(b, ' ');
			scalar(b, c, 12);
		}
		unit(b, r);
	} else if (is_matrix(r)) {
		sb_printf(b, "%*s%s", indent, "", name_of(r));
		if (unit_of(r->first))
			sb_printf(b, "  (%s)", unit_of(r->first));
		sb_putc(b, '\n');
		for (const struct rec *row = r->first; row; row = row->next) {
			label(b, indent + 2, "");
			for (const struct rec *c = row->first; c; c = c->next) {
				sb_putc(b, ' ');
				scalar(b, c, 12);
			}
			sb_putc(b, '\n');
		}
	} else if (alike_objects(r)) {
		columns(b, r, indent);
	} else if (r->type == REC_ARR && r->first && r->first->type == REC_OBJ) {
		history(b, r, indent, xkey);
	} else if (r->type == REC_ARR) {
		label(b, indent, name_of(r));
		for (const struct rec *c = r->first; c; c = c->next) {
			sb_putc(b, ' ');
			if (is_scalar(c))
				scalar(b, c, 0);
		}
		sb_putc(b, '\n');
	} else {
		const char *x = r->type == REC_OBJ ? rec_get_str(r, "x", NULL) : NULL;
		if (r->key || r->label)
			sb_printf(b, "%*s%s\n", indent, "", name_of(r));
		for (const struct rec *c = r->first; c; c = c->next)
			node(b, c, indent + (r->key || r->label ? 2 : 0), x);
	}
}

char *rec_to_table(const struct rec *r)
{
	struct sbuf b = { 0 };
	if (r)
		node(&b, r, 0, NULL);
	return sb_take(&b);
}
