/* box_sample.h - reproducible points of a strut box and the gradient of
 * eq. 36 at them, for the optimiser's tests (unit_opt.c, unit_spring_arm.c). */
#ifndef KS_BOX_SAMPLE_H
#define KS_BOX_SAMPLE_H

#include "optimize.h"

#include <math.h>
#include <string.h>

/* a reproducible number in [0, 1) */
static inline double rnd(unsigned *seed)
{
	*seed = *seed * 1103515245u + 12345u;
	return ((*seed >> 8) & 0xffffff) / (double)0x1000000;
}

/* a reproducible point (N1, N3) of the box */
static inline void box_point(const struct strut_box *b, unsigned *seed, double x[6])
{
	for (int j = 0; j < 2; j++)
		for (int a = 0; a < 3; a++)
			x[3 * j + a] = b->lo[j][a] + rnd(seed) * (b->hi[j][a] - b->lo[j][a]);
}

/* The analytic gradient of K against central differences (h = 1e-3 mm)
 * at n points of the box: the count of components off by more than
 * 1e-7 + 1e-6 |difference|, and the largest |analytic - difference|. */
static inline int kgrad_check(const struct opt_kfun *f, const struct strut_box *b, unsigned seed, int n,
		double *worst)
{
	int bad = 0;
	*worst = 0;
	for (int i = 0; i < n; i++) {
		double x[6], g[6];
		box_point(b, &seed, x);
		opt_kfun_eval(f, x, x + 3, g, NULL);
		for (int j = 0; j < 6; j++) {
			double xp[6], xm[6], h = 1e-3, fd;
			memcpy(xp, x, sizeof xp);
			memcpy(xm, x, sizeof xm);
			xp[j] += h;
			xm[j] -= h;
			fd = (opt_kfun_eval(f, xp, xp + 3, NULL, NULL) - opt_kfun_eval(f, xm, xm + 3, NULL, NULL)) / (2 * h);
			bad += !(fabs(g[j] - fd) <= 1e-7 + 1e-6 * fabs(fd));
			*worst = fmax(*worst, fabs(g[j] - fd));
		}
	}
	return bad;
}

#endif
