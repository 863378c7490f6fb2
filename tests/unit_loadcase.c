/* unit_loadcase.c - the steady load cases: braking, traction, combined,
 * the weight.  The paper vehicle's figures (both solvers), and on other
 * vehicles an equilibrium test written here from positions alone: at the
 * solver's answer, the generalised forces of every load for virtual heave,
 * roll and pitch (central differences of the closed linkage's points) sum
 * to zero. */
#include "check.h"
#include "cornering.h"
#include "fixtures.h"

#include <math.h>
#include <stdlib.h>

#define DEG (180.0 / M_PI)
#define V_PAPER "vehicles/zhou2020.lua"
#define V_MACPHERSON "vehicles/macpherson.lua"

static struct cornering *solve(const struct vehicle *v, const struct load_case *lc, int check)
{
	struct cornering *c = malloc(sizeof *c);
	struct ks_err err;
	enum ks_status st = check ? corn_check_lc(v, lc, c, &err) : corn_solve_lc(v, lc, CORN_MAXITER, c, &err);
	if (st) {
		printf("solve failed: %s\n", err.msg);
		exit(1);
	}
	return c;
}

/* one row of the figures: the equilibrium and the springs (NAN: not given) */
struct row {
	const char *what;
	double ay, ax;
	enum load_model model;
	enum ks_brakes brakes;
	int gravity;
	double roll, pitch, heave, spring[4];
};

static void lc_of(const struct vehicle *v, const struct row *r, struct load_case *lc)
{
	corn_load_case(v, r->ay, r->ax, r->model, lc);
	lc->bias = 0.6;
	lc->drive_front = 0.0;
	lc->brakes[0] = lc->brakes[1] = r->brakes;
	lc->gravity = r->gravity;
}

/* ---- the equilibrium from positions --------------------------------------- */

struct placed { vec3 cg, P[4], X[4]; double l[4]; struct pose body; };

/* the body at q = (heave, roll, pitch), every corner closed with P on z = 0 */
static void place(const struct vehicle *v, const struct cornering *c, const double q[3], struct vehicle_config *cfg,
		struct placed *out)
{
	vec3 t = { 0, 0, q[0] };
	struct ks_err err;
	pose_from_euler(q[1], q[2], 0, t, &cfg->body);
	for (int i = 0; i < 4; i++) {
		const struct corner *cn = &v->corner[i];
		const struct susp_layout *L = susp_layout(cn->kind);
		if (susp_close_ground(cn, &cfg->body, 0.0, &cfg->carrier[i], &err)) {
			printf("closure failed: %s\n", err.msg);
			exit(1);
		}
		pose_apply(&cfg->carrier[i], cn->pt[SUSP_CONTACT], out->P[i]);
		pose_apply(&cfg->carrier[i], c->tyre.at_w[i] ? cn->pt[L->wheel_center] : cn->pt[SUSP_CONTACT], out->X[i]);
		out->l[i] = susp_strut_length(cn, &cfg->body, &cfg->carrier[i]);
	}
	pose_apply(&cfg->body, v->cg, out->cg);
	out->body = cfg->body;
}

/* The generalised forces (N, N mm, N mm) of springs, weight, d'Alembert
 * force and tyre forces at the solver's equilibrium c (model linkage, rigid
 * tyres, no bars), the body moved by dq from it. */
