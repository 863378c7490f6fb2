/* linalg.c - null spaces and small solves through LAPACKE. */
#include "linalg.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

int la_nullspace(const double *A, int m, int n, double rtol, double *null, double *sv)
{
	double a[64], s[8], u[64], vt[64], superb[8];
	int k = m < n ? m : n, rank = 0;
	if (m > 8 || n > 8 || m < 1 || n < 1)
		return -1;
	memcpy(a, A, (size_t)(m * n) * sizeof(double));
	if (LAPACKE_dgesvd(LAPACK_ROW_MAJOR, 'N', 'A', m, n, a, n, s, u, m, vt, n, superb) != 0)
		return -1;
	for (int i = 0; i < k; i++)
		if (s[i] > rtol * s[0])
			rank++;
	if (sv)
		memcpy(sv, s, (size_t)k * sizeof(double));
	if (null)
		memcpy(null, vt + rank * n, (size_t)((n - rank) * n) * sizeof(double));
	return rank;
}

int la_solve(const double *A, int n, double *b, double rcond_min)
{
	double a[64], anorm = 0, rcond = 0;
	lapack_int ipiv[8];
	if (n > 8 || n < 1)
		return -1;
	memcpy(a, A, (size_t)(n * n) * sizeof(double));
	for (int j = 0; j < n; j++) { /* 1-norm */
		double c = 0;
		for (int i = 0; i < n; i++)
			c += fabs(a[i * n + j]);
		if (c > anorm)
			anorm = c;
	}
	if (LAPACKE_dgetrf(LAPACK_ROW_MAJOR, n, n, a, n, ipiv) != 0)
		return -1;
	if (rcond_min > 0) {
		if (LAPACKE_dgecon(LAPACK_ROW_MAJOR, '1', n, a, n, anorm, &rcond) != 0 || rcond < rcond_min)
			return -1;
	}
	if (LAPACKE_dgetrs(LAPACK_ROW_MAJOR, 'N', n, 1, a, n, ipiv, b, 1) != 0)
		return -1;
	return 0;
}
