/* unit_link_forces.c - the forces in a corner's links, spring and joints
 * (link_forces.h): the paper vehicle's figures of the link forces (design
 * position, 1 kN at the contact point), and on every vehicle two checks
 * computed here without link_forces.c:
 *   - the carrier's balance, force and moment about O, summed in plain
 *     vector algebra from the points: each link's force along its points,
 *     the spring's along N1-N3, a MacPherson strut's side load through N3
 *     normal to its axis, a loaded lower arm's ball joint force;
 *   - the spring's force from the virtual work of the exact closure: the
 *     ground raised and lowered under the wheel (susp_close_ground), the
 *     contact point's and the wheel centre's displacement against the
 *     strut's length change, F.dP + f_s dl = 0 (for a vertical load
 *     f_s = F_z / motion ratio).
 * After a load case the spring's force of the 6x6 solve is the load case's
 * own (its exact closure and springs), with model linkage exactly: the
 * tyre force there is what the solver's equilibrium put on the carrier. */
#include "antiroll.h"
#include "check.h"
#include "fixtures.h"
#include "link_forces.h"
#include "steering.h"

static struct vehicle paper, mac, elastic, arm;
static struct cornering corn;

/* ---- the independent checks ------------------------------------------------------ */

/* f along the unit vector a -> b, applied at a: force and moment about O added */
static void add_force(vec3 F, vec3 M, const double *at, const vec3 f)
{
	vec3 m;
	v3_add(F, f, F);
	v3_cross(at, f, m);
	v3_add(M, m, M);
}

static void along(const double *a, const double *b, double k, vec3 out)
{
	v3_sub(b, a, out);
	v3_scale(out, k / v3_norm(out), out);
}

/* The drop link's force on the carrier at its lower end T (a carrier
 * point), its tension g from the arm's balance about its pivot line (the
 * body's Y through pivot): the bar's moment M on the arm and the drop link's
 * pull on the arm's end A, g (T - A)/|T - A|, have no moment in sum. */
static void drop_link(const struct corner *c, const struct corner_state *st, double M, vec3 T, vec3 f)
{
	const struct susp_bar *b = &c->bar;
	struct ks_err err;
	double th = 0, cs, sn;
	vec3 r, A, piv, u, m, yb = { st->body.R[1], st->body.R[4], st->body.R[7] };
	if (arb_angle(c, st, &th, &err))
		printf("     drop link: %s\n", err.msg);
	cs = cos(th), sn = sin(th);
	v3_sub(b->arm, b->pivot, r);
	v3_set(A, b->pivot[0] + r[0] * cs + r[2] * sn, b->arm[1], b->pivot[2] - r[0] * sn + r[2] * cs);
	pose_apply(&st->body, A, A);
	pose_apply(&st->body, b->pivot, piv);
	arb_link_place(c, st, T);
	along(A, T, 1, u);
	v3_sub(A, piv, r);
	v3_cross(r, u, m);
	along(T, A, -M / v3_dot(m, yb), f);
}

/* The carrier's balance from the points of st: the tyre force F at P (and
 * Fx at W when x_at_w), each two-force link's force, a loaded arm's ball
 * joint's, the spring, a strut's side load; the moment of the residual about
 * O into *moment, its force returned. */
