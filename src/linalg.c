/* linalg.c - null spaces and small solves through LAPACKE. */
#include "linalg.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

int la_nullspace(const double *A, int m, int n, double rtol, double *null, double *sv)
{
	/* column-major copies and a fixed workspace: no allocation per call */
	double a[64], s[8], u[1], vt[64], work[512];
	int k = m < n ? m : n, rank = 0;
	if (m > 8 || n > 8 || m < 1 || n < 1)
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

int la_solve(const double *A, int n, double *b, double rcond_min)
{
	double a[64], anorm = 0, rcond = 0, work[32];
	lapack_int ipiv[8], iwork[8];
	if (n > 8 || n < 1)
		return -1;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			a[i + j * n] = A[i * n + j];
	for (int j = 0; j < n; j++) { /* 1-norm */
		double c = 0;
		for (int i = 0; i < n; i++)
			c += fabs(a[i + j * n]);
		if (c > anorm)
			anorm = c;
	}
	if (LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, n, n, a, n, ipiv) != 0)
		return -1;
	if (rcond_min > 0) {
		if (LAPACKE_dgecon_work(LAPACK_COL_MAJOR, '1', n, a, n, anorm, &rcond, work, iwork) != 0 ||
		    !(rcond >= rcond_min))
			return -1;
	}
	if (LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, a, n, ipiv, b, n) != 0)
		return -1;
	return 0;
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
