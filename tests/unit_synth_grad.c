/* unit_synth_grad.c - the synthesis's exact derivatives (synth_grad.h)
 * against central differences of positions computed here: every hardpoint
 * coordinate of a corner moved by +-h and +-2h (study_move), the moved
 * vehicle solved by qty_eval as the commands solve it, the derivative by
 * the fourth-order central difference; each exact derivative within 1e-6
 * of it, relative to the largest derivative of that quantity over the
 * coordinates.  On the paper's vehicle (double wishbone front, multi-link
 * rear: its kingpin the instant axis of the tie rod's steer), the
 * MacPherson front (a slider), the semi-trailing-arm rear (a revolute), the
 * pushrod car (rockers: K and ratio left to differences) and the paper's
 * front with the spring on the lower arm; axle points (both corners
 * mirrored), a corner's own points and two points moved together.  And
 * which quantities cannot depend on which coordinates. */
#include "check.h"
#include "lua_vehicle.h"
#include "quantities.h"
#include "synth_grad.h"

#include <stdlib.h>

#define H 0.01   /* mm */
#define REL 1e-6

static int compared; /* quantities compared with a non-zero derivative */

static const char *const corner_q[] = { "camber_gain", "bump_steer", "camber", "toe", "caster", "kpi", "scrub",
	"K", "ratio", "roll_steer", "roll_camber" };
#define NCQ (sizeof corner_q / sizeof corner_q[0])

/* the quantities of corner ci and its axle's roll centre */
static int quantities(int ci, int *idx)
{
	int n = 0;
	char name[48];
	for (size_t k = 0; k < NCQ; k++) {
		snprintf(name, sizeof name, "%s_%s", corner_q[k], ks_corner_names[ci]);
		if ((idx[n] = qty_find(name)) >= 0)
			n++;
		else
			printf("     no quantity %s\n", name);
	}
	idx[n++] = qty_find(ks_axle_of(ci) == KS_FRONT ? "rc_height_front" : "rc_height_rear");
	return n;
}

static double value_at(const struct vehicle *v, const struct study_coord *c, int nc, double d, int q)
{
	struct vehicle w;
	struct qty_case qc = { 0, 0, 0 };
	double delta[4] = { d, d, d, d }, x;
	struct ks_err err;
	study_move(v, c, delta, nc, &w);
	if (qty_eval(&w, &qc, &q, 1, &x, NULL, &err)) {
		printf("     %s: %s\n", qty_table[q].name, err.msg);
		return NAN;
	}
	return x;
}

/* the fourth-order central difference of quantity q by the offset of c */
static double fd(const struct vehicle *v, const struct study_coord *c, int nc, int q)
{
	double p1 = value_at(v, c, nc, H, q), m1 = value_at(v, c, nc, -H, q);
	double p2 = value_at(v, c, nc, 2 * H, q), m2 = value_at(v, c, nc, -2 * H, q);
	return (8 * (p1 - m1) - (p2 - m2)) / (12 * H);
}

static struct study_coord coord(int c0, int c1, int pt, int axis)
{
	struct study_coord c;
	memset(&c, 0, sizeof c);
	c.corner[0] = c0;
	c.corner[1] = c1;
	c.ncorners = c1 >= 0 ? 2 : 1;
	c.pt = pt;
	c.axis = axis;
	return c;
}

/* Every coordinate of corner ci's layout points, as an axle's (mirrored)
 * or the corner's own; with `pair` also the two points moved together.
 * expect_ok[q]: the quantities that must be exact (the others must not). */
static void check_corner(const char *file, int ci, int axle_pts, const char *const *not_exact, int pair_a, int pair_b,
		int arm_spring)
{
	struct vehicle v;
	struct ks_err err;
	const struct susp_layout *L;
	int idx[NCQ + 1], n, nv = 0;
	struct study_coord c[3 * SUSP_MAXPTS + 1][2];
	int ncs[3 * SUSP_MAXPTS + 1];
	static double jac[(NCQ + 1) * (3 * SUSP_MAXPTS + 1)], fdj[(NCQ + 1) * (3 * SUSP_MAXPTS + 1)];
	int ok[NCQ + 1];
	if (vfile_load(file, &v, &err)) {
		printf("     %s: %s\n", file, err.msg);
		CHECK(0);
		return;
	}
	if (arm_spring) /* the strut's N1 on the lower arm, both corners of the axle */
		for (int side = 0; side < 2; side++)
			v.corner[ks_corner_at(ks_axle_of(ci), side)].spring_on = SPRING_ON_LOWER_ARM;
	L = susp_layout(v.corner[ci].kind);
	n = quantities(ci, idx);
	for (int p = 0; p < L->npts; p++)
		for (int a = 0; a < 3; a++) {
			int other = ks_corner_at(ks_axle_of(ci), !ks_is_right(ci));
			c[nv][0] = coord(ci, axle_pts ? other : -1, p, a);
			ncs[nv++] = 1;
		}
	if (pair_a >= 0) {
		int other = ks_corner_at(ks_axle_of(ci), !ks_is_right(ci));
		c[nv][0] = coord(ci, axle_pts ? other : -1, pair_a, 2);
		c[nv][1] = coord(ci, axle_pts ? other : -1, pair_b, 2);
		ncs[nv++] = 2;
	}
	{
		/* the variables as the synthesis passes them: coordinates and their variable */
		struct study_coord flat[2 * (3 * SUSP_MAXPTS + 1)];
		int var_of[2 * (3 * SUSP_MAXPTS + 1)], m = 0;
		for (int j = 0; j < nv; j++)
			for (int k = 0; k < ncs[j]; k++) {
				flat[m] = c[j][k];
				var_of[m++] = j;
			}
		sgrad_eval(&v, flat, var_of, m, nv, idx, n, jac, ok);
	}
	for (int i = 0; i < n; i++) {
		int want_ok = 1;
		double big = 0;
		for (const char *const *s = not_exact; s && *s; s++)
			if (!strncmp(qty_table[idx[i]].name, *s, strlen(*s)))
				want_ok = 0;
		if (ok[i] != want_ok) {
			printf("     %s %s: exact %d, want %d\n", file, qty_table[idx[i]].name, ok[i], want_ok);
			CHECK(0);
		}
		for (int j = 0; j < nv; j++) {
			fdj[i * nv + j] = fd(&v, c[j], ncs[j], idx[i]);
			big = fmax(big, fabs(fdj[i * nv + j]));
		}
		if (!ok[i])
			continue;
		if (big > 0)
			compared++;
		for (int j = 0; j < nv; j++) {
			double got = jac[i * nv + j], want = fdj[i * nv + j];
			if (!(fabs(got - want) <= REL * fmax(big, 1e-12))) {
				printf("     %s %s by %s.%c%s: exact %.12g, differences %.12g\n", file, qty_table[idx[i]].name,
					L->pt[c[j][0].pt], 'x' + c[j][0].axis, ncs[j] > 1 ? " (pair)" : "", got, want);
				CHECK(0);
			}
		}
	}
}

