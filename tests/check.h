/* check.h - a small C test runner with tolerance comparisons (after redis's
 * testhelp.h).  Each TEST prints one line; main() ends with check_report(). */
#ifndef KS_CHECK_H
#define KS_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_passed, check_failed, check_current_failed;
static const char *check_current;

#define TEST(name) \
	for (check_current = (name), check_current_failed = 0, check_begin(); check_current; \
	     check_end(), check_current = NULL)

static inline void check_begin(void) {}
static inline void check_end(void)
{
	if (check_current_failed) {
		check_failed++;
		printf("FAIL %s\n", check_current);
	} else {
		check_passed++;
		printf("ok   %s\n", check_current);
	}
}

#define CHECK(cond) do { if (!(cond)) { check_current_failed = 1; \
	printf("     %s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond); } } while (0)

#define CHECK_NEAR(got, want, tol) do { double g_ = (got), w_ = (want), t_ = (tol); \
	if (!(fabs(g_ - w_) <= t_)) { check_current_failed = 1; \
	printf("     %s:%d: %s = %.10g, want %.10g +- %g\n", __FILE__, __LINE__, #got, g_, w_, t_); } } while (0)

/* a vector against printed figures, each to the digits shown (half a unit
 * of the last digit) */
#define CHECK_VEC_DIGITS(got, want, n, tol) do { for (int k_ = 0; k_ < (n); k_++) \
	CHECK_NEAR((got)[k_], (want)[k_], (tol)); } while (0)

static inline int check_report(void)
{
	printf("%d passed, %d failed\n", check_passed, check_failed);
	return check_failed ? 1 : 0;
}

#endif