static double balance(const struct corner *c, const struct corner_state *st, const vec3 F, const double *P,
		const double *W, const struct lf_corner *r, double *moment)
{
	const struct susp_layout *L = susp_layout(c->kind);
	vec3 sf = { 0, 0, 0 }, sm = { 0, 0, 0 }, f;
	v3_set(f, W ? 0 : F[0], F[1], F[2]);
	add_force(sf, sm, P, f);
	if (W) {
		v3_set(f, F[0], 0, 0);
		add_force(sf, sm, W, f);
	}
	for (int k = 0; k < r->nlinks; k++)
		if (r->two_force[k]) {
			along(st->pt[r->link[k][0]], st->pt[r->link[k][1]], r->force[k], f);
			add_force(sf, sm, st->pt[r->link[k][0]], f);
		}
	if (r->arm_loaded)
		for (int j = 0; j < r->njoints; j++)
			if (r->joint[j] == r->arm_ball)
				add_force(sf, sm, st->pt[r->arm_ball], r->joint_force[j]);
	if (c->spring_on == SPRING_ON_CARRIER) {
		along(st->pt[L->strut[1]], st->pt[L->strut[0]], r->spring, f); /* away from N3 */
		add_force(sf, sm, st->pt[L->strut[0]], f);
	}
	if (r->strut)
		add_force(sf, sm, st->pt[r->mount], r->side_load);
	if (c->bar.on && c->bar.link_on == SPRING_ON_CARRIER) {
		vec3 T;
		drop_link(c, st, r->bar_moment, T, f);
		add_force(sf, sm, T, f);
	}
	*moment = v3_norm(sm);
	return v3_norm(sf);
}

/* The spring's force from the virtual work of the exact closure: the
 * ground under the wheel at +-h, the body held at `body` (the carrier
 * closed from `from`), P and W points of the carrier, the strut's length:
 * F.dP + f_s dl = 0 (Fx at W when x_at_w). */
static double spring_closed(const struct corner *c, const struct pose *body, const struct pose *from,
		const vec3 F, int x_at_w)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double h = 0.01;
	struct pose cp[2];
	struct ks_err err;
	vec3 P[2], W[2];
	double l[2], work = 0;
	for (int s = 0; s < 2; s++) {
		cp[s] = *from;
		if (susp_close_ground(c, body, s ? -h : h, &cp[s], &err)) {
			printf("     closure: %s\n", err.msg);
			return NAN;
		}
		pose_apply(&cp[s], c->pt[SUSP_CONTACT], P[s]);
		pose_apply(&cp[s], c->pt[L->wheel_center], W[s]);
		l[s] = susp_strut_length(c, body, &cp[s]);
	}
	for (int j = 0; j < 3; j++)
		work += F[j] * ((j == 0 && x_at_w ? W[0][j] - W[1][j] : P[0][j] - P[1][j]));
	return -work / (l[0] - l[1]);
}

/* the same in the design position */
static double spring_by_closure(const struct corner *c, const vec3 F, int x_at_w)
{
	struct pose id;
	pose_identity(&id);
	return spring_closed(c, &id, &id, F, x_at_w);
}

/* The motion ratio by the exact closure: the strut's shortening per mm the
 * ground rises under the wheel. */
static double ratio_by_closure(const struct corner *c)
{
	vec3 F = { 0, 0, 1 };
	return 1 / spring_by_closure(c, F, 0);
}

/* lf_rest, its balance and its spring by the closure, for one load */
static void check_rest(const struct vehicle *v, int i, const vec3 F, struct lf_corner *r)
{
	struct ks_err err;
	struct corner_state st;
	struct pose id;
	vec3 P;
	double mom, res;
	if (lf_rest(v, i, F, r, P, &err)) {
		printf("     lf_rest: %s\n", err.msg);
		CHECK(0);
		return;
	}
	pose_identity(&id);
	susp_place(&v->corner[i], &id, &id, &st);
	res = balance(&v->corner[i], &st, F, P, NULL, r, &mom);
	CHECK(res < 1e-8 * 1000);
	CHECK(mom < 1e-8 * 1000 * 2000);
	CHECK(r->residual_force < 1e-8 * 1000 && r->residual_moment < 1e-8 * 1000 * 2000);
	if (!v->corner[i].bar.on)
		CHECK_NEAR(r->spring, spring_by_closure(&v->corner[i], F, 0), 1e-3);
}

/* ---- the paper's vehicle ------------------------------------------------------------ */

static const vec3 FZ = { 0, 0, 1000 }, FY = { 0, -1000, 0 }, FX = { -1000, 0, 0 };

