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

#endif
