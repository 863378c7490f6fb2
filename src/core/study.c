/* study.c - coordinates, deviations and statistics of the studies (see
 * study.h). */
#include "study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *study_point_name(const struct vehicle *v, const struct study_coord *c, char *buf, size_t n)
{
	const struct susp_layout *L = susp_layout(v->corner[c->corner[0]].kind);
	const char *who = c->ncorners == 2 ? ks_axle_names[ks_axle_of(c->corner[0])] : ks_corner_names[c->corner[0]];
	snprintf(buf, n, "%s.%s", who, L->pt[c->pt]);
	return buf;
}

const char *study_coord_key(const struct vehicle *v, const struct study_coord *c, const char *prefix, char *buf,
		size_t n)
{
	const struct susp_layout *L = susp_layout(v->corner[c->corner[0]].kind);
	const char *who = c->ncorners == 2 ? ks_axle_names[ks_axle_of(c->corner[0])] : ks_corner_names[c->corner[0]];
	snprintf(buf, n, "%s%s_%s_%c_mm", prefix, who, L->pt[c->pt], 'x' + c->axis);
	return buf;
}

void study_move(const struct vehicle *base, const struct study_coord *c, const double *delta, int n,
		struct vehicle *out)
{
	if (out != base)
		*out = *base;
	for (int i = 0; i < n; i++)
		for (int k = 0; k < c[i].ncorners; k++) {
			struct corner *cn = &out->corner[c[i].corner[k]];
			/* the right corner of a mirrored pair moves the other way in y */
			double d = c[i].ncorners == 2 && k == 1 && c[i].axis == 1 ? -delta[i] : delta[i];
			cn->pt[c[i].pt][c[i].axis] += d;
			if (susp_layout(cn->kind)->optional[c[i].pt])
				cn->given |= 1u << c[i].pt;
		}
}

enum ks_status study_apply(const struct vehicle *base, const struct study_coord *c, const double *delta, int n,
		struct vehicle *out, struct ks_err *err)
{
	study_move(base, c, delta, n, out);
	return veh_validate(out, err);
}

/* ---- deviations ------------------------------------------------------------------ */

