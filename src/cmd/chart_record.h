/* chart_record.h - chart records, what plot draws and export writes: a
 * title, the row key of the abscissa and its label, a few figures, and
 * `rows`, an array of objects of scalars.  A sweep's record is one too. */
#ifndef KS_CHART_RECORD_H
#define KS_CHART_RECORD_H

#include "commands.h"

/* A chart record: its name, title, the row key of the abscissa and its label. */
struct rec *chart_record(const char *name, const char *title, const char *x, const char *xlabel);
/* A labelled number in a row. */
struct rec *chart_num(struct rec *row, const char *key, double v, const char *unit, const char *label);

/* The note of a run that Ctrl-C stopped at "where" after done of n steps. */
void chart_stopped_note(struct rec *r, const char *where, long done, long n);

/* The chart records (cmd_geometry.c) of plot travel and plot
 * steer, the rows of travel and steer curve with the columns the QUANTITY
 * words name (default: camber, toe, roll centre; the steer angles and the
 * Ackermann); note (of n bytes) says where rows that stopped short end. */
enum ks_status chart_travel(struct session *s, const struct cmd_args *a, struct rec **out, char *note, size_t n,
		struct ks_err *err);
enum ks_status chart_steer(struct session *s, const struct cmd_args *a, struct rec **out, char *note, size_t n,
		struct ks_err *err);

/* A range whose step st failed (not interrupted) after rows
 * were made keeps them: the chart record gets "stopped" (where and why,
 * err's message) and complete = false, and 1 is returned (the command goes
 * on with the rows); 0 when st is no such failure. */
int chart_stopped(struct rec *chart, const struct rec *rows, enum ks_status st, const struct ks_err *err);

/* The baseline's curves beside the live model's: chart_baseline_session
 * is a copy of the session (heap, freed with free(); NULL without a
 * baseline) whose model is the baseline, for a chart's builder to make the
 * same chart of it; chart_merge_baseline then adds to each row of chart
 * the drawn columns of base's row of the same abscissa (and ordinate y, a
 * grid's) as
 * baseline_KEY (labelled "LABEL, baseline"; null where the baseline has
 * no such row), and the baseline's rows past the live model's last (its
 * columns null there), and says what the baseline is in "baseline". */
#define CHART_BASELINE_PREFIX "baseline_"
struct session *chart_baseline_session(const struct session *s);
/* A sweep's record kept in the session holds the baseline's sweep (its
 * rows, and baseline_gen: the baseline it was made of) as this member. */
#define CHART_BASELINE_SWEEP "baseline_sweep"
void chart_merge_baseline(struct rec *chart, const struct rec *base, const char *what);
/* The same for a picture (plot geometry): each row of chart gets the
 * coordinates of base's row of the same element, corner and point (the
 * k-th such for the k-th) as baseline_x_mm, baseline_y_mm, baseline_z_mm
 * (null where the baseline has none), and base's rows of no live one are
 * added, their live coordinates null. */
void chart_merge_points(struct rec *chart, const struct rec *base, const char *what);

#endif
