/* plot.c - the gnuplot pipe: a chart spec and its rows become one gnuplot
 * script (the rows inline as datablocks), written to a gnuplot started by
 * fork/exec with its standard output and error caught in temporary files.
 * The terminal is chosen here: a file by its extension, a window where one
 * can open, else the text terminal (sixel where it is known to work, else
 * dumb sized to the terminal, the text handed back for the front end). */
#include "plot.h"
#include "file_replace.h"
#include "rows_write.h"
#include "sbuf.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/ioctl.h>
#include <sys/select.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

const char *const plot_format_names[] = { "", "png", "svg", "pdf" };

enum plot_format plot_file_format(const char *path)
{
	const char *dot = path ? strrchr(path, '.') : NULL;
	if (!dot || strchr(dot, '/'))
		return PLOT_NOFORMAT;
	for (int f = PLOT_PNG; f <= PLOT_PDF; f++)
		if (!strcasecmp(dot + 1, plot_format_names[f]))
			return (enum plot_format)f;
	return PLOT_NOFORMAT;
}

/* a gnuplot single-quoted string: no escapes, '' is a quote; control
 * characters (a name's) are left out: a title never needs one, and none
 * reaches gnuplot's output */
static void quoted(struct sbuf *b, const char *s)
{
	sb_putc(b, '\'');
	for (; s && *s; s++) {
		if (*s == '\'')
			sb_putc(b, '\'');
		if ((unsigned char)s[0] == 0xc2 && (unsigned char)s[1] >= 0x80 && (unsigned char)s[1] < 0xa0)
			s++; /* a C1 control character in UTF-8 */
		else if ((unsigned char)*s >= 0x20 && *s != 0x7f)
			sb_putc(b, *s);
	}
	sb_putc(b, '\'');
}

/* a title in rows of at most cols characters (0: one row),
 * broken at words, as a gnuplot string expression ('a' . "\n" . 'b'): a
 * title is never clipped by a narrow chart; its rows */
static int title_text(struct sbuf *b, const char *t, int cols)
{
	int rows = 1;
	while (cols >= 16 && t && (int)strlen(t) > cols) {
		int cut = cols;
		char row[256];
		while (cut > cols / 2 && t[cut] != ' ')
			cut--;
		if (t[cut] != ' ')
			cut = cols;
		snprintf(row, sizeof row, "%.*s", cut < 255 ? cut : 255, t);
		quoted(b, row);
		sb_puts(b, " . \"\\n\" . ");
		t += cut;
		while (*t == ' ')
			t++;
		rows++;
	}
	quoted(b, t);
	return rows;
}

/* one value of a row as the datablock holds it (NaN: none) */
static void value(struct sbuf *b, const struct rec *v)
{
	struct rows_out o = { b, ROWS_CSV, 0 };
	switch (v ? v->type : REC_NULL) {
	case REC_NUM:
		if (isfinite(v->num)) /* no -0; a value below 1e-9 is 0 (no axis of 1e-16) */
			sb_printf(b, "%.10g", v->num == 0 || fabs(v->num) < 1e-9 ? 0.0 : v->num);
		else
			sb_puts(b, "NaN");
		break;
	case REC_INT: sb_printf(b, "%lld", v->ival); break;
	case REC_BOOL: sb_printf(b, "%d", (int)v->ival); break;
	case REC_STR: rows_str(&o, NULL, v->str); break; /* in quotes, as in CSV */
	default: sb_puts(b, "NaN"); break;
	}
}

static const struct rec *member(const struct rec *row, const char *key)
{
	for (const struct rec *c = row ? row->first : NULL; c; c = c->next)
		if (c->key && !strcmp(c->key, key))
			return c;
	return NULL;
}

/* whether row's member key is a finite number */
static int number_at(const struct rec *row, const char *key)
{
	const struct rec *v = member(row, key);
	return v && ((v->type == REC_NUM && isfinite(v->num)) || v->type == REC_INT);
}

/* 1-based column of key in the rows' first object, 0 if absent */
static int column_of(const struct rec *rows, const char *key)
{
	int i = 1;
	for (const struct rec *c = rows && rows->first ? rows->first->first : NULL; c; c = c->next, i++)
		if (c->key && !strcmp(c->key, key))
			return i;
	return 0;
}

void plot_series_range(const struct plot_series *s, const struct rec *rows, double *lo, double *hi)
{
	for (const struct rec *r = rows ? rows->first : NULL; r; r = r->next) {
		const struct rec *v = member(r, s->column);
		if (v && (v->type == REC_NUM || v->type == REC_INT) && isfinite(v->num)) {
			*lo = fmin(*lo, v->num);
			*hi = fmax(*hi, v->num);
		}
	}
}

/* The tic step of panel p's first (y2 0) or second axis for a chart in the
 * terminal: the least of 1, 2, 5 times a power of ten that puts a tic at
 * most every other row of the panel (gnuplot's own step can put two labels
 * on one row of text, which then read as one garbled number); 0 where the
 * series have no range. */
static double text_tic_step(const struct plot_spec *sp, const struct rec *rows, int p, int y2)
{
	double lo = INFINITY, hi = -INFINITY, step, mag;
	int panels = sp->npanels > 1 ? sp->npanels : 1;
	/* rows inside a panel: the chart's less its title, key and x axis
	 * (about 6), less each panel's frame */
	int inner = (sp->text_rows - 6) / panels - 2, most = inner / 2 > 2 ? inner / 2 : 2;
	for (int i = 0; i < sp->nseries; i++)
		if (sp->series[i].panel == p && !sp->series[i].y2 == !y2)
			plot_series_range(&sp->series[i], rows, &lo, &hi);
	if (!y2 && sp->from_zero[p] && isfinite(lo)) /* (its axis from 0) */
		lo = fmin(lo, 0);
	if (!(hi > lo))
		return 0;
	step = (hi - lo) / most;
	mag = pow(10, floor(log10(step)));
	return step <= mag ? mag : step <= 2 * mag ? 2 * mag : step <= 5 * mag ? 5 * mag : 10 * mag;
}

/* the key outside the curves, so that it never hides one: below the plot
 * (key_below), else to its right */
static int key_below(const struct plot_spec *sp)
{
	/* (panels one above the other: a key beside them takes the right third
	 * of every panel's width, below each it takes a row or two) */
	return sp->key_below || sp->npanels > 1;
}

static void key_place(struct sbuf *b, const struct plot_spec *sp)
{
	/* (a file's key below gets a row's more room: gnuplot's own runs into
	 * the x axis's title) */
	sb_puts(b, !key_below(sp) ? "set key outside right top vertical box\n" : sp->text_rows > 0 ?
		"set key below center horizontal nobox width 2\n" : "set key below center horizontal nobox width 2 height 1\n");
}

/* the colour of series i of a 2-D chart: one of ten by its place among the
 * series that mirror none, the same in every panel and for its baseline */
static const char *series_colour(const struct plot_spec *sp, int i)
{
	static const char *const colour[] = { "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
		"#e377c2", "#17becf", "#7f7f7f", "#bcbd22" };
	int k = 0;
	for (int j = 0; j < i && j < sp->nseries; j++)
		k += !sp->series[j].mirror;
	return colour[k % (int)(sizeof colour / sizeof colour[0])];
}

/* the title's font, where the chart asks for one of its own */
static void title_font(struct sbuf *b, const struct plot_spec *sp)
{
	if (sp->title_pt > 0)
		sb_printf(b, " font ',%d'", sp->title_pt);
}

/* a chart drawn inside a margin of its page (clear of the paper's edge,
 * where a printer does not print) */
static int paged(const struct plot_spec *sp)
{
	return sp->page_margin > 0 && sp->page_margin < 0.25 && sp->page_h_pt > 0;
}

/* a single plot drawn smaller, inside the page's margin */
static void page_margin(struct sbuf *b, const struct plot_spec *sp)
{
	double m = sp->page_margin;
	if (paged(sp))
		sb_printf(b, "set origin %.4g,%.4g\nset size %.4g,%.4g\n", m, m, 1 - 2 * m, 1 - 2 * m);
}

/* panel p of a page's chart: the pages's height less its margins and the
 * title's rows (two blank ones above them: the panel's own top margin is
 * about one), shared alike, top to bottom */