/* splitmix64's finaliser: a bijection of 64 bits that mixes them well */
static uint64_t mix(uint64_t z)
{
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

double study_uniform(uint64_t seed, uint64_t sample, uint64_t coord)
{
	uint64_t h = mix(seed + 0x9e3779b97f4a7c15ull);
	h = mix(h ^ (sample * 0xd1b54a32d192ed03ull + 0x632be59bd9b4e019ull));
	h = mix(h ^ (coord * 0x8cb92ba72f3d8dd7ull + 0x2545f4914f6cdd1dull));
	return ((double)(h >> 11) + 0.5) / 9007199254740992.0; /* (k + 1/2) / 2^53: never 0 or 1 */
}

/* Acklam's rational approximation: relative error below 1.15e-9, far
 * below the 1e-6 mm to which a deviation is rounded */
double study_norminv(double p)
{
	static const double a[] = { -3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
		1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00 };
	static const double b[] = { -5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
		6.680131188771972e+01, -1.328068155288572e+01 };
	static const double c[] = { -7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
		-2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00 };
	static const double d[] = { 7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
		3.754408661907416e+00 };
	double q, r;
	if (p < 0.02425) {
		q = sqrt(-2 * log(p));
		return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
			((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
	} else if (p > 1 - 0.02425) {
		q = sqrt(-2 * log(1 - p));
		return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
			((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
	} else {
		q = p - 0.5;
		r = q * q;
		return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
			(((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
	}
}

double study_deviation(enum study_dist dist, double tol, uint64_t seed, uint64_t sample, uint64_t coord)
{
	double u = study_uniform(seed, sample, coord), x;
	if (!(tol > 0))
		return 0;
	x = dist == STUDY_UNIFORM ? tol * (2 * u - 1) : tol / 3 * study_norminv(u);
	return round(x * 1e6) / 1e6;
}

/* ---- statistics ------------------------------------------------------------------- */

const double study_pcts[5] = { 1, 5, 50, 95, 99 };

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

void study_stats(const double *x, int n, struct study_stats *out)
{
	double *v = malloc((size_t)(n > 0 ? n : 1) * sizeof *v), s = 0, ss = 0;
	int m = 0, e = 0;
	memset(out, 0, sizeof *out);
	if (!v)
		abort();
	for (int i = 0; i < n; i++)
		if (isfinite(x[i]))
			v[m++] = x[i];
	out->n = m;
	if (m == 0) {
		free(v);
		return;
	}
	qsort(v, (size_t)m, sizeof *v, cmp_double);
	/* values so large that their differences or squares would overflow
	 * (near 1e308) are worked on scaled by a power of two, exactly, and
	 * scaled back: every statistic of finite values is finite */
	{
		double big = fmax(fabs(v[0]), fabs(v[m - 1]));
		if (big > 0x1p500) {
			frexp(big, &e);
			for (int i = 0; i < m; i++)
				v[i] = ldexp(v[i], -e);
		}
	}
	/* about the median: equal values give their value and sd 0 exactly */
	for (int i = 0; i < m; i++)
		s += v[i] - v[m / 2];
	out->mean = v[m / 2] + s / m;
	for (int i = 0; i < m; i++)
		ss += (v[i] - out->mean) * (v[i] - out->mean);
	out->sd = m > 1 ? sqrt(ss / (m - 1)) : 0;
	out->min = v[0];
	out->max = v[m - 1];
	for (int k = 0; k < 5; k++) {
		double h = (m - 1) * study_pcts[k] / 100;
		int lo = (int)floor(h);
		out->p[k] = lo + 1 < m ? v[lo] + (h - lo) * (v[lo + 1] - v[lo]) : v[m - 1];
	}
	if (e) {
		out->mean = ldexp(out->mean, e);
		out->sd = ldexp(out->sd, e);
		out->min = ldexp(out->min, e);
		out->max = ldexp(out->max, e);
		for (int k = 0; k < 5; k++)
			out->p[k] = ldexp(out->p[k], e);
	}
	free(v);
}

/* a merge sort of indices by key (stable, no global state: threads rank at once) */
static void sort_indices(int *idx, int *tmp, int n, const double *key)
{
	if (n < 2)
		return;
	if (n <= 16) {
		for (int i = 1; i < n; i++) {
			int v = idx[i], j = i;
			while (j > 0 && key[idx[j - 1]] > key[v]) {
				idx[j] = idx[j - 1];
				j--;
			}
			idx[j] = v;
		}
		return;
	}
	{
		int h = n / 2, i = 0, j = h, k = 0;
		sort_indices(idx, tmp, h, key);
		sort_indices(idx + h, tmp, n - h, key);
		while (i < h && j < n)
			tmp[k++] = key[idx[j]] < key[idx[i]] ? idx[j++] : idx[i++];
		while (i < h)
			tmp[k++] = idx[i++];
		while (j < n)
			tmp[k++] = idx[j++];
		memcpy(idx, tmp, (size_t)n * sizeof *idx);
	}
}

int study_ranks(const double *x, int n, double *rank, int *scratch)
{
	int m = 0, *tmp = malloc((size_t)(n > 0 ? n : 1) * sizeof *tmp);
	if (!tmp)
		abort();
	for (int i = 0; i < n; i++) {
		rank[i] = NAN;
		if (isfinite(x[i]))
			scratch[m++] = i;
	}
	sort_indices(scratch, tmp, m, x);
	free(tmp);
	for (int i = 0; i < m;) {
		int j = i;
		while (j + 1 < m && x[scratch[j + 1]] == x[scratch[i]])
			j++;
		for (int k = i; k <= j; k++)
			rank[scratch[k]] = (i + j) / 2.0 + 1;
		i = j + 1;
	}
	return m;
}

double study_rank_corr(const double *ra, const double *rb, int n)
{
	double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
	int m = 0;
	for (int i = 0; i < n; i++)
		if (isfinite(ra[i]) && isfinite(rb[i])) {
			sa += ra[i];
			sb += rb[i];
			m++;
		}
	if (m < 2)
		return 0;
	sa /= m;
	sb /= m;
	for (int i = 0; i < n; i++)
		if (isfinite(ra[i]) && isfinite(rb[i])) {
			double a = ra[i] - sa, b = rb[i] - sb;
			saa += a * a;
			sbb += b * b;
			sab += a * b;
		}
	if (!(saa > 0) || !(sbb > 0))
		return 0;
	return sab / sqrt(saa * sbb);
}
