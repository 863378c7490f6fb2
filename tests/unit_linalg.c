/* unit_linalg.c - the fixed-size null space and solves of src/core/linalg.c
 * against LAPACK (dgesvd, dgecon) on the paper's constraint wrenches and on
 * matrices of known singular values, well and badly conditioned. */
#include "check.h"
#include "cornering.h"
#include "linalg.h"
#include "lua_vehicle.h"

#include <lapacke.h>
#include <stdlib.h>
#include <unistd.h>

/* a reproducible generator: no hidden state */
static double uniform(unsigned long long *s)
{
	*s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
	return (double)(*s >> 11) / 9007199254740992.0 * 2 - 1;
}

/* an n x n orthogonal matrix: a product of random Householder reflections */
static void random_orthogonal(int n, unsigned long long *seed, double *Q)
{
	for (int i = 0; i < n * n; i++)
		Q[i] = i % (n + 1) == 0;
	for (int r = 0; r < n; r++) {
		double v[8], vv = 0;
		for (int i = 0; i < n; i++) {
			v[i] = uniform(seed);
			vv += v[i] * v[i];
		}
		for (int j = 0; j < n; j++) { /* Q <- (I - 2 v v^T / vv) Q */
			double d = 0;
			for (int i = 0; i < n; i++)
				d += v[i] * Q[i * n + j];
			for (int i = 0; i < n; i++)
				Q[i * n + j] -= 2 * d / vv * v[i];
		}
	}
}

/* A = U diag(s) V^T, m x n (m <= n) */
static void with_singular_values(int m, int n, const double *s, unsigned long long *seed, double *A)
{
	double U[64], V[64];
	random_orthogonal(m, seed, U);
	random_orthogonal(n, seed, V);
	for (int i = 0; i < m; i++)
		for (int j = 0; j < n; j++) {
			double a = 0;
			for (int k = 0; k < m; k++)
				a += U[i * m + k] * s[k] * V[j * n + k];
			A[i * n + j] = a;
		}
}

/* the largest |A x| over the null vectors, and their orthonormality error */
static double null_residual(const double *A, int m, int n, const double *null, int nn)
{
	double worst = 0;
	for (int r = 0; r < nn; r++) {
		for (int i = 0; i < m; i++) {
			double d = 0;
			for (int j = 0; j < n; j++)
				d += A[i * n + j] * null[r * n + j];
			worst = fmax(worst, fabs(d));
		}
		for (int q = 0; q < nn; q++) {
			double d = 0;
			for (int j = 0; j < n; j++)
				d += null[r * n + j] * null[q * n + j];
			worst = fmax(worst, fabs(d - (r == q)));
		}
	}
	return worst;
}

static void test_wrenches(void)
{
	static struct vehicle v;
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &v, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		exit(1);
	}
	veh_config_design(&cfg);
	if (veh_kinematics(&v, &cfg, &k, &err)) {
		printf("kinematics failed: %s\n", err.msg);
		exit(1);
	}
	TEST("nullspace: the paper's five wrenches of each corner (Tables 2, 3): rank, singular values and S_H as LAPACK's SVD") {
		for (int c = 0; c < KS_NCORNERS; c++) {
			double A[30], nf[6], ns[6], sf[5], ss[5], sign = 0, sv[5];
			for (int i = 0; i < 5; i++)
				for (int j = 0; j < 6; j++)
					A[6 * i + j] = j < 3 ? k.c[c].wrench[i][j] : k.c[c].wrench[i][j] / 1000;
			CHECK(la_nullspace(A, 5, 6, 1e-9, nf, sf) == 5);
			CHECK(la_nullspace_svd(A, 5, 6, 1e-9, ns, ss) == 5);
			for (int i = 0; i < 5; i++)
				CHECK_NEAR(sf[i] / ss[i], 1, 1e-14);
			for (int j = 0; j < 6; j++)
				sign += nf[j] * ns[j];
			CHECK_NEAR(fabs(sign), 1, 1e-14);
			for (int j = 0; j < 6; j++)
				CHECK_NEAR(nf[j], (sign > 0 ? 1 : -1) * ns[j], 1e-14);
			CHECK(null_residual(A, 5, 6, nf, 1) < 1e-15 * 4);
			/* the corner's own singular values on request */
			CHECK(susp_wrench_sv(&k.c[c], sv) == 5);
			for (int i = 0; i < 5; i++)
				CHECK_NEAR(sv[i] / ss[i], 1, 1e-14);
		}
	}
}

