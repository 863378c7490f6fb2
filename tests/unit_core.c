/* unit_core.c - the screw-algebra core, the paper's linear kinestatics and
 * the cornering equilibrium, number for number (man/guide/paper-example.md and cornering.md). */
#include "check.h"
#include "cornering.h"
#include "fixtures.h"

#define DEG (180.0 / M_PI)

static struct vehicle paper;

static void test_algebra(void)
{
	TEST("screw: a line's pitch is 0 and a twist's axis is recovered") {
		vec3 p = { 100, -20, 300 }, s = { 1, 2, -0.5 }, d, q;
		screw6 L, T;
		double h;
		scr_line(p, s, L);
		CHECK_NEAR(scr_wrench_pitch(L), 0, 1e-12);
		scr_twist(p, s, 0, T);
		scr_twist_axis(T, d, q, &h);
		CHECK_NEAR(h, 0, 1e-12);
		scr_twist(p, s, 12.5, T);
		scr_twist_axis(T, d, q, &h);
		CHECK_NEAR(h, 12.5, 1e-9);
		/* the axis point lies on the line through p along s */
		{
			vec3 u, pq, c;
			v3_normalize(s, u);
			v3_sub(q, p, pq);
			v3_cross(pq, u, c);
			CHECK_NEAR(v3_norm(c), 0, 1e-9);
			CHECK_NEAR(v3_dot(d, u), 1, 1e-12);
		}
	}
	TEST("screw: the reciprocal product is unchanged by a rigid displacement of both screws") {
		vec3 p1 = { 10, 20, 30 }, s1 = { 0.3, -1, 2 }, p2 = { -500, 40, 800 }, s2 = { 1, 0.2, 0.1 };
		vec3 t = { 120, -340, 56 };
		screw6 W, T, W2, T2;
		struct pose g;
		scr_line(p1, s1, W);
		scr_twist(p2, s2, 7.0, T);
		pose_from_euler(0.3, -0.7, 1.1, t, &g);
		scr_wrench_transform(&g, W, W2);
		scr_twist_transform(&g, T, T2);
		CHECK_NEAR(scr_reciprocal(W2, T2), scr_reciprocal(W, T), 1e-9);
		/* a transformed line is still the line through the moved point */
		{
			vec3 gp, gs;
			screw6 L;
			pose_apply(&g, p1, gp);
			pose_rotate(&g, s1, gs);
			scr_line(gp, gs, L);
			for (int i = 0; i < 6; i++)
				CHECK_NEAR(W2[i], L[i], 1e-9);
		}
	}
	TEST("screw: mirroring keeps the reciprocal product") {
		vec3 p1 = { 10, 20, 30 }, s1 = { 0.3, -1, 2 }, p2 = { -500, 40, 800 }, s2 = { 1, 0.2, 0.1 };
		screw6 W, T, Wm, Tm;
		scr_line(p1, s1, W);
		scr_twist(p2, s2, 3.0, T);
		scr_wrench_mirror_y(W, Wm);
		scr_twist_mirror_y(T, Tm);
		CHECK_NEAR(scr_reciprocal(Wm, Tm), scr_reciprocal(W, T), 1e-9);
	}
}

