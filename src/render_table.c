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
#define FIT_W 80 /* the widest line of a fitted record (rec_fit) */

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

/* text put on from column col (after a space when sep), wrapped at spaces
 * before FIT_W, the lines after the first from column cont; returns the
 * column it ends at */
static int wrap(struct sbuf *b, const char *p, int col, int cont, int sep)
{
	for (int gap = sep; *p; gap = 1) {
		size_t len = strcspn(p, " ");
		if (col > cont && col + gap + (int)len > FIT_W) {
			sb_printf(b, "\n%*s", cont, "");
			col = cont;
		} else if (gap) {
			sb_putc(b, ' ');
			col++;
		}
		sb_printf(b, "%.*s", (int)len, p);
		col += (int)len;
		p += len;
		while (*p == ' ')
			p++;
	}
	return col;
}

/* a fitted string: its label and its text, both wrapped within FIT_W, the
 * text from column LABEL_W + 1 (with own_line, below a label that passes
 * that column) */
static void fitted_text(struct sbuf *b, const struct rec *r, int indent, int own_line)
{
	struct sbuf t = { 0 };
	char *v;
	int col;
	sb_put_visible(&t, r->str, 0);
	v = sb_take(&t);
	sb_printf(b, "%*s", indent, "");
	col = wrap(b, name_of(r), indent, indent + 2, 0);
	if (own_line && col >= LABEL_W) {
		sb_printf(b, "\n%*s", LABEL_W, "");
		col = LABEL_W;
	} else if (col < LABEL_W) {
		sb_printf(b, "%*s", LABEL_W - col, "");
		col = LABEL_W;
	}
	wrap(b, v, col, LABEL_W + 1, 1);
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
	case REC_NULL: right(b, r->str ? r->str : "-", width); break; /* (words of the command's own) */
	default: right(b, "-", width); break;
	}
}

static void label_w(struct sbuf *b, int indent, const char *text, int width)
{
	size_t n = strlen(text);
	sb_pad(b, indent);
	sb_putn(b, text, n);
	sb_pad(b, width - indent - (int)n);
}