static void panel_place(struct sbuf *b, const struct plot_spec *sp, int p)
{
	struct sbuf scratch = { 0 };
	double m = sp->page_margin, rows = 1 + title_text(&scratch, sp->title, sp->title_cols), title, h;
	free(scratch.s);
	title = rows * 1.25 * (sp->title_pt > 0 ? sp->title_pt : 12) / sp->page_h_pt;
	h = (1 - 2 * m - title) / sp->npanels;
	sb_printf(b, "set origin %.4g,%.4g\nset size %.4g,%.4g\n", m, 1 - m - title - (p + 1) * h, 1 - 2 * m, h);
}

/* whether a series of panel p has a value to draw */
static int panel_values(const struct plot_spec *sp, const struct rec *rows, int p)
{
	double lo = INFINITY, hi = -INFINITY;
	for (int i = 0; i < sp->nseries; i++)
		if (sp->series[i].panel == p)
			plot_series_range(&sp->series[i], rows, &lo, &hi);
	return lo <= hi;
}

static void script_2d(struct sbuf *b, const struct plot_spec *sp, const struct rec *rows)
{
	int xc = column_of(rows, sp->x), order[PLOT_MAXSERIES], no = 0;
	for (int i = 0; i < sp->nseries; i++) /* a series, then its baseline's */
		if (!sp->series[i].mirror) {
			order[no++] = i;
			for (int j = 0; j < sp->nseries; j++)
				if (sp->series[j].mirror == i + 1)
					order[no++] = j;
		}
	for (int i = 0; i < sp->nseries; i++) /* (a baseline's of a series not drawn) */
		if (sp->series[i].mirror && (sp->series[i].mirror > sp->nseries || sp->series[sp->series[i].mirror - 1].mirror))
			order[no++] = i;
	sb_puts(b, "$data << EOD\n");
	for (const struct rec *r = rows->first; r; r = r->next) {
		for (const struct rec *v = r->first; v; v = v->next) {
			if (v != r->first)
				sb_putc(b, ' ');
			value(b, v);
		}
		sb_putc(b, '\n');
	}
	/* the key outside the curves, so that it never hides one (below the
	 * plot when key_below, else to its right); each axis autoscaled to its
	 * own series (a second one where they differ) */
	sb_puts(b, "EOD\nset grid\nset autoscale xfix\n");
	key_place(b, sp);
	if (sp->npanels > 1) {
		/* the panels' x axes one above the other: margins of fixed widths
		 * (characters), not each panel's own by its tics and key */
		int second = 0, keyw = 0;
		for (int i = 0; i < sp->nseries; i++) {
			const struct plot_series *s = &sp->series[i];
			int len = (int)strlen(s->title ? s->title : s->column) + (s->y2 ? 14 : 0);
			second |= s->y2;
			keyw = len > keyw ? len : keyw;
		}
		if (sp->note[0] && (int)strlen(sp->note) > keyw)
			keyw = (int)strlen(sp->note);
		sb_printf(b, "set lmargin %d\nset rmargin %d\n", 12,
			(second ? 11 : 2) + (key_below(sp) ? 0 : keyw + 12));
	}
	if (sp->xmark_label[0] && isfinite(sp->xmark)) {
		/* the line, and the abscissae beyond it shaded (in the terminal, the
		 * line alone) */
		sb_printf(b, "set arrow 1 from %.10g, graph 0 to %.10g, graph 1 nohead dt 3 lw 1.5 lc rgb '#555555' front\n",
			sp->xmark, sp->xmark);
		if (!sp->text_rows)
			sb_printf(b, "set object 1 rect from %.10g, graph 0 to graph 1, graph 1 behind fc rgb '#e8e8e8' "
				"fs solid noborder\n", sp->xmark);
		sb_puts(b, "set label 1 ");
		quoted(b, sp->xmark_label);
		sb_printf(b, " at %.10g, graph 0.06 right offset -0.5,0 front\n", sp->xmark);
	}
	if (sp->nvlines > 0) { /* the abscissae of the rows and the lines, a little room each side */
		struct plot_series xs = { .column = sp->x };
		double lo = INFINITY, hi = -INFINITY, pad;
		plot_series_range(&xs, rows, &lo, &hi);
		for (int k = 0; k < sp->nvlines && k < 2; k++)
			if (isfinite(sp->vline[k].x)) {
				lo = fmin(lo, sp->vline[k].x);
				hi = fmax(hi, sp->vline[k].x);
			}
		pad = hi > lo ? 0.06 * (hi - lo) : fmax(1e-6, 0.06 * fabs(lo));
		if (lo <= hi && isfinite(lo - pad) && isfinite(hi + pad) && isfinite(pad))
			sb_printf(b, "set xrange [%.10g:%.10g]\n", lo - pad, hi + pad);
	}
	for (int k = 0; k < sp->nvlines && k < 2; k++) /* (named in the key: two close together keep their words apart) */
		/* (text: a row short of the top, where the dumb terminal runs one row over) */
		sb_printf(b, "set arrow %d from %.10g, graph 0 to %.10g, graph %s nohead lw 2%s lc rgb '%s' front\n", 10 + k,
			sp->vline[k].x, sp->vline[k].x, sp->text_rows > 0 ? "0.95" : "1", sp->vline[k].dashed ? " dt 2" : "",
			sp->vline[k].colour ? sp->vline[k].colour : "#000000");
	if (sp->npanels > 1 && paged(sp)) {
		/* a page's panels placed here: below the title (two blank rows
		 * above it, clear of the paper's edge), inside the margin */
		sb_puts(b, "set multiplot title \"\\n\\n\" . ");
		title_text(b, sp->title, sp->title_cols);
		title_font(b, sp);
		sb_putc(b, '\n');
	} else if (sp->npanels > 1) {
		sb_printf(b, "set multiplot layout %d,1 title ", sp->npanels);
		title_text(b, sp->title, sp->title_cols);
		title_font(b, sp);
		sb_putc(b, '\n');
	} else {
		sb_puts(b, "set title ");
		title_text(b, sp->title, sp->title_cols);
		title_font(b, sp);
		sb_putc(b, '\n');
		page_margin(b, sp);
	}
	for (int p = 0; p < (sp->npanels > 0 ? sp->npanels : 1); p++) {
		int first = 1;
		if (sp->npanels > 1 && paged(sp))
			panel_place(b, sp, p);
		if (p == sp->npanels - 1 || sp->npanels <= 1) {
			sb_puts(b, "set xlabel ");
			quoted(b, sp->xlabel);
			sb_putc(b, '\n');
		} else {
			sb_puts(b, "unset xlabel\n");
		}
		sb_puts(b, "set ylabel ");
		/* (text: the key gives each curve's unit; a title in the fixed
		 * margin would be read as a tic) */
		quoted(b, sp->text_rows > 0 && sp->npanels > 1 ? "" : sp->ylabel[p]);
		{
			int second = 0;
			for (int i = 0; i < sp->nseries; i++)
				second |= sp->series[i].panel == p && sp->series[i].y2;
			/* (the key says which series the right axis is: no label to crowd it) */
			if (second)
				sb_puts(b, "\nset y2tics\nset ytics nomirror");
			else
				sb_puts(b, "\nunset y2tics\nset ytics mirror");
			sb_puts(b, "\nset y2label ");
			if (sp->text_rows > 0) { /* (text: the key says which it is, with its unit) */
				quoted(b, "");
			} else if (second && !sp->y2label[p][0]) {
				/* the second axis's series by name (one) or its unit (several) */
				char lab[128] = "";
				int k = 0;
				for (int i = 0; i < sp->nseries; i++) {
					const struct plot_series *s = &sp->series[i];
					const struct rec *m = rows->first ? member(rows->first, s->column) : NULL;
					if (s->panel != p || !s->y2 || s->mirror)
						continue;
					if (k++ == 0)
						snprintf(lab, sizeof lab, "%s (%s)", s->title ? s->title : s->column,
							m && m->unit ? m->unit : "-");
					else
						snprintf(lab, sizeof lab, "%s", m && m->unit ? m->unit : "-");
				}
				quoted(b, lab);
			} else {
				quoted(b, second ? sp->y2label[p] : "");
			}
			if (!panel_values(sp, rows, p)) /* (no value to scale it to: gnuplot would fail) */
				sb_puts(b, "\nset yrange [-1:1]");
			else if (sp->from_zero[p])
				sb_puts(b, "\nset yrange [0:*]");
			else if (p > 0 && (sp->from_zero[p - 1] || !panel_values(sp, rows, p - 1)))
				sb_puts(b, "\nset autoscale y");
			for (int y2 = 0; sp->text_rows > 0 && y2 <= second; y2++) {
				double step = text_tic_step(sp, rows, p, y2);
				if (step > 0)
					sb_printf(b, "\nset %s %.6g", y2 ? "y2tics" : "ytics", step);
			}
		}
		sb_puts(b, "\nplot ");
		for (int o = 0; o < sp->nseries; o++) {
			/* each series, and after it the baseline's of it */
			const struct plot_series *s = &sp->series[order[o]];
			int yc = column_of(rows, s->column);
			char style[96];
			if (s->panel != p || !yc)
				continue;
			if (!first)
				sb_puts(b, ", \\\n     ");
			first = 0;
			if (s->mirror)
				snprintf(style, sizeof style, "lines lw 1.5 dt 2 lc rgb '%s'", series_colour(sp, s->mirror - 1));
			else
				snprintf(style, sizeof style, "linespoints lw 1.5 pt 7 ps 0.5 lc rgb '%s'",
					series_colour(sp, (int)(s - sp->series)));
			sb_printf(b, "$data using %d:%d%s with %s ", xc, yc, s->y2 ? " axes x1y2" : "",
				s->with ? s->with : style);
			if (s->title) {
				/* which curves the right axis is; in the terminal the
				 * unit too (a text chart draws no vertical axis title) */
				char t[200], paren[48];
				const struct rec *m = rows->first ? member(rows->first, s->column) : NULL;
				const char *u = sp->text_rows > 0 && m ? m->unit : NULL;
				snprintf(paren, sizeof paren, "(%s)", u ? u : "");
				if (u && strstr(s->title, paren)) /* "FL wheel travel (mm, + bump)" says it already */
					u = NULL;
				double lo = INFINITY, hi = -INFINITY;
				plot_series_range(s, rows, &lo, &hi);
				/* (a file's axes are titled by their series: the key needs
				 * not say which is on the right) */
				if (!(lo <= hi))
					snprintf(t, sizeof t, "%s (no values)", s->title);
				else if (u)
					snprintf(t, sizeof t, "%s (%s%s)", s->title, u, s->y2 ? ", right axis" : "");
				else
					snprintf(t, sizeof t, "%s%s", s->title, s->y2 && sp->text_rows > 0 ? " (right axis)" : "");
				sb_puts(b, "title ");
				quoted(b, t);
			} else {
				sb_puts(b, "notitle");
			}
		}
		if (p == 0 && sp->note[0]) {
			sb_puts(b, first ? "" : ", \\\n     ");
			sb_puts(b, "keyentry with lines lt nodraw title ");
			quoted(b, sp->note);
			first = 0;
		}
		for (int k = 0; p == 0 && k < sp->nvlines && k < 2; k++) {
			sb_puts(b, first ? "" : ", \\\n     ");
			sb_printf(b, "keyentry with lines lw 2%s lc rgb '%s' title ", sp->vline[k].dashed ? " dt 2" : "",
				sp->vline[k].colour ? sp->vline[k].colour : "#000000");
			quoted(b, sp->vline[k].title);
			first = 0;
		}
		if (first) /* an empty panel still draws its axes */
			sb_puts(b, "NaN notitle");
		sb_putc(b, '\n');
	}
	if (sp->npanels > 1)
		sb_puts(b, "unset multiplot\n");
}

