/* linalg.c - null spaces and small solves: fixed-size routes written out,
 * LAPACK's SVD for the rank-deficient and nearly rank-deficient cases. */
#include "linalg.h"

#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <string.h>

#define LA_MAX 8
/* the fast route answers when its lower bound on sigma_min / sigma_max
 * exceeds the rank threshold by this factor; closer to it, the SVD decides */
#define LA_MARGIN 1e3
/* fixed sizes as constants: the compiler unrolls the loops (GCC told so;
 * clang as it sees fit: told so, it takes minutes over this file, and
 * with the sanitizers of make fuzz more).  Under AddressSanitizer (make
 * asan) neither: the same code, instrumented, took GCC half a minute to
 * unroll and inline for a build that is not for speed. */
#if defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define LA_INLINE static inline __attribute__((always_inline))
#define LA_PRAGMA(x) _Pragma(#x)
#else
#define LA_INLINE static inline
#endif
#if defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define LA_UNROLL LA_PRAGMA(GCC unroll 8)
#else
#define LA_UNROLL
#endif

int la_nullspace_svd(const double *A, int m, int n, double rtol, double *null, double *sv)
{
	/* column-major copies and a fixed workspace: no allocation per call */
	double a[64], s[8], u[1], vt[64], work[512];
	int k = m < n ? m : n, rank = 0;
	if (m > LA_MAX || n > LA_MAX || m < 1 || n < 1)
		return -1;
	for (int i = 0; i < m; i++)
		for (int j = 0; j < n; j++)
			a[i + j * m] = A[i * n + j];
	if (LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', m, n, a, m, s, u, 1, vt, n, work,
			(lapack_int)(sizeof work / sizeof work[0])) != 0)
		return -1;
	for (int i = 0; i < k; i++)
		if (s[i] > rtol * s[0])
			rank++;
	if (sv)
		memcpy(sv, s, (size_t)k * sizeof(double));
	/* the rows rank..n-1 of V^T (column-major: vt[r + c * n]) */
	if (null)
		for (int r = rank; r < n; r++)
			for (int c = 0; c < n; c++)
				null[(r - rank) * n + c] = vt[r + c * n];
	return rank;
}

/* Singular values of the m x m matrix whose columns are x[0..m-1]
 * (overwritten), largest first: one-sided Jacobi (Hestenes), rotating
 * pairs of columns until no rotation would change the column norms by
 * more than tol = m ulps relative.  The norms are then the singular
 * values to (m - 1) tol relative: a pair with cosine c and squared norms
 * d_p, d_q moves them by c^2 d_q / |d_p - d_q| (second order), or by at
 * most c (first order). */
static void jacobi_sv(double x[LA_MAX][LA_MAX], int m, double *sv)
{
	const double tol = m * DBL_EPSILON;
	double nrm[LA_MAX];
	for (int sweep = 0; sweep < 30; sweep++) {
		int rotated = 0;
		for (int p = 0; p < m; p++) {
			double s = 0;
			LA_UNROLL
			for (int i = 0; i < m; i++)
				s += x[p][i] * x[p][i];
			nrm[p] = s;
		}
		for (int p = 0; p < m - 1; p++)
			for (int q = p + 1; q < m; q++) {
				double g = 0, gg, np, zeta, t, c, s;
				LA_UNROLL
				for (int i = 0; i < m; i++)
					g += x[p][i] * x[q][i];
				/* skip a pair whose cosine c is below tol, or whose
				 * c^2 is below tol times the relative gap of its
				 * squared norms: the rotation would move the norms by
				 * less than tol relative (second order in c) */
				gg = g * g;
				np = nrm[p] * nrm[q];
				if (!(gg > tol * tol * np) ||
				    !(gg * (nrm[p] > nrm[q] ? nrm[p] : nrm[q]) > tol * np * fabs(nrm[p] - nrm[q])))
					continue;
				zeta = (nrm[q] - nrm[p]) / (2 * g);
				t = fabs(zeta) < 1e150 ? 1 / (fabs(zeta) + sqrt(1 + zeta * zeta)) : 0.5 / fabs(zeta);
				if (zeta < 0)
					t = -t;
				c = 1 / sqrt(1 + t * t);
				s = c * t;
				LA_UNROLL
				for (int i = 0; i < m; i++) {
					double xp = x[p][i], xq = x[q][i];
					x[p][i] = c * xp - s * xq;
					x[q][i] = s * xp + c * xq;
				}
				nrm[p] -= t * g;
				nrm[q] += t * g;
				rotated = 1;
			}
		if (!rotated)
			break;
	}
	for (int p = 0; p < m; p++) { /* the norms, sorted: insertion */
		double s = 0, v;
		int k;
		LA_UNROLL
		for (int i = 0; i < m; i++)
			s += x[p][i] * x[p][i];
		v = sqrt(s);
		for (k = p; k > 0 && sv[k - 1] < v; k--)
			sv[k] = sv[k - 1];
		sv[k] = v;
	}
}

