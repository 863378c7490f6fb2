/* sweep_harness.c - a sweep's or a study's items on threads, for a command
 * of the session (see sweep_harness.h). */
#include "sweep_harness.h"
#include "parallel.h"

#include <stdlib.h>

struct run {
	struct harness *h;
	struct cornering *work;  /* per thread, or NULL */
};

static void run_job(void *ctx, int i, int worker)
{
	struct run *r = ctx;
	r->h->job(r->h->ctx, i, worker, r->work ? &r->work[worker] : NULL);
}

static int run_poll(void *ctx, int prefix, int done)
{
	struct harness *h = ctx;
	char what[96];
	h->what(h->what_ctx ? h->what_ctx : h->ctx, prefix, done, what, sizeof what);
	return session_poll(h->s, &h->stopped, h->n ? (double)done / h->n : 1, what);
}

int harness_run(struct harness *h, struct ks_err *err)
{
	/* a buffer per thread par_run may start: at most PAR_MAXTHREADS, and
	 * one item each at least */
	int nt = h->nthreads < 1 ? 1 : h->nthreads > PAR_MAXTHREADS ? PAR_MAXTHREADS : h->nthreads;
	struct run r = { h, NULL };
	struct par_run pr = { .n = h->n, .nthreads = h->nthreads, .chunk = h->chunk, .job = run_job, .ctx = &r,
		.poll = run_poll, .poll_ctx = h };
	int done;
	if (h->n > 0 && nt > h->n)
		nt = h->n;
	h->stopped = 0;
	if (h->scratch && !(r.work = calloc((size_t)nt, sizeof *r.work))) {
		ks_fail(err, KS_ENOMEM, "out of memory");
		return -1;
	}
	done = h->n > 0 ? par_run(&pr) : 0;
	session_progress(h->s, 1.0, NULL);
	free(r.work);
	if (done < 0)
		ks_fail(err, KS_ENOMEM, "cannot start a thread");
	return done;
}