int main(void)
{
	static const char *const rocker[] = { "K_", "ratio_", NULL };
	struct vehicle v;
	struct ks_err err;

	TEST("paper front (double wishbone): axle points, N91+N92 together") {
		CHECK(vfile_load("vehicles/zhou2020.lua", &v, &err) == KS_OK);
		check_corner("vehicles/zhou2020.lua", KS_FL, 1, NULL, susp_point_index(v.corner[KS_FL].kind, "N91"),
			susp_point_index(v.corner[KS_FL].kind, "N92"), 0);
	}
	TEST("paper front-left: d bump steer / d N7 z as sens gives it") {
		struct study_coord n7 = coord(KS_FL, KS_FR, susp_point_index(v.corner[KS_FL].kind, "N7"), 2);
		int q = qty_find("bump_steer_FL"), var = 0, ok = 0;
		double d = 0;
		sgrad_eval(&v, &n7, &var, 1, 1, &q, 1, &d, &ok);
		CHECK(ok);
		CHECK_NEAR(d, 0.00128, 5e-5);
		CHECK(compared == 12); /* every quantity of the corner and the axle's roll centre */
	}
	{
		static const struct {
			const char *what, *file;
			int corner, axle_pts;
			const char *const *not_exact;
			int arm_spring;
		} cases[] = {
			{ "paper front right (double wishbone): the mirrored corner", "vehicles/zhou2020.lua", KS_FR, 1, NULL, 0 },
			{ "paper front-left: the corner's own points", "vehicles/zhou2020.lua", KS_FL, 0, NULL, 0 },
			{ "paper rear (multi-link): its kingpin the instant axis", "vehicles/zhou2020.lua", KS_RL, 1, NULL, 0 },
			{ "MacPherson front (slider)", "vehicles/macpherson.lua", KS_FL, 1, NULL, 0 },
			{ "semi-trailing-arm rear (revolute)", "vehicles/semi_trailing.lua", KS_RL, 1, NULL, 0 },
			{ "pushrod front (rocker): K and ratio by differences", "vehicles/fs_pushrod.lua", KS_FL, 1, rocker, 0 },
			{ "paper front, the spring on the lower arm", "vehicles/zhou2020.lua", KS_FL, 1, NULL, 1 },
		};
		for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++)
			TEST(cases[k].what) {
				check_corner(cases[k].file, cases[k].corner, cases[k].axle_pts, cases[k].not_exact, -1, -1,
					cases[k].arm_spring);
			}
	}
	TEST("what cannot depend on what") {
		struct study_coord fN7 = coord(KS_FL, KS_FR, susp_point_index(v.corner[KS_FL].kind, "N7"), 2);
		struct study_coord flN7 = coord(KS_FL, -1, fN7.pt, 2);
		CHECK(!sgrad_depends(qty_find("rc_height_rear"), &fN7, 1));
		CHECK(!sgrad_depends(qty_find("bump_steer_RL"), &fN7, 1));
		CHECK(!sgrad_depends(qty_find("bump_steer_FR"), &flN7, 1));
		CHECK(sgrad_depends(qty_find("rc_height_front"), &flN7, 1));
		CHECK(sgrad_depends(qty_find("bump_steer_FL"), &fN7, 1));
		CHECK(sgrad_depends(qty_find("roll"), &fN7, 1));
		/* and the differences agree: rc_height_rear does not move with N7 */
		CHECK(fd(&v, &fN7, 1, qty_find("rc_height_rear")) == 0);
	}
	printf("     %d quantities compared\n", compared);
	return check_report();
}