/* Householder QR (with column pivoting if asked) of the n x m matrix whose
 * columns are q[0..m-1] (m <= n; overwritten): H_{m-1} .. H_0 (q P) = [R; 0], the
 * upper triangle R to r (rows), H_k = I - tau[k] v[k] v[k]^T with
 * v[k][k] = 1 and zeros above.  The column exchanges permute R's columns
 * only: singular values and the complement of the span do not change. */
LA_INLINE void householder_qr(double q[LA_MAX][LA_MAX], int m, int n, int pivot, double v[LA_MAX][LA_MAX],
		double tau[LA_MAX], double r[LA_MAX][LA_MAX])
{
	LA_UNROLL
	for (int k = 0; k < m; k++) {
		double best = -1, alpha, x0, nx;
		int piv = k;
		/* column pivoting: the largest remaining column next */
		for (int j = k; j < (pivot ? m : k + 1); j++) {
			double t = 0;
			LA_UNROLL
			for (int i = k; i < n; i++)
				t += q[j][i] * q[j][i];
			if (t > best) {
				best = t;
				piv = j;
			}
		}
		if (piv != k) {
			double t[LA_MAX];
			memcpy(t, q[k], sizeof t);
			memcpy(q[k], q[piv], sizeof t);
			memcpy(q[piv], t, sizeof t);
			LA_UNROLL
			for (int i = 0; i < k; i++) {
				double u = r[i][k];
				r[i][k] = r[i][piv];
				r[i][piv] = u;
			}
		}
		/* H_k maps q[k][k..n-1] to (alpha, 0, ..., 0) */
		x0 = q[k][k];
		nx = sqrt(best);
		alpha = x0 > 0 ? -nx : nx;
		LA_UNROLL
		for (int i = 0; i < k; i++)
			r[k][i] = v[k][i] = 0;
		v[k][k] = 1;
		tau[k] = 0;
		if (nx > 0) {
			double d = x0 - alpha, vv = 1;
			LA_UNROLL
			for (int i = k + 1; i < n; i++) {
				v[k][i] = q[k][i] / d;
				vv += v[k][i] * v[k][i];
			}
			tau[k] = 2 / vv;
		} else {
			LA_UNROLL
			for (int i = k + 1; i < n; i++)
				v[k][i] = 0;
			alpha = x0;
		}
		r[k][k] = alpha;
		/* (over whole columns: v[k] is zero above k, and constant
		 * bounds unroll) */
		LA_UNROLL
		for (int j = k + 1; j < m; j++) {
			double d = 0;
			LA_UNROLL
			for (int i = 0; i < n; i++)
				d += v[k][i] * q[j][i];
			d *= tau[k];
			LA_UNROLL
			for (int i = 0; i < n; i++)
				q[j][i] -= d * v[k][i];
			r[k][j] = q[j][k];
		}
	}
}

/* A lower bound on sigma_min / sigma_max of the m x m upper triangle R:
 * 1 / (|R|_F |R^-1|_F), at most m times below the truth; 0 when R is
 * singular or not finite. */
LA_INLINE double tri_rcond_bound(double r[LA_MAX][LA_MAX], int m)
{
	double d[LA_MAX], x[LA_MAX], fr = 0, fi = 0;
	LA_UNROLL
	for (int i = 0; i < m; i++) {
		d[i] = 1 / r[i][i];
		LA_UNROLL
		for (int j = i; j < m; j++)
			fr += r[i][j] * r[i][j];
	}
	/* R^-1 column by column: R x = e_j by back substitution */
	LA_UNROLL
	for (int j = 0; j < m; j++) {
		x[j] = d[j];
		fi += x[j] * x[j];
		LA_UNROLL
		for (int i = j - 1; i >= 0; i--) {
			double t = 0;
			LA_UNROLL
			for (int k = i + 1; k <= j; k++)
				t += r[i][k] * x[k];
			x[i] = -t * d[i];
			fi += x[i] * x[i];
		}
	}
	return fr > 0 && fi > 0 && isfinite(fr) && isfinite(fi) ? 1 / sqrt(fr * fi) : 0;
}

