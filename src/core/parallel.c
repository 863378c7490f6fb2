/* parallel.c - a study's items on POSIX threads (see parallel.h). */
#include "parallel.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct pool {
	const struct par_run *r;
	int chunk, nchunks;
	pthread_mutex_t mu;
	pthread_cond_t cv;
	int next;          /* the next chunk to take */
	int stop;          /* the caller stopped the run */
	int finished;      /* chunks finished */
	int running;       /* threads still working */
	unsigned char *done; /* per chunk */
};

struct worker {
	struct pool *p;
	int id;
};

static int chunk_end(const struct pool *p, int c)
{
	int e = (c + 1) * p->chunk;
	return e < p->r->n ? e : p->r->n;
}

static void *work(void *arg)
{
	struct worker *w = arg;
	struct pool *p = w->p;
	for (;;) {
		int c;
		pthread_mutex_lock(&p->mu);
		c = p->stop || p->next >= p->nchunks ? -1 : p->next++;
		pthread_mutex_unlock(&p->mu);
		if (c < 0)
			break;
		for (int i = c * p->chunk; i < chunk_end(p, c); i++)
			p->r->job(p->r->ctx, i, w->id);
		pthread_mutex_lock(&p->mu);
		p->done[c] = 1;
		p->finished++;
		pthread_cond_signal(&p->cv);
		pthread_mutex_unlock(&p->mu);
	}
	pthread_mutex_lock(&p->mu);
	p->running--;
	pthread_cond_signal(&p->cv);
	pthread_mutex_unlock(&p->mu);
	return NULL;
}

static int prefix_of(const struct pool *p, int *pc)
{
	while (*pc < p->nchunks && p->done[*pc])
		(*pc)++;
	return *pc >= p->nchunks ? p->r->n : *pc * p->chunk;
}

static int done_items(const struct pool *p)
{
	int n = 0;
	for (int c = 0; c < p->nchunks; c++)
		if (p->done[c])
			n += chunk_end(p, c) - c * p->chunk;
	return n;
}

int par_run(const struct par_run *r)
{
	struct pool p;
	pthread_t tid[PAR_MAXTHREADS];
	struct worker w[PAR_MAXTHREADS];
	int nt = r->nthreads < 1 ? 1 : r->nthreads > PAR_MAXTHREADS ? PAR_MAXTHREADS : r->nthreads;
	int started = 0, pc = 0, prefix = 0, seen = -1;

	if (r->n <= 0)
		return 0;
	memset(&p, 0, sizeof p);
	p.r = r;
	/* chunks small enough for an even share and a lively progress, large
	 * enough that taking one costs nothing beside its solves */
	p.chunk = r->chunk > 0 ? r->chunk : r->n / (nt * 64) > 0 ? r->n / (nt * 64) : 1;
	if (p.chunk > 256 && r->chunk <= 0)
		p.chunk = 256;
	p.nchunks = (r->n + p.chunk - 1) / p.chunk;
	if (nt > p.nchunks)
		nt = p.nchunks;
	if (nt == 1) {
		for (int c = 0; c < p.nchunks; c++) {
			int e = chunk_end(&p, c);
			for (int i = c * p.chunk; i < e; i++)
				r->job(r->ctx, i, 0);
			if (r->poll && r->poll(r->poll_ctx, e, e) && e < r->n)
				return e;
		}
		return r->n;
	}
	if (!(p.done = calloc((size_t)p.nchunks, 1)))
		return -1;
	pthread_mutex_init(&p.mu, NULL);
	pthread_cond_init(&p.cv, NULL);
	pthread_mutex_lock(&p.mu);
	for (int t = 0; t < nt; t++) {
		w[t].p = &p;
		w[t].id = t;
		if (pthread_create(&tid[t], NULL, work, &w[t]))
			break;
		started++;
		p.running++;
	}
	if (!started) {
		pthread_mutex_unlock(&p.mu);
		pthread_mutex_destroy(&p.mu);
		pthread_cond_destroy(&p.cv);
		free(p.done);
		return -1;
	}
	while (p.running > 0) {
		if (p.finished == seen)
			pthread_cond_wait(&p.cv, &p.mu);
		if (p.finished != seen) {
			int done;
			seen = p.finished;
			prefix = prefix_of(&p, &pc);
			done = done_items(&p);
			pthread_mutex_unlock(&p.mu);
			if (r->poll && r->poll(r->poll_ctx, prefix, done)) {
				pthread_mutex_lock(&p.mu);
				p.stop = 1;
			} else {
				pthread_mutex_lock(&p.mu);
			}
		}
	}
	prefix = prefix_of(&p, &pc);
	pthread_mutex_unlock(&p.mu);
	for (int t = 0; t < started; t++)
		pthread_join(tid[t], NULL);
	pthread_mutex_destroy(&p.mu);
	pthread_cond_destroy(&p.cv);
	free(p.done);
	return prefix;
}

int par_online(void)
{
	long n = sysconf(_SC_NPROCESSORS_ONLN);
	return n < 1 ? 1 : n > PAR_MAXTHREADS ? PAR_MAXTHREADS : (int)n;
}

void par_shard(long n, int k, int nshards, long *first, long *last)
{
	/* contiguous, in order, sizes differing by one at most */
	*first = (long)((long long)n * (k - 1) / nshards);
	*last = (long)((long long)n * k / nshards);
}