/* The round levels of a contour chart over lo .. hi, about n of them: the
 * multiples of 1, 2 or 5 times a power of ten (the step nearest a
 * n-th of the range) inside; their count (at most max). */
static int contour_levels(double lo, double hi, int n, double *lv, int max)
{
	double step, mag;
	int k = 0;
	if (!(hi > lo))
		return 0;
	step = (hi - lo) / n;
	mag = pow(10, floor(log10(step)));
	/* the nearest of 1, 2, 5, 10 times mag (by ratio) */
	step = step < 1.5 * mag ? mag : step < 3.5 * mag ? 2 * mag : step < 7.5 * mag ? 5 * mag : 10 * mag;
	/* (none within a twentieth of the range of its ends: a line there is a
	 * dot in a corner, its value written over the frame) */
	for (double i = ceil(lo / step); i * step <= hi && k < max; i++)
		if (i * step > lo + 0.05 * (hi - lo) && i * step < hi - 0.05 * (hi - lo))
			lv[k++] = i * step == 0 ? 0.0 : i * step;
	return k;
}

/* the grid of a contour chart: nx values of x in each of ny scans of y */
struct grid {
	const struct rec **row; /* ny * nx, scan by scan */
	int nx, ny;
};

static double grid_at(const struct grid *g, int iy, int ix, const char *key)
{
	const struct rec *v = member(g->row[iy * g->nx + ix], key);
	return v && (v->type == REC_NUM || v->type == REC_INT) ? v->num : NAN;
}

/* the values written on a contour chart so far: where (x, y) */
struct placed {
	double x[64], y[64];
	int n;
	double dx, dy; /* nearer than this in x and y is on top of one */
};

static int clear_of(const struct placed *p, double x, double y)
{
	for (int i = 0; i < p->n; i++)
		if (fabs(x - p->x[i]) < p->dx && fabs(y - p->y[i]) < p->dy)
			return 0;
	return 1;
}

/* Where to write level L of key: where it crosses a line of the grid, the
 * scan (a row of one y) at the share `at` of the height when key changes
 * most across x, else the column at that share of the width (then the
 * lines nearest it, but not those on the frame), clear of the values
 * written already; where it first crosses when no place is clear; 0 when
 * it crosses none. */
static int level_point(const struct grid *g, const struct plot_spec *sp, const char *key, double L, double at,
		const struct placed *done, double *px, double *py)
{
	double fx = NAN, fy = NAN;
	int across = fabs(grid_at(g, g->ny / 2, g->nx - 1, key) - grid_at(g, g->ny / 2, 0, key)) >=
		fabs(grid_at(g, g->ny - 1, g->nx / 2, key) - grid_at(g, 0, g->nx / 2, key));
	int nl = across ? g->ny : g->nx, np = across ? g->nx : g->ny, l0 = (int)lround((nl - 1) * at);
	for (int d = 0; d < 2 * nl; d++) {
		int l = l0 + (d % 2 ? -(d + 1) / 2 : d / 2);
		if (l < (nl > 2) || l >= nl - (nl > 2)) /* (the lines of the frame only when there are no others) */
			continue;
		for (int j = 0; j + 1 < np; j++) {
			int y0 = across ? l : j, x0 = across ? j : l, y1 = across ? l : j + 1, x1 = across ? j + 1 : l;
			double z0 = grid_at(g, y0, x0, key), z1 = grid_at(g, y1, x1, key), t;
			if (!((z0 - L) * (z1 - L) <= 0) || z0 == z1)
				continue;
			t = (L - z0) / (z1 - z0);
			*px = grid_at(g, y0, x0, sp->x) + t * (grid_at(g, y1, x1, sp->x) - grid_at(g, y0, x0, sp->x));
			*py = grid_at(g, y0, x0, sp->y) + t * (grid_at(g, y1, x1, sp->y) - grid_at(g, y0, x0, sp->y));
			if (clear_of(done, *px, *py))
				return 1;
			if (isnan(fx)) {
				fx = *px;
				fy = *py;
			}
		}
	}
	*px = fx;
	*py = fy;
	return !isnan(fx);
}

/* the range of the values of series own of a contour chart and of its
 * baseline's (whose lines are drawn at the same levels) */
static void contour_range(const struct plot_spec *sp, const struct rec *rows, int own, int ns, double *lo, double *hi)
{
	for (int j = 0; j < ns; j++)
		if (j == own || sp->series[j].mirror == own + 1)
			plot_series_range(&sp->series[j], rows, lo, hi);
}