/* la_nullspace for m x n; inlined with constant sizes for the wrenches */
LA_INLINE int nullspace_qr(const double *A, int m, int n, double rtol, double *null, double *sv)
{
	double q[LA_MAX][LA_MAX], v[LA_MAX][LA_MAX], tau[LA_MAX], r[LA_MAX][LA_MAX];
	/* A^T P = Q R: the columns of A^T are the rows of A (pivoted only
	 * when Jacobi will want R's rows nearly orthogonal: the null space
	 * and the bound do not need it) */
	LA_UNROLL
	for (int j = 0; j < m; j++)
		memcpy(q[j], A + j * n, (size_t)n * sizeof(double));
	householder_qr(q, m, n, sv != NULL, v, tau, r);
	/* full rank for certain (the SVD's verdict too), or the SVD decides */
	if (!(tri_rcond_bound(r, m) > LA_MARGIN * rtol))
		return la_nullspace_svd(A, m, n, rtol, null, sv);
	if (sv) {
		/* R^T = Q2 R2 (one step of the QR algorithm on R R^T): the rows
		 * of R2 are nearly orthogonal, so that Jacobi on them (on the
		 * columns of R2^T) takes few sweeps; R2 has A's singular values */
		double v2[LA_MAX][LA_MAX], tau2[LA_MAX];
		LA_UNROLL
		for (int j = 0; j < m; j++)
			LA_UNROLL
			for (int i = 0; i < m; i++)
				q[j][i] = r[j][i];
		householder_qr(q, m, m, 1, v2, tau2, r);
		jacobi_sv(r, m, sv);
	}
	/* full rank: Q e_j, j = m..n-1, spans the complement of the row space */
	if (null)
		LA_UNROLL
		for (int j = m; j < n; j++) {
			double *e = null + (j - m) * n;
			memset(e, 0, (size_t)n * sizeof(double));
			e[j] = 1;
			LA_UNROLL
			for (int k = m - 1; k >= 0; k--) {
				double d = 0;
				LA_UNROLL
				for (int i = 0; i < n; i++)
					d += v[k][i] * e[i];
				d *= tau[k];
				LA_UNROLL
				for (int i = 0; i < n; i++)
					e[i] -= d * v[k][i];
			}
		}
	return m;
}

int la_nullspace(const double *A, int m, int n, double rtol, double *null, double *sv)
{
	/* a corner's five wrenches, the sizes as constants (unrolled loops);
	 * other sizes (the rank diagnosis of a failed corner) by the SVD */
	if (n == 6 && m == 5)
		return nullspace_qr(A, 5, 6, rtol, null, sv);
	return la_nullspace_svd(A, m, n, rtol, null, sv);
}

/* ---- square solves ------------------------------------------------------ */

/* LU with partial pivoting in place (row-major n x n), the row exchanges
 * in piv, the reciprocals of U's diagonal in d; -1 for a zero pivot. */
LA_INLINE int lu_factor(double a[LA_MAX][LA_MAX], int n, int piv[LA_MAX], double d[LA_MAX])
{
	LA_UNROLL
	for (int j = 0; j < n; j++) {
		int p = j;
		double big = fabs(a[j][j]), inv;
		LA_UNROLL
		for (int i = j + 1; i < n; i++)
			if (fabs(a[i][j]) > big) {
				big = fabs(a[i][j]);
				p = i;
			}
		piv[j] = p;
		if (!(big > 0))
			return -1;
		if (p != j)
			LA_UNROLL
			for (int k = 0; k < n; k++) {
				double t = a[j][k];
				a[j][k] = a[p][k];
				a[p][k] = t;
			}
		inv = d[j] = 1 / a[j][j];
		LA_UNROLL
		for (int i = j + 1; i < n; i++) {
			double l = a[i][j] *= inv;
			LA_UNROLL
			for (int k = j + 1; k < n; k++)
				a[i][k] -= l * a[j][k];
		}
	}
	return 0;
}

/* U x = x in place (d: the reciprocals of U's diagonal) */
LA_INLINE void upper_solve(double a[LA_MAX][LA_MAX], int n, const double d[LA_MAX], double *x)
{
	LA_UNROLL
	for (int i = n - 1; i >= 0; i--) {
		LA_UNROLL
		for (int k = i + 1; k < n; k++)
			x[i] -= a[i][k] * x[k];
		x[i] *= d[i];
	}
}

