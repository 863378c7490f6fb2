/* render_table.c - result record -> readable text tables, at most
 * TABLE_WIDTH (80) columns wide.
 *
 * Generic layout rules, so that every command's record reads alike:
 *   a scalar            label ......... value unit
 *   a vector            label   v1 v2 ... unit; one too long for the line
 *                       has its values on the rows below, indented
 *   a matrix            label, then one indented row per inner array
 *   an object of alike objects (the corners, the springs): one column per
 *                       member, one row per key, a vector over several rows
 *                       (the paper's 6 x 4 screw matrices); REC_T_ROWS: one
 *                       row per member instead (compare)
 *   an array of objects (a history, a chart's rows): one row per element,
 *                       one column per key; a table wider than the line is
 *                       cut into blocks of columns, each led by the first
 *   any other object    an indented section
 *   a long text         wrapped at words under its first row (a word wider
 *                       than the line, a path, is never cut)
 * REC_T_HIDE leaves a node out (the JSON and Lua have it).
 *
 * Numbers: one format for a group of numbers that are read together (a
 * vector, a matrix column, a table column, a row of the corners' table):
 * four decimals, fewer for numbers too large for the column, exponents for
 * a group of only small numbers (not of angles in degrees: every angle has
 * fixed decimals); a value below 1e-9 (and 1e-12 of the group's largest)
 * prints as 0, never as 9.94e-17 or -0.0000. */
#include "render.h"
#include "sbuf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TABLE_WIDTH 80
#define LABEL_W 32
#define NUM_W 12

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

static int shown(const struct rec *r)
{
	return r->table != REC_T_HIDE;
}

/* ---- numbers ------------------------------------------------------------------ */

/* the format of a group of numbers */
struct fmt {
	double max;   /* the largest magnitude */
	int dec;      /* decimals of a fixed-point group */
	int expo;     /* 1: every number with an exponent */
	int angle;    /* 1: an angle in degrees is among them */
};

static void fmt_add(struct fmt *f, const struct rec *r)
{
	if (r && r->type == REC_NUM && r->unit && !strcmp(r->unit, "deg"))
		f->angle = 1;
	if (r && r->type == REC_NUM && isfinite(r->num) && fabs(r->num) > f->max)
		f->max = fabs(r->num);
}

static int tiny(const struct fmt *f, double x)
{
	return fabs(x) < 1e-9 || fabs(x) < 1e-12 * f->max;
}

/* the format for numbers of at most width columns (a sign, the digits
 * before the point, the point and four decimals, or fewer decimals) */
static void fmt_done(struct fmt *f, int width)
{
	int digits = f->max >= 1 ? (int)floor(log10(f->max)) + 1 : 1;
	f->expo = 0;
	f->dec = 4;
	/* only small numbers: their digits, not 0.0000; but an angle in degrees
	 * has fixed decimals however small (pitch 0.0003 deg, as roll 3.0526) */
	if (f->max >= 1e-9 && f->max < 1e-3 && !f->angle) {
		f->expo = 1;
		return;
	}
	if (digits + 6 > width) {
		f->dec = width - digits - 2;
		if (f->dec < 0) {
			f->dec = 0;
			if (digits + 1 > width)
				f->expo = 1;
		}
	}
}

static void fmt_of_vec(struct fmt *f, const struct rec *v, int width)
{
	memset(f, 0, sizeof *f);
	for (const struct rec *c = v->first; c; c = c->next)
		fmt_add(f, c);
	fmt_done(f, width);
}

/* the table's word for a number that is not known (NaN: a result that
 * could not be computed), as compare and mc say it */
#define UNKNOWN "unknown"

static void put_num(struct sbuf *b, const struct fmt *f, double x, int width)
{
	if (isnan(x))
		sb_printf(b, "%*s", width, UNKNOWN);
	else if (!isfinite(x))
		sb_printf(b, "%*s", width, "-");
	else if (tiny(f, x))
		sb_printf(b, "%*.*f", width, f->expo ? 4 : f->dec, 0.0);
	else if (f->expo)
		sb_printf(b, "%*.4e", width, x);
	else {
		char t[64];
		sb_printf(b, "%*s", width, num_fixed(t, sizeof t, x, f->dec));
	}
}

