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

/* s right-aligned in width (no printf: the '*' widths took a fifth of a
 * whole run, issue 13) */
static void right(struct sbuf *b, const char *s, int width)
{
	int n = (int)strlen(s);
	sb_pad(b, width - n);
	sb_putn(b, s, (size_t)n);
}

static void num(struct sbuf *b, double x, int width)
{
	char t[64];
	if (!isfinite(x))
		right(b, "-", width);
	else if (fabs(x) < 1e-9)
		right(b, "0.0000", width);
	else {
		snprintf(t, sizeof t, fabs(x) >= 1e6 || fabs(x) < 1e-3 ? "%.4e" : "%.4f", x);
		right(b, t, width);
	}
}

/* a string as the table shows it: escaped (sb_put_visible), unless verbatim */
static void text(struct sbuf *b, const struct rec *r, int width)
{
	struct sbuf t = { 0 };
	char *v;
	if (r->verbatim) {
		right(b, r->str, width);
		return;
	}
	sb_put_visible(&t, r->str, 0);
	v = sb_take(&t);
	right(b, v, width);
	free(v);
}

static void scalar(struct sbuf *b, const struct rec *r, int width)
{
	char t[32];
	switch (r->type) {
	case REC_NUM: num(b, r->num, width); break;
	case REC_INT: snprintf(t, sizeof t, "%lld", r->ival); right(b, t, width); break;
	case REC_BOOL: right(b, r->ival ? "yes" : "no", width); break;
	case REC_STR: text(b, r, width); break;
	default: right(b, "-", width); break;
	}
}

static void label(struct sbuf *b, int indent, const char *text)
{
	size_t n = strlen(text);
	sb_pad(b, indent);
	sb_putn(b, text, n);
	sb_pad(b, LABEL_W - indent - (int)n);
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
	if (u && *u) {
		sb_putn(b, "  ", 2);
		sb_puts(b, u);
	}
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
	for (const struct rec *c = f; c; c = c->next) {
		sb_putc(b, ' ');
		right(b, c->key, w);
	}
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
					sb_pad(b, w);
			}
			unit(b, key);
		}
	}
}

static void history(struct sbuf *b, const struct rec *r, int indent)
{
	const struct rec *f = r->first;
	sb_pad(b, indent);
	sb_puts(b, name_of(r));
	sb_putc(b, '\n');
	sb_pad(b, indent + 2);
	for (const struct rec *k = f->first; k; k = k->next) {
		if (k->type == REC_ARR)
			for (int i = 0; i < k->n; i++) {
				char h[40];
				snprintf(h, sizeof h, "%s[%d]", k->key, i);
				sb_putc(b, ' ');
				right(b, h, 11);
			}
		else {
			sb_putc(b, ' ');
			right(b, k->key, 11);
		}
	}
	sb_putc(b, '\n');
	for (const struct rec *e = f; e; e = e->next) {
		sb_pad(b, indent + 2);
		for (const struct rec *v = e->first; v; v = v->next) {
			if (v->type == REC_ARR)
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

static void node(struct sbuf *b, const struct rec *r, int indent)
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
		sb_pad(b, indent);
		sb_puts(b, name_of(r));
		if (unit_of(r->first)) {
			sb_puts(b, "  (");
			sb_puts(b, unit_of(r->first));
			sb_putc(b, ')');
		}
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
		history(b, r, indent);
	} else if (r->type == REC_ARR) {
		label(b, indent, name_of(r));
		for (const struct rec *c = r->first; c; c = c->next) {
			sb_putc(b, ' ');
			if (is_scalar(c))
				scalar(b, c, 0);
		}
		sb_putc(b, '\n');
	} else {
		if (r->key || r->label) {
			sb_pad(b, indent);
			sb_puts(b, name_of(r));
			sb_putc(b, '\n');
		}
		for (const struct rec *c = r->first; c; c = c->next)
			node(b, c, indent + (r->key || r->label ? 2 : 0));
	}
}

char *rec_to_table(const struct rec *r)
{
	struct sbuf b = { 0 };
	if (r)
		node(&b, r, 0);
	return sb_take(&b);
}
