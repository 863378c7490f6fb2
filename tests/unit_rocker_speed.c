/* unit_rocker_speed.c - the speed of vehicles with rockers and revolute arms
 * against the paper's vehicle, in instructions, which callgrind counts the
 * same on any machine and under any load (no clock is read): analyze 3.0
 * within 2 us of the paper's, which takes some 2 us (18 000 instructions),
 * so within as many instructions again; corner 3.0 within 20 % of the
 * paper's.  The program runs itself under callgrind (--calls), counting
 * only the calls; without valgrind, or built with the sanitizers (whose
 * checks are no part of the figure), it is skipped.
 *
 * Also: the rocker a corner_state keeps (closed once where the corner is
 * placed, and read by the spring, the bar and the heave spring) is the
 * rocker closed afresh in that state, to the bit, and an exact closure: the
 * rod keeps its length, the rod's member point keeps its distances to the
 * lower arm's three joints, the rocker's points their distances to the
 * rocker's axis and to each other, checked here with plain distances. */
#include "check.h"
#include "rocker.h"
#include "rocker_speed.h"

/* the sanitizers' runtimes, linked when built with them (weak: NULL when not) */
extern void __asan_init(void) __attribute__((weak));
extern void __ubsan_handle_add_overflow(void) __attribute__((weak));
extern void __ubsan_handle_add_overflow_abort(void) __attribute__((weak));

static struct vehicle veh[RS_NVEH];

static double dist(const vec3 a, const vec3 b)
{
	return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* the distance of p from the line through a and b */
static double from_line(const vec3 p, const vec3 a, const vec3 b)
{
	double l = dist(a, b), t = 0, q = 0;
	for (int k = 0; k < 3; k++)
		t += (p[k] - a[k]) * (b[k] - a[k]) / l;
	q = dist(p, a);
	return sqrt(fmax(0.0, q * q - t * t));
}

/* corner i of v placed in cfg: its kept rocker against a fresh closure and
 * against the rocker's and the arm's lengths */
static void check_kept(const struct vehicle *v, int i, const struct vehicle_config *cfg)
{
	const struct corner *c = &v->corner[i];
	const struct susp_rocker *r = &c->rocker;
	const struct susp_layout *L = susp_layout(c->kind);
	struct corner_state st, fresh;
	struct rocker_pos rp;
	vec3 A, B, N, Bd;
	susp_place(c, &cfg->body, &cfg->carrier[i], &st);
	CHECK(st.rocker_ok == 1);
	fresh = st;
	fresh.rocker_ok = 0; /* not kept: susp_rocker closes it */
	CHECK(susp_rocker(c, &fresh, NULL, &rp, NULL, NULL) == 0);
	CHECK(!memcmp(&rp.angle, &st.rocker.angle, sizeof rp.angle));
	CHECK(!memcmp(&rp.spring_length, &st.rocker.spring_length, sizeof rp.spring_length));
	CHECK(!memcmp(rp.R, st.rocker.R, sizeof rp.R) && !memcmp(rp.Q, st.rocker.Q, sizeof rp.Q));
	/* the exact closure, by distances */
	pose_apply(&cfg->body, r->axis[0], A);
	pose_apply(&cfg->body, r->axis[1], B);
	pose_apply(&cfg->body, r->spring[1], N);
	CHECK_NEAR(dist(st.rocker.M, st.rocker.R), dist(r->rod[0], r->rod[1]), 1e-9);
	CHECK_NEAR(from_line(st.rocker.R, A, B), from_line(r->rod[1], r->axis[0], r->axis[1]), 1e-9);
	CHECK_NEAR(from_line(st.rocker.Q, A, B), from_line(r->spring[0], r->axis[0], r->axis[1]), 1e-9);
	CHECK_NEAR(dist(st.rocker.R, A), dist(r->rod[1], r->axis[0]), 1e-9);
	CHECK_NEAR(dist(st.rocker.Q, A), dist(r->spring[0], r->axis[0]), 1e-9);
	CHECK_NEAR(dist(st.rocker.R, st.rocker.Q), dist(r->rod[1], r->spring[0]), 1e-9);
	CHECK_NEAR(st.rocker.spring_length, dist(st.rocker.Q, N), 1e-9);
	if (r->rod_on == ROCKER_ON_LOWER_ARM) {
		const struct susp_chain *ch = &L->chain[susp_rocker_chain(c->kind, r->rod_on)];
		pose_apply(&cfg->body, c->pt[ch->b], Bd);
		CHECK_NEAR(dist(st.rocker.M, Bd), dist(r->rod[0], c->pt[ch->b]), 1e-9);
		pose_apply(&cfg->body, c->pt[ch->c], Bd);
		CHECK_NEAR(dist(st.rocker.M, Bd), dist(r->rod[0], c->pt[ch->c]), 1e-9);
		CHECK_NEAR(dist(st.rocker.M, st.pt[ch->a]), dist(r->rod[0], c->pt[ch->a]), 1e-9);
	}
	/* and the rocker moved: the closed position is not the design's */
	CHECK(fabs(st.rocker.angle) > 1e-4);
}

int main(int argc, char **argv)
{
	struct ks_err err;
	int rc;
	if (rs_load(veh, &err)) {
		printf("%s\n", err.msg);
		return 1;
	}
	if (rs_calls(argc, argv, veh, &rc))
		return rc;

	TEST("the rocker kept in a corner_state: a fresh closure's to the bit, and exact") {
		static struct cornering c;
		for (int v = RS_ROCKER; v <= RS_FS; v++) {
			CHECK(corn_solve(&veh[v], 3.0, LOAD_PAPER, &c, &err) == KS_OK);
			for (int i = 0; i < KS_NCORNERS; i++)
				if (veh[v].corner[i].rocker.on)
					check_kept(&veh[v], i, &c.cfg);
		}
	}

	if (&__asan_init || &__ubsan_handle_add_overflow || &__ubsan_handle_add_overflow_abort) {
		printf("skip: built with the sanitizers, whose checks are no part of the instruction counts\n");
		return check_report();
	}
	if (!rs_have_valgrind()) {
		int failed = check_report();
		printf("skip: valgrind not found (it counts the instructions)\n");
		return failed ? failed : 77;
	}

	TEST("analyze 3.0 within 2 us of the paper's, corner 3.0 within 20 % (instructions)") {
		double a0 = rs_instructions(argv[0], "analyze", RS_PAPER, 200);
		double c0 = rs_instructions(argv[0], "corner", RS_PAPER, 10);
		CHECK(a0 > 10000 && c0 > 100000);
		printf("     %-36s analyze %7.0f  corner 3.0 %7.0f\n", "the paper's vehicle", a0, c0);
		for (int v = RS_ROCKER; v < RS_NVEH; v++) {
			double a = rs_instructions(argv[0], "analyze", v, 200), cc = rs_instructions(argv[0], "corner", v, 10);
			printf("     %-36s analyze %7.0f (%+.0f %%)  corner 3.0 %7.0f (%+.1f %%)\n",
				rs_file[v] ? rs_file[v] : "the paper's with a front rocker", a, 100 * (a / a0 - 1), cc,
				100 * (cc / c0 - 1));
			CHECK(a > 0 && cc > 0);
			CHECK(a <= 2 * a0);
			CHECK(cc <= 1.2 * c0);
		}
	}
	return check_report();
}