/* the columns a number takes in a format */
static int num_len(const struct fmt *f, double x)
{
	struct sbuf t = { 0 };
	char *s;
	int n;
	put_num(&t, f, x, 0);
	s = sb_take(&t);
	n = (int)strlen(s);
	free(s);
	return n;
}

/* ---- text ----------------------------------------------------------------------- */

/* display columns of UTF-8 text (a continuation byte takes none) */
static int text_cols(const char *s)
{
	int n = 0;
	for (; *s; s++)
		n += ((unsigned char)*s & 0xc0) != 0x80;
	return n;
}

/* a string as the table shows it: escaped (sb_put_visible), unless verbatim */
static char *visible_text(const struct rec *r)
{
	struct sbuf t = { 0 };
	if (r->verbatim)
		sb_puts(&t, r->str);
	else
		sb_put_visible(&t, r->str, 0);
	return sb_take(&t);
}

/* text from column col on, wrapped at words within the line; continuation
 * rows start at column col */
static void wrapped(struct sbuf *b, const char *t, int col)
{
	int room = TABLE_WIDTH - col;
	if (room < 20 || text_cols(t) <= room) {
		sb_puts(b, t);
		return;
	}
	while (*t) {
		const char *p = t, *brk = NULL;
		int cols = 0;
		while (*p && cols < room) {
			if (*p == ' ')
				brk = p;
			cols += ((unsigned char)*p & 0xc0) != 0x80;
			p++;
		}
		if (!*p) {
			sb_puts(b, t);
			return;
		}
		if (*p == ' ')
			brk = p;
		if (!brk || brk == t) { /* one word wider than the line (a path): whole, on a row of its own */
			while (*p && *p != ' ')
				p++;
			brk = p;
		}
		sb_printf(b, "%.*s", (int)(brk - t), t);
		t = brk;
		while (*t == ' ')
			t++;
		if (*t)
			sb_printf(b, "\n%*s", col, "");
	}
}

