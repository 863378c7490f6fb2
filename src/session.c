/* session.c - the state the commands share (see session.h). */
#include "session.h"
#include "commands.h"
#include "record.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void session_init(struct session *s)
{
	memset(s, 0, sizeof *s);
	model_init(&s->model);
}

void session_forget_baseline_runs(struct session *s)
{
	for (int i = 0; i < s->nbaseline_runs; i++)
		rec_free(s->baseline_runs[i].rec);
	s->nbaseline_runs = s->baseline_next = 0;
}

/* a and b name one file */
static int same_file(const char *a, const char *b)
{
	struct stat sa, sb;
	return *a && *b && stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void session_vehicle_replaced(struct session *s, const char *file, struct rec *r)
{
	char q[1400], note[1400];
	if (!s->baseline)
		return;
	if (same_file(file, s->baseline_file) || same_file(file, s->model.path)) {
		snprintf(note, sizeof note, "kept (%s): %s loaded again", s->baseline_what,
			same_file(file, s->baseline_file) ? "the file it was pinned on" : "the live model's file");
	} else {
		snprintf(q, sizeof q, "a baseline is pinned (%s): keep it to compare %s, another vehicle, against it? (y/n)",
			s->baseline_what, file);
		if (s->confirm && s->confirm(s, q)) {
			snprintf(note, sizeof note, "kept (%s), as asked: the changes are against another vehicle's design",
				s->baseline_what);
		} else {
			snprintf(note, sizeof note, "cleared: it was %s, another vehicle's design (%s pins this one's)",
				s->baseline_what, ks_commands[KC_BASELINE].name);
			session_set_baseline(s, NULL, NULL);
		}
	}
	rec_label(rec_str(r, "baseline", note), "baseline");
}

void session_free(struct session *s)
{
	session_forget_baseline_runs(s);
	free(s->cornering);
	rec_free(s->sweep);
	rec_free(s->mc);
	free(s->baseline);
	model_free(&s->model);
	memset(s, 0, sizeof *s);
}

int session_interrupted(const struct session *s)
{
	return s->interrupted && *s->interrupted;
}

void session_progress(struct session *s, double fraction, const char *what)
{
	if (s->progress)
		s->progress(s, fraction, what);
}

void session_model_changed(struct session *s)
{
	free(s->cornering);
	s->cornering = NULL;
}

enum ks_status session_commit(struct session *s, const struct vehicle *next, const char *what,
		struct ks_err *err)
{
	enum ks_status st = model_commit(&s->model, next, what, err);
	if (st == KS_OK)
		session_model_changed(s);
	return st;
}

int session_poll(struct session *s, int *stopped, double fraction, const char *what)
{
	if (session_interrupted(s)) {
		if (stopped)
			*stopped = 1;
		return 1;
	}
	session_progress(s, fraction, what);
	return 0;
}
