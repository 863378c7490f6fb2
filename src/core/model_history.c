/* model_history.c - the live model and its undo/redo stacks. */
#include "model_history.h"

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
	(*st)[*n].gen = m->gen;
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
	m->gen = ++m->ngens;
	return KS_OK;
}

void model_mark_saved(struct model *m)
{
	m->saved = m->gen;
}

int model_modified(const struct model *m)
{
	return m->loaded && m->gen != m->saved;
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
	m->gen = s.gen;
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
