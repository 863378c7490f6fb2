/* session.c - the state the commands share (see session.h). */
#include "session.h"
#include "record.h"

#include <signal.h>
#include <stdlib.h>
#include <string.h>

void session_init(struct session *s)
{
	memset(s, 0, sizeof *s);
	model_init(&s->model);
}

void session_free(struct session *s)
{
	free(s->cornering);
	rec_free(s->sweep);
	rec_free(s->mc);
	rec_free(s->opt);
	free(s->baseline);
	free(s->cleared);
	model_free(&s->model);
	memset(s, 0, sizeof *s);
}

int session_interrupted(const struct session *s)
{
	return s->interrupted && *s->interrupted;
}

void session_progress(struct session *s, double fraction, const char *what)
{
	if (!what)
		s->polls = 0; /* the end of a run */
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

static long interrupt_at;

void session_interrupt_at(long k)
{
	interrupt_at = k > 0 ? k : 0;
}

void session_test_poll(long n)
{
	if (interrupt_at && n == interrupt_at) {
		interrupt_at = 0;
		raise(SIGINT); /* the front end's handler has run when raise returns */
	}
}

int session_poll(struct session *s, int *stopped, double fraction, const char *what)
{
	session_test_poll(++s->polls);
	if (session_interrupted(s)) {
		if (stopped)
			*stopped = 1;
		return 1;
	}
	session_progress(s, fraction, what);
	return 0;
}
