/* unit_rollstiff.c - roll stiffness as real cars have it (bars, tyres and
 * bushings): anti-roll bars, tyre rates, bushing compliance, wheel loads;
 * number for number against the figures of a 20 N m/deg front bar and of
 * 150 N/mm tyres on the paper's vehicle, and the bad inputs. */
#include "check.h"
#include "antiroll.h"
#include "compliance.h"
#include "lua_vehicle.h"
#include "model_edit.h"
#include "model_history.h"
#include "roll_report.h"

#include <stdlib.h>
#include <unistd.h>

#define DEG (180.0 / M_PI)

static struct vehicle paper, bar, tyres;
static struct cornering a, b; /* large: static */

static void load(const char *path, struct vehicle *v)
{
	struct ks_err err;
	if (vfile_load(path, v, &err)) {
		printf("cannot load %s: %s\n", path, err.msg);
		exit(1);
	}
}

/* an anti-roll bar of the given rate on the paper's front axle (20 N m/deg for the
 * figures below), the right end mirrored */
static void front_bar(struct vehicle *v, double rate)
{
	struct corner *l = &v->corner[KS_FL];
	l->bar.on = 1;
	v3_set(l->bar.pivot, 1200, 560, 230);
	v3_set(l->bar.arm, 1380, 560, 240);
	v3_set(l->bar.link, 1380, 600, 400);
	l->bar.rate = rate;
	susp_mirror(l, &v->corner[KS_FR]);
}

static void setup(void)
{
	struct ks_err err;
	load("vehicles/zhou2020.lua", &paper);
	bar = paper;
	front_bar(&bar, 20);
	tyres = paper;
	for (int i = 0; i < KS_NCORNERS; i++)
		tyres.corner[i].tyre_rate = 150;
	if (veh_validate(&bar, &err) || veh_validate(&tyres, &err)) {
		printf("the vehicles with the front bar and with 150 N/mm tyres are refused: %s\n", err.msg);
		exit(1);
	}
}

static void design_kin(const struct vehicle *v, struct vehicle_kin *k)
{
	struct ks_err err;
	CHECK(veh_kinematics_design(v, k, &err) == KS_OK || !printf("     %s\n", err.msg));
}

/* both solvers at AY against the figures the test gives */
static void both_solvers(const struct vehicle *v, double roll, double pitch, const double cg[3], double cg_tol)
{
	struct ks_err err;
	CHECK(corn_solve(v, 3, LOAD_PAPER, &a, &err) == KS_OK);
	CHECK(corn_check(v, 3, LOAD_PAPER, &b, &err) == KS_OK);
	CHECK(a.converged && b.converged);
	for (int s = 0; s < 2; s++) {
		const struct corn_state *f = s ? &b.final : &a.final;
		CHECK_NEAR(f->roll * DEG, roll, 5e-5);
		if (pitch == pitch)
			CHECK_NEAR(f->pitch * DEG, pitch, 5e-5);
		for (int j = 0; j < 3; j++)
			if (cg[j] == cg[j])
				CHECK_NEAR(f->cg[j], cg[j], cg_tol);
	}
	CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.002);
	CHECK_NEAR(a.final.pitch * DEG, b.final.pitch * DEG, 0.002);
}