LA_INLINE void lu_solve(double a[LA_MAX][LA_MAX], int n, const int piv[LA_MAX], const double d[LA_MAX],
		double *x)
{
	LA_UNROLL
	for (int j = 0; j < n; j++)
		if (piv[j] != j) {
			double t = x[j];
			x[j] = x[piv[j]];
			x[piv[j]] = t;
		}
	LA_UNROLL
	for (int i = 1; i < n; i++)
		LA_UNROLL
		for (int k = 0; k < i; k++)
			x[i] -= a[i][k] * x[k];
	upper_solve(a, n, d, x);
}

/* 1 / (|A|_1 |A^-1|_1) from the factors; 0 if it is not finite.  A^-1 =
 * U^-1 L^-1 P, and P only permutes the columns: the largest column sum of
 * U^-1 L^-1 is |A^-1|_1. */
LA_INLINE double lu_rcond(double a[LA_MAX][LA_MAX], int n, const double d[LA_MAX], double anorm)
{
	double inorm = 0;
	LA_UNROLL
	for (int j = 0; j < n; j++) {
		/* L^-1 e_j is zero above j */
		double x[LA_MAX] = { 0 }, c = 0;
		x[j] = 1;
		LA_UNROLL
		for (int i = j + 1; i < n; i++) {
			double t = 0;
			LA_UNROLL
			for (int k = j; k < i; k++)
				t += a[i][k] * x[k];
			x[i] = -t;
		}
		upper_solve(a, n, d, x);
		LA_UNROLL
		for (int i = 0; i < n; i++)
			c += fabs(x[i]);
		if (!(c <= inorm))
			inorm = c;
	}
	return anorm > 0 && isfinite(inorm) && inorm > 0 ? 1 / (anorm * inorm) : 0;
}

/* An upper bound on |A^-1|_1 <= |U^-1|_1 |L^-1|_1 from the comparison
 * matrices (|T^-1| <= M(T)^-1 elementwise for a triangle T, M(T) with
 * |t_ii| on the diagonal and -|t_ij| off it): the largest entries of
 * M(U)^-T e and M(L)^-T e, one triangular solve each (Higham, Accuracy
 * and Stability of Numerical Algorithms, section 8.3). */
LA_INLINE double lu_inorm_bound(double a[LA_MAX][LA_MAX], int n, const double d[LA_MAX])
{
	double y[LA_MAX], z[LA_MAX], by = 0, bz = 0;
	LA_UNROLL
	for (int i = 0; i < n; i++) {
		double t = 1;
		LA_UNROLL
		for (int k = 0; k < i; k++)
			t += fabs(a[k][i]) * y[k];
		y[i] = t * fabs(d[i]);
		by = y[i] > by ? y[i] : by;
	}
	LA_UNROLL
	for (int i = n - 1; i >= 0; i--) {
		double t = 1;
		LA_UNROLL
		for (int k = i + 1; k < n; k++)
			t += fabs(a[k][i]) * z[k];
		z[i] = t;
		bz = t > bz ? t : bz;
	}
	return by * bz;
}

LA_INLINE int lu_load(const double *A, int n, double a[LA_MAX][LA_MAX], double *anorm)
{
	*anorm = 0;
	LA_UNROLL
	for (int i = 0; i < n; i++)
		memcpy(a[i], A + i * n, (size_t)n * sizeof(double));
	LA_UNROLL
	for (int j = 0; j < n; j++) { /* 1-norm: the largest column sum */
		double c = 0;
		LA_UNROLL
		for (int i = 0; i < n; i++)
			c += fabs(a[i][j]);
		if (!(c <= *anorm))
			*anorm = c;
	}
	return 0;
}

/* la_rcond (b NULL) and la_solve for one size */
LA_INLINE int solve_n(const double *A, int n, double *b, double rcond_min, double *rcond)
{
	double a[LA_MAX][LA_MAX], d[LA_MAX], anorm;
	int piv[LA_MAX] = { 0 };
	lu_load(A, n, a, &anorm);
	if (lu_factor(a, n, piv, d)) {
		if (rcond)
			*rcond = 0;
		return -1;
	}
	if (rcond)
		*rcond = lu_rcond(a, n, d, anorm);
	else if (rcond_min > 0 && !(1 / (anorm * lu_inorm_bound(a, n, d)) >= rcond_min) &&
		 !(lu_rcond(a, n, d, anorm) >= rcond_min))
		return -1; /* the exact test where the cheap bound cannot tell */
	if (b)
		lu_solve(a, n, piv, d, b);
	return 0;
}

static int solve_any(const double *A, int n, double *b, double rcond_min, double *rcond)
{
	if (n > LA_MAX || n < 1) {
		if (rcond)
			*rcond = 0;
		return -1;
	}
	/* the core's sizes as constants: unrolled loops */
	if (n == 6)
		return solve_n(A, 6, b, rcond_min, rcond);
	if (n == 3)
		return solve_n(A, 3, b, rcond_min, rcond);
	return solve_n(A, n, b, rcond_min, rcond);
}