/* Contour lines of each series over the grid of x and y: the levels round
 * numbers (about 10 of each series, 6 in a text chart), found by gnuplot
 * (into a table of lines), drawn in the series' colour, each level's value
 * written where it crosses a line of the grid (the first series' on a line
 * a quarter of the way in, the second's three quarters, each clear of the
 * values written before it); a baseline's series (mirror) at the levels of
 * its own, in its colour, dashed, unlabelled (its shift from the labelled
 * line of the same colour is what moved). */
static void script_contour(struct sbuf *b, const struct plot_spec *sp, const struct rec *rows)
{
	static const char *const colour[] = { "#1f77b4", "#d62728", "#2ca02c", "#9467bd" };
	int xc = column_of(rows, sp->x), yc = column_of(rows, sp->y), first = 1, ns = sp->nseries, mirrored = 0, nlevels;
	struct plot_series xs = { .column = sp->x }, ys = { .column = sp->y };
	double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
	const struct rec *prev = NULL;
	struct grid g = { NULL, 0, 0 };
	struct placed done = { .n = 0 };
	if (ns > (int)(sizeof colour / sizeof colour[0])) /* (at most as many series as colours) */
		ns = (int)(sizeof colour / sizeof colour[0]);
	sb_puts(b, "$data << EOD\n");
	for (const struct rec *r = rows->first; r; prev = r, r = r->next) {
		const struct rec *y0 = prev ? member(prev, sp->y) : NULL, *y1 = member(r, sp->y);
		if (y0 && y1 && y0->num != y1->num)
			sb_putc(b, '\n'); /* a new scan of the grid */
		for (const struct rec *v = r->first; v; v = v->next) {
			if (v != r->first)
				sb_putc(b, ' ');
			value(b, v);
		}
		sb_putc(b, '\n');
	}
	/* the grid: the rows of the first scan, and as many scans as they fill */
	for (const struct rec *r = rows->first; r && member(r, sp->y) && member(r, sp->y)->num ==
	     member(rows->first, sp->y)->num; r = r->next)
		g.nx++;
	g.ny = g.nx > 0 ? rows->n / g.nx : 0;
	if (g.nx >= 2 && g.ny >= 2 && g.nx * g.ny == rows->n && (g.row = malloc((size_t)rows->n * sizeof *g.row))) {
		int i = 0;
		for (const struct rec *r = rows->first; r; r = r->next)
			g.row[i++] = r;
	}
	plot_series_range(&xs, rows, &xlo, &xhi);
	plot_series_range(&ys, rows, &ylo, &yhi);
	/* a value is about 4 characters wide and 1 high: of a text chart's 70
	 * columns and 14 rows, or of a file's 700 by 450 pixels (and a little
	 * room about it) */
	done.dx = (xhi - xlo) * (sp->text_rows > 0 ? 0.06 : 0.03);
	done.dy = (yhi - ylo) * (sp->text_rows > 0 ? 0.1 : 0.04);
	sb_puts(b, "EOD\nset view map\nset contour base\nunset surface\nset cntrparam linear\n");
	for (int i = 0; i < ns; i++)
		mirrored |= sp->series[i].mirror > 0 && sp->series[i].mirror <= ns;
	/* (text: fewer with a baseline's, whose lines would fill every row) */
	nlevels = sp->text_rows > 0 ? mirrored ? 3 : 6 : 10;
	for (int i = 0; i < ns; i++) {
		const struct plot_series *s = &sp->series[i];
		double lo = INFINITY, hi = -INFINITY, lv[16], px, py;
		int n, own = s->mirror > 0 && s->mirror <= ns ? s->mirror - 1 : i;
		contour_range(sp, rows, own, ns, &lo, &hi);
		n = contour_levels(lo, hi, nlevels, lv, 16);
		/* (without a baseline the second series dashed; with one, the
		 * baseline's lines, in their series' colour) */
		sb_printf(b, "set linetype %d lc rgb '%s' lw %s%s\n", i + 1, colour[own], s->mirror ? "1.2" : "1.5",
			(mirrored ? s->mirror > 0 : i > 0) ? " dt 2" : "");
		if (n == 0) /* (a flat series: no line) */
			continue;
		sb_puts(b, "set cntrparam levels discrete ");
		for (int k = 0; k < n; k++)
			sb_printf(b, "%s%.6g", k ? "," : "", lv[k]);
		sb_printf(b, "\nset table $c%d\nsplot $data using %d:%d:%d with lines notitle\nunset table\n", i, xc, yc,
			column_of(rows, sp->series[i].column));
		for (int k = 0; g.row && !s->mirror && k < n && done.n < 64; k++)
			if (level_point(&g, sp, sp->series[i].column, lv[k], i % 2 ? 0.75 : 0.25, &done, &px, &py)) {
				sb_printf(b, "set label '%.6g' at %.10g,%.10g center front tc lt %d%s\n", lv[k], px, py, i + 1,
					sp->text_rows > 0 ? "" : " boxed");
				done.x[done.n] = px;
				done.y[done.n++] = py;
			}
	}
	free(g.row);
	sb_puts(b, "unset contour\nset grid\nset style textbox opaque noborder\n");
	key_place(b, sp);
	if (xlo < xhi && ylo < yhi)
		sb_printf(b, "set xrange [%.10g:%.10g]\nset yrange [%.10g:%.10g]\n", xlo, xhi, ylo, yhi);
	sb_puts(b, "set title ");
	title_text(b, sp->title, sp->title_cols);
	title_font(b, sp);
	sb_puts(b, "\nset xlabel ");
	quoted(b, sp->xlabel);
	sb_puts(b, "\nset ylabel ");
	quoted(b, sp->ylabel[0]);
	sb_putc(b, '\n');
	page_margin(b, sp);
	sb_puts(b, "plot ");
	for (int i = 0; i < ns; i++) {
		double lo = INFINITY, hi = -INFINITY, lv[16];
		if (!first)
			sb_puts(b, ", \\\n     ");
		first = 0;
		contour_range(sp, rows, sp->series[i].mirror > 0 && sp->series[i].mirror <= ns ? sp->series[i].mirror - 1 : i,
			ns, &lo, &hi);
		if (contour_levels(lo, hi, nlevels, lv, 16) > 0)
			sb_printf(b, "$c%d using 1:2 with lines lt %d title ", i, i + 1);
		else /* (its key entry all the same) */
			sb_printf(b, "NaN with lines lt %d title ", i + 1);
		quoted(b, sp->series[i].title ? sp->series[i].title : sp->series[i].column);
	}
	if (sp->note[0]) {
		sb_puts(b, first ? "" : ", \\\n     ");
		sb_puts(b, "keyentry with lines lt nodraw title ");
		quoted(b, sp->note);
		first = 0;
	}
	if (first)
		sb_puts(b, "NaN notitle");
	sb_putc(b, '\n');
}

