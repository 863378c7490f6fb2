/* sweep_harness.h - the items 0 .. n-1 of a sweep or a study (sweep ay and
 * the AY charts, sweep POINT, sens, mc, doe) on several threads, for a
 * command of the session: par_run (parallel.h) with each thread's own
 * cornering buffer, the progress and Ctrl-C through the session from the
 * calling thread, and the end of the progress.
 *
 * The job computes item i from the session's vehicle (read only: a job
 * changes a copy of its own) into the caller's arrays at i, so the results
 * are in item order whatever the threads; after a Ctrl-C the finished
 * prefix is what the command keeps. */
#ifndef KS_SWEEP_HARNESS_H
#define KS_SWEEP_HARNESS_H

#include "session.h"

#include <stddef.h>

struct harness {
	struct session *s;
	int n;              /* items */
	int nthreads;       /* threads asked (cut to 1 .. PAR_MAXTHREADS and n) */
	int chunk;          /* items a thread takes at once; 0: par_run's choice */
	int scratch;        /* each thread gets a cornering buffer (else work is NULL) */
	/* item i on thread worker (0 .. threads-1), work its buffer */
	void (*job)(void *ctx, int i, int worker, struct cornering *work);
	void *ctx;
	/* the progress's words into buf: prefix the items 0 .. prefix-1 all
	 * finished, done the count finished in all (of n) */
	void (*what)(void *what_ctx, int prefix, int done, char *buf, size_t len);
	void *what_ctx;     /* NULL: ctx */
	int stopped;        /* out: Ctrl-C stopped the run */
};

/* Runs the items; the finished prefix (n unless Ctrl-C stopped the run),
 * or -1 with err (KS_ENOMEM: "cannot start a thread", "out of memory")
 * when nothing ran. */
int harness_run(struct harness *h, struct ks_err *err);

#endif
