/* linalg.h - the small dense linear algebra of the core: null space with
 * rank, small square solves.  Matrices are row-major, at most 8 x 8.
 *
 * Fixed-size routes written out here (no allocation, no state: safe to
 * call from any number of threads); LAPACK (reference, linked statically)
 * only where a matrix is rank-deficient or close to it. */
#ifndef KS_LINALG_H
#define KS_LINALG_H

/* Null space of the m x n matrix A (m <= n <= 8).  The numerical rank
 * counts singular values above rtol times the largest.  The n - rank null
 * vectors are written as orthonormal rows of `null` (n - rank rows of n),
 * and the singular values (min(m,n) of them, largest first) to sv if not
 * NULL.  Returns the rank, or -1 if LAPACK failed.
 *
 * Route for 5 x 6 (a corner's five wrenches): a Householder QR of A^T,
 * A^T = Q R, gives the complement of A's row space exactly (backward
 * stable).  When
 * 1 / (|R|_F |R^-1|_F), a lower bound on sigma_min / sigma_max, exceeds
 * 1e3 rtol, the rank is m for certain, the SVD's verdict too; the singular
 * values, if asked for, then come from one-sided Jacobi on R (to a few
 * ulps).  Otherwise the whole answer (rank, singular values, null vectors)
 * is LAPACK's SVD (dgesvd), so the rank decision near the threshold is the
 * SVD's.  Other sizes: the SVD. */
int la_nullspace(const double *A, int m, int n, double rtol, double *null, double *sv);

/* The same through LAPACK's SVD always (dgesvd): the reference route. */
int la_nullspace_svd(const double *A, int m, int n, double rtol, double *null, double *sv);

/* Solve the n x n system A x = b (n <= 8) in place of b: LU with partial
 * pivoting (LAPACK's dgetrf order), then the two triangular solves.
 * Returns 0, or -1 if A is singular to working precision or its 1-norm
 * reciprocal condition number 1 / (|A|_1 |A^-1|_1) is below rcond_min
 * (computed exactly from the inverse, not estimated: never above LAPACK
 * dgecon's estimate, so at least as strict). */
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
/* The reciprocal condition number of la_solve's test, exactly; 0 for a
 * matrix singular to working precision. */
double la_rcond(const double *A, int n);

#endif
