/* chart.h - chart records, what plot draws and export writes: a title, the
 * row key of the abscissa and its label, a few figures, and `rows`, an
 * array of objects of scalars.  A sweep's record is one too. */
#ifndef KS_CHART_H
#define KS_CHART_H

#include "commands.h"

#define CHART_DEFAULT_AY 3.0 /* m/s^2: the AY of a point sweep without ay= or a corner */

/* The AY of a command's AY quantities: its ay= (A_AY), else the last
 * corner's, else CHART_DEFAULT_AY (sweep POINT, sens, mc, doe, compare). */
double chart_ay(const struct session *s, const struct cmd_args *a);

/* A chart record: its name, title, the row key of the abscissa and its label. */
struct rec *chart_record(const char *name, const char *title, const char *x, const char *xlabel);
/* A labelled number in a row. */
struct rec *chart_num(struct rec *row, const char *key, double v, const char *unit, const char *label);

/* Cornering equilibrium at AY0, AY0 + STEP, ... AY1: one row each with the
 * roll and pitch, and with full also the heave and the strut forces; with
 * full CHART_AY_LOADS (issue 11) instead of them each axle's roll stiffness (the
 * roll moment its wheels' load changes carry per degree of roll; at AY = 0,
 * the design position's), its lateral load transfer and whether a wheel
 * lifts off (roll_report.h).  A failing step ends the rows with a message
 * naming its AY ("at AY = ..."); the rows before it stay in rows. */
enum { CHART_AY_ROLL, CHART_AY_FULL, CHART_AY_LOADS };
enum ks_status chart_ay_rows(struct session *s, double a0, double a1, double step, enum load_model model,
		int full, struct rec *rows, struct ks_err *err);
/* The same on nthreads threads (chart_ay_rows: the processors online), the
 * rows in AY order.  A Ctrl-C keeps the rows finished in order: with
 * stopped NULL it fails (KS_EINTR) saying how many steps were done; else
 * it succeeds with *stopped the count of rows kept (-1: not stopped). */
enum ks_status chart_ay_rows_n(struct session *s, double a0, double a1, double step, enum load_model model,
		int full, int nthreads, int *stopped, struct rec *rows, struct ks_err *err);
/* The note of a run that Ctrl-C stopped at "where" after done of n steps. */
void chart_stopped_note(struct rec *r, const char *where, long done, long n);

/* issue 10 (cmd_geometry.c): the chart records of plot travel and plot
 * steer, the rows of travel and steer curve with the columns the QUANTITY
 * words name (default: camber, toe, roll centre; the steer angles and the
 * Ackermann); note (of n bytes) says where rows that stopped short end. */
enum ks_status chart_travel(struct session *s, const struct cmd_args *a, struct rec **out, char *note, size_t n,
		struct ks_err *err);
enum ks_status chart_steer(struct session *s, const struct cmd_args *a, struct rec **out, char *note, size_t n,
		struct ks_err *err);

/* issue 14: a range whose step st failed (not interrupted) after rows
 * were made keeps them: the chart record gets "stopped" (where and why,
 * err's message) and complete = false, and 1 is returned (the command goes
 * on with the rows); 0 when st is no such failure. */
int chart_stopped(struct rec *chart, const struct rec *rows, enum ks_status st, const struct ks_err *err);

#endif
