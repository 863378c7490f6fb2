/* rotate_about.h - the tests' own turn of a point about a line (Rodrigues),
 * for closures written independently of the code under test. */
#ifndef KS_TEST_ROTATE_ABOUT_H
#define KS_TEST_ROTATE_ABOUT_H

#include "screw.h"

#include <math.h>

/* p turned by th about the line through A along the unit e (Rodrigues) */
static inline void rotate_about(const vec3 A, const vec3 e, double th, const vec3 p, vec3 out)
{
	vec3 d, x;
	double c = cos(th), s = sin(th), ed;
	v3_sub(p, A, d);
	ed = v3_dot(e, d);
	v3_cross(e, d, x);
	for (int i = 0; i < 3; i++)
		out[i] = A[i] + c * d[i] + s * x[i] + (1 - c) * ed * e[i];
}

#endif
