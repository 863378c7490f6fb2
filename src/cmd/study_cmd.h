/* study_cmd.h - what the study commands share: sens (cmd_sens.c), mc
 * (cmd_mc.c), mc summary (cmd_mc_summary.c) and doe (cmd_doe.c).
 *
 * Every sample and variant is an exact solve of its own vehicle, on copies
 * of the model (the live model is left as it was), on every core
 * (parallel.h); item i's result is stored at i, so the rows come in item
 * order whatever the threads.  Progress and Ctrl-C go through the session
 * from the calling thread (sweep_harness.h). */
#ifndef KS_STUDY_CMD_H
#define KS_STUDY_CMD_H

#include "assemble.h"
#include "ay_sweep.h"
#include "quantities.h"
#include "study.h"

/* a study's coordinates at most: what mc's default list can hold with the
 * parts kept (each corner's points, their copies on the carrier, its link
 * lengths, a rocker's rod and its body mounts), so that no list is ever
 * cut short */
#define STUDY_MAXCOORDS (KS_NCORNERS * (2 * SUSP_MAXPTS * 3 + SUSP_NWRENCH + 1 + 3 * ASM_ROCKER_MOUNTS))

/* threads= (A_THREADS), else the processors online */
int study_threads(const struct cmd_args *a);
/* the quantities= list into q[*nq], or the default: roll, pitch, heave and
 * each K; a quantity given twice is refused */
enum ks_status study_quantities(struct session *s, const struct cmd_args *a, int *q, int *nq,
		struct ks_err *err);
/* whether one of the quantities q[0 .. nq-1] is of an AY (ay_current) */
int study_needs_ay(const int *q, int nq);
/* whether one of them is of an AX (ax_current: braking or traction) */
int study_needs_ax(const int *q, int nq);
/* A coordinate given twice (FL.N3.z twice, or front.N3.z and FL.N3.z: the
 * axle's coordinate moves its corners') would add its two offsets under
 * two labels of one value: refused, as "CMD: [WHERE: ]FL.N3[.z] is given
 * twice".  x is checked against c[0 .. n-1] (the same corner, point, and
 * axis unless whole: mc's points move all three); 0, or the status. */
enum ks_status study_coord_once(const struct cmd_args *a, const char *where, const struct vehicle *v,
		const struct study_coord *c, int n, const struct study_coord *x, int whole, struct ks_err *err);

/* the first failure of a run: the lowest item, with its message (workers
 * write it under their own slot; merged after the run) */
struct study_fail {
	long item;        /* -1: none */
	char msg[sizeof ((struct ks_err *)0)->msg];
};
void study_fail_note(struct study_fail *f, long item, const struct ks_err *e);
/* the lowest of the workers' first failures w[0 .. n-1] */
void study_fail_merge(struct study_fail *into, const struct study_fail *w, int n);

/* items 0 .. m-1 of a study on nt threads (chunk 0: par_run's choice),
 * each thread with its cornering buffer (sweep_harness.h), progress ("N of
 * M what") and Ctrl-C (*stopped) through the session; the finished prefix,
 * with the first failure of the workers' fail[0 .. nt-1] in *ff, or -1 and
 * err when no thread could start */
long study_run_items(struct session *s, const char *cmd, const char *what, long m, int nt, int chunk,
		void (*job)(void *, int, int, struct cornering *), void *ctx, struct study_fail *fail,
		struct study_fail *ff, int *stopped, struct ks_err *err);

/* an item ranked by the magnitude of d (study_rank_cmp: the largest first,
 * then the lower j) */
struct study_rank {
	int j;
	double d;
};
int study_rank_cmp(const void *a, const void *b);

/* a row of nq quantities that has none: its sample or variant failed (a
 * solved one may leave a quantity unknown, never all) */
int study_row_failed(const double *q, int nq);

/* the items [*first, *last) of n the session's shard (kinestat --shard)
 * computes: all without one */
void study_shard(const struct session *s, long n, long *first, long *last);
/* the shard and its items ("what") in the record, with a shard */
void study_rec_shard(struct rec *r, const struct session *s, long first, long last, const char *what);
/* The counts of a study's record, as mc and doe give them: the items
 * asked (key "samples" or "variants"), the shard, those done (solved +
 * failed: what the results are of; fewer after Ctrl-C), the first failure
 * among the done ones, and with stopped what the kept results are. */
struct study_counts {
	const char *noun;         /* "samples", "variants": the key of the items asked */
	const char *failed_label; /* the table's label of the failed count */
	const char *kept;         /* after Ctrl-C, what the results are: "the rows are the finished ones" */
	long asked, first, last, done, failed, of;   /* of: the items this run had to do */
	int stopped;
	const struct study_fail *ff;
};
void study_rec_counts(struct rec *r, const struct session *s, const struct study_counts *c);

#endif
