/* bench_joints.c - vehicles whose rear corners are held by joints at the
 * body against the paper's vehicle: analyze 3.0 (whole vehicle, per call;
 * the target: within 2 us of the paper's) and corner 3.0 (the target:
 * within 20 % of the paper's), on the semi-trailing saloon
 * (vehicles/semi_trailing.lua, a revolute per rear corner) and on the saloon
 * with trailing arms and with three-link rears.  Prints figures; asserts
 * nothing about time. */
#include "bench_vehicle.h"
#include "lua_vehicle.h"

#include <stdlib.h>
#include <string.h>

/* the saloon's rear left replaced by corner c (the right its mirror) */
static int rear(const struct vehicle *from, const struct corner *c, struct vehicle *out)
{
	struct ks_err err;
	*out = *from;
	out->corner[KS_RL] = *c;
	susp_mirror(c, &out->corner[KS_RR]);
	if (veh_validate(out, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return -1;
	}
	return 0;
}

int main(void)
{
	static struct vehicle paper, semi, trail, three;
	struct ks_err err;
	struct corner c;
	char name[96];
	double mean, best;
	int it;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err) || vfile_load("vehicles/semi_trailing.lua", &semi, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	/* a trailing arm: the saloon's arm with its axis turned parallel to Y */
	c = semi.corner[KS_RL];
	c.kind = SUSP_TRAILING_ARM;
	v3_set(c.pt[4], c.pt[3][0], 200, c.pt[3][2]);
	if (rear(&semi, &c, &trail))
		return 1;
	/* a three-link: the ball joint at NA, an upper and a lower rod */
	memset(&c, 0, sizeof c);
	c = semi.corner[KS_RL];
	c.kind = SUSP_THREE_LINK;
	v3_set(c.pt[3], -900, 520, 300);
	v3_set(c.pt[4], -1300, 560, 420), v3_set(c.pt[5], -1300, 260, 440);
	v3_set(c.pt[6], -1320, 600, 160), v3_set(c.pt[7], -1330, 250, 180);
	v3_copy(semi.corner[KS_RL].pt[5], c.pt[8]), v3_copy(semi.corner[KS_RL].pt[6], c.pt[9]);
	v3_set(c.pt[1], -1290, 560, 180), v3_set(c.pt[2], -1300, 520, 470);
	if (rear(&semi, &c, &three))
		return 1;
	{
		const struct { const char *name; const struct vehicle *v; } row[] = {
			{ "the paper's vehicle", &paper }, { "semi-trailing rear", &semi }, { "trailing-arm rear", &trail },
			{ "three-link rear", &three } };
		for (int k = 0; k < 4; k++) {
			bench_analyze(row[k].v, &mean, &best);
			snprintf(name, sizeof name, "analyze 3.0, %s (per call)", row[k].name);
			bench_report(name, mean, "us", k ? "paper's + 2 us" : "5 us");
		}
		for (int k = 0; k < 4; k++) {
			mean = bench_corner(row[k].v, &it);
			snprintf(name, sizeof name, "corner 3.0 %s, %d iterations", row[k].name, it);
			bench_report(name, mean, "ms", k ? "paper's + 20 %" : "1 ms");
		}
	}
	return 0;
}