static void check_row(int i, const vec3 F, const double want[6])
{
	struct lf_corner r;
	check_rest(&paper, i, F, &r);
	CHECK(r.nlinks == 5);
	for (int k = 0; k < 5; k++)
		CHECK_NEAR(r.force[k], want[k], 0.005);
	CHECK_NEAR(r.spring, want[5], 0.005);
}

static void test_paper(void)
{
	static const double fl_fz[6] = { -311.66, +5.73, -233.07, +783.19, +201.23, +1162.82 };
	static const double fl_fy[6] = { +386.19, +88.07, +167.63, -1507.32, -103.24, -75.75 };
	static const double fl_fx[6] = { +496.14, -586.73, -2191.11, +1579.32, -35.01, -62.75 };
	static const double rl_fz[6] = { +242.02, -107.89, -174.65, +767.63, -272.56, +1189.28 };
	static const double rl_fx[6] = { +451.25, -394.87, +111.04, -750.20, +1575.36, +473.52 };
	struct lf_corner r;

	TEST("link forces: paper FL, fz +1000 N at P: N4-N51 -311.66, N4-N52 +5.73, N8-N91 -233.07, N8-N92 +783.19, "
	     "N6-N7 +201.23, spring +1162.82 (= 1000 / 0.86), balanced, the spring by the closure") {
		check_row(KS_FL, FZ, fl_fz);
		CHECK_NEAR(1000 / ratio_by_closure(&paper.corner[KS_FL]), 1162.82, 0.005);
	}
	TEST("link forces: paper FL, fy -1000 N (inwards): +386.19, +88.07, +167.63, -1507.32, -103.24, spring -75.75")
		check_row(KS_FL, FY, fl_fy);
	TEST("link forces: paper FL, fx -1000 N (braking): +496.14, -586.73, -2191.11, +1579.32, -35.01, spring -62.75")
		check_row(KS_FL, FX, fl_fx);
	TEST("link forces: paper RL, fz +1000 N: N4-N5 +242.02, N6-N7 -107.89, N8-N9 -174.65, N10-N11 +767.63, "
	     "N12-N13 -272.56, spring +1189.28")
		check_row(KS_RL, FZ, rl_fz);
	TEST("link forces: paper RL, fx -1000 N: +451.25, -394.87, +111.04, -750.20, +1575.36, spring +473.52")
		check_row(KS_RL, FX, rl_fx);
	TEST("link forces: the right corners mirror the left (fy mirrored), the links' names carrier point first") {
		struct lf_corner l;
		vec3 F = { 0, 1000, 0 }, G = { 0, -1000, 0 };
		check_rest(&paper, KS_FR, F, &r);
		check_rest(&paper, KS_FL, G, &l);
		for (int k = 0; k < 5; k++)
			CHECK_NEAR(r.force[k], l.force[k], 1e-9 * 2000);
		CHECK_NEAR(r.spring, l.spring, 1e-9 * 2000);
		CHECK(l.link[0][0] == 3 && l.link[0][1] == 4); /* N4-N51 */
		CHECK(l.link[4][0] == 6 && l.link[4][1] == 7); /* N6-N7 */
	}
	TEST("link forces: the ball joints N4 and N8 are their two legs' forces on the carrier; the rack force is "
	     "the tie rod's on N7 along +Y") {
		vec3 f, g;
		check_rest(&paper, KS_FL, FZ, &r);
		CHECK(r.njoints == 3 && r.joint[0] == 3 && r.joint[1] == 8 && r.joint[2] == 6);
		along(paper.corner[KS_FL].pt[3], paper.corner[KS_FL].pt[4], r.force[0], f);
		along(paper.corner[KS_FL].pt[3], paper.corner[KS_FL].pt[5], r.force[1], g);
		v3_add(f, g, f);
		CHECK_VEC_DIGITS(r.joint_force[0], f, 3, 1e-9);
		along(paper.corner[KS_FL].pt[7], paper.corner[KS_FL].pt[6], r.force[4], f); /* on N7, towards N6 */
		CHECK(r.rack);
		CHECK_NEAR(r.rack_force, f[1], 1e-9);
	}
}