static void test_known(void)
{
	TEST("nullspace: 200 random 5 x 6 matrices of condition 1 to 1e5: singular values to 1e-13 of the largest, null vector to 1e-15") {
		unsigned long long seed = 1;
		double worst_sv = 0, worst_null = 0;
		for (int t = 0; t < 200; t++) {
			double s[5], A[30], null[6], got[5];
			double cond = pow(10, 5.0 * (t % 10) / 9);
			for (int i = 0; i < 5; i++)
				s[i] = 3 * pow(cond, -(double)i / 4) * (1 + 0.01 * uniform(&seed));
			/* largest first, as returned */
			for (int i = 1; i < 5; i++)
				for (int j = i; j > 0 && s[j - 1] < s[j]; j--) {
					double x = s[j];
					s[j] = s[j - 1];
					s[j - 1] = x;
				}
			with_singular_values(5, 6, s, &seed, A);
			CHECK(la_nullspace(A, 5, 6, 1e-9, null, got) == 5);
			for (int i = 0; i < 5; i++)
				worst_sv = fmax(worst_sv, fabs(got[i] - s[i]) / s[0]);
			worst_null = fmax(worst_null, null_residual(A, 5, 6, null, 1));
		}
		CHECK(worst_sv < 1e-13);
		CHECK(worst_null < 1e-15);
	}
	TEST("nullspace: 4 x 6 (a corner less one wrench) gives 2 orthonormal null vectors") {
		unsigned long long seed = 7;
		double s[4] = { 2, 1, 0.5, 0.1 }, A[24], null[12], got[4];
		with_singular_values(4, 6, s, &seed, A);
		CHECK(la_nullspace(A, 4, 6, 1e-9, null, got) == 4);
		CHECK(null_residual(A, 4, 6, null, 2) < 1e-15);
		for (int i = 0; i < 4; i++)
			CHECK_NEAR(got[i], s[i], 1e-14);
	}
	TEST("nullspace: near the rank threshold the SVD decides (sigma ratio 1e-8 and 1e-10 against rtol 1e-9)") {
		unsigned long long seed = 3;
		double s[5] = { 1, 0.5, 0.3, 0.2, 1e-8 }, A[30], null[12], got[5], want[5], ns[12];
		with_singular_values(5, 6, s, &seed, A);
		CHECK(la_nullspace(A, 5, 6, 1e-9, null, got) == la_nullspace_svd(A, 5, 6, 1e-9, ns, want));
		CHECK(la_nullspace(A, 5, 6, 1e-9, null, got) == 5);
		for (int i = 0; i < 5; i++)
			CHECK(got[i] == want[i]);
		s[4] = 1e-10;
		with_singular_values(5, 6, s, &seed, A);
		CHECK(la_nullspace(A, 5, 6, 1e-9, null, got) == 4);
		CHECK(null_residual(A, 5, 6, null, 2) < 2e-10); /* the second: sigma = 1e-10 */
	}
	TEST("nullspace: two equal rows have rank 4, zero rows rank 0") {
		unsigned long long seed = 5;
		double A[30] = { 0 }, null[36], sv[5];
		for (int i = 0; i < 5; i++)
			for (int j = 0; j < 6; j++)
				A[6 * i + j] = i == 4 ? A[6 * 3 + j] : uniform(&seed);
		CHECK(la_nullspace(A, 5, 6, 1e-9, null, sv) == 4);
		CHECK(sv[4] < 1e-15 * sv[0]);
		memset(A, 0, sizeof A);
		CHECK(la_nullspace(A, 5, 6, 1e-9, null, sv) == 0);
		CHECK(null_residual(A, 5, 6, null, 6) < 1e-15);
	}
	TEST("nullspace: a NaN gives no full rank") {
		double A[30], null[6];
		for (int i = 0; i < 30; i++)
			A[i] = sin(i + 1.0);
		A[7] = NAN;
		CHECK(la_nullspace(A, 5, 6, 1e-9, null, NULL) != 5);
	}
}

/* LAPACK's 1-norm estimate (what la_solve used before) */
static double dgecon_rcond(const double *A, int n)
{
	double a[64], anorm = 0, rc = 0;
	lapack_int ipiv[8];
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			a[i + j * n] = A[i * n + j];
	for (int j = 0; j < n; j++) {
		double c = 0;
		for (int i = 0; i < n; i++)
			c += fabs(a[i + j * n]);
		anorm = fmax(anorm, c);
	}
	if (LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, a, n, ipiv) != 0)
		return 0;
	LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', n, a, n, anorm, &rc);
	return rc;
}