static void test_corners(void)
{
	struct vehicle_kin k;
	fixture_design_kin(&paper, &k);
	TEST("paper example: S_H reciprocal to each of its five constraint wrenches to 1e-9") {
		for (int i = 0; i < KS_NCORNERS; i++) {
			CHECK(k.c[i].rank == 5);
			for (int j = 0; j < 5; j++)
				CHECK_NEAR(scr_reciprocal(k.c[i].wrench[j], k.c[i].S_H), 0, 1e-9);
			CHECK(scr_reciprocal(k.c[i].r_H, k.c[i].S_H) > 0);
		}
	}
	TEST("paper example table: FL r_s, S_H, motion ratio and K (paper Table 2)") {
		const double rs[6] = { 0.1173, -0.4388, 0.8909, 669.04, -1169.76, -664.22 };
		const double SH[6] = { 423.79, -167.26, 2222.19, 0.7293, -0.6166, 0.2965 };
		for (int j = 0; j < 3; j++) {
			CHECK_NEAR(k.c[KS_FL].r_s[j], rs[j], 5e-5);
			CHECK_NEAR(k.c[KS_FL].r_s[3 + j], rs[3 + j], 5e-3);
			CHECK_NEAR(k.c[KS_FL].S_H[j], SH[j], 5e-3);
			CHECK_NEAR(k.c[KS_FL].S_H[3 + j], SH[3 + j], 5e-5);
		}
		CHECK_NEAR(k.c[KS_FL].ratio, 0.8600, 5e-5);
		CHECK_NEAR(k.c[KS_FL].K, 22.187, 5e-4);
	}
	TEST("paper example table: RL r_s, S_H, motion ratio and K (paper Table 3)") {
		const double rs[6] = { -0.3359, -0.4724, 0.8149, 748.75, 952.79, 861.01 };
		/* a hand check that prints this S_H with r_H.S_H < 0 has the same
		 * screw negated; kinestat orients every S_H with r_H.S_H > 0 */
		const double SH[6] = { 668.77, -119.76, -53.63, -0.3702, -0.9274, 0.0534 };
		for (int j = 0; j < 3; j++) {
			CHECK_NEAR(k.c[KS_RL].r_s[j], rs[j], 5e-5);
			CHECK_NEAR(k.c[KS_RL].r_s[3 + j], rs[3 + j], 5e-3);
			CHECK_NEAR(k.c[KS_RL].S_H[j], -SH[j], 5e-3);
			CHECK_NEAR(k.c[KS_RL].S_H[3 + j], -SH[3 + j], 5e-5);
		}
		CHECK_NEAR(k.c[KS_RL].ratio, 0.8408, 5e-5);
		CHECK_NEAR(k.c[KS_RL].K, 21.210, 5e-4);
	}
	TEST("paper example: the mirrored right corner equals the left one mirrored") {
		for (int a = 0; a < 2; a++) {
			const struct corner_kin *l = &k.c[2 * a], *r = &k.c[2 * a + 1];
			screw6 m;
			scr_twist_mirror_y(l->S_H, m);
			for (int j = 0; j < 6; j++)
				CHECK_NEAR(r->S_H[j], m[j], 1e-9);
			scr_wrench_mirror_y(l->r_s, m);
			for (int j = 0; j < 6; j++)
				CHECK_NEAR(r->r_s[j], m[j], 1e-9);
			CHECK_NEAR(r->K, l->K, 1e-12);
			CHECK_NEAR(r->ratio, l->ratio, 1e-12);
		}
	}
	TEST("paper example: a degenerate linkage is reported with its rank, never used") {
		struct vehicle v = paper;
		struct ks_err err;
		struct corner *c = &v.corner[KS_RL];
		/* link 2 (N6-N7) onto link 1 (N4-N5): two identical lines */
		memcpy(c->pt[susp_point_index(c->kind, "N7")], c->pt[susp_point_index(c->kind, "N5")], sizeof(vec3));
		CHECK(susp_validate(c, &err) == KS_ESINGULAR);
		CHECK(strstr(err.msg, "rank 4") != NULL);
		CHECK(strstr(err.msg, "N4-N5") != NULL && strstr(err.msg, "N6-N7") != NULL);
	}
}