static void label(struct sbuf *b, int indent, const char *text)
{
	label_w(b, indent, text, LABEL_W);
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
			if (strcmp(a->key, k->key) || (a->type != k->type && !(is_scalar(a) && is_scalar(k))) ||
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
			if ((v->type == REC_STR || (v->type == REC_NULL && v->str)) && (int)strlen(v->str) > w)
				w = (int)strlen(v->str);
	return w;
}

/* the label column of a table: LABEL_W, or (narrow) as wide as its labels */
static int label_width(const struct rec *r, int indent)
{
	int w = indent + (int)strlen(name_of(r)) + 1;
	if (!r->narrow)
		return LABEL_W;
	for (const struct rec *k = r->first->first; k; k = k->next)
		if (indent + 2 + (int)strlen(name_of(k)) + 1 > w)
			w = indent + 2 + (int)strlen(name_of(k)) + 1;
	return w < LABEL_W ? w : LABEL_W;
}

/* the widest unit of the members' keys, with its two spaces */
static int unit_width(const struct rec *f)
{
	int w = 0;
	for (const struct rec *k = f->first; k; k = k->next) {
		const char *u = unit_of(k);
		if (u && *u && (int)strlen(u) + 2 > w)
			w = (int)strlen(u) + 2;
	}
	return w;
}

/* the members from .. from + count - 1 of an object of alike objects */
static void column_group(struct sbuf *b, const struct rec *r, int indent, int w, int lw, int from, int count)
{
	const struct rec *f = r->first, *first = nth(r, from);
	label_w(b, indent, name_of(r), lw);
	for (const struct rec *c = first; c && c != nth(r, from + count); c = c->next)
		sb_printf(b, " %*s", w, c->key);
	sb_putc(b, '\n');
	for (int k = 0; k < f->n; k++) {
		const struct rec *key = nth(f, k);
		int rows = key->type == REC_ARR ? key->n : 1;
		if (key->type == REC_OBJ)
			continue;
		for (int row = 0; row < rows; row++) {
			label_w(b, indent + 2, row == 0 ? name_of(key) : "", lw);
			for (const struct rec *c = first; c && c != nth(r, from + count); c = c->next) {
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

/* one column per member; a fitted table (rec_fit) in groups of as many
 * members as fit in FIT_W columns */
static void columns(struct sbuf *b, const struct rec *r, int indent)
{
	int w = column_width(r), per = r->n, lw = label_width(r, indent);
	if (r->fit) {
		int room = FIT_W - (indent > lw ? indent : lw) - unit_width(r->first);
		int groups;
		per = room / (w + 1);
		if (per < 1)
			per = 1;
		groups = (r->n + per - 1) / per;
		per = (r->n + groups - 1) / groups; /* groups alike: 2 + 2, not 3 + 1 */
	}
	for (int from = 0; from < r->n; from += per)
		column_group(b, r, indent, w, lw, from, per);
}

/* A column of a history: a scalar member, or one element of a vector
 * member (key[i]). */
struct hcol {
	int member, elem;          /* elem -1: the member itself */
	char head[40];
	int width;
};

static void history_block(struct sbuf *b, const struct rec *r, int indent, const struct hcol *col,
		const int *pick, int n)
{
	sb_printf(b, "%*s", indent + 2, "");
	for (int j = 0; j < n; j++)
		sb_printf(b, " %*s", col[pick[j]].width, col[pick[j]].head);
	sb_putc(b, '\n');
	for (const struct rec *e = r->first; e; e = e->next) {
		sb_printf(b, "%*s", indent + 2, "");
		for (int j = 0; j < n; j++) {
			const struct hcol *c = &col[pick[j]];
			const struct rec *v = nth(e, c->member);
			if (v && c->elem >= 0)
				v = v->type == REC_ARR ? nth(v, c->elem) : NULL;
			sb_putc(b, ' ');
			if (v && is_scalar(v))
				scalar(b, v, c->width);
			else
				sb_printf(b, "%*s", c->width, "");
		}
		sb_putc(b, '\n');
	}
}

/* one row per element, one column per member (the first element's); a
 * fitted history (rec_fit) in blocks of columns that fit in FIT_W, each
 * with the first column again, its headers as wide as they are */
static void history(struct sbuf *b, const struct rec *r, int indent)
{
	struct hcol *col;
	int ncol = 0, cap = 0, *pick;
	sb_printf(b, "%*s%s\n", indent, "", name_of(r));
	for (const struct rec *k = r->first->first; k; k = k->next)
		cap += k->type == REC_ARR ? k->n : 1;
	if (!cap)
		return;
	col = calloc((size_t)cap, sizeof *col);
	pick = calloc((size_t)cap, sizeof *pick);
	if (!col || !pick)
		abort();
	{
		int m = 0;
		for (const struct rec *k = r->first->first; k; k = k->next, m++)
			for (int i = 0; i < (k->type == REC_ARR ? k->n : 1); i++) {
				struct hcol *c = &col[ncol++];
				c->member = m;
				c->elem = k->type == REC_ARR ? i : -1;
				if (k->type == REC_ARR)
					snprintf(c->head, sizeof c->head, "%s[%d]", k->key, i);
				else
					snprintf(c->head, sizeof c->head, "%s", k->key ? k->key : "");
				c->width = 11;
				if (r->fit && (int)strlen(c->head) > c->width)
					c->width = (int)strlen(c->head);
			}
	}
	if (!r->fit) {
		for (int j = 0; j < ncol; j++)
			pick[j] = j;
		history_block(b, r, indent, col, pick, ncol);
	} else {
		int next = 1;
		do { /* the first column, then as many as fit */
			int n = 0, used = indent + 2 + col[0].width + 1;
			pick[n++] = 0;
			while (next < ncol && (n == 1 || used + col[next].width + 1 <= FIT_W)) {
				used += col[next].width + 1;
				pick[n++] = next++;
			}
			history_block(b, r, indent, col, pick, n);
		} while (next < ncol);
	}
	free(col);
	free(pick);
}

/* a text longer than a whole line (FIT_W characters, UTF-8's continuation
 * bytes not counted): help's descriptions */
static int longer_than_line(const struct rec *r)
{
	int w = 0;
	for (const unsigned char *p = (const unsigned char *)r->str; p && *p; p++)
		w += (*p & 0xC0) != 0x80;
	return w > FIT_W;
}

static void node(struct sbuf *b, const struct rec *r, int indent)
{
	/* a fitted string, and any text longer than a line (help's
	 * descriptions), wrapped within FIT_W */
	if (r->type == REC_STR && !r->verbatim && (r->fit || longer_than_line(r))) {
		fitted_text(b, r, indent, !r->fit);
		unit(b, r);
	} else if (is_scalar(r)) {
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