static void script_3d(struct sbuf *b, const struct plot_spec *sp, const struct rec *rows)
{
	int first = 1;
	for (int i = 0; i < sp->nseries; i++) {
		const struct plot_series *s = &sp->series[i];
		static const char *const live[3] = { "x_mm", "y_mm", "z_mm" },
			*const base[3] = { "baseline_x_mm", "baseline_y_mm", "baseline_z_mm" };
		const char *const *key = s->mirror ? base : live;
		long seg = -1;
		sb_printf(b, "$e%d << EOD\n", i);
		for (const struct rec *r = rows->first; r; r = r->next) {
			const struct rec *el = member(r, "element"), *sg = member(r, "segment");
			if (!el || el->type != REC_STR || strcmp(el->str, s->column))
				continue;
			if (!number_at(r, key[0]) || !number_at(r, key[1]) || !number_at(r, key[2]))
				continue; /* (a place of the baseline's alone, or of the live model's alone) */
			if (sg && seg >= 0 && sg->ival != seg)
				sb_puts(b, "\n\n"); /* two: one would join the polylines into a mesh */
			seg = sg ? (long)sg->ival : 0;
			if (s->arrows) { /* x y z dx dy dz: from this row to the next of its segment */
				const struct rec *nx = r->next;
				if (!nx || member(nx, "segment") == NULL || member(nx, "segment")->ival != seg)
					continue;
				for (int k = 0; k < 3; k++) {
					if (k)
						sb_putc(b, ' ');
					value(b, member(r, key[k]));
				}
				for (int k = 0; k < 3; k++) {
					const struct rec *a = member(r, key[k]), *z = member(nx, key[k]);
					sb_printf(b, " %.10g", (z ? z->num : 0) - (a ? a->num : 0));
				}
				sb_putc(b, '\n');
				r = nx;
				continue;
			}
			value(b, member(r, key[0]));
			sb_putc(b, ' ');
			value(b, member(r, key[1]));
			sb_putc(b, ' ');
			value(b, member(r, key[2]));
			if (s->labels) {
				sb_putc(b, ' ');
				value(b, member(r, "point"));
			}
			sb_putc(b, '\n');
		}
		sb_puts(b, "EOD\n");
	}
	sb_puts(b, "set title ");
	title_text(b, sp->title, sp->title_cols);
	title_font(b, sp);
	sb_puts(b, "\nset xlabel 'X (mm)'\nset ylabel 'Y (mm)'\nset zlabel 'Z (mm)' rotate parallel\n"
		"set view equal xyz\nset xyplane at 0\nset grid\n"
		/* (the heights from 0 up: a tic below the ground meets the
		 * corner's x or y tic, "-200-2000") */
		"set ztics 0,200\n");
	/* the key beside the picture: below it, a row of many entries runs off
	 * the left edge and over the axes' titles (in the terminal: below, in
	 * columns that fit) */
	if (sp->text_rows > 0) { /* (in two columns: a third runs over the second's samples) */
		int titled = 0, mirrors = 0;
		for (int i = 0; i < sp->nseries; i++) {
			titled += sp->series[i].title && (!sp->series[i].mirror || !mirrors);
			mirrors += sp->series[i].mirror > 0;
		}
		sb_printf(b, "set key below center horizontal nobox maxrows %d\n", titled > 6 ? (titled + 1) / 2 : 3);
	}
	else if (sp->view == PLOT_VIEW_TOP) /* (its y tics run up the right side) */
		sb_puts(b, "set key outside right top vertical box\n");
	else
		/* (small and without a box: a box's width runs over the lines
		 * below it; the picture drawn a little lower and to the left,
		 * clear of it, its x axis's title inside the image) */
		sb_puts(b, "set key at screen 0.99, 0.97 right top vertical nobox font ',10' samplen 2 spacing 0.9\n");
	sb_puts(b, "set xtics offset 0,-0.5\n");
	/* view=: from where it is seen (gnuplot's set view rot_x, rot_z) */
	switch (sp->view) {
	case PLOT_VIEW_FRONT: sb_puts(b, "set view 90, 90, 1.3\nunset xtics\nunset xlabel\n"); break;
	case PLOT_VIEW_SIDE: sb_puts(b, "set view 90, 0, 1.3\nunset ytics\nunset ylabel\n"); break;
	case PLOT_VIEW_TOP: sb_puts(b, "set view 0, 0, 1.3\nunset ztics\nunset zlabel\n"); break;
	default: sb_puts(b, sp->text_rows > 0 ? "set view 62, 32, 1.3\n" : "set view 62, 32, 1.1\nset origin -0.04, 0\n"); break;
	}
	if (sp->text_rows > 0) { /* text: the picture smaller, clear of the key below it, and the
	                          * tics of the slanted axes (which run into one another as text) left out */
		sb_puts(b, "set view ,,1.0\n");
		if (sp->view == PLOT_VIEW_3D)
			sb_puts(b, "unset xtics\nunset ytics\nunset xlabel\nunset ylabel\n");
	}
	sb_puts(b, "splot ");
	for (int i = 0, mirrors = 0; i < sp->nseries; i++) {
		const struct plot_series *s = &sp->series[i];
		const char *title = s->title;
		if (!first)
			sb_puts(b, ", \\\n      ");
		first = 0;
		if (s->mirror && sp->text_rows > 0) /* text: the baseline's parts in one entry (the key's room is short) */
			title = mirrors++ ? NULL : "baseline (dashed, o)";
		if (s->labels) /* every other label on the other side: two points close together
		                  * (wheel_center, spindle) have their names apart */
			sb_printf(b, "$e%d using 1:2:3:4 every 2 with labels left offset 0.8,0.6 font ',8' notitle, \\\n"
				"      $e%d using 1:2:3:4 every 2::1 with labels right offset -0.8,-0.6 font ',8' ", i, i);
		else if (s->arrows)
			sb_printf(b, "$e%d using 1:2:3:4:5:6 with vectors head filled %s ", i, s->with ? s->with : "");
		else
			sb_printf(b, "$e%d using 1:2:3 with %s ", i, s->with ? s->with : "lines lw 1.5");
		if (title) {
			sb_puts(b, "title ");
			quoted(b, title);
		} else {
			sb_puts(b, "notitle");
		}
	}
	if (first)
		sb_puts(b, "NaN notitle");
	sb_putc(b, '\n');
}

char *plot_script(const struct plot_spec *sp, const struct rec *rows)
{
	struct sbuf b = { 0 };
	static const struct rec empty = { .type = REC_ARR };
	if (!rows)
		rows = &empty;
	if (sp->three_d)
		script_3d(&b, sp, rows);
	else if (sp->contour)
		script_contour(&b, sp, rows);
	else
		script_2d(&b, sp, rows);
	return sb_take(&b);
}

/* ---- the gnuplot process ------------------------------------------------ */

/* the gnuplot on PATH, or -1 */
static int find_gnuplot(char *path, size_t n)
{
	const char *p = getenv("PATH");
	if (!p)
		p = "/usr/local/bin:/usr/bin:/bin";
	while (*p) {
		size_t len = strcspn(p, ":");
		struct stat st;
		if (len == 0)
			snprintf(path, n, "./gnuplot");
		else
			snprintf(path, n, "%.*s/gnuplot", (int)len, p);
		if (!stat(path, &st) && S_ISREG(st.st_mode) && !access(path, X_OK))
			return 0;
		p += len;
		if (*p == ':')
			p++;
	}
	return -1;
}

/* a terminal that shows sixel images: told by KINESTAT_SIXEL=1 or known by name */
static int sixel_terminal(void)
{
	static const char *const names[] = { "mlterm", "yaft", "foot", "contour", "sixel", NULL };
	const char *e = getenv("KINESTAT_SIXEL"), *term = getenv("TERM"), *prog = getenv("TERM_PROGRAM");
	if (e && *e)
		return *e != '0';
	for (int i = 0; term && names[i]; i++)
		if (strstr(term, names[i]))
			return 1;
	return prog && (!strcmp(prog, "WezTerm") || !strcmp(prog, "mintty"));
}

/* the largest chart gnuplot's dumb terminal draws (beyond it, it draws
 * 80x24 without a word) */
#define DUMB_MAX 1024

/* the terminal's size for a text chart (at most DUMB_MAX): the one the
 * front end gives (t's term_cols, term_rows: the dashboard's panel), else
 * the terminal's */
static void terminal_size(const struct plot_target *t, int *cols, int *lines)
{
	struct winsize ws;
	if (t->term_cols > 0) { /* the size the front end gives (the dashboard's chart panel) */
		*cols = t->term_cols < DUMB_MAX ? t->term_cols : DUMB_MAX;
		*lines = t->term_rows > 4 ? (t->term_rows < DUMB_MAX ? t->term_rows : DUMB_MAX) : 24;
		return;
	}
	const char *c = getenv("COLUMNS"), *l = getenv("LINES");
	*cols = 80;
	*lines = 25;
	if ((isatty(STDOUT_FILENO) && !ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) && ws.ws_col > 0) ||
	    (isatty(STDERR_FILENO) && !ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) && ws.ws_col > 0)) {
		*cols = ws.ws_col;
		*lines = ws.ws_row > 4 ? ws.ws_row - 2 : ws.ws_row;
	} else {
		if (c && atoi(c) > 10)
			*cols = atoi(c);
		if (l && atoi(l) > 5)
			*lines = atoi(l) - 2;
	}
	if (*cols > DUMB_MAX)
		*cols = DUMB_MAX;
	if (*lines > DUMB_MAX)
		*lines = DUMB_MAX;
}