static void test_vehicle(void)
{
	struct vehicle_kin k;
	struct kinestatic ks;
	struct ks_err err;
	screw6 w;
	fixture_design_kin(&paper, &k);
	veh_cornering_wrench(&paper, 3.0, w);
	TEST("paper example: the kinestatic analysis of the paper's vehicle at AY = 3 succeeds") {
		CHECK(veh_kinestatic(&k, w, &ks, &err) == KS_OK);
	}
	TEST("paper example eq. 12: the cornering wrench at AY = 3 is [0 0 0 2.7e6 0 0]") {
		const double want[6] = { 0, 0, 0, 2.7e6, 0, 0 };
		for (int j = 0; j < 6; j++)
			CHECK_NEAR(w[j], want[j], 1e-6);
	}
	TEST("paper example eq. 27: n = (-0.987, 0.987, 1)") {
		const double n[3] = { -0.987, 0.987, 1 };
		CHECK_VEC_DIGITS(k.n, n, 3, 5e-4);
	}
	TEST("paper example eq. 29: Jp columns are r_H1..r_H3") {
		const double P[3][2] = { { 1360, 770 }, { 1360, -770 }, { -1340, 760 } };
		for (int i = 0; i < 3; i++) {
			const double want[6] = { 0, 0, 1, P[i][1], -P[i][0], 0 };
			for (int j = 0; j < 6; j++)
				CHECK_NEAR(k.Jp[i][j], want[j], 1e-12);
		}
	}
	TEST("paper example: Jrp^T rows (0 0 0.580 -0.870 0.493 0), (0 0 764.96 -1 -0.0037 0), (0 0 1360 0 1 0)") {
		const double want[3][6] = { { 0, 0, 0.580, -0.870, 0.493, 0 },
			{ 0, 0, 764.96, -1, -0.0037, 0 }, { 0, 0, 1360, 0, 1, 0 } };
		/* half a unit of the last digit shown; the whole numbers (-1, 1360,
		 * 0, 1) are exact to 5e-4 */
		const double tol[3][6] = { { 0, 0, 5e-4, 5e-4, 5e-4, 0 },
			{ 0, 0, 5e-3, 5e-4, 5e-5, 0 }, { 0, 0, 5e-4, 5e-4, 5e-4, 0 } };
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 6; j++)
				CHECK_NEAR(k.Jrp[i][j], want[i][j], tol[i][j] + 1e-12);
		/* each R_Hi reciprocal to r_Hj, j != i */
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				if (i != j)
					CHECK_NEAR(scr_reciprocal(k.Jp[j], k.Jrp[i]), 0, 1e-9);
	}
	TEST("paper example eq. 32: the stiffness matrix") {
		const double K[3][3] = { { 42.85, -20.66, -20.94 }, { -20.66, 42.85, 20.94 }, { -20.94, 20.94, 42.42 } };
		for (int i = 0; i < 3; i++)
			CHECK_VEC_DIGITS(k.Kmat[i], K[i], 3, 5e-3);
	}
	TEST("paper example eq. 31: lambda = (1753.25, -1753.25, 0) N") {
		const double l[3] = { 1753.25, -1753.25, 0 };
		CHECK_VEC_DIGITS(ks.lambda, l, 3, 5e-3);
	}
	TEST("paper example eq. 33: dl = (40.92, -40.92, 40.38) mm (the paper prints a tenth of it)") {
		const double dl[3] = { 40.92, -40.92, 40.38 };
		CHECK_VEC_DIGITS(ks.dl, dl, 3, 5e-3);
	}
	TEST("paper example eq. 35: D_r is a roll of 0.0531 rad (3.04 deg) and nothing else") {
		const double Dr[6] = { 0, 0, 0, 0.0531, 0, 0 };
		for (int j = 0; j < 6; j++)
			CHECK_NEAR(ks.Dr[j], Dr[j], 5e-5);
		CHECK_NEAR(ks.Dr[3] * DEG, 3.04, 5e-3);
	}
	TEST("paper example: the roll axis S_r is the X axis through O, pitch 0") {
		CHECK(ks.axis_kind == 0);
		CHECK_NEAR(ks.axis_dir[0], 1, 1e-9);
		CHECK_NEAR(ks.axis_point[1], 0, 1e-6);
		CHECK_NEAR(ks.axis_point[2], 0, 1e-6);
		CHECK_NEAR(ks.axis_pitch, 0, 1e-6);
	}
}

