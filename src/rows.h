/* rows.h - rows of results over a range, shared by the charts (cmd_plot.c)
 * and the sweeps (cmd_sweep.c): the steps of a range, the options of a
 * range command, the pace of its progress reports, and the chart record
 * whose `rows` the charts draw and export writes. */
#ifndef KS_ROWS_H
#define KS_ROWS_H

#include "commands.h"

#define ROWS_MAXSTEPS 10001 /* rows of one range at most */
#define ROWS_DEFAULT_AY 3.0 /* m/s^2: the AY of a point sweep without ay= or a corner */

/* A chart record: its name, title, the row key of the abscissa and its label. */
struct rec *rows_chart(const char *name, const char *title, const char *x, const char *xlabel);
/* A labelled number in a row. */
struct rec *rows_num(struct rec *row, const char *key, double v, const char *unit, const char *label);

/* The count of the values FROM, FROM + STEP, ... up to TO (included when it
 * is hit), at most ROWS_MAXSTEPS; the message names cmd. */
enum ks_status rows_steps(const char *cmd, double from, double to, double step, int *n, struct ks_err *err);
/* FROM + i STEP, rid of the last bits of rounding (0.1 * 3 = 0.3). */
double rows_step_value(double from, double step, int i);

/* options of a range command: ay=A model=M corner; the rest are positional words */
struct rows_opts {
	double ay;
	int have_ay;
	enum load_model model;
	int equilibrium;
	int npos;
	char *pos[8];
};

enum ks_status rows_options(const char *cmd, const char *usage, int argc, char **argv,
		struct rows_opts *o, struct ks_err *err);

/* Progress of a long run: shown once it has taken 0.3 s, then every 0.05 s,
 * and closed with "done". */
struct rows_pace {
	struct session *s;
	double next;  /* monotonic seconds of the next update */
	int shown;
};

void rows_pace_start(struct rows_pace *p, struct session *s);
void rows_pace_step(struct rows_pace *p, double fraction, const char *fmt, double x)
	__attribute__((format(printf, 3, 0)));   /* FMT formats the one double X */
void rows_pace_done(struct rows_pace *p);

/* Cornering equilibrium at AY0, AY0 + STEP, ... AY1: one row each with the
 * roll and pitch, and with full also the heave and the strut forces. */
enum ks_status rows_ay(struct session *s, const char *cmd, double a0, double a1, double step,
		enum load_model model, int full, struct rec *rows, struct ks_err *err);

#endif
