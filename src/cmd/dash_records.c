/* dash_records.c - the records the dashboard shows (see dash_records.h). */
#include "dash_records.h"
#include "commands.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* show TOPIC's record, through the command table (its words, no line to
 * split); NULL, and why in d->err, when it fails */
static struct rec *show(struct session *s, int topic, struct dash_records *d)
{
	char *argv[] = { (char *)ks_commands[KC_SHOW].name, (char *)ks_show_topics[topic], NULL };
	struct rec *r = NULL;
	struct ks_err err;
	if (cmd_execv(s, 2, argv, &r, &err)) {
		snprintf(d->err, sizeof d->err, "%s", err.msg);
		rec_free(r);
		return NULL;
	}
	return r;
}

/* analyze's record of v at ay, or NULL */
static struct rec *analyze_at(const struct vehicle *v, double ay)
{
	struct rec *r = NULL;
	struct ks_err err;
	if (rec_analyze(v, ay, &r, &err)) {
		rec_free(r);
		return NULL;
	}
	return r;
}

/* geometry's record of v (all four corners), or NULL */
static struct rec *geometry_of(const struct vehicle *v)
{
	struct rec *r = NULL;
	struct ks_err err;
	if (rec_geometry(v, -1, &r, &err)) {
		rec_free(r);
		return NULL;
	}
	return r;
}

/* the record of load case lc on v (as corner, brake or accel solves it) */
static struct rec *load_case_of(const struct vehicle *v, const struct load_case *lc)
{
	struct cornering *c = malloc(sizeof *c);
	struct ks_err err;
	struct rec *r = NULL;
	if (c && corn_solve_lc(v, lc, CORN_MAXITER, c, &err) == KS_OK)
		r = rec_cornering(v, c);
	free(c);
	return r;
}

static int same_case(const struct load_case *a, const struct load_case *b)
{
	return a->ay == b->ay && a->ax == b->ax && a->model == b->model && a->bias == b->bias &&
		a->drive_front == b->drive_front && a->brakes[KS_FRONT] == b->brakes[KS_FRONT] &&
		a->brakes[KS_REAR] == b->brakes[KS_REAR] && a->gravity == b->gravity;
}

static void forget_baseline(struct dash_records *d)
{
	rec_free(d->bgeo);
	rec_free(d->bana);
	rec_free(d->bcorn);
	d->bgeo = d->bana = d->bcorn = NULL;
	d->bkept = 0;
}

/* the live model's records */
static void forget_live(struct dash_records *d)
{
	rec_free(d->veh);
	rec_free(d->hp);
	rec_free(d->corners);
	rec_free(d->corn);
	rec_free(d->geo);
	rec_free(d->ana);
	rec_free(d->cmp);
	d->veh = d->hp = d->corners = d->corn = d->geo = d->ana = d->cmp = NULL;
}

void dash_records_free(struct dash_records *d)
{
	forget_live(d);
	forget_baseline(d);
}

/* the baseline's records at ay (and its solve of the last load case),
 * made again only when the baseline, ay or the load case (or whether there
 * is one) changed */
static void baseline_records(struct session *s, struct dash_records *d, double ay)
{
	int cornering = s->cornering != NULL;
	if (d->bkept && d->bgen == s->baseline_gen && d->bay == ay && d->bcornering == cornering &&
	    (!cornering || same_case(&d->blc, &s->cornering->lc)))
		return;
	forget_baseline(d);
	d->bgeo = geometry_of(s->baseline);
	d->bana = analyze_at(s->baseline, ay);
	if (cornering) {
		d->bcorn = load_case_of(s->baseline, &s->cornering->lc);
		d->blc = s->cornering->lc;
	}
	d->bkept = 1;
	d->bgen = s->baseline_gen;
	d->bay = ay;
	d->bcornering = cornering;
}

void dash_records_update(struct session *s, struct dash_records *d)
{
	double ay = s->cornering ? s->cornering->ay : 0.0;
	forget_live(d);
	d->err[0] = 0;
	if (!s->model.loaded) {
		forget_baseline(d);
		return;
	}
	d->veh = show(s, SHOW_VEHICLE, d);
	d->hp = show(s, SHOW_HARDPOINTS, d);
	d->corners = show(s, SHOW_CORNERS, d);
	if (s->cornering)
		d->corn = rec_cornering(&s->model.veh, s->cornering);
	d->geo = geometry_of(&s->model.veh);
	d->ana = analyze_at(&s->model.veh, ay);
	if (d->ana && !rec_get(d->ana, "axles")) { /* (only its elastic parts' keys are shown) */
		rec_free(d->ana);
		d->ana = NULL;
	}
	if (!s->baseline) {
		forget_baseline(d);
		return;
	}
	{ /* compare, through the command table (its default AY and model) */
		char *argv[] = { (char *)ks_commands[KC_COMPARE].name, NULL };
		struct ks_err err;
		if (cmd_execv(s, 1, argv, &d->cmp, &err)) {
			rec_free(d->cmp);
			d->cmp = NULL;
		}
	}
	baseline_records(s, d, ay);
}