static void test_bar_tyre_figures(void)
{
	TEST("front bar 20 N m/deg, AY 3, model paper: roll 1.1954, pitch 0.0148, CG (0.232, -18.776, 899.671), both solvers") {
		const double cg[3] = { 0.232, -18.776, 899.671 };
		both_solvers(&bar, 1.1954, 0.0148, cg, 5e-4);
	}
	TEST("tyre_rate 150 on all four, AY 3, model paper: roll 3.4933, CG y -54.838, both solvers") {
		const double cg[3] = { NAN, -54.838, NAN };
		both_solvers(&tyres, 3.4933, NAN, cg, 5e-4);
	}
	TEST("the two solvers agree with bar and tyres together, both load models, AY 1..5") {
		struct vehicle v = tyres;
		struct ks_err err;
		front_bar(&v, 20);
		for (int m = 0; m < LOAD_NMODELS; m++)
			for (double ay = 1; ay <= 5.0001; ay += 2) {
				CHECK(corn_solve(&v, ay, (enum load_model)m, &a, &err) == KS_OK);
				CHECK(corn_check(&v, ay, (enum load_model)m, &b, &err) == KS_OK);
				CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.002);
				CHECK_NEAR(a.final.pitch * DEG, b.final.pitch * DEG, 0.002);
				for (int j = 0; j < 3; j++)
					CHECK_NEAR(a.final.cg[j], b.final.cg[j], 0.01);
				for (int i = 0; i < KS_NCORNERS; i++) {
					CHECK_NEAR(a.final.tyre_dz[i], b.final.tyre_dz[i], 1e-3);
					CHECK_NEAR(a.fz[i], b.fz[i], 0.05);
				}
				CHECK_NEAR(a.final.bar_twist[KS_FRONT], b.final.bar_twist[KS_FRONT], 1e-6);
			}
	}
	TEST("a very stiff tyre (1e6 N/mm) gives the rigid-tyre figures back to 0.001 deg (cornering table: 3.053)") {
		struct vehicle v = paper;
		struct ks_err err;
		for (int i = 0; i < KS_NCORNERS; i++)
			v.corner[i].tyre_rate = 1e6;
		CHECK(corn_solve(&paper, 3, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(corn_solve(&v, 3, LOAD_PAPER, &b, &err) == KS_OK);
		CHECK_NEAR(b.final.roll * DEG, a.final.roll * DEG, 0.001);
		CHECK_NEAR(b.final.pitch * DEG, a.final.pitch * DEG, 0.001);
		CHECK_NEAR(b.final.roll * DEG, 3.053, 5e-4);
		CHECK(corn_check(&v, 3, LOAD_PAPER, &b, &err) == KS_OK);
		CHECK_NEAR(b.final.roll * DEG, a.final.roll * DEG, 0.001);
	}
	TEST("at equilibrium each tyre is deflected by its load change over its rate, both solvers") {
		struct ks_err err;
		CHECK(corn_solve(&tyres, 3, LOAD_LINKAGE, &a, &err) == KS_OK);
		CHECK(corn_check(&tyres, 3, LOAD_LINKAGE, &b, &err) == KS_OK);
		for (int i = 0; i < KS_NCORNERS; i++) {
			CHECK_NEAR(a.final.tyre_dz[i], a.fz[i] / 150, 1e-5);
			CHECK_NEAR(b.final.tyre_dz[i], b.fz[i] / 150, 1e-5);
			/* the contact point sits that far below the ground */
			struct corner_state st;
			susp_place(&tyres.corner[i], &a.cfg.body, &a.cfg.carrier[i], &st);
			CHECK_NEAR(st.pt[SUSP_CONTACT][2], -a.final.tyre_dz[i], 1e-8);
		}
		/* the inner (left) wheels unload, the outer ones take more */
		CHECK(a.final.tyre_dz[KS_FL] < -1 && a.final.tyre_dz[KS_FR] > 1);
	}
}

/* roll of the linear step per m/s^2 against the exact solution's slope */
static void slope_case(const struct vehicle *v, const char *what)
{
	struct vehicle_kin k;
	struct kinestatic ks;
	struct ks_err err;
	screw6 w;
	const double h = 0.01;
	design_kin(v, &k);
	veh_cornering_wrench(v, 1.0, w);
	CHECK(veh_kinestatic(&k, w, &ks, &err) == KS_OK);
	CHECK(corn_check(v, h, LOAD_PAPER, &b, &err) == KS_OK);
	CHECK(corn_solve(v, h, LOAD_PAPER, &a, &err) == KS_OK);
	if (fabs(ks.Dr[3] - b.final.roll / h) > 1e-4 * fabs(ks.Dr[3]))
		printf("     %s: linear %.8g, exact slope %.8g rad per m/s^2\n", what, ks.Dr[3], b.final.roll / h);
	CHECK_NEAR(b.final.roll / h, ks.Dr[3], 1e-4 * fabs(ks.Dr[3]));
	CHECK_NEAR(a.final.roll / h, ks.Dr[3], 1e-4 * fabs(ks.Dr[3]));
	/* and the bar's twist and the tyres' deflections with it */
	CHECK_NEAR(b.final.bar_twist[KS_FRONT] / h, ks.bar_twist[KS_FRONT], 1e-4 * fabs(ks.bar_twist[KS_FRONT]) + 1e-12);
	for (int i = 0; i < KS_NCORNERS; i++) {
		CHECK_NEAR(b.final.tyre_dz[i] / h, ks.tyre_dz[i], 1e-3 * fabs(ks.tyre_dz[i]) + 1e-9);
		CHECK_NEAR(b.fz[i] / h, ks.force[i], 1e-3 * fabs(ks.force[i]) + 1e-6);
	}
}

static void test_linear(void)
{
	TEST("the linear roll step with the bar equals the exact solution's slope at AY -> 0") {
		slope_case(&bar, "bar");
	}
	TEST("the same with tyres 150 N/mm, and with bar and tyres together") {
		struct vehicle v = tyres;
		slope_case(&tyres, "tyres");
		front_bar(&v, 20);
		slope_case(&v, "bar and tyres");
	}
	TEST("paper example unchanged: without bars and tyres the stiffness matrix is the paper's diag(K) + n n^T K4") {
		struct vehicle_kin k;
		design_kin(&paper, &k);
		CHECK(!k.elastic);
		for (int r = 0; r < 3; r++)
			for (int c = 0; c < 3; c++)
				CHECK_NEAR(k.Kmat[r][c], k.n[r] * k.n[c] * k.c[3].K + (r == c ? k.c[r].K : 0), 1e-12);
	}
	TEST("bars, tyres and bushings: with bars and tyres Kmat = T^T Ktot T, Ktot = Ks (I + Ct Ks)^-1, so that Ktot^-1 = Ks^-1 + Ct") {
		struct vehicle v = tyres;
		struct vehicle_kin k;
		front_bar(&v, 20);
		design_kin(&v, &k);
		CHECK(k.elastic);
		/* Ks (Ktot^-1) = I + Ks Ct: check Ktot (I + Ct Ks) = Ks */
		for (int r = 0; r < 4; r++)
			for (int c = 0; c < 4; c++) {
				double s = 0;
				for (int j = 0; j < 4; j++)
					s += k.Ktot[r][j] * ((j == c) + k.Ks[j][c] / k.Kt[j]);
				CHECK_NEAR(s, k.Ks[r][c], 1e-9 * (1 + fabs(k.Ks[r][c])));
			}
		/* the bar couples the two front springs only */
		CHECK(k.Ks[KS_FL][KS_FR] < 0);
		CHECK_NEAR(k.Ks[KS_RL][KS_RR], 0, 0);
		CHECK_NEAR(k.Ks[KS_FL][KS_RL], 0, 0);
	}
}

static void test_bar(void)
{
	TEST("a bar adds nothing in parallel bump and its full rate in opposite travel") {
		struct vehicle_kin k, k0;
		struct vehicle_config cfg;
		struct roll_stiffness rs;
		struct ks_err err;
		double th[2], kt = veh_bar_kt(&bar, KS_FRONT), g;
		design_kin(&bar, &k);
		design_kin(&paper, &k0);
		g = k.bar_gain[KS_FL];
		CHECK(g != 0);
		CHECK_NEAR(k.bar_gain[KS_FR], g, 1e-12 * fabs(g)); /* mirrored ends */
		/* the linear form: parallel (1, 1) sees no bar, opposite (1, -1) its whole 4 kt g^2 */
		CHECK_NEAR(k.Ks[0][0] + k.Ks[0][1] + k.Ks[1][0] + k.Ks[1][1],
			k0.Ks[0][0] + k0.Ks[1][1], 1e-9);
		CHECK_NEAR(k.Ks[0][0] - k.Ks[0][1] - k.Ks[1][0] + k.Ks[1][1],
			k0.Ks[0][0] + k0.Ks[1][1] + 4 * kt * g * g, 1e-9);
		/* exactly: the body 30 mm down (both wheels in bump) twists nothing */
		veh_config_design(&cfg);
		{
			vec3 t = { 0, 0, -30 };
			pose_from_euler(0, 0, 0, t, &cfg.body);
		}
		for (int i = 0; i < KS_NCORNERS; i++)
			CHECK(susp_close(&bar.corner[i], &cfg.body, &cfg.carrier[i], &err) == KS_OK);
		CHECK(veh_bar_angles(&bar, KS_FRONT, &cfg, th, &err) == KS_OK);
		CHECK(fabs(th[0]) > 0.05); /* the arms turned... */
		CHECK_NEAR(th[0] - th[1], 0, 1e-12); /* ...together */
		/* a small roll (opposite travel): the arms turn apart, the bar's
		 * energy is the linear form's */
		veh_config_design(&cfg);
		{
			vec3 t = { 0, 0, 0 };
			pose_from_euler(1e-4, 0, 0, t, &cfg.body);
		}
		for (int i = 0; i < KS_NCORNERS; i++)
			CHECK(susp_close(&bar.corner[i], &cfg.body, &cfg.carrier[i], &err) == KS_OK);
		CHECK(veh_bar_angles(&bar, KS_FRONT, &cfg, th, &err) == KS_OK);
		CHECK_NEAR(th[1], -th[0], 1e-3 * fabs(th[0]));
		CHECK(roll_stiffness(&bar, &rs, &err) == KS_OK);
		{
			double exact = kt * pow((th[0] - th[1]) / 1e-4, 2) * 1e-3 / DEG; /* N m/deg */
			CHECK_NEAR(rs.axle[KS_FRONT].bar_Nm_per_deg, exact, 1e-3 * exact);
			CHECK_NEAR(rs.axle[KS_REAR].bar_Nm_per_deg, 0, 0);
		}
	}
	TEST("the bar's torque is its rate times its twist, and it resists the roll") {
		struct ks_err err;
		CHECK(corn_solve(&bar, 3, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(a.final.bar_twist[KS_FRONT] > 0.05); /* the left (inner) wheel droops: +Y arm turn */
		CHECK_NEAR(a.final.bar_torque[KS_FRONT], veh_bar_kt(&bar, KS_FRONT) * a.final.bar_twist[KS_FRONT], 1e-6);
		CHECK_NEAR(a.final.bar_twist[KS_REAR], 0, 0);
		CHECK(corn_solve(&paper, 3, LOAD_PAPER, &b, &err) == KS_OK);
		CHECK(a.final.roll < 0.5 * b.final.roll);
	}
	TEST("antiroll_bar: a steel bar of 20 mm and 1000 mm active length is 21.741 N m/deg (G 79.3 GPa)") {
		CHECK_NEAR(arb_rate_steel(20, 1000), 21.741, 5e-4);
		struct susp_bar s = { .on = 1, .diameter = 20, .active_length = 1000 };
		CHECK_NEAR(arb_kt(&s), 21.741 * 1000 * DEG, 0.5 * 1000 * DEG * 1e-3);
	}
}

static void test_outputs(void)
{
	TEST("paper example + 8: paper roll stiffness, springs 2 K y^2: front 22.187 N/mm at 770 mm, rear 21.210 at 760 mm (N m/deg)") {
		struct roll_stiffness rs;
		struct ks_err err;
		const double f = 2 * 22.187 * 770 * 770 * 1e-3 / DEG, r = 2 * 21.210 * 760 * 760 * 1e-3 / DEG;
		CHECK(roll_stiffness(&paper, &rs, &err) == KS_OK);
		CHECK_NEAR(rs.axle[KS_FRONT].springs_Nm_per_deg, f, 5e-4 * 2 * 770 * 770 * 1e-3 / DEG);
		CHECK_NEAR(rs.axle[KS_REAR].springs_Nm_per_deg, r, 5e-4 * 2 * 760 * 760 * 1e-3 / DEG);
		CHECK_NEAR(rs.axle[KS_FRONT].total_Nm_per_deg, rs.axle[KS_FRONT].springs_Nm_per_deg, 1e-9);
		CHECK(rs.axle[KS_FRONT].tyres_rigid && rs.axle[KS_FRONT].bar_Nm_per_deg == 0);
		CHECK_NEAR(rs.front_share_pct, 100 * f / (f + r), 0.01);
		/* the roll gradient is paper example's linear roll, 3.04 deg at AY = 3 */
		CHECK_NEAR(rs.gradient_deg_per_g * 3 / ROLL_G, 3.04, 5e-3);
	}
	TEST("bars, tyres and bushings: tyres 150 N/mm in series: tyres 2 kt y^2, total 1 / (1/springs + 1/tyres) per axle") {
		struct roll_stiffness rs, r0;
		struct ks_err err;
		CHECK(roll_stiffness(&tyres, &rs, &err) == KS_OK);
		CHECK(roll_stiffness(&paper, &r0, &err) == KS_OK);
		for (int x = 0; x < KS_NAXLES; x++) {
			double y = x ? 760 : 770, t = 2 * 150 * y * y * 1e-3 / DEG, s = r0.axle[x].springs_Nm_per_deg;
			CHECK(!rs.axle[x].tyres_rigid);
			CHECK_NEAR(rs.axle[x].tyres_Nm_per_deg, t, 1e-9 * t);
			CHECK_NEAR(rs.axle[x].total_Nm_per_deg, 1 / (1 / s + 1 / t), 1e-9 * t);
		}
	}
	TEST("bars, tyres and bushings: with the bar the front roll stiffness is springs + bar and the front share grows") {
		struct roll_stiffness rs, r0;
		struct ks_err err;
		CHECK(roll_stiffness(&bar, &rs, &err) == KS_OK);
		CHECK(roll_stiffness(&paper, &r0, &err) == KS_OK);
		CHECK_NEAR(rs.axle[KS_FRONT].total_Nm_per_deg,
			rs.axle[KS_FRONT].springs_Nm_per_deg + rs.axle[KS_FRONT].bar_Nm_per_deg, 1e-9);
		CHECK(rs.front_share_pct > r0.front_share_pct + 10);
		/* gradient = m g h / total roll stiffness for a symmetric vehicle */
		CHECK_NEAR(rs.gradient_deg_per_g, 1000 * ROLL_G * 900 * 1e-3 / rs.total_Nm_per_deg, 1e-6);
	}
	TEST("static wheel loads add up to m g, and balance the CG's moments, also off-centre") {
		struct wheel_loads w;
		double zero[KS_NCORNERS] = { 0 };
		struct ks_err err;
		struct vehicle v = paper;
		CHECK(wload_fill(&paper, zero, &w, &err) == KS_OK);
		CHECK_NEAR(w.static_N[KS_FL] + w.static_N[KS_FR] + w.static_N[KS_RL] + w.static_N[KS_RR], 1000 * 9.80665, 1e-9);
		/* the paper's: front 9806.65 * 1340 / 2700 shared by two */
		CHECK_NEAR(w.static_N[KS_FL], 9806.65 * 1340 / 2700 / 2, 1e-9);
		CHECK_NEAR(w.static_N[KS_RR], 9806.65 * 1360 / 2700 / 2, 1e-9);
		v3_set(v.cg, 150, 40, 500);
		CHECK(wload_static(&v, w.static_N, &err) == KS_OK);
		double s = 0, mx = 0, my = 0;
		for (int i = 0; i < KS_NCORNERS; i++) {
			s += w.static_N[i];
			mx += w.static_N[i] * v.corner[i].pt[SUSP_CONTACT][0];
			my += w.static_N[i] * v.corner[i].pt[SUSP_CONTACT][1];
		}
		CHECK_NEAR(s, 9806.65, 1e-9);
		CHECK_NEAR(mx, 9806.65 * 150.0, 1e-6);
		CHECK_NEAR(my, 9806.65 * 40.0, 1e-6);
	}
	TEST("with the bar the front axle's load transfer grows (AY 3, both solvers), the changes add up to zero") {
		struct roll_report r0, r1;
		struct ks_err err;
		CHECK(corn_solve(&paper, 3, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(rrep_cornering(&paper, &a, &r0, &err) == KS_OK);
		for (int s = 0; s < 2; s++) {
			CHECK((s ? corn_check : corn_solve)(&bar, 3, LOAD_PAPER, &b, &err) == KS_OK);
			CHECK(rrep_cornering(&bar, &b, &r1, &err) == KS_OK);
			CHECK(r1.loads.transfer_N[KS_FRONT] > r0.loads.transfer_N[KS_FRONT] + 300);
			CHECK(r1.loads.transfer_N[KS_REAR] < r0.loads.transfer_N[KS_REAR]);
			CHECK_NEAR(b.fz[0] + b.fz[1] + b.fz[2] + b.fz[3], 0, 1e-3);
		}
		/* a left turn loads the right (outer) wheels */
		CHECK(r0.loads.transfer_N[KS_FRONT] > 0 && r0.loads.change_N[KS_FR] > 0 && r0.loads.change_N[KS_FL] < 0);
		CHECK(r0.loads.lifted == 0);
		CHECK(r1.bar[KS_FRONT] && !r1.bar[KS_REAR] && r1.tyre_rigid[KS_FL]);
		CHECK_NEAR(r1.bar_torque_Nm[KS_FRONT], 20 * r1.bar_twist_deg[KS_FRONT], 1e-9);
	}
	TEST("lift-off: with the bar at AY 6 the front inner wheel's load reaches zero and is flagged") {
		struct roll_report r;
		struct ks_err err;
		char msg[256];
		CHECK(corn_solve(&bar, 6, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(rrep_cornering(&bar, &a, &r, &err) == KS_OK);
		CHECK(r.loads.lift_off[KS_FL] && !r.loads.lift_off[KS_FR] && !r.loads.lift_off[KS_RL]);
		CHECK(r.loads.load_N[KS_FL] <= 0);
		CHECK(wload_warning(&r.loads, msg, sizeof msg) == 1);
		CHECK(strstr(msg, "wheel FL lifts off") && strstr(msg, "not physical"));
		CHECK(wload_warning(&(struct wheel_loads){ 0 }, msg, sizeof msg) == 0 && msg[0] == 0);
	}
	TEST("analyze's report: the linear step's roll, gradient, loads and tyres (never a NaN)") {
		struct vehicle v = tyres;
		struct vehicle_kin k;
		struct kinestatic ks;
		struct roll_report r;
		struct ks_err err;
		screw6 w;
		front_bar(&v, 20);
		design_kin(&v, &k);
		for (double ay = 0; ay <= 3; ay += 3) {
			veh_cornering_wrench(&v, ay, w);
			CHECK(veh_kinestatic(&k, w, &ks, &err) == KS_OK);
			CHECK(rrep_linear(&v, &k, &ks, ay, &r, &err) == KS_OK);
			CHECK_NEAR(r.roll_gradient_deg_per_g, r.stiffness.gradient_deg_per_g, 1e-9);
			CHECK_NEAR(r.roll_deg, ks.Dr[3] * DEG, 1e-12);
			for (int i = 0; i < KS_NCORNERS; i++)
				CHECK(isfinite(r.loads.load_N[i]) && isfinite(r.tyre_dz_mm[i]) && !r.tyre_rigid[i]);
			CHECK(isfinite(r.bar_twist_deg[KS_FRONT]) && isfinite(r.stiffness.front_share_pct));
		}
		CHECK(r.tyre_dz_mm[KS_FR] > 0 && r.bar_twist_deg[KS_FRONT] > 0);
	}
}

static void test_compliance(void)
{
	TEST("bars, tyres and bushings: compliance, paper FL, bushing 5000 N/mm, ks 30: toe +0.0886, camber +0.0788 deg/kN, lateral 0.6848 mm/kN") {
		struct vehicle v = paper;
		struct cmpl_corner c[KS_NCORNERS];
		struct ks_err err;
		for (int i = 0; i < KS_NCORNERS; i++)
			for (int k = 0; k < SUSP_NWRENCH; k++)
				v.corner[i].bushing[k] = 5000;
		CHECK(cmpl_vehicle(&v, c, &err) == KS_OK);
		CHECK_NEAR(c[KS_FL].toe_deg_per_kN, 0.0886, 5e-5);
		CHECK_NEAR(c[KS_FL].camber_deg_per_kN, 0.0788, 5e-5);
		CHECK_NEAR(c[KS_FL].lateral_mm_per_kN, 0.6848, 5e-5);
		/* the right side is the mirror: the same figures */
		CHECK_NEAR(c[KS_FR].toe_deg_per_kN, c[KS_FL].toe_deg_per_kN, 1e-9);
		CHECK_NEAR(c[KS_FR].camber_deg_per_kN, c[KS_FL].camber_deg_per_kN, 1e-9);
		CHECK_NEAR(c[KS_FR].lateral_mm_per_kN, c[KS_FL].lateral_mm_per_kN, 1e-9);
		/* K is symmetric and K twist = the side force */
		for (int r = 0; r < 6; r++)
			for (int s = 0; s < 6; s++)
				CHECK_NEAR(c[KS_RL].K[r][s], c[KS_RL].K[s][r], 1e-6 * (1 + fabs(c[KS_RL].K[r][s])));
		{
			double f = 0;
			for (int j = 0; j < 6; j++)
				f += c[KS_FL].K[1][j] * c[KS_FL].twist[j];
			CHECK_NEAR(f, -1000, 1e-6);
		}
	}
	TEST("bars, tyres and bushings: stiffer bushings comply less; a bar adds its end to the carrier's stiffness") {
		struct vehicle v = paper;
		struct cmpl_corner c1, c2, c3;
		struct ks_err err;
		for (int k = 0; k < SUSP_NWRENCH; k++)
			v.corner[KS_FL].bushing[k] = 5000;
		CHECK(cmpl_corner(&v.corner[KS_FL], &c1, &err) == KS_OK);
		for (int k = 0; k < SUSP_NWRENCH; k++)
			v.corner[KS_FL].bushing[k] = 10000;
		CHECK(cmpl_corner(&v.corner[KS_FL], &c2, &err) == KS_OK);
		CHECK(c2.lateral_mm_per_kN < c1.lateral_mm_per_kN && fabs(c2.toe_deg_per_kN) < fabs(c1.toe_deg_per_kN));
		front_bar(&v, 20);
		CHECK(cmpl_corner(&v.corner[KS_FL], &c3, &err) == KS_OK);
		CHECK(c3.K[2][2] > c2.K[2][2]);
	}
}

static int load_text(const char *text, struct vehicle *v, struct ks_err *err)
{
	char path[] = "/tmp/ks_rollstiff_XXXXXX";
	int fd = mkstemp(path);
	FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
	enum ks_status st;
	if (!f)
		return -2;
	fputs(text, f);
	fclose(f);
	st = vfile_load(path, v, err);
	unlink(path);
	return st;
}

/* the paper's front corner with one line changed */
static enum ks_status load_front(const char *extra, struct vehicle *v, struct ks_err *err)
{
	char text[4096];
	snprintf(text, sizeof text,
		"return vehicle { mass = 1000, cg = {0, 0, 900},\n"
		"  front = double_wishbone { contact = {1360, 770, 0}, spring = 30,\n"
		"    N1 = {1340, 650, 205}, N3 = {1401.5, 420, 672}, N4 = {1330, 664.5, 687},\n"
		"    N51 = {1294, 420, 666}, N52 = {1509, 420, 678}, N6 = {1220, 702.5, 336.8}, N7 = {1185, 370, 332},\n"
		"    N8 = {1359.5, 736.7, 202}, N91 = {1007, 367.5, 219}, N92 = {1334, 353.5, 212},\n"
		"    %s },\n"
		"  rear = multilink { contact = {-1340, 760, 0}, spring = 30,\n"
		"    N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9}, N4 = {-1360, 680, 690.9}, N5 = {-1492, 465, 682.9},\n"
		"    N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9}, N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9},\n"
		"    N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9}, N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9} },\n"
		"}\n", extra);
	return (enum ks_status)load_text(text, v, err);
}

/* a message on one of load_front's extra fields names their line, the 6th */
#define AT_EXTRA ":6:"
#define BAR_OK "antiroll_bar = { pivot = {1200, 560, 230}, arm = {1380, 560, 240}, link = {1380, 600, 400}, rate = 20 }"

static void test_files(void)
{
	TEST("vehicle files: zhou2020.lua keeps no bar, rigid tyres and no bushings (paper example/optimisation table stand)") {
		for (int i = 0; i < KS_NCORNERS; i++) {
			CHECK(!paper.corner[i].bar.on);
			CHECK(paper.corner[i].tyre_rate == 0);
			CHECK(!cmpl_has_bushings(&paper.corner[i]));
		}
	}
	TEST("vehicle files: elastic_zhou2020.lua gives the bar, tyres and bushings, and saves to the same model") {
		struct vehicle v, back;
		struct ks_err err;
		char p1[] = "/tmp/ks_rs1_XXXXXX", p2[] = "/tmp/ks_rs2_XXXXXX";
		int f1 = mkstemp(p1), f2 = mkstemp(p2);
		FILE *a1 = fdopen(f1, "w+"), *a2 = fdopen(f2, "w+");
		load("vehicles/elastic_zhou2020.lua", &v);
		CHECK(v.corner[KS_FL].bar.on && v.corner[KS_FR].bar.on && !v.corner[KS_RL].bar.on);
		CHECK_NEAR(arb_rate(&v.corner[KS_FR].bar), 20, 0);
		CHECK_NEAR(v.corner[KS_FR].bar.pivot[1], -560, 0);
		CHECK_NEAR(v.corner[KS_RR].tyre_rate, 150, 0);
		CHECK_NEAR(v.corner[KS_FL].bushing[4], 5000, 0);
		CHECK(!v.corner[KS_FL].bushing_each && v.corner[KS_RL].bushing_each);
		CHECK_NEAR(v.corner[KS_RR].bushing[2], 8000, 0); /* the toe link N8-N9 by its key N9 */
		CHECK(vfile_write(a1, &v) == 0);
		fflush(a1);
		CHECK(vfile_load(p1, &back, &err) == KS_OK);
		CHECK(vfile_write(a2, &back) == 0);
		fflush(a2);
		rewind(a1);
		rewind(a2);
		{
			static char t1[16384], t2[16384];
			size_t n1 = fread(t1, 1, sizeof t1 - 1, a1), n2 = fread(t2, 1, sizeof t2 - 1, a2);
			t1[n1] = t2[n2] = 0;
			CHECK(n1 == n2 && !strcmp(t1, t2));
			CHECK(strstr(t1, "antiroll_bar") && strstr(t1, "tyre_rate = 150") && strstr(t1, "N9 = 8000"));
		}
		for (int i = 0; i < KS_NCORNERS; i++) {
			CHECK(!memcmp(&back.corner[i].bar, &v.corner[i].bar, sizeof v.corner[i].bar));
			CHECK(!memcmp(back.corner[i].bushing, v.corner[i].bushing, sizeof v.corner[i].bushing));
			CHECK(back.corner[i].tyre_rate == v.corner[i].tyre_rate);
		}
		fclose(a1);
		fclose(a2);
		unlink(p1);
		unlink(p2);
	}
	TEST("vehicle files: a steel bar (diameter + active_length) and a drop link on the lower arm load and round-trip") {
		struct vehicle v;
		struct ks_err err;
		/* a vertical drop link down to the lower arm, near its ball joint */
		CHECK(load_front("antiroll_bar = { pivot = {1150, 560, 380}, arm = {1300, 560, 390}, "
			"link = {1300, 600, 215}, diameter = 20, active_length = 1000, link_on = \"lower_arm\" }", &v, &err) == KS_OK);
		CHECK(v.corner[KS_FL].bar.link_on == SPRING_ON_LOWER_ARM);
		CHECK_NEAR(arb_rate(&v.corner[KS_FR].bar), 21.741, 5e-4);
		/* both solvers agree with the link on the arm too */
		CHECK(corn_solve(&v, 3, LOAD_PAPER, &a, &err) == KS_OK || !printf("     %s\n", err.msg));
		CHECK(corn_check(&v, 3, LOAD_PAPER, &b, &err) == KS_OK || !printf("     %s\n", err.msg));
		CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.002);
		CHECK(a.final.bar_twist[KS_FRONT] > 0);
		slope_case(&v, "bar on the lower arm");
	}
}

/* a message holds every fragment */
static int says(const char *msg, const char *s1, const char *s2, const char *s3)
{
	int ok = strstr(msg, s1) && (!s2 || strstr(msg, s2)) && (!s3 || strstr(msg, s3));
	if (!ok)
		printf("     message: %s\n", msg);
	return ok;
}

static void test_bad_input(void)
{
	struct vehicle v;
	struct ks_err err;
	TEST("bad input: a drop link that cannot close at some travel names the corner, the link and the travel") {
		struct vehicle w = paper;
		struct vehicle_config cfg;
		struct vehicle_kin k;
		struct corner *l = &w.corner[KS_FL];
		/* an arm along +X and a drop link 10 deg off its line, near full reach */
		l->bar.on = 1;
		l->bar.rate = 20;
		v3_set(l->bar.pivot, 1200, 600, 300);
		v3_set(l->bar.arm, 1380, 600, 300);
		v3_set(l->bar.link, 1380 + 100 * cos(10 / DEG), 600, 300 + 100 * sin(10 / DEG));
		susp_mirror(l, &w.corner[KS_FR]);
		CHECK(veh_validate(&w, &err) == KS_OK);
		veh_config_design(&cfg);
		{
			vec3 t = { 0, 0, 80 }; /* the body up: both wheels 80 mm in rebound */
			pose_from_euler(0, 0, 0, t, &cfg.body);
		}
		for (int i = 0; i < KS_NCORNERS; i++)
			CHECK(susp_close(&w.corner[i], &cfg.body, &cfg.carrier[i], &err) == KS_OK);
		CHECK(veh_kinematics(&w, &cfg, &k, &err) == KS_ECLOSE);
		CHECK(says(err.msg, "front corner FL: antiroll_bar: the drop link arm-link (100.0 mm) cannot close",
			"at wheel travel -8", "(+ bump)"));
	}
	TEST("bad input: a bar whose pivot lies on the arm's end: file, line, corner and item; C check too") {
		CHECK(load_front("antiroll_bar = { pivot = {1200, 560, 230}, arm = {1200, 600, 230}, link = {1380, 600, 400}, rate = 20 }",
			&v, &err) == KS_EINPUT);
		CHECK(says(err.msg, AT_EXTRA " front corner FL: antiroll_bar: the pivot lies on the arm's end", "/tmp/ks_rollstiff_", NULL));
		/* a drop link (almost) in line with the arm cannot turn it */
		CHECK(load_front("antiroll_bar = { pivot = {1200, 560, 230}, arm = {1380, 560, 240}, link = {1250, 600, 230}, "
			"rate = 20, link_on = \"lower_arm\" }", &v, &err) == KS_EINPUT);
		CHECK(says(err.msg, AT_EXTRA " front corner FL: antiroll_bar: the drop link arm-link is in line with the arm", NULL, NULL));
		v = bar;
		v3_copy(v.corner[KS_FL].bar.pivot, v.corner[KS_FL].bar.arm);
		v.corner[KS_FL].bar.arm[1] += 10;
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(says(err.msg, "front corner FL: antiroll_bar: the pivot lies on the arm's end", NULL, NULL));
	}
	TEST("bad input: a zero or negative bar rate or tyre rate is refused with the file, line, corner and item") {
		CHECK(load_front("antiroll_bar = { pivot = {1200, 560, 230}, arm = {1380, 560, 240}, link = {1380, 600, 400}, rate = 0 }",
			&v, &err) == KS_EINPUT);
		CHECK(says(err.msg, AT_EXTRA " front corner FL: antiroll_bar.rate: 0 N m/deg is not a rate > 0 up to 100000 N m/deg", NULL, NULL));
		CHECK(load_front("tyre_rate = -150", &v, &err) == KS_EINPUT);
		CHECK(says(err.msg, AT_EXTRA " front corner FL: tyre_rate: -150 N/mm is not a rate > 0 up to 1e+06 N/mm", NULL, NULL));
		CHECK(load_front("tyre_rate = 0", &v, &err) == KS_EINPUT);
		CHECK(says(err.msg, AT_EXTRA " front corner FL: tyre_rate: 0 N/mm is not a rate > 0 up to 1e+06 N/mm", NULL, NULL));
		CHECK(load_front("bushing = 0", &v, &err) == KS_EINPUT);
		CHECK(says(err.msg, AT_EXTRA " front corner FL: bushing: 0 N/mm is not a rate > 0 up to 1e+06 N/mm", NULL, NULL));
		CHECK(load_front("tyre_rate = true", &v, &err) == KS_EINPUT); /* the vocabulary's check: a number */
		CHECK(says(err.msg, AT_EXTRA " front corner FL: tyre_rate: expected a number (N/mm, vertical; leave it out for a rigid "
			"tyre), got boolean", NULL, NULL));
		/* the C checks, for a model changed by other means */
		v = bar;
		v.corner[KS_FR].bar.rate = -1;
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(says(err.msg, "front corner FR: antiroll_bar.rate: -1 N m/deg is not a rate > 0 up to 100000 N m/deg", NULL, NULL));
		v = paper;
		v.corner[KS_RL].tyre_rate = NAN;
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(says(err.msg, "rear corner RL: tyre_rate: nan N/mm is not a rate > 0 up to 1e+06 N/mm", NULL, NULL));
		v = paper;
		v.corner[KS_RL].tyre_rate = -3;
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(says(err.msg, "rear corner RL: tyre_rate: -3 N/mm is not a rate > 0 up to 1e+06 N/mm", NULL, NULL));
	}
	TEST("bad input: the two ends of a bar disagree (one end only, two rates)") {
		v = bar;
		v.corner[KS_FR].bar.on = 0;
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(says(err.msg, "front axle: antiroll_bar: FL has a bar end and FR none", NULL, NULL));
		v = bar;
		v.corner[KS_FR].bar.rate = 25;
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(says(err.msg, "front axle: antiroll_bar: FL and FR give one bar two rates (20 and 25 N m/deg)", NULL, NULL));
		CHECK(load_front(BAR_OK ", antiroll_bar = 3", &v, &err) == KS_EINPUT);
	}
	TEST("bad input: a bushing rate that makes the compliance singular names the file, line, corner and link") {
		CHECK(load_front("bushing = 5000, bushings = { N91 = 1e-9 }", &v, &err) == KS_ESINGULAR);
		CHECK(says(err.msg, AT_EXTRA " front corner FL: bushing N8-N91: its rate 1e-09 N/mm makes the carrier's compliance singular",
			NULL, NULL));
		CHECK(load_front("bushings = { N51 = 5000, N52 = 5000, N91 = 5000, N92 = 5000 }", &v, &err) == KS_EINPUT);
		CHECK(says(err.msg, AT_EXTRA " front corner FL: bushings: no rate for link N6-N7 (give bushings.N7", NULL, NULL));
		CHECK(load_front("bushings = { N4 = 5000 }", &v, &err) == KS_EINPUT);
		CHECK(says(err.msg, "bushings: 'N4' is not a link's body joint", NULL, NULL));
		/* a corner without bushings, a spring off: no compliance, said so */
		struct cmpl_corner c;
		CHECK(cmpl_corner(&paper.corner[KS_FL], &c, &err) == KS_EINPUT);
		CHECK(says(err.msg, "bushing N4-N51: no rate > 0 given", NULL, NULL));
		v = paper;
		for (int k = 0; k < SUSP_NWRENCH; k++)
			v.corner[KS_RR].bushing[k] = 5000;
		v.corner[KS_RR].spring_off = 1;
		CHECK(veh_validate(&v, &err) == KS_OK); /* spring RR off stays possible */
		static struct cmpl_corner all[KS_NCORNERS];
		CHECK(cmpl_vehicle(&v, all, &err) != KS_OK);
		CHECK(says(err.msg, "front corner FL", NULL, NULL));
		CHECK(cmpl_corner(&v.corner[KS_RR], &c, &err) == KS_ESINGULAR);
		CHECK(says(err.msg, "the strut spring carries no load", NULL, NULL));
	}
	TEST("bad input: a refused vehicle leaves the model as it was") {
		static struct model m;
		static struct vehicle before;
		model_init(&m);
		CHECK(model_commit(&m, &bar, "load", &err) == KS_OK);
		before = m.veh;
		v = bar;
		v.corner[KS_FL].bar.rate = 0;
		CHECK(model_commit(&m, &v, "set", &err) == KS_EINPUT);
		CHECK(!memcmp(&m.veh, &before, sizeof before));
		model_free(&m);
	}
}

static void test_set(void)
{
	static struct model m;
	static struct vehicle next, before;
	struct ks_err err;
	char what[128];
	TEST("model: set a tyre rate, a bushing, a bar's rate and point, each undoable; a refused one changes nothing") {
		model_init(&m);
		CHECK(model_commit(&m, &bar, "load", &err) == KS_OK);
		before = m.veh;
		CHECK(model_set_rate(&m.veh, ks_target_of_axle(KS_FRONT), "tyre_rate", 150, &next, &err) == KS_OK);
		CHECK(next.corner[KS_FL].tyre_rate == 150 && next.corner[KS_FR].tyre_rate == 150 && next.corner[KS_RL].tyre_rate == 0);
		CHECK(model_commit(&m, &next, "set front.tyre_rate 150", &err) == KS_OK);
		CHECK(model_set_rate(&m.veh, ks_target_of_corner(KS_FL), "antiroll_bar.rate", 25, &next, &err) == KS_OK);
		CHECK(next.corner[KS_FR].bar.rate == 25); /* one bar: both ends */
		CHECK(model_commit(&m, &next, "set FL.antiroll_bar.rate 25", &err) == KS_OK);
		CHECK(model_set_rate(&m.veh, ks_target_of_axle(KS_REAR), "bushing", 4000, &next, &err) == KS_OK);
		CHECK(model_commit(&m, &next, "set rear.bushing 4000", &err) == KS_OK);
		CHECK(model_set_rate(&m.veh, ks_target_of_corner(KS_RL), "bushings.N7", 9000, &next, &err) == KS_OK);
		CHECK(next.corner[KS_RL].bushing[1] == 9000 && next.corner[KS_RL].bushing_each && next.corner[KS_RR].bushing[1] == 4000);
		CHECK(model_commit(&m, &next, "set RL.bushings.N7 9000", &err) == KS_OK);
		{
			const double p[3] = { 1200, 570, 230 };
			CHECK(model_set_bar_point(&m.veh, ks_target_of_axle(KS_FRONT), "antiroll_bar.pivot", p, &next, &err) == KS_OK);
			CHECK(next.corner[KS_FR].bar.pivot[1] == -570);
			CHECK(model_commit(&m, &next, "set front.antiroll_bar.pivot", &err) == KS_OK);
		}
		/* refused: zero rates, no bar, unknown link; *out untouched */
		next = m.veh;
		CHECK(model_set_rate(&m.veh, ks_target_of_axle(KS_FRONT), "tyre_rate", 0, &next, &err) == KS_EINPUT);
		CHECK(says(err.msg, "tyre_rate: 0 N/mm is not a rate > 0 up to 1e+06 N/mm", NULL, NULL));
		CHECK(model_set_rate(&m.veh, ks_target_of_axle(KS_REAR), "antiroll_bar.rate", 20, &next, &err) == KS_EINPUT);
		CHECK(says(err.msg, "the rear axle has no anti-roll bar", NULL, NULL));
		CHECK(model_set_rate(&m.veh, ks_target_of_corner(KS_RL), "bushings.N4", 20, &next, &err) == KS_EINPUT);
		CHECK(says(err.msg, "'N4' is not a link's body joint of a multi-link (N5, N7, N9, N11, N13)", NULL, NULL));
		{
			const double p[3] = { 1200, 600, 230 }; /* the arm's end onto the pivot's line along Y */
			CHECK(model_set_bar_point(&m.veh, ks_target_of_axle(KS_FRONT), "antiroll_bar.arm", p, &next, &err) == KS_EINPUT);
			CHECK(says(err.msg, "front corner FL: antiroll_bar: the pivot lies on the arm's end",
				NULL, NULL));
		}
		CHECK(!memcmp(&next, &m.veh, sizeof next));
		for (int u = 0; u < 5; u++)
			CHECK(model_undo(&m, what, sizeof what) == 0);
		CHECK(!strcmp(what, "set front.tyre_rate 150"));
		CHECK(!memcmp(&m.veh, &before, sizeof before));
		model_free(&m);
	}
}

int main(void)
{
	setup();
	test_bar_tyre_figures();
	test_linear();
	test_bar();
	test_outputs();
	test_compliance();
	test_files();
	test_bad_input();
	test_set();
	return check_report();
}