double la_rcond(const double *A, int n)
{
	double rc = 0;
	solve_any(A, n, NULL, 0, &rc);
	return rc;
}

int la_solve(const double *A, int n, double *b, double rcond_min)
{
	return solve_any(A, n, b, rcond_min, NULL);
}

int la_solve_spd(const double *A, int n, double *b, double rcond_min)
{
	double a[64], lo = HUGE_VAL, hi = 0;
	if (n > 8 || n < 1)
		return -1;
	memcpy(a, A, (size_t)(n * n) * sizeof(double)); /* symmetric: either order */
	if (LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', n, a, n) != 0)
		return -1;
	for (int i = 0; i < n; i++) {
		lo = fmin(lo, a[i + i * n]);
		hi = fmax(hi, a[i + i * n]);
	}
	if (!(lo > 0) || !(lo * lo >= rcond_min * hi * hi))
		return -1;
	if (LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', n, 1, a, n, b, n) != 0)
		return -1;
	return 0;
}

int la_solve_small(const double *A, int n, double *b, double pivot_min)
{
	double a[64], big = 0;
	if (n > 8 || n < 1)
		return -1;
	memcpy(a, A, (size_t)(n * n) * sizeof(double));
	for (int i = 0; i < n * n; i++)
		big = fmax(big, fabs(a[i]));
	if (!(big > 0))
		return -1;
	for (int k = 0; k < n; k++) {
		int p = k;
		for (int i = k + 1; i < n; i++)
			if (fabs(a[i * n + k]) > fabs(a[p * n + k]))
				p = i;
		if (!(fabs(a[p * n + k]) > pivot_min * big))
			return -1;
		if (p != k) {
			double t;
			for (int j = k; j < n; j++) {
				t = a[k * n + j];
				a[k * n + j] = a[p * n + j];
				a[p * n + j] = t;
			}
			t = b[k];
			b[k] = b[p];
			b[p] = t;
		}
		for (int i = k + 1; i < n; i++) {
			double f = a[i * n + k] / a[k * n + k];
			for (int j = k + 1; j < n; j++)
				a[i * n + j] -= f * a[k * n + j];
			b[i] -= f * b[k];
		}
	}
	for (int k = n - 1; k >= 0; k--) {
		double x = b[k];
		for (int j = k + 1; j < n; j++)
			x -= a[k * n + j] * b[j];
		b[k] = x / a[k * n + k];
	}
	return 0;
}

/* ---- what LAPACK calls back -------------------------------------------- */

/* An illegal argument: the reference LAPACK reports it through XERBLA,
 * which prints and then stops the program; LAPACKE through LAPACKE_xerbla,
 * which prints.  Here neither does anything: the routine returns INFO < 0,
 * the LAPACKE call above returns it, and the caller fails with its own
 * message (the core never prints, and a bad call must not end the
 * workbench). */
void xerbla_(const char *srname, const int *info, size_t srname_len);
void LAPACKE_xerbla(const char *name, lapack_int info);

void xerbla_(const char *srname, const int *info, size_t srname_len)
{
	(void)srname, (void)info, (void)srname_len;
}

void LAPACKE_xerbla(const char *name, lapack_int info)
{
	(void)name, (void)info;
}

/* Fortran's concatenation, DEST = S1 // S2 padded with blanks to destlen
 * characters (GNU Fortran's calling convention: the lengths as size_t).
 * It is the only routine of the Fortran run-time library that the LAPACK
 * routines kinestat calls need (dgesvd joins its two one-letter job options
 * for ILAENV).  Defined here, it keeps that library out of the program: the
 * library's initialisation of its I/O units, at every start, cost a process
 * 16 page faults and a tenth of its time (man/guide/speed.md). */
void _gfortran_concat_string(size_t destlen, char *dest, size_t len1, const char *s1, size_t len2,
		const char *s2);

void _gfortran_concat_string(size_t destlen, char *dest, size_t len1, const char *s1, size_t len2,
		const char *s2)
{
	if (len1 >= destlen) {
		memcpy(dest, s1, destlen);
		return;
	}
	memcpy(dest, s1, len1);
	dest += len1;
	destlen -= len1;
	if (len2 >= destlen) {
		memcpy(dest, s2, destlen);
		return;
	}
	memcpy(dest, s2, len2);
	memset(dest + len2, ' ', destlen - len2);
}
