/* rows.c - rows of results over a range (see rows.h). */
#include "rows.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define PROGRESS_AFTER 0.3
#define PROGRESS_EVERY 0.05

static const char *const force_key[KS_NCORNERS] = { "force_FL_N", "force_FR_N", "force_RL_N", "force_RR_N" };
static const char *const force_label[KS_NCORNERS] = { "strut force FL", "strut force FR",
	"strut force RL", "strut force RR" };

struct rec *rows_chart(const char *name, const char *title, const char *x, const char *xlabel)
{
	struct rec *r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, "chart", name), "chart");
	rec_label(rec_str(r, "title", title), "title");
	rec_label(rec_str(r, "x", x), "abscissa (row key)");
	rec_label(rec_str(r, "xlabel", xlabel), "abscissa");
	return r;
}

struct rec *rows_num(struct rec *row, const char *key, double v, const char *unit, const char *label)
{
	return rec_label(rec_num(row, key, v, unit), label);
}

/* The values FROM, FROM + STEP, ... up to TO (included when it is hit). */
enum ks_status rows_steps(const char *cmd, double from, double to, double step, int *n, struct ks_err *err)
{
	double span = (to - from) / step;
	if (step == 0)
		return ks_fail(err, KS_EINPUT, "%s: STEP must not be zero", cmd);
	if (!isfinite(to - from))
		return ks_fail(err, KS_EINPUT, "%s: the range from %g to %g is too large (TO - FROM overflows)",
			cmd, from, to);
	if (span < -1e-9)
		return ks_fail(err, KS_EINPUT, "%s: STEP %g goes away from %g to %g (give it the sign of TO - FROM)",
			cmd, step, from, to);
	if (!(span + 1 <= ROWS_MAXSTEPS)) { /* (also a span that overflows) */
		char count[40];
		if (span < 1e15)
			snprintf(count, sizeof count, "%.0f", floor(span + 1e-9) + 1);
		else
			snprintf(count, sizeof count, "more than 10^15");
		return ks_fail(err, KS_EINPUT, "%s: %s steps from %g to %g by %g; at most %d", cmd, count, from, to,
			step, ROWS_MAXSTEPS);
	}
	*n = (int)floor(span + 1e-9) + 1;
	return KS_OK;
}

/* FROM + i STEP, rid of the last bits of rounding (0.1 * 3 = 0.3) */
double rows_step_value(double from, double step, int i)
{
	char buf[40];
	snprintf(buf, sizeof buf, "%.12g", from + step * i);
	return strtod(buf, NULL);
}

enum ks_status rows_options(const char *cmd, const char *usage, int argc, char **argv,
		struct rows_opts *o, struct ks_err *err)
{
	enum ks_status st;
	memset(o, 0, sizeof *o);
	o->model = LOAD_PAPER;
	for (int i = 0; i < argc; i++) {
		if (!strncmp(argv[i], "ay=", 3)) {
			if ((st = arg_number(cmd, "ay= (m/s^2)", argv[i] + 3, &o->ay, err)))
				return st;
			o->have_ay = 1;
		} else if (!strncmp(argv[i], "model=", 6)) {
			if ((st = arg_model(cmd, argv[i] + 6, &o->model, err)))
				return st;
		} else if (!strcmp(argv[i], "corner")) {
			o->equilibrium = 1;
		} else if (o->npos < 8) {
			o->pos[o->npos++] = argv[i];
		} else {
			return ks_fail(err, KS_EINPUT, "%s", usage);
		}
	}
	return KS_OK;
}

static double rows_seconds(void)
{
	struct timespec ts;
	return clock_gettime(CLOCK_MONOTONIC, &ts) ? 0 : (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void rows_pace_start(struct rows_pace *p, struct session *s)
{
	*p = (struct rows_pace){ s, rows_seconds() + PROGRESS_AFTER, 0 };
}

void rows_pace_step(struct rows_pace *p, double fraction, const char *fmt, double x)
{
	char what[96];
	double t;
	if (!p->s->progress || (t = rows_seconds()) < p->next)
		return;
	snprintf(what, sizeof what, fmt, x);
	p->s->progress(p->s, fraction, what);
	p->next = t + PROGRESS_EVERY;
	p->shown = 1;
}

void rows_pace_done(struct rows_pace *p)
{
	if (p->shown && p->s->progress)
		p->s->progress(p->s, 1.0, "done");
}

/* Cornering equilibrium at AY0, AY0 + STEP, ... AY1: one row each with the
 * roll and pitch, and with full the heave and the strut forces. */
enum ks_status rows_ay(struct session *s, const char *cmd, double a0, double a1, double step,
		enum load_model model, int full, struct rec *rows, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	struct cornering *c;
	enum ks_status st = KS_OK;
	struct rows_pace pace;
	int n;
	if ((st = rows_steps(cmd, a0, a1, step, &n, err)))
		return st;
	if (!(c = malloc(sizeof *c)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	rows_pace_start(&pace, s);
	for (int i = 0; i < n; i++) {
		double ay = rows_step_value(a0, step, i);
		struct rec *row;
		if (session_interrupted(s)) {
			st = ks_fail(err, KS_EINTR, "%s: interrupted at AY = %g m/s^2 (%d of %d steps done); "
				"the model is unchanged", cmd, ay, i, n);
			break;
		}
		rows_pace_step(&pace, (double)i / n, "cornering at AY = %g m/s^2", ay);
		if ((st = corn_solve(v, ay, model, c, err))) {
			char at[48];
			snprintf(at, sizeof at, "AY = %g m/s^2", ay);
			if (strstr(err->msg, at)) /* the message names the AY already */
				ks_err_prefix(err, "%s", cmd);
			else
				ks_err_prefix(err, "%s: at %s", cmd, at);
			break;
		}
		if (!c->converged) {
			st = ks_fail(err, KS_ENOCONV, "%s: at AY = %g m/s^2 the cornering did not converge", cmd, ay);
			break;
		}
		row = rec_obj(rows, NULL);
		rows_num(row, "ay", ay, "m/s^2", "lateral acceleration AY");
		rows_num(row, "roll_deg", c->final.roll * DEG, "deg", "roll");
		rows_num(row, "pitch_deg", c->final.pitch * DEG, "deg", "pitch");
		if (full) {
			rows_num(row, "heave_mm", c->final.heave, "mm", "heave");
			for (int k = 0; k < KS_NCORNERS; k++)
				rows_num(row, force_key[k], c->final.force[k], "N", force_label[k]);
		}
	}
	rows_pace_done(&pace);
	free(c);
	return st;
}
