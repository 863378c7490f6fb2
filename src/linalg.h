/* linalg.h - the LAPACKE calls of the core: null space with rank, small
 * square solves.  Matrices are row-major. */
#ifndef KS_LINALG_H
#define KS_LINALG_H

/* Null space of the m x n matrix A (m <= n <= 8) by SVD.  The numerical
 * rank counts singular values above rtol times the largest.  The n - rank
 * null vectors are written as rows of `null` (n - rank rows of n), and the
 * singular values (min(m,n) of them) to sv if not NULL.  Returns the rank,
 * or -1 if LAPACK failed. */
int la_nullspace(const double *A, int m, int n, double rtol, double *null, double *sv);

/* Solve the n x n system A x = b (n <= 8) in place of b.  Returns 0, or -1
 * if A is singular to working precision or rcond < rcond_min. */
int la_solve(const double *A, int n, double *b, double rcond_min);

/* The same for a symmetric positive (semi-)definite A by Cholesky (no
 * condition estimate: cheaper).  -1 if A is not positive definite or the
 * factor's diagonal spans more than 1/sqrt(rcond_min) (its square is a
 * lower bound of the condition number). */
int la_solve_spd(const double *A, int n, double *b, double rcond_min);
/* The same by Gaussian elimination with partial pivoting in plain C, for
 * the 6 x 6 systems of closures and twists, where LAPACK's call overhead
 * and its condition estimate cost more than the solve.  Returns 0, or -1
 * when a pivot falls below pivot_min times the largest |entry| of A. */
int la_solve_small(const double *A, int n, double *b, double pivot_min);

#endif