/* ---- other vehicles, other points ---------------------------------------------------- */

static void test_others(void)
{
	struct lf_corner r;
	vec3 F = { -700, -1300, 2500 };

	TEST("link forces: the MacPherson front: the side load through N3 normal to the strut's axis, balanced, "
	     "the spring by the closure") {
		const struct corner *c = &mac.corner[KS_FL];
		vec3 axis, all;
		const vec3 *loads[] = { &FZ, &FY, &FX, &F };
		for (int n = 0; n < 4; n++) {
			check_rest(&mac, KS_FL, *loads[n], &r);
			CHECK(r.strut && r.nlinks == 3);
			v3_sub(c->pt[2], c->pt[1], axis);
			v3_normalize(axis, axis);
			CHECK(fabs(v3_dot(r.side_load, axis)) < 1e-9 * 1000);
			along(c->pt[2], c->pt[1], r.spring, all);
			v3_add(all, r.side_load, all);
			CHECK_VEC_DIGITS(r.mount_force, all, 3, 1e-9);
		}
		CHECK_NEAR(1000 / ratio_by_closure(c), 1045.46, 0.005);
	}
	TEST("link forces: the spring on the lower arm: ball joint N8 and the pivot reactions balance the arm about "
	     "its axis and in full; spring 1000 / 0.6775 under fz 1000") {
		const struct corner *c = &arm.corner[KS_FL];
		const double *A = c->pt[8], *B = c->pt[9], *C = c->pt[10], *N1 = c->pt[1], *N3 = c->pt[2];
		const vec3 *loads[] = { &FZ, &FY, &FX, &F };
		for (int n = 0; n < 4; n++) {
			vec3 F8, fs, e, sf = { 0, 0, 0 }, sm = { 0, 0, 0 }, neg, rc, d;
			check_rest(&arm, KS_FL, *loads[n], &r);
			CHECK(r.arm_loaded && r.pivots && r.arm_ball == 8 && r.joint[1] == 8);
			CHECK(!r.two_force[2] && !r.two_force[3] && r.two_force[0] && r.two_force[4]);
			v3_copy(r.joint_force[1], F8);
			/* on the arm: -F8 at N8, the spring's push -f_s (N3 - N1)/|.| at N1, the body's at N91 and N92 */
			v3_scale(F8, -1, neg);
			along(N1, N3, -r.spring, fs);
			v3_sub(C, B, e);
			v3_normalize(e, e);
			{
				vec3 t, m1, m2;
				v3_sub(A, B, t);
				v3_cross(t, neg, m1);
				v3_sub(N1, B, t);
				v3_cross(t, fs, m2);
				CHECK(fabs(v3_dot(m1, e) + v3_dot(m2, e)) < 1e-8 * 1e6); /* about the pivot axis */
			}
			add_force(sf, sm, A, neg);
			add_force(sf, sm, N1, fs);
			add_force(sf, sm, B, r.pivot_radial[0]);
			add_force(sf, sm, C, r.pivot_radial[1]);
			v3_scale(e, r.pivot_axial, d);
			add_force(sf, sm, B, d);
			CHECK(v3_norm(sf) < 1e-8 * 1000 && v3_norm(sm) < 1e-8 * 1e6);
			v3_copy(r.pivot_radial[1], rc);
			CHECK(fabs(v3_dot(rc, e)) < 1e-9 * 1000 && fabs(v3_dot(r.pivot_radial[0], e)) < 1e-9 * 1000);
		}
		check_rest(&arm, KS_FL, FZ, &r);
		CHECK_NEAR(ratio_by_closure(c), 0.6775, 5e-5);
		CHECK_NEAR(r.spring, 1000 / ratio_by_closure(c), 1e-3);
	}
	TEST("link forces: hardpoints moved (N3, N7, N51, N92, RL N9 and N13): balanced, the spring by the closure") {
		static struct vehicle moved;
		struct ks_err err;
		const vec3 *loads[] = { &FZ, &FY, &FX, &F };
		moved = paper;
		for (int s = 0; s < 2; s++) {
			struct corner *c = &moved.corner[s], *rc = &moved.corner[2 + s];
			double e = s ? -1 : 1;
			c->pt[2][0] += 20, c->pt[2][1] -= 30 * e, c->pt[2][2] += 15;
			c->pt[7][1] += 12 * e, c->pt[7][2] -= 8;
			c->pt[4][0] -= 25, c->pt[10][2] += 10;
			rc->pt[8][0] += 15, rc->pt[12][1] -= 20 * e;
		}
		CHECK(veh_validate(&moved, &err) == KS_OK);
		for (int n = 0; n < 4; n++) {
			check_rest(&moved, KS_FL, *loads[n], &r);
			check_rest(&moved, KS_RR, *loads[n], &r);
		}
	}
	TEST("link forces: a steered corner at rest (rack +20 mm): the force at the steered wheel's contact point, "
	     "balanced in the rest pose, the spring by the closure that holds that point on the ground") {
		static struct vehicle steered;
		struct ks_err err;
		const vec3 *loads[] = { &FZ, &FY, &FX, &F };
		CHECK(steer_set(&paper, KS_FRONT, 20, &steered, &err) == KS_OK);
		for (int i = KS_FL; i <= KS_FR; i++) {
			struct corner c = steered.corner[i];
			struct pose body, rest;
			struct corner_state st;
			vec3 P, W, a, Pw;
			double mom;
			pose_identity(&body);
			CHECK(susp_rest(&c, &rest, &err) == KS_OK);
			susp_place(&c, &body, &rest, &st);
			susp_wheel(&c, &st, W, a, Pw);
			for (int n = 0; n < 4; n++) {
				CHECK(lf_rest(&steered, i, *loads[n], &r, P, &err) == KS_OK);
				CHECK_VEC_DIGITS(P, Pw, 3, 1e-12);
				CHECK(balance(&c, &st, *loads[n], P, NULL, &r, &mom) < 1e-5 && mom < 1e-2);
				/* the carrier's point at P as the contact point the closure holds */
				pose_invert_apply(&rest, Pw, c.pt[SUSP_CONTACT]);
				CHECK_NEAR(r.spring, spring_closed(&c, &body, &rest, *loads[n], 0), 1e-3);
				v3_copy(steered.corner[i].pt[SUSP_CONTACT], c.pt[SUSP_CONTACT]);
			}
		}
	}
	TEST("link forces: an anti-roll bar's end (the elastic vehicle) shares the load with the spring by the "
	     "rates, the bar's other end held: F.dP + f_s dl + M dtheta = 0, f_s / ks : M / kt = -dl : -dtheta") {
		const struct corner *c = &elastic.corner[KS_FL];
		const vec3 *loads[] = { &FZ, &FY, &F };
		for (int n = 0; n < 3; n++) {
			struct pose body, cp[2];
			struct corner_state st;
			struct ks_err err;
			vec3 P[2];
			double l[2], th[2], work = 0, kt = 20 * 1000 * 180 / M_PI;
			check_rest(&elastic, KS_FL, *loads[n], &r);
			CHECK(r.bar);
			pose_identity(&body);
			for (int s = 0; s < 2; s++) {
				pose_identity(&cp[s]);
				CHECK(susp_close_ground(c, &body, s ? -0.01 : 0.01, &cp[s], &err) == KS_OK);
				susp_place(c, &body, &cp[s], &st);
				CHECK(arb_angle(c, &st, &th[s], &err) == KS_OK);
				pose_apply(&cp[s], c->pt[SUSP_CONTACT], P[s]);
				l[s] = susp_strut_length(c, &body, &cp[s]);
			}
			for (int j = 0; j < 3; j++)
				work += (*loads[n])[j] * (P[0][j] - P[1][j]);
			CHECK_NEAR(work + r.spring * (l[0] - l[1]) + r.bar_moment * (th[0] - th[1]), 0, 1e-4 * 1000);
			CHECK_NEAR(r.spring / c->ks * (th[0] - th[1]), r.bar_moment / kt * (l[0] - l[1]), 1e-6);
		}
	}
	TEST("link forces: a spring that is off, with nothing else to hold the wheel, is refused; a load it need "
	     "not hold (along the links) is not") {
		static struct vehicle off;
		struct ks_err err;
		vec3 P;
		off = paper;
		off.corner[KS_FL].spring_off = 1;
		CHECK(lf_rest(&off, KS_FL, FZ, &r, P, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "spring is off") != NULL);
		{
			/* a force along the tie rod's line through N6: the links hold it, the spring carries 0 */
			vec3 f;
			screw6 w;
			struct pose id;
			along(paper.corner[KS_FL].pt[6], paper.corner[KS_FL].pt[7], 1000, f);
			lf_force_wrench(f, paper.corner[KS_FL].pt[6], w);
			pose_identity(&id);
			CHECK(lf_solve(&off.corner[KS_FL], &id, &id, w, NULL, &r, &err) == KS_OK);
			CHECK_NEAR(r.spring, 0, 1e-9);
			CHECK_NEAR(r.force[4], -1000, 1e-9);
		}
	}
	TEST("link forces: a load that is not finite is refused") {
		struct ks_err err;
		vec3 P, bad = { 0, NAN, 0 }, huge = { 0, 0, 2 * LF_MAX_FORCE };
		CHECK(lf_rest(&paper, KS_FL, bad, &r, P, &err) == KS_EINPUT);
		CHECK(lf_rest(&paper, KS_FL, huge, &r, P, &err) == KS_EINPUT);
	}
}