static void gen_forces(const struct vehicle *v, const struct cornering *c, const double dq[3], double Q[3])
{
	static const double eps[3] = { 1e-3, 1e-6, 1e-6 };
	double q[3] = { c->final.heave + dq[0], c->final.roll + dq[1], c->final.pitch + dq[2] };
	double m = v->mass, g = c->lc.gravity ? KS_G : 0.0, l0[4], f[4];
	struct vehicle_config cfg = c->cfg;
	struct placed at, pm[2];
	struct pose id;
	vec3 M[4];
	pose_identity(&id);
	place(v, c, q, &cfg, &at);
	for (int i = 0; i < 4; i++) {
		const struct corner *cn = &v->corner[i];
		const struct susp_layout *L = susp_layout(cn->kind);
		vec3 W, PW, F = { c->tyre.fx[i], 0, 0 };
		l0[i] = susp_strut_length(cn, &id, &id);
		f[i] = c->F0[i] + susp_rate(cn) * (l0[i] - at.l[i]);
		pose_apply(&cfg.carrier[i], cn->pt[L->wheel_center], W);
		v3_sub(at.P[i], W, PW);
		v3_cross(PW, F, M[i]); /* the shaft's moment on the body (zero at P) */
		if (!c->tyre.at_w[i])
			v3_set(M[i], 0, 0, 0);
	}
	for (int j = 0; j < 3; j++) {
		double dRt[9], th[3];
		for (int s = 0; s < 2; s++) {
			struct vehicle_config d = cfg;
			double qq[3] = { q[0], q[1], q[2] };
			qq[j] += s ? -eps[j] : eps[j];
			place(v, c, qq, &d, &pm[s]);
		}
		/* the body's small turn: the axial vector of R+ R-^T */
		for (int a = 0; a < 3; a++)
			for (int b = 0; b < 3; b++) {
				dRt[3 * a + b] = 0;
				for (int k = 0; k < 3; k++)
					dRt[3 * a + b] += pm[0].body.R[3 * a + k] * pm[1].body.R[3 * b + k];
			}
		th[0] = 0.5 * (dRt[7] - dRt[5]);
		th[1] = 0.5 * (dRt[2] - dRt[6]);
		th[2] = 0.5 * (dRt[3] - dRt[1]);
		Q[j] = -m * (c->ax * (pm[0].cg[0] - pm[1].cg[0]) + c->ay * (pm[0].cg[1] - pm[1].cg[1]) +
			     g * (pm[0].cg[2] - pm[1].cg[2]));
		for (int i = 0; i < 4; i++)
			Q[j] += f[i] * (pm[0].l[i] - pm[1].l[i]) + c->tyre.fy[i] * (pm[0].P[i][1] - pm[1].P[i][1]) +
				c->tyre.fx[i] * (pm[0].X[i][0] - pm[1].X[i][0]) + M[i][0] * th[0] + M[i][1] * th[1] +
				M[i][2] * th[2];
		Q[j] /= 2 * eps[j];
	}
}

static int in_equilibrium(const struct vehicle *v, const struct cornering *c, const double dq[3])
{
	double Q[3];
	gen_forces(v, c, dq, Q);
	/* N for heave, N mm for the turns: a millionth of the loads' scale */
	return fabs(Q[0]) < 0.05 && fabs(Q[1]) < 50 && fabs(Q[2]) < 50;
}