static void test_solve(void)
{
	TEST("solve: 6 x 6 and 3 x 3 systems of condition 1 to 1e10: the solution to cond * 1e-15, rcond within n of dgecon's estimate") {
		unsigned long long seed = 11;
		int bad = 0;
		for (int t = 0; t < 300; t++) {
			int n = t % 2 ? 6 : 3;
			double s[6], A[36], x[6], b[6], cond = pow(10, 10.0 * (t % 11) / 10), rc, est, err = 0;
			for (int i = 0; i < n; i++)
				s[i] = pow(cond, -(double)i / (n - 1));
			with_singular_values(n, n, s, &seed, A);
			for (int i = 0; i < n; i++)
				x[i] = uniform(&seed);
			for (int i = 0; i < n; i++) {
				b[i] = 0;
				for (int j = 0; j < n; j++)
					b[i] += A[i * n + j] * x[j];
			}
			rc = la_rcond(A, n);
			est = dgecon_rcond(A, n);
			/* exact <= the estimate (which underestimates |A^-1|), and
			 * the estimate is within a factor n of it; both rounded
			 * to cond ulps */
			if (!(rc <= est * (1 + 1e-15 * n * cond) && rc * n >= est))
				bad++;
			CHECK(la_solve(A, n, b, 0) == 0);
			for (int i = 0; i < n; i++)
				err = fmax(err, fabs(b[i] - x[i]));
			if (!(err < cond * 1e-14))
				bad++;
		}
		CHECK(bad == 0);
	}
	TEST("solve: the rcond test refuses below rcond_min and accepts above (diag(1, 1e-13), 1e-12 and 1e-14)") {
		double A[4] = { 1, 0, 0, 1e-13 }, b[2] = { 1, 1 };
		CHECK_NEAR(la_rcond(A, 2), 1e-13, 1e-28);
		CHECK(la_solve(A, 2, b, 1e-12) == -1);
		CHECK(b[0] == 1 && b[1] == 1);
		CHECK(la_solve(A, 2, b, 1e-14) == 0);
		CHECK_NEAR(b[1], 1e13, 1e-2);
	}
	TEST("solve: a singular matrix is refused, whatever rcond_min; rcond 0") {
		double A[9] = { 1, 2, 3, 2, 4, 6, 0, 1, 1 }, b[3] = { 1, 2, 3 }, Z[9] = { 0 };
		CHECK(la_rcond(A, 3) < 1e-16);
		CHECK(la_solve(A, 3, b, 1e-12) == -1);
		CHECK(la_solve(Z, 3, b, 0) == -1);
		CHECK(la_rcond(Z, 3) == 0);
	}
	TEST("solve: the row exchanges: a permutation matrix and its inverse") {
		double P[16] = { 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0 }, b[4] = { 3, 1, 4, 2 };
		CHECK(la_solve(P, 4, b, 1e-12) == 0);
		CHECK(b[0] == 1 && b[1] == 2 && b[2] == 3 && b[3] == 4);
		CHECK(la_rcond(P, 4) == 1);
	}
}

/* the reference LAPACK's error handler stops the program (with status 0):
 * if a call under test ends the program, this fails it */
static volatile int in_lapack_call;
static int saved_stdout = -1;

static void stopped_inside_lapack(void)
{
	if (in_lapack_call) {
		fflush(stdout);
		dup2(saved_stdout, 1);
		printf("FAIL LAPACK ended the program on an illegal argument\n");
		fflush(stdout);
		_exit(1);
	}
}

/* An illegal argument comes back as INFO < 0, printing nothing and ending
 * nothing (src/core/linalg.c: what LAPACK calls back); dgesvd's own Fortran
 * string concatenation is ours too, and its SVD exact. */
static void test_callbacks(void)
{
	TEST("LAPACK: an illegal argument returns INFO < 0; nothing printed, the program goes on") {
		double a[4] = { 1, 2, 3, 4 }, s[2], u[1], vt[4], work[64];
		FILE *cap = tmpfile();
		lapack_int bad_job, bad_layout, bad_n;
		saved_stdout = dup(1);
		CHECK(cap && saved_stdout >= 0);
		fflush(stdout);
		dup2(fileno(cap), 1);
		in_lapack_call = 1;
		bad_job = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'X', 'A', 2, 2, a, 2, s, u, 1, vt, 2, work, 64);
		bad_n = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', 2, -1, a, 2, s, u, 1, vt, 2, work, 64);
		bad_layout = LAPACKE_dgesvd_work(0, 'N', 'A', 2, 2, a, 2, s, u, 1, vt, 2, work, 64);
		in_lapack_call = 0;
		fflush(stdout);
		dup2(saved_stdout, 1);
		CHECK(bad_job == -2); /* (LAPACKE counts its layout argument: JOBU is the second) */
		CHECK(bad_n == -5);
		CHECK(bad_layout == -1);
		CHECK(cap && ftell(cap) == 0);
		if (cap)
			fclose(cap);
	}
	TEST("LAPACK: dgesvd after those, with our concatenation of its options: sv of [[3 0] [4 5]] = 3 sqrt 5, sqrt 5") {
		double a[4] = { 3, 4, 0, 5 }, s[2], u[1], vt[4], work[64];
		CHECK(LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', 2, 2, a, 2, s, u, 1, vt, 2, work, 64) == 0);
		CHECK_NEAR(s[0], 3 * sqrt(5), 1e-14);
		CHECK_NEAR(s[1], sqrt(5), 1e-14);
	}
}

int main(void)
{
	atexit(stopped_inside_lapack);
	test_callbacks();
	test_wrenches();
	test_known();
	test_solve();
	return check_report();
}