/* ---- after a load case ------------------------------------------------------------------ */

/* every corner of the load case: balanced, and (model linkage, or no side
 * force) the spring's force the load case's own */
static void check_case(const struct vehicle *v, const struct load_case *lc)
{
	struct ks_err err;
	if (corn_solve_lc(v, lc, CORN_MAXITER, &corn, &err)) {
		printf("     load case: %s\n", err.msg);
		CHECK(0);
		return;
	}
	CHECK(corn.converged);
	for (int i = 0; i < KS_NCORNERS; i++) {
		struct lf_case f;
		struct corner_state st;
		double mom, res;
		if (lf_load_case(v, &corn, i, &f, &err)) {
			printf("     %s: %s\n", ks_corner_names[i], err.msg);
			CHECK(0);
			continue;
		}
		CHECK_NEAR(f.F[0], corn.tyre.fx[i], 0);
		CHECK_NEAR(f.F[1], corn.tyre.fy[i], 0);
		CHECK_NEAR(f.case_spring, (lc->gravity ? corn.F0[i] : 0) + corn.final.force[i], 0);
		/* the 6x6 solve against the load case's own spring force */
		CHECK_NEAR(f.f.spring, f.case_spring, 1e-6 * fmax(1, fabs(f.case_spring)));
		susp_place(&v->corner[i], &corn.cfg.body, &corn.cfg.carrier[i], &st);
		res = balance(&v->corner[i], &st, f.F, f.P, f.at_w ? f.W : NULL, &f.f, &mom);
		CHECK(res < 1e-8 * 5000 && mom < 1e-8 * 5000 * 2000);
	}
}

