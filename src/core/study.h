/* study.h - what sens, mc and doe share: hardpoint coordinates
 * to move, a vehicle with them moved, the random deviations of a Monte
 * Carlo sample, and the statistics of a column of results.
 *
 * A coordinate is one axis of one hardpoint on one corner, or on both
 * corners of an axle moved as mirrors (y -> -y: the right corner's y moves
 * the other way), as `set front.N3` moves them.  Deviations are in mm from
 * the vehicle's own coordinates.
 *
 * Random numbers come from a counter: the value for (seed, sample,
 * coordinate) is a hash of the three, never a stream's next number, so a
 * sample's deviations are the same whichever thread, shard or machine
 * computes it, and in whatever order.  Nothing here keeps state. */
#ifndef KS_STUDY_H
#define KS_STUDY_H

#include "vehicle.h"

#include <stdint.h>

struct study_coord {
	int corner[2], ncorners; /* one corner, or an axle's left and right (mirrored) */
	int pt;                  /* the point's index in the corners' layout */
	int axis;                /* 0 x, 1 y, 2 z */
	double tol;              /* mc: the tolerance, mm (3 sigma, or the half-width) */
};

/* The coordinate's name: "front.N3" and "z" (the point as the grammar
 * names it; names.h, the layout's paper name). */
const char *study_point_name(const struct vehicle *v, const struct study_coord *c, char *buf, size_t n);
/* A column key: "d_FL_N3_z_mm" (prefix "d_"), "front_N3_z_mm" (prefix ""). */
const char *study_coord_key(const struct vehicle *v, const struct study_coord *c, const char *prefix, char *buf,
		size_t n);

/* base with coordinate c[i] moved by delta[i] (mm) for i < n, into out; then
 * checked as a vehicle file is (veh_validate), the message naming the
 * corner and point.  out is written even on failure. */
enum ks_status study_apply(const struct vehicle *base, const struct study_coord *c, const double *delta, int n,
		struct vehicle *out, struct ks_err *err);
/* The same without the check (the caller solves next, which fails as
 * clearly on a broken linkage). */
void study_move(const struct vehicle *base, const struct study_coord *c, const double *delta, int n,
		struct vehicle *out);

/* ---- Monte Carlo deviations ------------------------------------------------- */

enum study_dist { STUDY_NORMAL, STUDY_UNIFORM };
/* A uniform number in (0, 1) for (seed, sample, coordinate): 53 bits. */
double study_uniform(uint64_t seed, uint64_t sample, uint64_t coord);
/* The deviation of a coordinate of tolerance tol (mm) in a sample: normal
 * with tol = 3 sigma, or uniform on [-tol, tol]; rounded to 1e-6 mm (so
 * that six decimals write it exactly). */
double study_deviation(enum study_dist d, double tol, uint64_t seed, uint64_t sample, uint64_t coord);
/* The inverse of the standard normal distribution function, p in (0, 1)
 * (relative error below 1.15e-9). */
double study_norminv(double p);

/* ---- statistics ----------------------------------------------------------------- */

struct study_stats {
	int n;                        /* finite values */
	double mean, sd;              /* sd with n - 1 (0 for n < 2) */
	double min, max;
	double p[5];                  /* percentiles 1, 5, 50, 95, 99 (linear between order statistics) */
};
extern const double study_pcts[5];
/* The statistics of x[0..n-1] (NaN: a failed sample, left out). */
void study_stats(const double *x, int n, struct study_stats *out);
/* Ranks 1..m of the finite x[i] (ties: their mean rank), NaN for the rest;
 * returns m.  scratch: n ints. */
int study_ranks(const double *x, int n, double *rank, int *scratch);
/* Spearman's rank correlation: the correlation of two rank columns over
 * the rows where both are finite; 0 when either is constant. */
double study_rank_corr(const double *ra, const double *rb, int n);

#endif
