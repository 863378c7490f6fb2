/* plot.h - charts through gnuplot, an external program behind a pipe, and
 * the CSV of the data behind them.
 *
 * A chart is a spec (titles, axis labels, which row key is drawn how) and
 * the rows of a result record: an array of objects with scalar members.
 * The same rows become the gnuplot datablock and the CSV file, so what
 * `export` writes is exactly what the chart shows.
 *
 * 2-D charts: every series draws row key `column` against row key `x`, in
 * one of up to PLOT_MAXPANELS panels stacked vertically (multiplot).
 * 3-D charts (three_d): rows hold element, segment, x_mm, y_mm, z_mm (and
 * point for labels); a series draws the rows whose element equals
 * `column`, one polyline per segment.
 *
 * Contour charts (contour): the rows are a grid of row keys `x` and `y`,
 * the rows of one y together (the same x in each); a series draws the
 * contour lines of row key `column` over it, each line labelled with its
 * value. */
#ifndef KS_PLOT_H
#define KS_PLOT_H

#include "record.h"
#include "status.h"

#include <signal.h>

#define PLOT_MAXSERIES 24
#define PLOT_MAXPANELS 4
#define PLOT_WIDTH 800   /* default size of a file or window, pixels */
#define PLOT_HEIGHT 600

struct plot_series {
	const char *column;  /* 2-D: row key of the ordinate; 3-D: the element */
	const char *title;   /* key entry; NULL: no entry */
	int panel;           /* 2-D: 0 .. npanels-1 */
	const char *with;    /* gnuplot style ("lines lw 2 lc rgb '#d62728'"), NULL: default */
	int labels;          /* 3-D: draw the row key `point` as text at each row */
	int y2;              /* 2-D: on the panel's second (right) axis, autoscaled apart */
	int arrows;          /* 3-D: each segment an arrow from its first row to its second */
	int mirror;          /* 1 + the series this one is the baseline of; 0: none.  2-D: drawn
	                      * after it in its colour, dashed, on its axis; contour: its lines at
	                      * the same levels, in its colour, dashed, unlabelled; 3-D: the rows
	                      * of its element at baseline_x_mm, baseline_y_mm, baseline_z_mm */
};

/* The least and largest finite value of series s in rows (*lo > *hi:
 * none); each widens what *lo and *hi already hold. */
void plot_series_range(const struct plot_series *s, const struct rec *rows, double *lo, double *hi);

/* the views of a 3-D chart (plot geometry view=) */
enum plot_view { PLOT_VIEW_3D, PLOT_VIEW_FRONT, PLOT_VIEW_SIDE, PLOT_VIEW_TOP, PLOT_NVIEWS };

struct plot_spec {
	char name[32];                          /* roll, springs, ... (window title) */
	char title[200];
	const char *x;                          /* 2-D: row key of the abscissa */
	char xlabel[96];
	int npanels;
	char ylabel[PLOT_MAXPANELS][96];
	int nseries;
	struct plot_series series[PLOT_MAXSERIES];
	char note[160];                         /* an extra key line in panel 0 */
	int three_d;
	enum plot_view view;                    /* 3-D: from where it is seen */
	int contour;                            /* contour lines over the grid of x and y (ylabel[0]) */
	const char *y;                          /* contour: row key of the ordinate */
	int title_cols;                         /* the title broken into rows this wide (0: one) */
	int key_below;                          /* the key under the plot, not beside it (a narrow text chart,
	                                         * or a chart of long key entries) */
	int text_rows;                          /* a chart in the terminal: its rows, for tics that fit (0: none) */
	char y2label[PLOT_MAXPANELS][96];       /* 2-D: the label of a panel's second axis ("": none) */
	int from_zero[PLOT_MAXPANELS];          /* 2-D: the panel's first axis from 0 (sizes compare by eye) */
	double xmark;                           /* 2-D: a vertical line at this abscissa (xmark_label[0]: none) */
	char xmark_label[96];                   /* its text, at its top */
	int nvlines;                            /* 2-D: vertical lines named in the key (a nominal value) */
	struct plot_vline {
		double x;
		char title[96];                 /* its key entry */
		int dashed;
		const char *colour;             /* "#000000" */
	} vline[2];
	int title_pt;                           /* the title's font size, points (0: the terminal's font) */
	double page_margin;                     /* a margin of this share of the width and height about the
	                                         * chart (0: none: gnuplot's own, at the image's edges) */
	double page_h_pt;                       /* with page_margin: the page's height, points (the title's room) */
};

enum plot_dest {
	PLOT_AUTO,      /* a window if one can open, else the terminal */
	PLOT_WINDOW,    /* qt, wxt or x11 (persist) */
	PLOT_TERMINAL,  /* sixel where the terminal supports it, else dumb */
	PLOT_FILE       /* by extension: .png .svg .pdf */
};

enum plot_format { PLOT_NOFORMAT, PLOT_PNG, PLOT_SVG, PLOT_PDF };

struct plot_target {
	enum plot_dest dest;
	const char *file;      /* PLOT_FILE */
	int width, height;     /* pixels (characters on the terminal); 0: default */
	int term_cols, term_rows; /* a terminal chart's size when none is given (the dashboard's
	                           * panel); 0: the terminal's */
	volatile sig_atomic_t *interrupted; /* set by Ctrl-C (the session's flag): gnuplot is stopped; or NULL */
};

struct plot_done {
	char terminal[32];     /* the gnuplot terminal that drew it */
	const char *dest;      /* "file", "window" or "terminal" */
	int width, height;
	char *text;            /* the terminal chart (dumb text or sixel), heap; or NULL */
	char instead[200];     /* why a window became a chart in the terminal, or "" */
	int no_gnuplot;        /* plot_draw failed because gnuplot is not on PATH */
};

/* The format of a file name by its extension (case-insensitive). */
enum plot_format plot_file_format(const char *path);
extern const char *const plot_format_names[]; /* "", "png", "svg", "pdf" */

/* The gnuplot script of the chart without its terminal lines (heap). */
char *plot_script(const struct plot_spec *spec, const struct rec *rows);

/* Draw the chart with the gnuplot found on PATH.  Fails with a message when
 * gnuplot is missing, cannot be started, closes its input or exits with an
 * error (its message quoted, without the command's name: the caller's);
 * SIGPIPE is ignored while writing.  A Ctrl-C (t->interrupted set) while
 * gnuplot reads or draws stops it (killed) and fails with KS_EINTR, a
 * file's chart left as it was.  done->text must be freed by the caller. */
enum ks_status plot_draw(const struct plot_spec *spec, const struct rec *rows,
		const struct plot_target *t, struct plot_done *done, struct ks_err *err);

/* Write rows as CSV: a header of the row keys, then one line per row,
 * numbers with 10 significant digits.  Written by file_write_named as
 * FILE_CSV: only to a name that ends in .csv, never over keep (the file of
 * the vehicle loaded) or a file kinestat did not write; anew and renamed
 * into place (a symbolic link's target, keeping its mode); a character
 * device or a FIFO (/dev/stdout) is written as it is; anything else that
 * is not a regular file is refused (the message names the file, not the
 * command). */
enum ks_status plot_csv(const struct rec *rows, const char *path, const char *keep, struct ks_err *err);

#endif