/* where the chart goes: without `to`, a window where one can open */
static int display(void)
{
	return (getenv("DISPLAY") && *getenv("DISPLAY")) || (getenv("WAYLAND_DISPLAY") && *getenv("WAYLAND_DISPLAY"));
}

static enum plot_dest destination(const struct plot_target *t)
{
	if (t->dest != PLOT_AUTO)
		return t->dest;
	return display() ? PLOT_WINDOW : PLOT_TERMINAL;
}

/* A PDF's fonts in points, as they print: pixels are taken at 100 an inch,
 * so that a chart of a page's size (1169x827, A4) prints its tics and
 * labels at PDF_FONT_PT and its title at PDF_TITLE_PT (a report's page,
 * as a printed K&C report has them); a PNG's and an SVG's title a few
 * points above their text. */
#define PDF_FONT_PT 11
#define PDF_TITLE_PT 14
#define PNG_FONT_PT 10
#define SVG_FONT_PT 12
#define PDF_MARGIN 0.04  /* of the page's width and height, each side: 0.47 x 0.33 in on A4 */

/* the lines that choose gnuplot's terminal and output (a file: the new
 * file that file_replace_begin opened, descriptor 3 of gnuplot) */
static void terminal_lines(struct sbuf *b, const struct plot_spec *sp, const struct plot_target *t,
		struct plot_done *done)
{
	int w = t->width > 0 ? t->width : PLOT_WIDTH, h = t->height > 0 ? t->height : PLOT_HEIGHT;
	enum plot_dest d = destination(t);
	char wtitle[64];
	snprintf(wtitle, sizeof wtitle, "kinestat: %s", sp->name);
	sb_puts(b, "set encoding utf8\n");
	done->width = w;
	done->height = h;
	if (d == PLOT_FILE) {
		done->dest = "file";
		switch (plot_file_format(t->file)) {
		case PLOT_PNG:
			sb_printf(b, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
				"  set terminal pngcairo size %d,%d noenhanced font 'Sans,%d'\n} else {\n"
				"  set terminal png size %d,%d noenhanced\n}\n", w, h, PNG_FONT_PT, w, h);
			break;
		case PLOT_SVG:
			sb_printf(b, "set terminal svg size %d,%d noenhanced font 'Sans,%d' background rgb 'white'\n", w, h,
				SVG_FONT_PT);
			break;
		default: /* PDF: pixels at 100 per inch */
			sb_printf(b, "set terminal pdfcairo size %.2fin,%.2fin noenhanced font 'Sans,%d'\n",
				w / 100.0, h / 100.0, PDF_FONT_PT);
			break;
		}
		sb_puts(b, "set output '/dev/fd/3'\n");
		return;
	}
	if (d == PLOT_WINDOW && !display()) { /* no display to open a window on: text instead, and why */
		snprintf(done->instead, sizeof done->instead, "no window: neither DISPLAY nor WAYLAND_DISPLAY is set "
			"(no graphical display); drawn as text in the terminal (gnuplot's dumb) instead");
		d = PLOT_TERMINAL;
	}
	if (d == PLOT_WINDOW) {
		/* a window terminal if this gnuplot has one, else the text terminal */
		int cols, lines;
		terminal_size(t, &cols, &lines);
		done->dest = "window";
		sb_puts(b, "if (strstrt(' ' . GPVAL_TERMINALS . ' ', ' qt ') > 0) {\n  set terminal qt persist ");
		sb_printf(b, "size %d,%d noenhanced title ", w, h);
		quoted(b, wtitle);
		sb_puts(b, "\n} else { if (strstrt(' ' . GPVAL_TERMINALS . ' ', ' wxt ') > 0) {\n  set terminal wxt persist ");
		sb_printf(b, "size %d,%d noenhanced title ", w, h);
		quoted(b, wtitle);
		sb_puts(b, "\n} else { if (strstrt(' ' . GPVAL_TERMINALS . ' ', ' x11 ') > 0) {\n  set terminal x11 persist ");
		sb_printf(b, "size %d,%d noenhanced title ", w, h);
		quoted(b, wtitle);
		sb_printf(b, "\n} else {\n  set terminal dumb size %d,%d noenhanced\n} } }\n", cols, lines);
		return;
	}
	done->dest = "terminal";
	if (sixel_terminal()) {
		sb_printf(b, "if (strstrt(GPVAL_TERMINALS, 'sixelgd') > 0) {\n"
			"  set terminal sixelgd size %d,%d noenhanced truecolor\n} else {\n", w, h);
	}
	{
		int cols, lines;
		terminal_size(t, &cols, &lines);
		if (t->width > 0)
			cols = t->width;
		if (t->height > 0)
			lines = t->height;

		done->width = cols;
		done->height = lines;
		sb_printf(b, "set terminal dumb size %d,%d noenhanced\n", cols, lines);
	}
	if (sixel_terminal())
		sb_puts(b, "}\n");
}

/* what a scratch file holds, from its start */
static char *read_all(int fd)
{
	struct sbuf none = { 0 };
	return lseek(fd, 0, SEEK_SET) < 0 ? sb_take(&none) : sb_read_fd(fd, NULL);
}

static int temp_fd(void)
{
	const char *dir = getenv("TMPDIR");
	char path[1024];
	int fd;
	snprintf(path, sizeof path, "%s/kinestat-plot-XXXXXX", dir && *dir ? dir : "/tmp");
	fd = mkstemp(path);
	if (fd < 0) {
		snprintf(path, sizeof path, "/tmp/kinestat-plot-XXXXXX");
		fd = mkstemp(path);
	}
	if (fd >= 0)
		unlink(path);
	return fd;
}

/* the gist of gnuplot's complaint: the last line that says something, and
 * the "line N:" line before it, joined and squeezed */
static void gnuplot_message(const char *text, char *out, size_t n)
{
	const char *best = NULL, *p = text;
	size_t bestlen = 0;
	while (*p) {
		const char *e = strchr(p, '\n');
		size_t len = e ? (size_t)(e - p) : strlen(p);
		const char *q = p;
		while (q < p + len && isspace((unsigned char)*q))
			q++;
		if (q < p + len && strncmp(q, "kinestat-terminal:", 18) && *q != '^') {
			best = q;
			bestlen = len - (size_t)(q - p);
		}
		p += len + (e ? 1 : 0);
	}
	if (!best) {
		snprintf(out, n, "no message");
		return;
	}
	snprintf(out, n, "%.*s", (int)(bestlen < 300 ? bestlen : 300), best);
}

/* Ctrl-C while gnuplot runs.  SIGINT and SIGCHLD are blocked from before
 * the fork until gnuplot is done and let through only inside pselect, so
 * that a signal between a look at the flag and the wait is not lost: the
 * wait returns, the flag is looked at again.  A gnuplot that never reads
 * or never ends is so stopped by a Ctrl-C as any other long run. */
struct gp_wait {
	volatile sig_atomic_t *stop;  /* the session's Ctrl-C flag, or NULL */
	sigset_t mask;                /* the signal mask while waiting */
};

static int stopped(const struct gp_wait *g)
{
	return g->stop && *g->stop;
}

/* until fd (-1: none) can be written or a signal has come */
static void wait_signal(const struct gp_wait *g, int fd)
{
	fd_set w;
	FD_ZERO(&w);
	if (fd >= 0)
		FD_SET(fd, &w);
	pselect(fd >= 0 ? fd + 1 : 0, NULL, fd >= 0 ? &w : NULL, NULL, NULL, &g->mask);
}

/* n bytes of s to the pipe fd (O_NONBLOCK): 0, 1 stopped by Ctrl-C, or -1
 * with errno (EPIPE: gnuplot closed its input) */
static int write_all(const struct gp_wait *g, int fd, const char *s, size_t n)
{
	while (n > 0) {
		ssize_t w;
		if (stopped(g))
			return 1;
		w = write(fd, s, n);
		if (w > 0) {
			s += w;
			n -= (size_t)w;
		} else if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
			wait_signal(g, fd);
		} else if (!(w < 0 && errno == EINTR)) {
			return -1;
		}
	}
	return 0;
}

/* gnuplot's exit status in *status (-1: none to be had): 0, or 1 when
 * Ctrl-C stopped the wait (gnuplot killed and reaped) */
