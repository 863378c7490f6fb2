/* ay_sweep.h - cornering equilibrium against lateral acceleration: the rows
 * of sweep ay and of the AY charts (plot roll, plot loads, ...), on every
 * core; and the current AY of the commands that take one. */
#ifndef KS_AY_SWEEP_H
#define KS_AY_SWEEP_H

#include "chart_record.h"

#define AY_DEFAULT 3.0 /* m/s^2: the current AY without ay= or a corner */

/* The AY of a command's AY quantities (the "current AY"): its ay= (A_AY),
 * else the last corner's, else AY_DEFAULT (sweep POINT, sens, mc, doe,
 * compare; their help texts say so). */
double ay_current(const struct session *s, const struct cmd_args *a);

/* Cornering equilibrium at AY0, AY0 + STEP, ... AY1: one row each with the
 * roll and pitch, and with full also the heave and the strut forces; with
 * full AY_SWEEP_LOADS instead of them each axle's roll stiffness (the roll
 * moment its wheels' load changes carry per degree of roll; at AY = 0, the
 * design position's), its lateral load transfer and whether a wheel
 * lifts off (roll_report.h).  A failing step ends the rows with a message
 * naming its AY ("at AY = ..."); the rows before it stay in rows. */
enum { AY_SWEEP_ROLL, AY_SWEEP_FULL, AY_SWEEP_LOADS };
enum ks_status ay_sweep_rows(struct session *s, double a0, double a1, double step, enum load_model model,
		int full, struct rec *rows, struct ks_err *err);
/* The same on nthreads threads (ay_sweep_rows: the processors online), the
 * rows in AY order.  A Ctrl-C keeps the rows finished in order: with
 * stopped NULL it fails (KS_EINTR) saying how many steps were done; else
 * it succeeds with *stopped the count of rows kept (-1: not stopped). */
enum ks_status ay_sweep_rows_n(struct session *s, double a0, double a1, double step, enum load_model model,
		int full, int nthreads, int *stopped, struct rec *rows, struct ks_err *err);

#endif