static void test_load_cases(void)
{
	struct load_case lc;
	TEST("link forces after a load case: model linkage, corner 3, brake 5 (outboard and inboard: Fx at W), "
	     "accel 3, corner 3 ax=-4 and gravity=on: the spring from the 6x6 solve is the load case's own "
	     "(F0 + its change), an exact independent check; every carrier balanced") {
		corn_load_case(&paper, 3, 0, LOAD_LINKAGE, &lc);
		check_case(&paper, &lc);
		CHECK_NEAR(corn.final.force[KS_FL], -961.03, 0.01); /* the linkage model's FL spring */
		corn_load_case(&paper, 0, -5, LOAD_LINKAGE, &lc);
		check_case(&paper, &lc);
		CHECK_NEAR(corn.final.force[KS_FL], 831.53, 0.005);
		CHECK_NEAR(corn.final.force[KS_RL], -464.78, 0.005);
		lc.brakes[KS_FRONT] = lc.brakes[KS_REAR] = KS_BRAKES_INBOARD;
		check_case(&paper, &lc);
		CHECK(corn.tyre.at_w[KS_FL] && corn.tyre.at_w[KS_RL]);
		CHECK_NEAR(corn.final.force[KS_FL], 907.36, 0.005);
		corn_load_case(&paper, 0, 3, LOAD_LINKAGE, &lc);
		check_case(&paper, &lc);
		corn_load_case(&paper, 3, -4, LOAD_LINKAGE, &lc);
		check_case(&paper, &lc);
		CHECK_NEAR(corn.final.force[KS_FR], 1608.89, 0.005);
		corn_load_case(&paper, 3, 0, LOAD_LINKAGE, &lc);
		lc.gravity = 1;
		check_case(&paper, &lc);
		CHECK_NEAR(corn.F0[KS_FL], 2829.71, 0.005);
	}
	TEST("link forces after a load case: other vehicles, masses, CG heights and biases (MacPherson 1350 kg, CG "
	     "620 mm, bias 0.72; the spring on the lower arm; the bars and tyres): the spring is the load case's") {
		static struct vehicle heavy;
		heavy = mac;
		heavy.mass = 1350;
		heavy.cg[0] = 150, heavy.cg[2] = 620;
		corn_load_case(&heavy, 2.5, -4.5, LOAD_LINKAGE, &lc);
		lc.bias = 0.72;
		lc.gravity = 1;
		check_case(&heavy, &lc);
		corn_load_case(&arm, 3, -4, LOAD_LINKAGE, &lc);
		check_case(&arm, &lc);
		corn_load_case(&elastic, 3, -2, LOAD_LINKAGE, &lc);
		lc.brakes[KS_FRONT] = KS_BRAKES_INBOARD;
		check_case(&elastic, &lc);
		CHECK(corn.final.bar_torque[KS_FRONT] != 0);
	}
	TEST("link forces after a load case: model paper (the side forces went to the body in the solve): the whole "
	     "tyre force on the carrier, the spring then differs from the load case's by the side force's share") {
		struct ks_err err;
		corn_load_case(&paper, 3, 0, LOAD_PAPER, &lc);
		CHECK(corn_solve_lc(&paper, &lc, CORN_MAXITER, &corn, &err) == KS_OK);
		for (int i = 0; i < KS_NCORNERS; i++) {
			const struct corner *c = &paper.corner[i];
			struct lf_case f;
			vec3 all = { 0, corn.tyre.fy[i], corn.fz[i] }, fz = { 0, 0, corn.fz[i] };
			CHECK(lf_load_case(&paper, &corn, i, &f, &err) == KS_OK);
			/* by the exact closure at the equilibrium's body pose: the load case's spring holds the
			 * vertical load alone, the 6x6 solve's the side force too */
			CHECK_NEAR(f.case_spring, spring_closed(c, &corn.cfg.body, &corn.cfg.carrier[i], fz, 0), 1e-3);
			CHECK_NEAR(f.f.spring, spring_closed(c, &corn.cfg.body, &corn.cfg.carrier[i], all, 0), 1e-3);
			CHECK(fabs(f.f.spring - f.case_spring) > 30);
		}
	}
}

int main(void)
{
	struct ks_err err;
	fixture_load("vehicles/zhou2020.lua", &paper);
	fixture_load("vehicles/macpherson.lua", &mac);
	fixture_load("vehicles/elastic_zhou2020.lua", &elastic);
	arm = paper;
	arm.corner[KS_FL].spring_on = arm.corner[KS_FR].spring_on = SPRING_ON_LOWER_ARM;
	if (veh_validate(&arm, &err)) {
		printf("the arm-mounted vehicle is refused: %s\n", err.msg);
		return 1;
	}
	test_paper();
	test_others();
	test_load_cases();
	return check_report();
}
