/* model.c - the live model and its undo/redo stacks. */
#include "model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void model_init(struct model *m)
{
	memset(m, 0, sizeof *m);
}

void model_free(struct model *m)
{
	free(m->undo);
	free(m->redo);
	memset(m, 0, sizeof *m);
}

static int push(struct model_snapshot **st, int *n, int *cap, const struct model *m, const char *what)
{
	if (*n == *cap) {
		int nc = *cap ? *cap * 2 : 16;
		if (nc > MODEL_HISTORY_STEPS)
			nc = MODEL_HISTORY_STEPS;
		if (nc <= *n)
			return -1;
		struct model_snapshot *p = realloc(*st, (size_t)nc * sizeof **st);
		if (!p)
			return -1;
		*st = p;
		*cap = nc;
	}
	(*st)[*n].veh = m->veh;
	memcpy((*st)[*n].path, m->path, sizeof m->path);
	snprintf((*st)[*n].what, sizeof (*st)[*n].what, "%s", what);
	(*n)++;
	return 0;
}

enum ks_status model_commit(struct model *m, const struct vehicle *next, const char *what, struct ks_err *err)
{
	enum ks_status st = veh_validate(next, err);
	int drop = 0;
	if (st)
		return st;
	/* the redo steps go with the change: the history full, its oldest
	 * quarter goes too (one move for many changes) */
	if (m->loaded && m->nundo + 1 > MODEL_HISTORY_STEPS) {
		drop = MODEL_HISTORY_STEPS / 4;
		memmove(m->undo, m->undo + drop, (size_t)(m->nundo - drop) * sizeof *m->undo);
		m->nundo -= drop;
	}
	if (m->loaded && push(&m->undo, &m->nundo, &m->capundo, m, what))
		return ks_fail(err, KS_ENOMEM, "out of memory for the undo history");
	m->dropped = drop;
	free(m->redo);
	m->redo = NULL;
	m->nredo = m->capredo = 0;
	m->veh = *next;
	m->loaded = 1;
	return KS_OK;
}

static int move(struct model *m, struct model_snapshot *from, int *nfrom, struct model_snapshot **to,
		int *nto, int *capto, char *what, size_t n)
{
	struct model_snapshot s;
	if (*nfrom == 0)
		return -1;
	s = from[*nfrom - 1];
	if (push(to, nto, capto, m, s.what))
		return -1;
	(*nfrom)--;
	m->veh = s.veh;
	memcpy(m->path, s.path, sizeof m->path);
	if (what)
		snprintf(what, n, "%s", s.what);
	return 0;
}

int model_undo(struct model *m, char *what, size_t n)
{
	return move(m, m->undo, &m->nundo, &m->redo, &m->nredo, &m->capredo, what, n);
}

int model_redo(struct model *m, char *what, size_t n)
{
	return move(m, m->redo, &m->nredo, &m->undo, &m->nundo, &m->capundo, what, n);
}

const char *model_dropped_note(const struct model *m, char *buf, size_t n)
{
	if (!m->dropped)
		return NULL;
	snprintf(buf, n, "full: the oldest %d changes were dropped (it holds %d, %u MiB)", m->dropped,
		MODEL_HISTORY_STEPS, MODEL_HISTORY_BYTES >> 20);
	return buf;
}

int model_target(const char *name, int corners[2])
{
	for (int t = 0; t < KS_NTARGETS; t++) {
		if (strcmp(name, ks_target_names[t]))
			continue;
		if (t < KS_NAXLES) {
			corners[0] = 2 * t;
			corners[1] = 2 * t + 1;
			return 2;
		}
		corners[0] = t - KS_NAXLES;
		return 1;
	}
	return 0;
}

enum ks_status model_set_point(const struct vehicle *v, const char *target, const char *point,
		const double xyz[3], struct vehicle *out, struct ks_err *err)
{
	int cs[2], n = model_target(target, cs);
	struct vehicle next = *v;
	enum ks_status st;
	if (!n)
		return ks_fail(err, KS_EINPUT, "set %s.%s: unknown axle or corner '%s' (front, rear, FL, FR, RL, RR)",
			target, point, target);
	for (int j = 0; j < 3; j++)
		if (!isfinite(xyz[j]))
			return ks_fail(err, KS_EINPUT, "set %s.%s: coordinate %c is not a finite number", target, point, "xyz"[j]);
	for (int k = 0; k < n; k++) {
		struct corner *c = &next.corner[cs[k]];
		int idx = susp_point_index(c->kind, point);
		if (idx < 0) {
			const struct susp_layout *L = susp_layout(c->kind);
			char names[256] = "";
			for (int i = 0; i < L->npts; i++) {
				strncat(names, i ? ", " : "", sizeof names - strlen(names) - 1);
				strncat(names, L->pt[i], sizeof names - strlen(names) - 1);
			}
			return ks_fail(err, KS_EINPUT, "set %s.%s: unknown hardpoint '%s' (a %s has %s)", target, point,
				point, L->title, names);
		}
		memcpy(c->pt[idx], xyz, sizeof(vec3));
		/* the right side of an axle is the mirror of the left */
		if (n == 2 && (cs[k] & 1))
			c->pt[idx][1] = -xyz[1];
	}
	st = veh_validate(&next, err);
	if (st) {
		ks_err_prefix(err, "set %s.%s", target, point);
		return st;
	}
	*out = next;
	return KS_OK;
}
