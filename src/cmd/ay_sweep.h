/* ay_sweep.h - steady load cases against the accelerations: the rows of
 * sweep ay and sweep ax and of the load-case charts (plot gradient, loads,
 * pitch, gg, forces), on every core; and the current AY and AX of the commands
 * that take one. */
#ifndef KS_AY_SWEEP_H
#define KS_AY_SWEEP_H

#include "chart_record.h"

#define AY_DEFAULT 3.0 /* m/s^2: the current AY without ay= or a corner */
#define LCS_STEP 0.5   /* m/s^2: the step of a sweep or chart of accelerations that gives none */

/* The AY of a command's AY quantities (the "current AY"): its ay= (A_AY),
 * else the last corner's (a braking or traction case alone, AY 0 and AX
 * not, is no cornering), else AY_DEFAULT (sweep POINT, sens, mc, doe,
 * compare; their help texts say so). */
double ay_current(const struct session *s, const struct cmd_args *a);
/* The AX of a command's AX quantities (quantities.h: QTY_LONG): its ax=
 * (A_AX), else the last load case's when it had one (brake, accel, corner
 * AY ax=AX), else AX_DEFAULT, a firm braking. */
#define AX_DEFAULT -5.0 /* m/s^2 */
double ax_current(const struct session *s, const struct cmd_args *a);

/* The values of one acceleration (m/s^2): from, from + step, ... to
 * (range.h); a constant is the range (x, x, 1) of one value. */
struct acc_range {
	double from, to, step;
};

/* The columns of a row, in this order. */
enum {
	LCS_AX = 1,      /* ax: the longitudinal acceleration, m/s^2 */
	LCS_AY = 2,      /* ay: the lateral acceleration */
	LCS_ROLL = 4,    /* roll_deg */
	LCS_PITCH = 8,   /* pitch_deg */
	LCS_HEAVE = 16,  /* heave_mm */
	LCS_FORCES = 32, /* force_FL_N ...: the four strut forces */
	/* instead of the figures of the body: each axle's roll stiffness (the
	 * roll moment its wheels' load changes carry per degree of roll; at
	 * AY = 0, the design position's), its lateral load transfer and
	 * whether a wheel lifts off (roll_report.h) */
	LCS_LOADS = 64,
	/* the forces in the links of one corner (N, tension +: each link by its
	 * points, carrier point first, "N4-N51_N"; an arm that carries the
	 * spring has none) and in its spring ("spring_N", compression +), in
	 * the equilibrium (link_forces.h: lf_load_case) */
	LCS_LINKS = 128,
	/* load_FL_N ...: the four wheels' vertical loads, static + change (N,
	 * wheel_loads.h, as corner, brake and accel give them), and lift_off:
	 * whether a wheel's load has reached zero (its own with LCS_LOADS) */
	LCS_WHEELS = 256,
};

/* A sweep of a steady load case (cornering.h struct load_case) over a
 * grid of accelerations: each AX of ax (the outer) with each AY of ay. */
struct lc_sweep {
	struct load_case lc; /* every step's load case, but for its AX and AY */
	struct acc_range ax, ay;
	int columns;         /* LCS_...; LCS_AX and LCS_AY also say how a step is named */
	int corner;          /* LCS_LINKS: whose links */
	int nthreads;        /* threads to solve on; 0: the processors online */
};

/* The steps of w, at most RANGE_MAXSTEPS in all (a message names the
 * range or the grid at fault). */
enum ks_status lc_sweep_steps(const struct lc_sweep *w, int *n, struct ks_err *err);
/* Step i of w named by the accelerations its columns show: "AY = 3
 * m/s^2", "AX = -4 m/s^2", "AX = -4, AY = 3 m/s^2". */
void lc_sweep_where(const struct lc_sweep *w, int i, char *buf, size_t n);

/* A chart's title: what, then w's load case ("..., model linkage, brake
 * bias 0.6, traction's front share 0", and "with gravity"). */
void lc_sweep_title(const struct lc_sweep *w, const char *what, char *buf, size_t n);

/* The equilibrium at each step of w, one row each (the order of the
 * steps, whatever the threads).  A failing step ends the rows with a
 * message naming it ("at AY = ..."); the rows before it stay in rows.  A
 * Ctrl-C keeps the rows finished in order: with stopped NULL it fails
 * (KS_EINTR) saying how many steps were done; else it succeeds with
 * *stopped the count of rows kept (-1: not stopped). */
enum ks_status lc_sweep_rows(struct session *s, const struct lc_sweep *w, int *stopped, struct rec *rows,
		struct ks_err *err);

/* A sweep of the vehicle's own load case (corn_load_case) at AX = 0 over
 * AY0 .. AY1 by STEP (as corner AY model=M solves each), on every core:
 * the rows of sweep ay and the AY charts. */
void lc_sweep_ay(const struct vehicle *v, double ay0, double ay1, double step, enum load_model model,
		int columns, struct lc_sweep *w);

#endif