static int wait_gnuplot(const struct gp_wait *g, pid_t pid, int *status)
{
	for (;;) {
		pid_t r = waitpid(pid, status, WNOHANG);
		if (r == pid)
			return 0;
		if (r < 0 && errno != EINTR) {
			*status = -1;
			return 0;
		}
		if (stopped(g)) {
			kill(pid, SIGKILL);
			while (waitpid(pid, status, 0) < 0 && errno == EINTR)
				;
			return 1;
		}
		if (r == 0)
			wait_signal(g, -1); /* until SIGCHLD or SIGINT */
	}
}

static void on_sigchld(int sig)
{
	(void)sig; /* (it only wakes wait_signal) */
}

/* gnuplot opens the file itself: say early, and by name, when it cannot */
static enum ks_status file_writable(const char *file, struct ks_err *err)
{
	const char *slash = strrchr(file, '/');
	char dir[1024];
	struct stat fs;
	if (!stat(file, &fs)) {
		if (S_ISDIR(fs.st_mode))
			return ks_fail(err, KS_EIO, "cannot write '%s': it is a directory", file);
		if (access(file, W_OK))
			return ks_fail(err, KS_EIO, "cannot write '%s': %s", file, strerror(errno));
		return KS_OK;
	}
	if (errno != ENOENT)
		return ks_fail(err, KS_EIO, "cannot write '%s': %s", file, strerror(errno));
	if (!slash)
		snprintf(dir, sizeof dir, ".");
	else /* (the root for "/x.png") */
		snprintf(dir, sizeof dir, "%.*s", slash == file ? 1 : (int)(slash - file), file);
	if (stat(dir, &fs))
		return ks_fail(err, KS_EIO, "cannot write '%s': %s", file, strerror(errno));
	if (!S_ISDIR(fs.st_mode))
		return ks_fail(err, KS_EIO, "cannot write '%s': %s is not a directory", file, dir);
	if (access(dir, W_OK | X_OK))
		return ks_fail(err, KS_EIO, "cannot write '%s': %s", file, strerror(errno));
	return KS_OK;
}

/* gnuplot gp draws the chart; chart (or -1) is the new file of a chart to
 * a file, which gnuplot has as its descriptor 3 */
static enum ks_status gnuplot_run(const char *gp, const struct plot_spec *sp, const struct rec *rows,
		const struct plot_target *t, struct plot_done *done, int chart, struct ks_err *err)
{
	char msg[320];
	struct sbuf b = { 0 };
	char *script, *body, *outtext, *errtext;
	int pfd[2], outfd, errfd, status = 0, wfail = 0, werr = 0, intr;
	struct sigaction ign, old, chld, old_chld;
	struct gp_wait g;
	sigset_t block, old_mask;
	pid_t pid;

	g.stop = t->interrupted;
	terminal_lines(&b, sp, t, done);
	{ /* the title broken to the chart's width (a window's: about 8 pixels a character) */
		struct plot_spec wrapped = *sp;
		int in_terminal = strcmp(done->dest, "file") && strcmp(done->dest, "window"); /* characters, not pixels */
		enum plot_format f = t->dest == PLOT_FILE ? plot_file_format(t->file) : PLOT_NOFORMAT;
		int cols = in_terminal ? done->width - 6 : done->width / 8;
		if (f != PLOT_NOFORMAT) { /* a file's title a size above its text, and a PDF's page a margin */
			wrapped.title_pt = f == PLOT_PDF ? PDF_TITLE_PT : f == PLOT_SVG ? SVG_FONT_PT + 3 : PNG_FONT_PT + 3;
			/* (a character of the title's font at most 0.8 of its size
			 * in pixels: 10 at 13) */
			cols = (int)(done->width / (0.8 * wrapped.title_pt));
			if (f == PLOT_PDF) { /* (about 0.55 em a character, 100 pixels an inch) */
				wrapped.page_margin = PDF_MARGIN;
				wrapped.page_h_pt = done->height * 0.72;
				cols = (int)(done->width * (1 - 2 * PDF_MARGIN) / (0.55 * PDF_TITLE_PT * 100 / 72.0));
			}
		}
		/* a text chart narrower than 160 columns has its key below the plot
		 * (beside it, the key takes the plot's room), as has a chart that
		 * asks (its key's entries are long), and a file's (a page's or a
		 * document's: beside the plot the key takes a fifth to a third of
		 * its width, and halves the title's) */
		wrapped.key_below = sp->key_below || (!sp->three_d && (in_terminal ? done->width < 160 : f != PLOT_NOFORMAT));
		if (!key_below(&wrapped))
			cols /= 2; /* centred over the plot, the key beside it on the right: half the width */
		wrapped.title_cols = cols > 16 ? cols : 16;
		if (in_terminal)
			wrapped.text_rows = done->height;
		if (in_terminal && wrapped.xmark_label[0] && !wrapped.note[0]) {
			/* text: the mark's words in the key (a line and its words would
			 * be drawn over the few rows of a panel) */
			snprintf(wrapped.note, sizeof wrapped.note, "%s", wrapped.xmark_label);
			wrapped.xmark_label[0] = 0;
		}
		body = plot_script(&wrapped, rows);
	}
	sb_puts(&b, body);
	free(body);
	sb_puts(&b, "unset output\nprint 'kinestat-terminal: ' . GPVAL_TERM\n");
	script = sb_take(&b);

	outfd = temp_fd();
	errfd = temp_fd();
	if (outfd < 0 || errfd < 0 || pipe(pfd)) {
		int e = errno;
		if (outfd >= 0)
			close(outfd);
		if (errfd >= 0)
			close(errfd);
		free(script);
		return ks_fail(err, KS_EIO, "cannot make a pipe or temporary file for gnuplot: %s", strerror(e));
	}
	if (pfd[1] >= FD_SETSIZE || fcntl(pfd[1], F_SETFL, O_NONBLOCK)) { /* (pselect's limit) */
		close(pfd[0]);
		close(pfd[1]);
		close(outfd);
		close(errfd);
		free(script);
		return ks_fail(err, KS_EIO, "cannot make a pipe for gnuplot: too many open files");
	}
	sigemptyset(&block);
	sigaddset(&block, SIGCHLD);
	if (g.stop) /* (without a flag a Ctrl-C ends the process, as anywhere else) */
		sigaddset(&block, SIGINT);
	pthread_sigmask(SIG_BLOCK, &block, &old_mask);
	g.mask = old_mask;
	sigdelset(&g.mask, SIGCHLD);
	memset(&chld, 0, sizeof chld);
	chld.sa_handler = on_sigchld;
	chld.sa_flags = SA_NOCLDSTOP;
	sigemptyset(&chld.sa_mask);
	sigaction(SIGCHLD, &chld, &old_chld);
	fflush(NULL);
	pid = fork();
	if (pid < 0) {
		int e = errno;
		sigaction(SIGCHLD, &old_chld, NULL);
		pthread_sigmask(SIG_SETMASK, &old_mask, NULL);
		close(pfd[0]);
		close(pfd[1]);
		close(outfd);
		close(errfd);
		free(script);
		return ks_fail(err, KS_EIO, "cannot start gnuplot: %s", strerror(e));
	}
	if (pid == 0) {
		char *args[] = { "gnuplot", NULL };
		int c = chart >= 0 ? fcntl(chart, F_DUPFD, 10) : -1;
		signal(SIGPIPE, SIG_DFL);
		sigaction(SIGCHLD, &old_chld, NULL);
		pthread_sigmask(SIG_SETMASK, &old_mask, NULL);
		dup2(pfd[0], STDIN_FILENO);
		dup2(outfd, STDOUT_FILENO);
		dup2(errfd, STDERR_FILENO);
		close(pfd[0]);
		close(pfd[1]);
		close(outfd);
		close(errfd);
		if (c >= 0) { /* the chart's file: set output '/dev/fd/3' */
			dup2(c, 3);
			close(c);
		}
		execv(gp, args);
		_exit(127);
	}
	close(pfd[0]);
	/* a gnuplot that quits early must not take the workbench with it */
	memset(&ign, 0, sizeof ign);
	ign.sa_handler = SIG_IGN;
	sigemptyset(&ign.sa_mask);
	sigaction(SIGPIPE, &ign, &old);
	intr = write_all(&g, pfd[1], script, strlen(script));
	if (intr < 0) {
		wfail = 1;
		werr = errno;
	}
	close(pfd[1]);
	sigaction(SIGPIPE, &old, NULL);
	free(script);
	intr = wait_gnuplot(&g, pid, &status) || intr > 0;
	sigaction(SIGCHLD, &old_chld, NULL);
	pthread_sigmask(SIG_SETMASK, &old_mask, NULL); /* (a SIGINT that waited is handled here) */
	if (intr) {
		close(outfd);
		close(errfd);
		return ks_fail(err, KS_EINTR, "interrupted (Ctrl-C) before gnuplot (%s) finished the chart: it was "
			"stopped%s%s%s", gp, t->dest == PLOT_FILE ? "; '" : "", t->dest == PLOT_FILE ? t->file : "",
			t->dest == PLOT_FILE ? "' is unchanged" : "");
	}
	outtext = read_all(outfd);
	errtext = read_all(errfd);
	close(outfd);
	close(errfd);
	{
		const char *tm = strstr(errtext, "kinestat-terminal: ");
		if (tm)
			snprintf(done->terminal, sizeof done->terminal, "%.*s", (int)strcspn(tm + 19, "\r\n"), tm + 19);
	}
	gnuplot_message(errtext, msg, sizeof msg);
	free(errtext);
	if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
		enum ks_status st;
		free(outtext);
		if (status != -1 && WIFSIGNALED(status))
			st = ks_fail(err, KS_EIO, "gnuplot (%s) was killed by signal %d", gp, WTERMSIG(status));
		else if (status != -1 && WEXITSTATUS(status) == 127 && !done->terminal[0])
			st = ks_fail(err, KS_EIO, "gnuplot (%s) could not be started", gp);
		else
			st = ks_fail(err, KS_EIO, "gnuplot (%s) failed (exit %d): %s%s%s%s", gp,
				status == -1 ? -1 : WEXITSTATUS(status), msg, t->dest == PLOT_FILE ? " (drawing to '" : "",
				t->dest == PLOT_FILE ? t->file : "", t->dest == PLOT_FILE ? "')" : "");
		return st;
	}
	if (wfail) {
		free(outtext);
		return ks_fail(err, KS_EIO, "gnuplot (%s) stopped reading the chart: %s", gp,
			werr == EPIPE ? "broken pipe" : strerror(werr));
	}
	if (!done->terminal[0]) {
		free(outtext);
		return ks_fail(err, KS_EIO, "gnuplot (%s) did not finish the chart: %s", gp, msg);
	}
	if (!strcmp(done->dest, "window") && outtext[0]) { /* no window terminal in this gnuplot */
		done->dest = "terminal";
		terminal_size(t, &done->width, &done->height);
		snprintf(done->instead, sizeof done->instead, "no window: this gnuplot has no window terminal (qt, wxt "
			"or x11: Debian's gnuplot-qt or gnuplot-x11 has them); drawn as text in the terminal (gnuplot's "
			"dumb) instead");
	}
	if (t->dest == PLOT_FILE) {
		free(outtext);
		return KS_OK; /* plot_draw checks the file */
	}
	{ /* gnuplot's dumb terminal starts a page with a form feed, which goes,
	   * as does any other control character but the newline (sixel is
	   * escape sequences through and through: kept) */
		int dumb = strncmp(done->terminal, "sixel", 5) != 0;
		char *w = outtext;
		for (const char *r = outtext; *r; r++)
			if (*r != '\f' && (!dumb || *r == '\n' || ((unsigned char)*r >= 0x20 && *r != 0x7f)))
				*w++ = *r;
		*w = 0;
	}
	if (outtext[0])
		done->text = outtext;
	else
		free(outtext);
	return KS_OK;
}