static void corner_case(const char *name, struct vehicle *v, double ay, enum load_model m, double roll,
		double pitch, const double cg[3])
{
	static struct cornering c;
	struct ks_err err;
	TEST(name) {
		CHECK(corn_solve(v, ay, m, &c, &err) == KS_OK);
		CHECK(c.converged);
		CHECK_NEAR(c.final.roll * DEG, roll, 0.01);
		CHECK_NEAR(c.final.pitch * DEG, pitch, 0.01);
		for (int j = 0; j < 3; j++)
			CHECK_NEAR(c.final.cg[j], cg[j], 0.1);
		/* the history ends at the answer */
		CHECK(c.nhist == c.iterations + 1);
		CHECK_NEAR(c.hist[c.nhist - 1].roll, c.final.roll, 1e-15);
	}
}

static void test_cornering(void)
{
	static struct cornering a, b;
	struct vehicle v = paper;
	struct ks_err err;
	const double cg1[3] = { 0.08, -47.93, 900.08 }, cg2[3] = { 0.31, -43.89, 899.53 };
	const double cg3[3] = { -26.72, -89.29, 859.52 };

	corner_case("cornering table table: model paper, four springs: roll 3.053, pitch 0.005, CG (0.08, -47.93, 900.08)",
		&v, 3, LOAD_PAPER, 3.053, 0.005, cg1);
	corner_case("cornering table table: model linkage, four springs: roll 2.795, pitch 0.020, CG (0.31, -43.89, 899.53)",
		&v, 3, LOAD_LINKAGE, 2.795, 0.020, cg2);
	v.corner[KS_RR].spring_off = 1;
	corner_case("cornering table table (Table 4 explained): RR spring off: roll 5.694, pitch -1.710, CG (-26.72, -89.29, 859.52)",
		&v, 3, LOAD_PAPER, 5.694, -1.710, cg3);
	v.corner[KS_RR].spring_off = 0;

	TEST("cornering table: the paper's procedure and the exact check agree to 0.01 deg and 0.1 mm, AY 0..7") {
		for (int m = 0; m < LOAD_NMODELS; m++)
			for (double ay = 0; ay <= 7.0001; ay += 1.0) {
				CHECK(corn_solve(&v, ay, (enum load_model)m, &a, &err) == KS_OK);
				CHECK(corn_check(&v, ay, (enum load_model)m, &b, &err) == KS_OK);
				CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.01);
				CHECK_NEAR(a.final.pitch * DEG, b.final.pitch * DEG, 0.01);
				CHECK_NEAR(a.final.heave, b.final.heave, 0.1);
				for (int j = 0; j < 3; j++)
					CHECK_NEAR(a.final.cg[j], b.final.cg[j], 0.1);
			}
	}
	TEST("cornering table: the two solvers also agree with the RR spring off at AY 3") {
		v.corner[KS_RR].spring_off = 1;
		CHECK(corn_solve(&v, 3, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(corn_check(&v, 3, LOAD_PAPER, &b, &err) == KS_OK);
		CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.01);
		CHECK_NEAR(a.final.pitch * DEG, b.final.pitch * DEG, 0.01);
		for (int j = 0; j < 3; j++)
			CHECK_NEAR(a.final.cg[j], b.final.cg[j], 0.1);
		v.corner[KS_RR].spring_off = 0;
	}
	TEST("cornering: AY = 0 gives zero roll; roll grows monotonically with AY") {
		double last = -1;
		CHECK(corn_solve(&v, 0, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK_NEAR(a.final.roll, 0, 1e-12);
		CHECK(a.iterations == 0);
		for (double ay = 0.5; ay <= 7.0001; ay += 0.5) {
			CHECK(corn_solve(&v, ay, LOAD_PAPER, &a, &err) == KS_OK);
			CHECK(a.final.roll > last);
			last = a.final.roll;
		}
	}
	TEST("cornering: AY -> -AY mirrors the answer (roll and CG y change sign)") {
		for (int m = 0; m < LOAD_NMODELS; m++) {
			CHECK(corn_solve(&v, 3, (enum load_model)m, &a, &err) == KS_OK);
			CHECK(corn_solve(&v, -3, (enum load_model)m, &b, &err) == KS_OK);
			CHECK_NEAR(b.final.roll, -a.final.roll, 1e-9);
			CHECK_NEAR(b.final.pitch, a.final.pitch, 1e-9);
			CHECK_NEAR(b.final.cg[1], -a.final.cg[1], 1e-6);
			CHECK_NEAR(b.final.cg[0], a.final.cg[0], 1e-6);
			CHECK_NEAR(b.final.cg[2], a.final.cg[2], 1e-6);
		}
	}
	TEST("closure: every corner keeps its link lengths and its contact on the ground") {
		CHECK(corn_solve(&v, 5, LOAD_LINKAGE, &a, &err) == KS_OK);
		for (int i = 0; i < KS_NCORNERS; i++) {
			const struct corner *c = &v.corner[i];
			const struct susp_layout *L = susp_layout(c->kind);
			struct corner_state st;
			susp_place(c, &a.cfg.body, &a.cfg.carrier[i], &st);
			CHECK_NEAR(st.pt[SUSP_CONTACT][2], 0, 1e-9);
			unsigned char link[SUSP_NWRENCH][2];
			int nl = susp_links(L, link);
			CHECK(nl == SUSP_NWRENCH);
			for (int l = 0; l < nl; l++)
				CHECK_NEAR(v3_dist(st.pt[link[l][0]], st.pt[link[l][1]]),
					v3_dist(c->pt[link[l][0]], c->pt[link[l][1]]), 1e-9);
		}
	}
	TEST("closure: a body pose the linkage cannot reach is reported, the guess kept") {
		struct pose body, carrier;
		vec3 t = { 0, 0, 900 };
		pose_from_euler(0, 0, 0, t, &body);
		pose_identity(&carrier);
		CHECK(susp_close(&v.corner[KS_FL], &body, &carrier, &err) == KS_ECLOSE);
		CHECK(strstr(err.msg, "cannot") != NULL);
		CHECK_NEAR(carrier.t[2], 0, 0);
		CHECK_NEAR(carrier.R[0], 1, 0);
	}
	TEST("cornering: an iteration stopped early returns the state reached, marked unconverged") {
		CHECK(corn_solve_n(&v, 3, LOAD_PAPER, 2, &a, &err) == KS_OK);
		CHECK(!a.converged && a.iterations == 2 && a.nhist == 3);
		CHECK(a.residual > 1e-6);
		CHECK(a.final.roll == a.hist[2].roll);
		CHECK(corn_solve_n(&v, 3, LOAD_PAPER, 6, &a, &err) == KS_OK && a.iterations == 6 && a.converged);
	}
	TEST("cornering: a tiny AY is solved, not taken as converged at rest (relative tolerance)") {
		/* the roll is linear in AY near 0: 2e-8 m/s^2 gives 2e-8 / 3 of the roll at 3 */
		CHECK(corn_solve(&v, 2e-8, LOAD_PAPER, &a, &err) == KS_OK && a.converged && a.iterations > 0);
		CHECK_NEAR(a.final.roll * DEG / 2e-8, 3.0445 / 3, 0.002);
		CHECK(corn_solve(&v, 0, LOAD_PAPER, &a, &err) == KS_OK && a.iterations == 0 && a.final.roll == 0);
	}
	TEST("cornering: an AY at which a corner cannot close names the iteration and the corner") {
		CHECK(corn_solve(&v, 20, LOAD_PAPER, &a, &err) == KS_ECLOSE);
		CHECK(strstr(err.msg, "iteration 1: front corner FL: cannot close: link N4-N52 cannot reach") != NULL);
	}
}

int main(void)
{
	fixture_load("vehicles/zhou2020.lua", &paper);
	test_algebra();
	test_corners();
	test_vehicle();
	test_cornering();
	return check_report();
}