int main(void)
{
	static const struct row rows[] = {
		{ "brake 5 outboard", 0, -5, LOAD_LINKAGE, KS_BRAKES_OUTBOARD, 0, 0, 1.0730, -6.471,
		  { 831.53, 831.53, -464.78, -464.78 } },
		{ "brake 5 inboard", 0, -5, LOAD_LINKAGE, KS_BRAKES_INBOARD, 0, 0, 1.3301, -3.246,
		  { 907.36, 907.36, -692.88, -692.88 } },
		{ "accel 3 rear drive", 0, 3, LOAD_LINKAGE, KS_BRAKES_OUTBOARD, 0, 0, -0.6681, 7.202,
		  { -591.64, -591.64, 213.73, 213.73 } },
		{ "corner 3 ax -4", 3, -4, LOAD_LINKAGE, KS_BRAKES_OUTBOARD, 0, 2.6395, 0.8839, -4.803,
		  { -248.65, 1608.89, -1256.71, 484.19 } },
		{ "corner 3 gravity paper", 3, 0, LOAD_PAPER, KS_BRAKES_OUTBOARD, 1, 3.4060, -0.0010, 1.600,
		  { NAN, NAN, NAN, NAN } },
		{ "corner 3 gravity linkage", 3, 0, LOAD_LINKAGE, KS_BRAKES_OUTBOARD, 1, 3.1146, 0.0158, 0.758,
		  { -1075.15, 1083.85, -1056.29, 1026.40 } },
		{ "brake 5 gravity", 0, -5, LOAD_LINKAGE, KS_BRAKES_OUTBOARD, 1, 0, 1.0439, -6.317,
		  { 809.32, 809.32, -451.79, -451.79 } },
	};
	struct vehicle paper, mac;
	fixture_load(V_PAPER, &paper);
	fixture_load(V_MACPHERSON, &mac);

	for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++)
		for (int check = 0; check < 2; check++) {
			char name[96];
			struct load_case lc;
			struct cornering *c;
			snprintf(name, sizeof name, "paper vehicle, %s (%s)", rows[r].what,
				check ? "Newton on the virtual work" : "Jacobian iteration");
			lc_of(&paper, &rows[r], &lc);
			c = solve(&paper, &lc, check);
			TEST(name) {
				CHECK(c->converged);
				CHECK_NEAR(c->final.roll * DEG, rows[r].roll, 6e-5);
				CHECK_NEAR(c->final.pitch * DEG, rows[r].pitch, 6e-5);
				CHECK_NEAR(c->final.heave, rows[r].heave, 6e-4);
				for (int i = 0; i < 4; i++)
					if (!isnan(rows[r].spring[i]))
						CHECK_NEAR(c->final.force[i], rows[r].spring[i], 1e-2);
				if (lc.gravity) {
					CHECK_NEAR(c->F0[KS_FL], 2829.71, 6e-3);
					CHECK_NEAR(c->F0[KS_RR], 2937.32, 6e-3);
				}
			}
			free(c);
		}

	TEST("tyre forces: the braking force split by the bias, the traction on the driven axle") {
		struct load_case lc;
		struct tyre_forces t;
		corn_load_case(&paper, 0, -5, LOAD_LINKAGE, &lc);
		lc.bias = 0.7;
		lc.brakes[KS_REAR] = KS_BRAKES_INBOARD;
		corn_tyre_loads(&paper, &lc, &t);
		CHECK_NEAR(t.fx[KS_FL] + t.fx[KS_FR], -0.7 * 5000, 1e-9);
		CHECK_NEAR(t.fx[KS_RL], -0.15 * 5000, 1e-9);
		CHECK(!t.at_w[KS_FL] && t.at_w[KS_RR]);
		lc.ax = 2;
		lc.drive_front = 0.25;
		corn_tyre_loads(&paper, &lc, &t);
		CHECK_NEAR(t.fx[KS_FR], 0.125 * 2000, 1e-9);
		CHECK_NEAR(t.fx[KS_RL], 0.375 * 2000, 1e-9);
		CHECK(t.at_w[KS_FL] && t.at_w[KS_RL]); /* the drive shafts */
	}

	TEST("gravity: the preloads make the design position the equilibrium under the weight alone") {
		struct load_case lc;
		struct cornering *c;
		corn_load_case(&paper, 0, 0, LOAD_LINKAGE, &lc);
		lc.gravity = 1;
		c = solve(&paper, &lc, 0);
		CHECK(c->converged);
		CHECK(fabs(c->final.heave) < 1e-6 && fabs(c->final.pitch) < 1e-9 && fabs(c->final.roll) < 1e-9);
		/* the wheels' static loads carry the weight */
		CHECK_NEAR(c->N0[0] + c->N0[1] + c->N0[2] + c->N0[3], 1000 * KS_G, 1e-6);
		free(c);
	}

	{
		/* other vehicles, masses, CG heights, biases, brakes and drives */
		struct vehicle heavy = paper;
		struct { const char *what; const struct vehicle *v; double ay, ax, bias, front; enum ks_brakes b; int grav; }
			cases[] = {
			{ "MacPherson, braking 6, bias 0.7, inboard", &mac, 0, -6, 0.7, 0, KS_BRAKES_INBOARD, 0 },
			{ "MacPherson, combined 4 and -3, gravity", &mac, 4, -3, 0.65, 0, KS_BRAKES_OUTBOARD, 1 },
			{ "1500 kg, CG 600 mm high and 120 mm forward, all-wheel drive 0.4, AX 4", &heavy, 2, 4, 0.6, 0.4,
			  KS_BRAKES_OUTBOARD, 1 },
			{ "1500 kg, braking 7, bias 0.8, inboard, AY -2.5", &heavy, -2.5, -7, 0.8, 0, KS_BRAKES_INBOARD, 0 },
		};
		heavy.mass = 1500;
		heavy.cg[0] = 120;
		heavy.cg[2] = 600;
		for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
			struct load_case lc;
			struct cornering *c, *x;
			static const double none[3] = { 0, 0, 0 }, off[3] = { 0, 0, 1e-4 }; /* 0.006 deg of pitch */
			corn_load_case(cases[k].v, cases[k].ay, cases[k].ax, LOAD_LINKAGE, &lc);
			lc.bias = cases[k].bias;
			lc.drive_front = cases[k].front;
			lc.brakes[0] = lc.brakes[1] = cases[k].b;
			lc.gravity = cases[k].grav;
			c = solve(cases[k].v, &lc, 0);
			x = solve(cases[k].v, &lc, 1);
			TEST(cases[k].what) {
				CHECK(c->converged && x->converged);
				CHECK(in_equilibrium(cases[k].v, c, none));
				/* the test can fail: 0.006 deg away is out of balance */
				CHECK(!in_equilibrium(cases[k].v, c, off));
				CHECK_NEAR(c->final.pitch * DEG, x->final.pitch * DEG, 1e-4);
				CHECK_NEAR(c->final.roll * DEG, x->final.roll * DEG, 1e-4);
				CHECK_NEAR(c->final.heave, x->final.heave, 1e-3);
			}
			free(c);
			free(x);
		}
	}
	return check_report();
}
