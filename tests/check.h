/* check.h - a small C test runner with tolerance comparisons (after redis's
 * testhelp.h).  Each TEST prints one line; main() ends with check_report().
 * A failed check anywhere fails the program: inside a TEST it fails that
 * TEST, outside any TEST it prints its own FAIL line and is counted too. */
#ifndef KS_CHECK_H
#define KS_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_passed, check_failed, check_current_failed, check_stray_failed;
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

/* a check failed: its TEST fails, or, outside any TEST, the program */
static inline void check_fail(void)
{
	if (check_current) {
		check_current_failed = 1;
	} else {
		check_stray_failed++;
		printf("FAIL a check outside any TEST\n");
	}
}

#define CHECK(cond) do { if (!(cond)) { check_fail(); \
	printf("     %s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond); } } while (0)

#define CHECK_NEAR(got, want, tol) do { double g_ = (got), w_ = (want), t_ = (tol); \
	if (!(fabs(g_ - w_) <= t_)) { check_fail(); \
	printf("     %s:%d: %s = %.10g, want %.10g +- %g\n", __FILE__, __LINE__, #got, g_, w_, t_); } } while (0)

/* a vector against printed figures, each to the digits shown (half a unit
 * of the last digit) */
#define CHECK_VEC_DIGITS(got, want, n, tol) do { for (int k_ = 0; k_ < (n); k_++) \
	CHECK_NEAR((got)[k_], (want)[k_], (tol)); } while (0)

/* "N passed, M failed" (M counts the failed TESTs and the failed checks
 * outside any TEST); nonzero when anything failed */
static inline int check_report(void)
{
	int failed = check_failed + check_stray_failed;
	if (check_stray_failed)
		printf("%d failed checks outside any TEST\n", check_stray_failed);
	printf("%d passed, %d failed\n", check_passed, failed);
	return failed ? 1 : 0;
}

#endif
