/* parallel.h - items 0 .. n-1 of a study on several POSIX threads, with
 * the results in item order whatever the thread count, so that a study's
 * rows and figures are the same on one thread or many.
 *
 * Each item is independent: job(ctx, i, worker) computes item i into the
 * caller's arrays (worker 0 .. nthreads-1 names the thread's own scratch).
 * The calling thread runs no item when nthreads > 1: it waits for chunks to
 * finish and calls poll(poll_ctx, prefix, done) after each, from the calling
 * thread only (so that progress and Ctrl-C go through the session there):
 * prefix is the count of items 0 .. prefix-1 all finished, done the count
 * finished in all; a nonzero return stops the run (no new chunk starts,
 * the running ones finish).  With nthreads 1 everything runs on the
 * calling thread, poll after each chunk.  Nothing is kept between runs. */
#ifndef KS_PARALLEL_H
#define KS_PARALLEL_H

#define PAR_MAXTHREADS 256

struct par_run {
	int n;              /* items */
	int nthreads;       /* 1 .. PAR_MAXTHREADS (more are cut to n) */
	int chunk;          /* items a thread takes at once; 0: chosen here */
	void (*job)(void *ctx, int i, int worker);
	void *ctx;
	int (*poll)(void *poll_ctx, int prefix, int done); /* may be NULL */
	void *poll_ctx;
};

/* Runs the items; returns the finished prefix (n unless poll stopped it),
 * or -1 when no thread could be started (then nothing ran). */
int par_run(const struct par_run *r);
/* The processors online (at least 1). */
int par_online(void);
/* The share of shard k (1 .. nshards) of n items: [*first, *last). */
void par_shard(long n, int k, int nshards, long *first, long *last);

#endif