static void scalar(struct sbuf *b, const struct rec *r, const struct fmt *f, int width)
{
	struct fmt own;
	switch (r->type) {
	case REC_NUM:
		if (!f) {
			memset(&own, 0, sizeof own);
			fmt_add(&own, r);
			fmt_done(&own, width > 0 ? width : NUM_W);
			f = &own;
		}
		put_num(b, f, r->num, width);
		break;
	case REC_INT: sb_printf(b, "%*lld", width, r->ival); break;
	case REC_BOOL: sb_printf(b, "%*s", width, r->ival ? "yes" : "no"); break;
	case REC_STR: {
		char *v = visible_text(r);
		sb_printf(b, "%*s", width, v);
		free(v);
		break;
	}
	case REC_NULL: sb_printf(b, "%*s", width, r->str ? r->str : "-"); break; /* (words of the command's own) */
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

static int unit_len(const struct rec *r)
{
	const char *u = unit_of(r);
	return u && *u ? 2 + (int)strlen(u) : 0;
}

static void unit(struct sbuf *b, const struct rec *r)
{
	const char *u = unit_of(r);
	if (u && *u)
		sb_printf(b, "  %s", u);
	sb_putc(b, '\n');
}

/* the width of the label column at indent: LABEL_W, or the longest label
 * of the rows (and at least the one given) */
static int label_cols(int indent, const char *text)
{
	int n = indent + text_cols(text);
	return n < LABEL_W ? LABEL_W : n;
}

/* ---- vectors and matrices ------------------------------------------------------- */

static void vector(struct sbuf *b, const struct rec *r, int indent)
{
	struct fmt f;
	int n = r->n, lc = label_cols(indent, name_of(r)), per;
	fmt_of_vec(&f, r, NUM_W);
	if (lc + n * (NUM_W + 1) + unit_len(r) <= TABLE_WIDTH) {
		label(b, indent, name_of(r));
		for (const struct rec *c = r->first; c; c = c->next) {
			sb_putc(b, ' ');
			scalar(b, c, &f, NUM_W);
		}
		unit(b, r);
		return;
	}
	/* the label alone, the values below it */
	sb_printf(b, "%*s%s", indent, "", name_of(r));
	per = (TABLE_WIDTH - indent - 1 - unit_len(r)) / (NUM_W + 1);
	if (per < 1)
		per = 1;
	if (per < n && unit_len(r)) { /* the unit beside the label, the values on full rows */
		unit(b, r);
		per = (TABLE_WIDTH - indent - 1) / (NUM_W + 1);
	} else {
		sb_putc(b, '\n');
	}
	{
		int k = 0;
		for (const struct rec *c = r->first; c; c = c->next, k++) {
			if (k % per == 0)
				sb_printf(b, "%*s", indent + 1, "");
			sb_putc(b, ' ');
			scalar(b, c, &f, NUM_W);
			if (k % per == per - 1 || !c->next) {
				if (!c->next && per >= n)
					unit(b, r);
				else
					sb_putc(b, '\n');
			}
		}
	}
}

static void matrix(struct sbuf *b, const struct rec *r, int indent)
{
	struct fmt f[16];
	int ncol = 0, at;
	for (const struct rec *row = r->first; row; row = row->next)
		if (row->n > ncol)
			ncol = row->n;
	if (ncol > 16)
		ncol = 16;
	memset(f, 0, sizeof f);
	for (const struct rec *row = r->first; row; row = row->next) {
		int j = 0;
		for (const struct rec *c = row->first; c && j < ncol; c = c->next)
			fmt_add(&f[j++], c);
	}
	for (int j = 0; j < ncol; j++)
		fmt_done(&f[j], NUM_W);
	at = LABEL_W + ncol * (NUM_W + 1) <= TABLE_WIDTH ? LABEL_W : indent + 2;
	if (at + ncol * (NUM_W + 1) > TABLE_WIDTH)
		at = TABLE_WIDTH - ncol * (NUM_W + 1) > 0 ? TABLE_WIDTH - ncol * (NUM_W + 1) : 0;
	sb_printf(b, "%*s%s", indent, "", name_of(r));
	if (unit_of(r->first))
		sb_printf(b, "  (%s)", unit_of(r->first));
	sb_putc(b, '\n');
	for (const struct rec *row = r->first; row; row = row->next) {
		int j = 0;
		sb_printf(b, "%*s", at, "");
		for (const struct rec *c = row->first; c; c = c->next, j++) {
			sb_putc(b, ' ');
			scalar(b, c, j < ncol ? &f[j] : NULL, NUM_W);
		}
		sb_putc(b, '\n');
	}
}

/* ---- the corners' table: one column per member ------------------------------------- */

/* members all objects with the same keys in the same order */
static int alike_objects(const struct rec *r)
{
	const struct rec *f = r->first;
	if (r->type != REC_OBJ || !f || r->n < 2)
		return 0;
	for (const struct rec *c = f; c; c = c->next) {
		const struct rec *a, *k;
		if (!shown(c) || c->type != REC_OBJ || c->n != f->n) /* (a hidden member is no column) */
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

/* the column width: at least least (NUM_W, or one less for a tighter
 * table), else the longest string value or key of the members */
static int column_width(const struct rec *r, int least)
{
	int w = least;
	for (const struct rec *c = r->first; c; c = c->next) {
		if ((int)strlen(c->key) > w)
			w = (int)strlen(c->key);
		for (const struct rec *v = c->first; v; v = v->next)
			if ((v->type == REC_STR || (v->type == REC_NULL && v->str)) && text_cols(v->str) > w)
				w = text_cols(v->str);
	}
	return w;
}

/* a row label of the corners' table, with its unit when the units go there */
static void row_label(char *buf, size_t n, const struct rec *key, int with_unit)
{
	const char *u = unit_of(key);
	if (with_unit && u && *u)
		snprintf(buf, n, "%s (%s)", name_of(key), u);
	else
		snprintf(buf, n, "%s", name_of(key));
}

/* the sizes of the corners' table of r at indent: its columns' width, its
 * label column's, the room its units take at the rows' end (0: the units
 * are in the labels); 1 if the members fit side by side */
struct col_sizes {
	int w, lw, ulen, inlabel;
};

static int column_sizes(const struct rec *r, int indent, struct col_sizes *z)
{
	const struct rec *f = r->first;
	int w = column_width(r, NUM_W), lw = LABEL_W, ulen = 0, nm = r->n, inlabel = 0;
	char lab[160];
	for (int k = 0; k < f->n; k++)
		if (unit_len(nth(f, k)) > ulen)
			ulen = unit_len(nth(f, k));
	/* too wide with the units at the end: the label column as narrow as its
	 * labels, then the units in the labels, then narrower columns, then
	 * the members in blocks */
	for (int pass = 0; pass < 3 && lw + nm * (w + 1) + (inlabel ? 0 : ulen) > TABLE_WIDTH; pass++) {
		int need = indent + text_cols(name_of(r));
		inlabel = pass >= 2;
		if (pass >= 1)
			w = column_width(r, NUM_W - 1);
		for (int k = 0; k < f->n; k++) {
			int l;
			row_label(lab, sizeof lab, nth(f, k), inlabel);
			l = indent + 2 + text_cols(lab);
			if (l > need)
				need = l;
		}
		lw = need + 1 < LABEL_W ? need + 1 : LABEL_W;
	}
	if (inlabel)
		ulen = 0;
	/* the members side by side over a label column a little narrower: a
	 * longer label has a row of its own */
	if (inlabel && lw + nm * (w + 1) > TABLE_WIDTH && TABLE_WIDTH - nm * (w + 1) >= indent + 24)
		lw = TABLE_WIDTH - nm * (w + 1);
	z->w = w;
	z->lw = lw;
	z->ulen = ulen;
	z->inlabel = inlabel;
	return lw + nm * (w + 1) + ulen <= TABLE_WIDTH;
}

/* a text too wide for the corners' table: a text widens its columns so
 * that the members do not fit side by side (in blocks of one member each
 * every row would be padded to the longest text); the members are then
 * shown one after the other, each as a section with its texts wrapped */
static int text_too_wide(const struct rec *r, int indent)
{
	struct col_sizes z;
	return !column_sizes(r, indent, &z) && z.w > NUM_W;
}

static void columns(struct sbuf *b, const struct rec *r, int indent)
{
	const struct rec *f = r->first;
	struct col_sizes z;
	int w, lw, ulen, per, nm = r->n, inlabel;
	char lab[160];
	column_sizes(r, indent, &z);
	w = z.w;
	lw = z.lw;
	ulen = z.ulen;
	inlabel = z.inlabel;
	per = (TABLE_WIDTH - lw - ulen) / (w + 1);
	if (per < 1)
		per = 1;
	for (int from = 0; from < nm; from += per) {
		int to = from + per < nm ? from + per : nm;
		sb_printf(b, "%*s%-*s", indent, "", lw - indent, name_of(r));
		for (int m = from; m < to; m++)
			sb_printf(b, " %*s", w, nth(r, m)->key);
		sb_putc(b, '\n');
		for (int k = 0; k < f->n; k++) {
			const struct rec *key = nth(f, k);
			int rows = key->type == REC_ARR ? key->n : 1;
			if (key->type == REC_OBJ || !shown(key))
				continue;
			row_label(lab, sizeof lab, key, inlabel);
			for (int row = 0; row < rows; row++) {
				struct fmt fm;
				memset(&fm, 0, sizeof fm);
				for (const struct rec *c = f; c; c = c->next) { /* one format along the row */
					const struct rec *v = nth(c, k);
					fmt_add(&fm, v && v->type == REC_ARR ? nth(v, row) : v);
				}
				fmt_done(&fm, w);
				if (row == 0 && indent + 2 + text_cols(lab) > lw) /* a label too long: on a row of its own */
					sb_printf(b, "%*s%s\n%*s", indent + 2, "", lab, lw, "");
				else
					sb_printf(b, "%*s%-*s", indent + 2, "", lw - indent - 2, row == 0 ? lab : "");
				for (int m = from; m < to; m++) {
					const struct rec *v = nth(nth(r, m), k);
					if (v && v->type == REC_ARR)
						v = nth(v, row);
					sb_putc(b, ' ');
					if (v && is_scalar(v))
						scalar(b, v, &fm, w);
					else
						sb_printf(b, "%*s", w, "");
				}
				if (inlabel)
					sb_putc(b, '\n');
				else
					unit(b, key);
			}
		}
	}
}

/* ---- tables of rows: an array of objects, or an object shown a member a row ------- */

#define MAXCOLS 64

/* the key of the rows of the chart being rendered (its abscissa), or NULL:
 * the blocks of its rows are led by that column, others by the row's number */
static const char *row_key;

struct col {
	const struct rec *key;  /* the first row's member */
	int sub;                /* its element (a vector member), or -1 */
	char head[48];
	int width;
	struct fmt f;
	int sig;                /* a chart's abscissa: significant digits that tell
	                         * its rows apart (0: the column's format does) */
};

static const struct rec *cell(const struct rec *e, const struct col *c, int index);

/* The significant digits of a chart's abscissa c when the format of its
 * column shows two neighbouring rows of different values alike (sweep ay 3
 * 3.000000000001 1e-13: 3, 3.0000000000001, ...); 0 when it tells them
 * apart. */
static int key_digits(const struct rec *r, const struct col *c, int index)
{
	for (int digits = 0; digits <= 17; digits = digits ? digits + 1 : 5) {
		const struct rec *prev = NULL;
		int apart = 1;
		for (const struct rec *e = r->first; e && apart; e = e->next) {
			const struct rec *v = cell(e, c, index);
			if (!v || v->type != REC_NUM)
				return 0;
			if (!isfinite(v->num)) /* (shown as such, whatever the digits) */
				continue;
			if (prev && prev->num != v->num) {
				char a[40], b[40];
				struct sbuf ta = { 0 }, tb = { 0 };
				char *sa, *sb2;
				if (digits) {
					snprintf(a, sizeof a, "%.*g", digits, prev->num);
					snprintf(b, sizeof b, "%.*g", digits, v->num);
					apart = strcmp(a, b) != 0;
				} else {
					put_num(&ta, &c->f, prev->num, 0);
					put_num(&tb, &c->f, v->num, 0);
					sa = sb_take(&ta);
					sb2 = sb_take(&tb);
					apart = strcmp(sa, sb2) != 0;
					free(sa);
					free(sb2);
				}
			}
			prev = v;
		}
		if (apart)
			return digits;
	}
	return 17;
}

/* the cell of column c in row e */
static const struct rec *cell(const struct rec *e, const struct col *c, int index)
{
	const struct rec *v = nth(e, index);
	if (v && c->key->key && v->key && strcmp(v->key, c->key->key)) /* not in the same order */
		for (v = e->first; v && strcmp(v->key ? v->key : "", c->key->key); v = v->next)
			;
	if (v && c->sub >= 0)
		v = v->type == REC_ARR ? nth(v, c->sub) : NULL;
	return v;
}

static void rows_table(struct sbuf *b, const struct rec *r, int indent, int by_member)
{
	const struct rec *f = r->first;
	struct col cols[MAXCOLS];
	int idx[MAXCOLS], nc = 0, lw = 0, at, nw = 0;
	/* the columns: the first row's members, a vector's elements one each */
	{
		int i = 0;
		for (const struct rec *k = f->first; k && nc < MAXCOLS; k = k->next, i++) {
			int n = k->type == REC_ARR ? k->n : 1;
			if (k->type == REC_OBJ || !shown(k))
				continue;
			for (int s = 0; s < n && nc < MAXCOLS; s++) {
				struct col *c = &cols[nc];
				memset(c, 0, sizeof *c);
				c->key = k;
				c->sub = k->type == REC_ARR ? s : -1;
				if (k->type == REC_ARR)
					snprintf(c->head, sizeof c->head, "%s[%d]", k->key ? k->key : "", s);
				else
					snprintf(c->head, sizeof c->head, "%s", k->key ? k->key : "");
				idx[nc++] = i;
			}
		}
	}
	for (int j = 0; j < nc; j++) {
		struct col *c = &cols[j];
		memset(&c->f, 0, sizeof c->f);
		for (const struct rec *e = f; e; e = e->next)
			fmt_add(&c->f, cell(e, c, idx[j]));
		fmt_done(&c->f, NUM_W);
		if (j == 0 && !by_member && row_key && !strcmp(c->head, row_key))
			c->sig = key_digits(r, c, idx[j]);
		c->width = (int)strlen(c->head);
		for (const struct rec *e = f; e; e = e->next) {
			const struct rec *v = cell(e, c, idx[j]);
			int l = 1;
			if (!v)
				continue;
			if (v->type == REC_NUM && c->sig && isfinite(v->num))
				l = snprintf(NULL, 0, "%.*g", c->sig, v->num);
			else if (v->type == REC_NUM)
				l = num_len(&c->f, v->num);
			else if (v->type == REC_INT)
				l = snprintf(NULL, 0, "%lld", v->ival);
			else if (v->type == REC_STR || (v->type == REC_NULL && v->str))
				l = text_cols(v->str);
			else if (v->type == REC_BOOL)
				l = 3;
			if (l > c->width)
				c->width = l;
		}
	}
	if (by_member) /* the row labels: the members' labels */
		for (const struct rec *e = f; e; e = e->next) {
			int l = text_cols(name_of(e));
			if (l > lw)
				lw = l;
		}
	/* a table of members is headed by its column line; rows by their name */
	if (!by_member)
		sb_printf(b, "%*s%s\n", indent, "", name_of(r));
	else if (lw < text_cols(name_of(r)))
		lw = text_cols(name_of(r));
	at = indent + (by_member ? 0 : 2);
	{
		int total = at + (by_member ? lw : 0), fits = 1;
		for (int j = 0; j < nc; j++)
			total += cols[j].width + 1;
		if (total > TABLE_WIDTH && !by_member && at > indent) { /* the indent, before cutting */
			total -= at - indent;
			at = indent;
		}
		fits = total <= TABLE_WIDTH;
		/* cut into blocks of columns, each led by a chart's abscissa (its
		 * first column) or else by the row's number */
		int keyed = !fits && !by_member && row_key && !strcmp(cols[0].head, row_key);
		nw = fits || by_member || keyed ? 0 : snprintf(NULL, 0, "%d", r->n - 1) + 1;
		for (int from = 0; from < nc;) {
			int lead = keyed && from > 0, to = from, row = 0;
			int w = at + (by_member ? lw : 0) + nw + (lead ? cols[0].width + 1 : 0);
			while (to < nc && (to == from || w + cols[to].width + 1 <= TABLE_WIDTH))
				w += cols[to++].width + 1;
			if (!fits && from > 0)
				sb_putc(b, '\n');
			sb_printf(b, "%*s", at, "");
			if (by_member)
				sb_printf(b, "%-*s", lw, name_of(r));
			if (nw)
				sb_printf(b, "%*s", nw, "#");
			if (lead)
				sb_printf(b, " %*s", cols[0].width, cols[0].head);
			for (int j = from; j < to; j++)
				sb_printf(b, " %*s", cols[j].width, cols[j].head);
			sb_putc(b, '\n');
			for (const struct rec *e = f; e; e = e->next, row++) {
				const char *u = NULL;
				sb_printf(b, "%*s", at, "");
				if (by_member)
					sb_printf(b, "%-*s", lw, name_of(e));
				if (nw)
					sb_printf(b, "%*d", nw, row);
				for (int j = lead ? -1 : from; j < to; j = j < 0 ? from : j + 1) {
					int jj = j < 0 ? 0 : j;
					const struct rec *v = cell(e, &cols[jj], idx[jj]);
					sb_putc(b, ' ');
					if (v && v->type == REC_NUM && cols[jj].sig && isfinite(v->num))
						sb_printf(b, "%*.*g", cols[jj].width, cols[jj].sig, v->num);
					else if (v && is_scalar(v))
						scalar(b, v, &cols[jj].f, cols[jj].width);
					else
						sb_printf(b, "%*s", cols[jj].width, "");
					if (v && v->unit && !u)
						u = v->unit;
				}
				if (by_member && u && w + 2 + (int)strlen(u) <= TABLE_WIDTH)
					sb_printf(b, "  %s", u);
				sb_putc(b, '\n');
			}
			from = to;
		}
	}
}

/* ---- the walk -------------------------------------------------------------------- */

static void node(struct sbuf *b, const struct rec *r, int indent);

/* a section: its name, then its texts under labels as wide as they need,
 * anything else as usual; an array: each element a section */
static void section(struct sbuf *b, const struct rec *r, int indent, int number)
{
	int lw = 0;
	if (r->type == REC_ARR) { /* its elements numbered */
		int i = 0;
		if (r->key || r->label)
			sb_printf(b, "%*s%s\n", indent, "", name_of(r));
		for (const struct rec *c = r->first; c; c = c->next) {
			sb_putc(b, '\n');
			if (c->table == REC_T_SECTION)
				section(b, c, indent, ++i);
			else
				node(b, c, indent);
		}
		return;
	}
	if (number)
		sb_printf(b, "%*s%d. %s\n", indent, "", number, name_of(r));
	else if (r->key || r->label)
		sb_printf(b, "%*s%s\n", indent, "", name_of(r));
	indent += 2;
	for (const struct rec *c = r->first; c; c = c->next)
		if (shown(c) && c->type == REC_STR && text_cols(name_of(c)) > lw)
			lw = text_cols(name_of(c));
	for (const struct rec *c = r->first; c; c = c->next) {
		if (!shown(c))
			continue;
		if (c->type == REC_STR) {
			char *v = visible_text(c);
			sb_printf(b, "%*s%-*s  ", indent, "", lw, name_of(c));
			wrapped(b, v, indent + lw + 2);
			sb_putc(b, '\n');
			free(v);
		} else if (c->table == REC_T_SECTION) {
			section(b, c, indent, 0);
		} else {
			node(b, c, indent);
		}
	}
}

static void node(struct sbuf *b, const struct rec *r, int indent)
{
	if (!shown(r))
		return;
	if (r->table == REC_T_SECTION && (r->type == REC_OBJ || r->type == REC_ARR)) {
		section(b, r, indent, 0);
		return;
	}
	if (is_scalar(r)) {
		int lc = label_cols(indent, name_of(r));
		if (r->type == REC_STR && !r->verbatim && lc > LABEL_W && lc + 1 + text_cols(r->str) > TABLE_WIDTH) {
			/* a label too long for its column (a usage line): the text under it */
			char *v = visible_text(r);
			sb_printf(b, "%*s", indent, "");
			wrapped(b, name_of(r), indent + 2);
			sb_printf(b, "\n%*s", indent + 4, "");
			wrapped(b, v, indent + 4);
			sb_putc(b, '\n');
			free(v);
			return;
		}
		label(b, indent, name_of(r));
		sb_putc(b, ' ');
		if (r->type == REC_STR) {
			char *v = visible_text(r);
			if (r->verbatim)
				sb_puts(b, v);
			else
				wrapped(b, v, lc + 1);
			free(v);
		} else {
			scalar(b, r, NULL, NUM_W);
		}
		unit(b, r);
	} else if (is_numvec(r)) {
		vector(b, r, indent);
	} else if (is_matrix(r)) {
		matrix(b, r, indent);
	} else if (r->table == REC_T_ROWS && alike_objects(r)) {
		rows_table(b, r, indent, 1);
	} else if (alike_objects(r) && !text_too_wide(r, indent)) {
		columns(b, r, indent);
	} else if (r->type == REC_ARR && r->first && r->first->type == REC_OBJ) {
		rows_table(b, r, indent, 0);
	} else if (r->type == REC_ARR && r->first && r->first->type == REC_STR && strchr(r->first->str, ' ')) {
		/* sentences (warnings): one a row, under the label */
		sb_printf(b, "%*s%s\n", indent, "", name_of(r));
		for (const struct rec *c = r->first; c; c = c->next) {
			char *v = c->type == REC_STR ? visible_text(c) : NULL;
			sb_printf(b, "%*s- ", indent + 2, "");
			wrapped(b, v ? v : "", indent + 4);
			sb_putc(b, '\n');
			free(v);
		}
	} else if (r->type == REC_ARR) {
		struct sbuf t = { 0 };
		char *v;
		for (const struct rec *c = r->first; c; c = c->next) {
			if (c != r->first)
				sb_putc(&t, ' ');
			if (is_scalar(c))
				scalar(&t, c, NULL, 0);
		}
		v = sb_take(&t);
		label(b, indent, name_of(r));
		sb_putc(b, ' ');
		wrapped(b, r->first ? v : "none", label_cols(indent, name_of(r)) + 1); /* an empty list says so */
		sb_putc(b, '\n');
		free(v);
	} else if (r->type == REC_OBJ && !r->first && (r->key || r->label)) {
		label(b, indent, name_of(r)); /* an empty table says so */
		sb_puts(b, " none\n");
	} else {
		const char *outer = row_key;
		if (r->type == REC_OBJ) /* a chart's record names its rows' key (x) */
			row_key = rec_get_str(r, "x", NULL);
		if (r->key || r->label)
			sb_printf(b, "%*s%s\n", indent, "", name_of(r));
		for (const struct rec *c = r->first; c; c = c->next)
			node(b, c, indent + (r->key || r->label ? 2 : 0));
		row_key = outer;
	}
}

char *rec_to_table(const struct rec *r)
{
	struct sbuf b = { 0 };
	if (r)
		node(&b, r, 0);
	return sb_take(&b);
}