/* the chart gnuplot wrote to the file is whole: a PNG ends with its IEND
 * chunk, an SVG with </svg>, a PDF with %%EOF (a full disk cuts it short,
 * and gnuplot does not always say so) */
static int chart_complete(int fd, enum plot_format f)
{
	static const unsigned char iend[12] = { 0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82 };
	char tail[1025];
	struct stat st;
	off_t from;
	ssize_t n;
	if (fstat(fd, &st) || st.st_size == 0)
		return 0;
	from = st.st_size > 1024 ? st.st_size - 1024 : 0;
	if ((n = pread(fd, tail, (size_t)(st.st_size - from), from)) != st.st_size - from)
		return 0;
	tail[n] = 0;
	if (f == PLOT_PNG)
		return n >= 12 && !memcmp(tail + n - 12, iend, 12);
	for (ssize_t i = 0; i < n; i++) /* a NUL of a binary tail ends no search */
		if (!tail[i])
			tail[i] = ' ';
	switch (f) {
	case PLOT_SVG:
		return strstr(tail, "</svg>") != NULL;
	default:
		return strstr(tail, "%%EOF") != NULL;
	}
}

enum ks_status plot_draw(const struct plot_spec *sp, const struct rec *rows,
		const struct plot_target *t, struct plot_done *done, struct ks_err *err)
{
	char gp[1024];
	struct file_new fn;
	enum ks_status st;

	memset(done, 0, sizeof *done);
	if (t->dest == PLOT_FILE && !plot_file_format(t->file))
		return ks_fail(err, KS_EINPUT, "cannot tell the format of '%s' (accepted: .png, .svg, .pdf)",
			t->file ? t->file : "");
	if (destination(t) == PLOT_TERMINAL && (t->width > DUMB_MAX || t->height > DUMB_MAX))
		return ks_fail(err, KS_EINPUT, "size %dx%d: a chart in the terminal is at most %dx%d characters",
			t->width, t->height, DUMB_MAX, DUMB_MAX);
	if (t->dest == PLOT_FILE && (st = file_writable(t->file, err)))
		return st;
	if (find_gnuplot(gp, sizeof gp)) {
		done->no_gnuplot = 1;
		return ks_fail(err, KS_EIO, "gnuplot is not on PATH: install gnuplot (Debian: apt-get "
			"install gnuplot-nox)");
	}
	if (t->dest != PLOT_FILE)
		return gnuplot_run(gp, sp, rows, t, done, -1, err);
	/* a file: gnuplot draws into a new file beside it, which replaces it
	 * only once it is whole (as save and export do) */
	if ((st = file_replace_begin(t->file, &fn, err)))
		return st;
	if ((st = gnuplot_run(gp, sp, rows, t, done, fn.fd, err))) {
		file_replace_abort(&fn);
		return st;
	}
	if (!chart_complete(fn.fd, plot_file_format(t->file))) {
		file_replace_abort(&fn);
		return ks_fail(err, KS_EIO, "gnuplot's chart for '%s' is incomplete (is the disk full?): the file is "
			"unchanged", t->file);
	}
	return file_replace_commit(&fn, err);
}

/* ---- CSV ------------------------------------------------------------------ */

static int put_text(FILE *f, void *text)
{
	return fputs(text, f) < 0;
}

enum ks_status plot_csv(const struct rec *rows, const char *path, const char *keep, struct ks_err *err)
{
	struct sbuf b = { 0 };
	struct rows_out o = { &b, ROWS_CSV, 0 };
	char *text;
	enum ks_status st;
	if (!rows || rows->type != REC_ARR)
		return ks_fail(err, KS_EINPUT, "no rows to write");
	if (rows->first)
		for (const struct rec *k = rows->first->first; k; k = k->next)
			rows_key(&o, k->key);
	rows_end(&o);
	for (const struct rec *r = rows->first; r; r = r->next) {
		for (const struct rec *v = r->first; v; v = v->next) {
			switch (v->type) {
			/* 10 significant digits, no -0 */
			case REC_NUM: rows_num(&o, v->key, v->num == 0 ? 0.0 : v->num, "%.10g"); break;
			case REC_INT: case REC_BOOL: rows_int(&o, v->key, v->ival); break;
			case REC_STR: rows_str(&o, v->key, v->str); break;
			default: rows_none(&o, v->key); break;
			}
		}
		rows_end(&o);
	}
	text = sb_take(&b);
	/* a file anew, renamed into place; a device or a FIFO is written as it is */
	st = file_write_named(path, FILE_CSV, keep, put_text, text, err);
	free(text);
	return st;
}
