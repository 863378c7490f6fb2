/* bench.h - timing helpers for the benchmarks (make bench).  Benchmarks
 * print figures and assert nothing about time. */
#ifndef KS_BENCH_H
#define KS_BENCH_H

#include <stdio.h>
#include <time.h>

static inline double bench_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* print "name: value unit (target: ...)" */
static inline void bench_report(const char *name, double value, const char *unit, const char *target)
{
	printf("%-48s %12.3f %-6s (target %s)\n", name, value, unit, target);
}

#endif
