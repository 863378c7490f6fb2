/* unit_rocker_bar.c - an anti-roll bar driven by the rockers and a heave
 * (third) spring between an axle's two rockers, on the paper's vehicle with
 * the pushrod rocker of the rocker guide in front.  Each figure against an
 * independent computation written here: the bar arm's angle by Newton on
 * the drop link's length to the rocker point (the rocker's angle by Newton
 * on the rod's length, the rod's point on the lower arm turned about its
 * pivots), the heave spring's length from the two rockers' angles closed
 * the same way, the roll stiffness the bar adds against a central
 * difference of the bar's energy over the body's roll (both wheels closed
 * on the ground), the heave spring's rate of lengthening against a central
 * difference of its length over the wheel's travel; the heave spring adds
 * nothing to the roll stiffness and lessens the pitch in braking; the two
 * cornering solvers agree.  In the records (tests/data/zhou2020_rockers.lua):
 * corner check's heave springs at the check's own equilibrium and their
 * differences against the closure here, and the roll table's heave spring
 * row against a central difference of its energy over the body's roll. */
#include "antiroll.h"
#include "check.h"
#include "commands.h"
#include "compliance.h"
#include "cornering.h"
#include "lua_vehicle.h"
#include "rocker.h"
#include "roll_stiffness.h"
#include "rotate_about.h"

#include <stdlib.h>
#include <string.h>

static struct vehicle rock, bar, heave, both;

static const struct susp_rocker paper_rocker = { 1, ROCKER_ON_LOWER_ARM,
	{ { 1350, 700, 215 }, { 1350, 440, 640 } }, { { 1300, 380, 600 }, { 1400, 380, 600 } },
	{ { 1350, 400, 680 }, { 1350, 150, 700 } } };
/* the bar's arm along X at the rocker's height less 100 mm, its drop link
 * up to a rocker point level with the rocker's axis */
static const struct susp_bar rocker_bar = { .on = 1, .pivot = { 1250, 430, 500 }, .arm = { 1350, 430, 500 },
	.link = { 1350, 430, 600 }, .link_on = SPRING_ON_CARRIER, .link_rocker = 1, .rate = 10 };
static const struct susp_heave third = { 1, 50, { 1350, 380, 650 }, { 1350, -380, 650 } };

static void build(struct vehicle *v, const struct vehicle *paper, int with_bar, int with_heave)
{
	struct ks_err err;
	*v = *paper;
	v->corner[KS_FL].rocker = paper_rocker;
	if (with_bar)
		v->corner[KS_FL].bar = rocker_bar;
	if (with_heave)
		v->corner[KS_FL].heave = third;
	susp_mirror(&v->corner[KS_FL], &v->corner[KS_FR]);
	if (veh_validate(v, &err)) {
		printf("the test vehicle is refused: %s\n", err.msg);
		exit(1);
	}
}

static void load(void)
{
	static struct vehicle paper;
	struct ks_err err;
	if (vfile_load("vehicles/zhou2020.lua", &paper, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		exit(1);
	}
	build(&rock, &paper, 0, 0);
	build(&bar, &paper, 1, 0);
	build(&heave, &paper, 0, 1);
	build(&both, &paper, 1, 1);
}

/* ---- the independent closure ---------------------------------------------------- */

/* the angle th about A, e from th0 at which |p(th) - M| = len, by Newton */
static double newton(const vec3 A, const vec3 e, const vec3 p, const vec3 M, double len, double th0)
{
	double th = th0;
	for (int it = 0; it < 60; it++) {
		double h = 1e-7, f0, f1;
		vec3 q;
		rotate_about(A, e, th, p, q);
		f0 = v3_dist(q, M) - len;
		rotate_about(A, e, th + h, p, q);
		f1 = v3_dist(q, M) - len;
		if (fabs(f0) < 1e-13)
			break;
		th -= f0 * h / (f1 - f0);
	}
	return th;
}

/* In the body's frame, corner c's carrier at `carrier` with the body at
 * `body`: the rod's point on the lower arm (N8 on N91-N92), turned about
 * the pivots by the angle that takes the ball joint to its place; the
 * rocker's angle by Newton on the rod's length. */
static double rocker_angle(const struct corner *c, const struct pose *body, const struct pose *carrier)
{
	const struct susp_rocker *r = &c->rocker;
	const double *N8 = c->pt[susp_point_index(c->kind, "N8")], *B = c->pt[susp_point_index(c->kind, "N91")],
		     *C = c->pt[susp_point_index(c->kind, "N92")];
	vec3 e, ball, wb, r0, r1, n, M, ea;
	pose_apply(carrier, N8, wb);
	pose_invert_apply(body, wb, ball);
	v3_sub(C, B, e);
	v3_normalize(e, e);
	v3_sub(N8, B, r0);
	v3_sub(ball, B, r1);
	{
		double d0 = v3_dot(r0, e), d1 = v3_dot(r1, e);
		for (int j = 0; j < 3; j++)
			r0[j] -= d0 * e[j], r1[j] -= d1 * e[j];
	}
	v3_cross(r0, r1, n);
	rotate_about(B, e, atan2(v3_dot(n, e), v3_dot(r0, r1)), r->rod[0], M);
	v3_sub(r->axis[1], r->axis[0], ea);
	v3_normalize(ea, ea);
	return newton(r->axis[0], ea, r->rod[1], M, v3_dist(r->rod[0], r->rod[1]), 0.0);
}

/* a rocker point p (design) of corner c turned by the rocker's angle th, body frame */
static void rocker_pt(const struct corner *c, double th, const vec3 p, vec3 out)
{
	vec3 e;
	v3_sub(c->rocker.axis[1], c->rocker.axis[0], e);
	v3_normalize(e, e);
	rotate_about(c->rocker.axis[0], e, th, p, out);
}

/* the bar arm's angle about Y through its pivot: its end at the drop link's
 * length from the rocker point */
static double bar_angle(const struct corner *c, const struct pose *body, const struct pose *carrier)
{
	static const vec3 ey = { 0, 1, 0 };
	const struct susp_bar *b = &c->bar;
	vec3 T;
	rocker_pt(c, rocker_angle(c, body, carrier), b->link, T);
	return newton(b->pivot, ey, b->arm, T, v3_dist(b->arm, b->link), 0.0);
}

/* the heave spring's length, both front rockers closed */
static double heave_len(const struct vehicle *v, const struct vehicle_config *cfg)
{
	const struct corner *l = &v->corner[KS_FL], *r = &v->corner[KS_FR];
	vec3 pl, pr;
	rocker_pt(l, rocker_angle(l, &cfg->body, &cfg->carrier[KS_FL]), l->heave.left, pl);
	rocker_pt(r, rocker_angle(r, &cfg->body, &cfg->carrier[KS_FR]), r->heave.right, pr);
	return v3_dist(pl, pr);
}

/* the configuration with the body at `body`, every wheel closed on the ground */
static void closed(const struct vehicle *v, const struct pose *body, struct vehicle_config *cfg)
{
	struct ks_err err;
	veh_config_design(cfg);
	cfg->body = *body;
	for (int i = 0; i < KS_NCORNERS; i++)
		if (susp_close_ground(&v->corner[i], body, 0.0, &cfg->carrier[i], &err)) {
			printf("closure: %s\n", err.msg);
			exit(1);
		}
}

/* the energy (N mm) of the front bar (bar_or_heave 0) or heave spring (1)
 * with the body rolled by phi about X, every wheel closed on the ground */
static double roll_energy(const struct vehicle *v, int bar_or_heave, double phi)
{
	struct pose body;
	struct vehicle_config cfg;
	vec3 t = { 0, 0, 0 };
	double x;
	pose_from_euler(phi, 0.0, 0.0, t, &body);
	closed(v, &body, &cfg);
	if (bar_or_heave) {
		x = heave_len(v, &cfg) - v3_dist(v->corner[KS_FL].heave.left, v->corner[KS_FL].heave.right);
		return 0.5 * v->corner[KS_FL].heave.rate * x * x;
	}
	x = bar_angle(&v->corner[KS_FL], &body, &cfg.carrier[KS_FL]) - bar_angle(&v->corner[KS_FR], &body, &cfg.carrier[KS_FR]);
	return 0.5 * arb_kt(&v->corner[KS_FL].bar) * x * x;
}

/* the configuration with the body at rest, FL at travel sl, FR at sr (mm, + bump) */
static void at_travel(const struct vehicle *v, double sl, double sr, struct vehicle_config *cfg)
{
	struct ks_err err;
	veh_config_design(cfg);
	if (susp_close_ground(&v->corner[KS_FL], &cfg->body, sl, &cfg->carrier[KS_FL], &err) ||
	    susp_close_ground(&v->corner[KS_FR], &cfg->body, sr, &cfg->carrier[KS_FR], &err)) {
		printf("closure: %s\n", err.msg);
		exit(1);
	}
}

static void test_bar(void)
{
	TEST("rocker bar: the arm's angle equals the drop link's closure to the rocker point written here, -25 .. +25 mm, both sides, the body rolled") {
		for (double s = -25; s <= 25.001; s += 12.5) {
			struct vehicle_config cfg;
			struct ks_err err;
			double th[2];
			at_travel(&bar, s, -s / 2, &cfg);
			CHECK(veh_bar_angles(&bar, KS_FRONT, &cfg, th, &err) == KS_OK);
			CHECK_NEAR(th[0], bar_angle(&bar.corner[KS_FL], &cfg.body, &cfg.carrier[KS_FL]), 1e-10);
			CHECK_NEAR(th[1], bar_angle(&bar.corner[KS_FR], &cfg.body, &cfg.carrier[KS_FR]), 1e-10);
			if (s > 20)
				CHECK(fabs(th[0]) > 0.05); /* the rocker turns the arm */
		}
		{
			struct pose body;
			struct vehicle_config cfg;
			struct ks_err err;
			double th[2];
			vec3 t = { 0, 0, 5 };
			pose_from_euler(0.03, 0.01, 0.0, t, &body);
			closed(&bar, &body, &cfg);
			CHECK(veh_bar_angles(&bar, KS_FRONT, &cfg, th, &err) == KS_OK);
			CHECK_NEAR(th[0], bar_angle(&bar.corner[KS_FL], &cfg.body, &cfg.carrier[KS_FL]), 1e-10);
			CHECK_NEAR(th[1], bar_angle(&bar.corner[KS_FR], &cfg.body, &cfg.carrier[KS_FR]), 1e-10);
		}
	}
	TEST("rocker bar: the roll stiffness it adds (analyze) equals a central difference of its energy over the body's roll, both wheels closed") {
		struct roll_stiffness rs, r0;
		struct ks_err err;
		double h = 1e-3, E[3], d2;
		for (int k = 0; k < 3; k++)
			E[k] = roll_energy(&bar, 0, (k - 1) * h);
		d2 = (E[0] - 2 * E[1] + E[2]) / (h * h) * 1e-3 * M_PI / 180.0; /* N mm/rad -> N m/deg */
		CHECK(roll_stiffness(&bar, &rs, &err) == KS_OK);
		CHECK(roll_stiffness(&rock, &r0, &err) == KS_OK);
		CHECK_NEAR(rs.axle[KS_FRONT].bar_Nm_per_deg, 676.9455, 5e-4);
		CHECK_NEAR(rs.axle[KS_FRONT].bar_Nm_per_deg, d2, 2e-3 * d2);
		CHECK_NEAR(rs.axle[KS_FRONT].total_Nm_per_deg - r0.axle[KS_FRONT].total_Nm_per_deg, d2, 2e-3 * d2);
		CHECK_NEAR(rs.axle[KS_REAR].total_Nm_per_deg, r0.axle[KS_REAR].total_Nm_per_deg, 1e-9);
	}
	TEST("rocker bar: corner 3: roll 1.7423 deg (3.1161 without the bar), the paper's procedure and the exact check agree") {
		static struct cornering a, b, c0;
		struct ks_err err;
		CHECK(corn_solve(&bar, 3, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(corn_check(&bar, 3, LOAD_PAPER, &b, &err) == KS_OK);
		CHECK(corn_solve(&rock, 3, LOAD_PAPER, &c0, &err) == KS_OK);
		CHECK(a.converged && b.converged);
		CHECK_NEAR(a.final.roll * 180 / M_PI, 1.7423, 5e-5);
		CHECK_NEAR(c0.final.roll * 180 / M_PI, 3.1161, 5e-5);
		CHECK_NEAR(a.final.roll * 180 / M_PI, b.final.roll * 180 / M_PI, 1e-4);
		CHECK_NEAR(a.final.pitch * 180 / M_PI, b.final.pitch * 180 / M_PI, 1e-4);
		CHECK_NEAR(a.final.heave, b.final.heave, 1e-3);
		CHECK_NEAR(a.final.bar_twist[KS_FRONT], b.final.bar_twist[KS_FRONT], 1e-6);
		CHECK(fabs(a.final.bar_twist[KS_FRONT]) > 0.01);
	}
	TEST("rocker bar: link_on \"rocker\" on a corner without a rocker is refused naming the field") {
		static struct vehicle v;
		struct ks_err err;
		v = rock;
		v.corner[KS_RL].bar = rocker_bar;
		susp_mirror(&v.corner[KS_RL], &v.corner[KS_RR]);
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "antiroll_bar.link_on") != NULL);
		CHECK(strstr(err.msg, "no rocker") != NULL);
	}
}

static void test_heave(void)
{
	TEST("heave spring: its length equals the two rockers' closures written here, the wheels at different travels") {
		static const double s[][2] = { { 0, 0 }, { 20, 20 }, { 25, -10 }, { -20, 15 }, { -25, -25 } };
		for (size_t k = 0; k < sizeof s / sizeof s[0]; k++) {
			struct vehicle_config cfg;
			struct ks_err err;
			double len;
			at_travel(&heave, s[k][0], s[k][1], &cfg);
			CHECK(veh_heave_length(&heave, KS_FRONT, &cfg, NULL, &len, NULL, &err) == KS_OK);
			CHECK_NEAR(len, heave_len(&heave, &cfg), 1e-9);
			if (k == 0)
				CHECK_NEAR(len, 760, 1e-9);
			if (k == 1)
				CHECK(len < 760 - 10); /* both rockers pull it in: it is a heave spring */
		}
	}
	TEST("heave spring: its rate of lengthening per mm of each virtual spring equals a central difference of the closed length over that wheel's travel") {
		struct vehicle_kin k;
		struct ks_err err;
		CHECK(veh_kinematics_design(&heave, &k, &err) == KS_OK);
		for (int s = 0; s < 2; s++) {
			struct vehicle_config lo, hi;
			double h = 1e-3, rHS = scr_reciprocal(k.c[s].r_H, k.c[s].S_H), fd;
			at_travel(&heave, s ? 0 : -h, s ? -h : 0, &lo);
			at_travel(&heave, s ? 0 : h, s ? h : 0, &hi);
			/* the wheel rising by h is the body sinking at P: dl = -h */
			fd = -(heave_len(&heave, &hi) - heave_len(&heave, &lo)) / (2 * h);
			CHECK_NEAR(k.heave_gain[s], fd, 1e-6 * fmax(1.0, fabs(fd)));
			CHECK(fabs(fd) > 0.5);
			(void)rHS;
		}
		CHECK_NEAR(k.heave_gain[0], k.heave_gain[1], 1e-9);
		CHECK_NEAR(k.Ks[0][1], 50 * k.heave_gain[0] * k.heave_gain[1], 1e-9);
		CHECK(k.Ks[0][1] > 0); /* the bar's coupling has the other sign */
	}
	TEST("heave spring: no roll stiffness (analyze's roll, the heave spring's energy over the body's roll), pitch 1.0038 -> 0.6894 deg in brake 5") {
		struct roll_stiffness a, b;
		struct ks_err err;
		static struct cornering p0, p1, c1;
		struct load_case lc;
		double h = 1e-4, E[3];
		CHECK(roll_stiffness(&heave, &a, &err) == KS_OK);
		CHECK(roll_stiffness(&rock, &b, &err) == KS_OK);
		CHECK_NEAR(a.axle[KS_FRONT].total_Nm_per_deg, b.axle[KS_FRONT].total_Nm_per_deg, 1e-9);
		CHECK_NEAR(a.gradient_deg_per_g, b.gradient_deg_per_g, 1e-9);
		for (int k = 0; k < 3; k++)
			E[k] = roll_energy(&heave, 1, (k - 1) * h);
		/* its length changes as the roll squared: the difference of its
		 * energy (as roll^4) vanishes with h, 0.00016 N m/deg at 1e-3 rad */
		CHECK(fabs((E[0] - 2 * E[1] + E[2]) / (h * h)) * 1e-3 * M_PI / 180.0 < 1e-4);
		corn_load_case(&rock, 0.0, -5.0, LOAD_PAPER, &lc);
		CHECK(corn_solve_lc(&rock, &lc, CORN_MAXITER, &p0, &err) == KS_OK);
		corn_load_case(&heave, 0.0, -5.0, LOAD_PAPER, &lc);
		CHECK(corn_solve_lc(&heave, &lc, CORN_MAXITER, &p1, &err) == KS_OK);
		CHECK(corn_check_lc(&heave, &lc, &c1, &err) == KS_OK);
		CHECK_NEAR(p0.final.pitch * 180 / M_PI, 1.0038, 5e-5);
		CHECK_NEAR(p1.final.pitch * 180 / M_PI, 0.6894, 5e-5);
		CHECK_NEAR(p1.final.pitch, c1.final.pitch, 2e-6);
		CHECK_NEAR(p1.final.heave, c1.final.heave, 1e-3);
	}
	TEST("heave spring: corner 3 with the bar: roll 1.7423 -> 1.7295 deg (the rocker's rising ratio makes it work in roll at second order), the two solvers agree") {
		static struct cornering a, b;
		struct ks_err err;
		CHECK(corn_solve(&both, 3, LOAD_PAPER, &a, &err) == KS_OK);
		CHECK(corn_check(&both, 3, LOAD_PAPER, &b, &err) == KS_OK);
		CHECK_NEAR(a.final.roll * 180 / M_PI, 1.7295, 5e-5);
		CHECK_NEAR(a.final.roll * 180 / M_PI, b.final.roll * 180 / M_PI, 1e-4);
		CHECK_NEAR(a.final.heave, b.final.heave, 1e-3);
	}
	TEST("heave spring: refused on an axle without rockers, and with a point on a rocker's axis, naming the field") {
		static struct vehicle v;
		struct ks_err err;
		v = rock;
		v.corner[KS_RL].heave = third;
		v.corner[KS_RR].heave = third;
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "heave_spring") != NULL && strstr(err.msg, "no rocker") != NULL);
		v = heave;
		v.corner[KS_FL].heave.left[1] = 380, v.corner[KS_FL].heave.left[2] = 600;
		v.corner[KS_FR].heave = v.corner[KS_FL].heave;
		CHECK(veh_validate(&v, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "heave_spring.left") != NULL);
	}
}

/* the rocker's spring length with the carrier displaced by the twist T, body at rest */
static double spring_len(const struct corner *c, const screw6 T)
{
	struct pose id, carrier;
	vec3 Q;
	pose_identity(&id);
	pose_identity(&carrier);
	pose_displace(&carrier, T);
	rocker_pt(c, rocker_angle(c, &id, &carrier), c->rocker.spring[0], Q);
	return v3_dist(Q, c->rocker.spring[1]);
}

static void test_compliance(void)
{
	TEST("compliance: the rocker's spring in the carrier's stiffness is ks q q^T, q a central difference of the spring's length closed here over the carrier's twist") {
		struct corner c = rock.corner[KS_FL], off;
		double K[6][6], K0[6][6], q[6], h = 1e-6, big = 0;
		struct ks_err err;
		for (int k = 0; k < SUSP_NWRENCH; k++)
			c.bushing[k] = 5000;
		off = c;
		off.spring_off = 1;
		CHECK(cmpl_stiffness(&c, K, &err) == KS_OK);
		CHECK(cmpl_stiffness(&off, K0, &err) == KS_OK);
		for (int j = 0; j < 6; j++) {
			screw6 T = { 0, 0, 0, 0, 0, 0 };
			double lp, lm;
			T[j] = h;
			lp = spring_len(&c, T);
			T[j] = -h;
			lm = spring_len(&c, T);
			q[j] = (lp - lm) / (2 * h);
		}
		for (int a = 0; a < 6; a++)
			big = fmax(big, c.ks * q[a] * q[a]);
		for (int a = 0; a < 6; a++)
			for (int b = 0; b < 6; b++)
				CHECK_NEAR(K[a][b] - K0[a][b], c.ks * q[a] * q[b], 1e-6 * big);
		CHECK(fabs(q[2]) > 0.5); /* the wheel's rise works the spring */
	}
}

/* ---- the records: corner check's heave springs, the roll table's row ----------- */

static struct session ses;

static struct rec *run(const char *line)
{
	struct rec *r = NULL;
	struct ks_err err;
	if (cmd_exec(&ses, line, &r, &err)) {
		printf("     %s: %s\n", line, err.msg);
		exit(1);
	}
	return r;
}

/* the heave spring's length change, force and rockers' angles (deg) in cfg, closed here */
static void heave_closed(const struct vehicle *v, const struct vehicle_config *cfg, double f[4])
{
	const struct corner *l = &v->corner[KS_FL], *r = &v->corner[KS_FR];
	f[0] = heave_len(v, cfg) - v3_dist(l->heave.left, l->heave.right);
	f[1] = -l->heave.rate * f[0];
	f[2] = rocker_angle(l, &cfg->body, &cfg->carrier[KS_FL]) * 180 / M_PI;
	f[3] = rocker_angle(r, &cfg->body, &cfg->carrier[KS_FR]) * 180 / M_PI;
}

/* the candidates for the word after "set" hold want (or, with 0, do not) */
static int set_offers(const char *want)
{
	static const char *const set[] = { "set" };
	int files, hit = 0;
	char **v = cmd_complete(&ses, 1, (char **)set, &files);
	for (int i = 0; v && v[i]; i++)
		hit |= !strcmp(v[i], want);
	gram_free_list(v);
	return hit;
}

static void test_records(void)
{
	static const char *const key[4] = { "length_change_mm", "force_N", "rocker_angle_left_deg",
		"rocker_angle_right_deg" };
	session_init(&ses);
	rec_free(run("load tests/data/zhou2020_rockers.lua"));
	TEST("corner 3 check: the check's heave spring (length change, force, both rockers' angles) is the closure written here at the check's own equilibrium, and the difference lines are paper - check of the same") {
		static struct cornering c, x;
		const struct vehicle *v = &ses.model.veh;
		struct ks_err err;
		struct rec *r = run("corner 3 check");
		double fc[4], fx[4];
		char path[128];
		CHECK(corn_solve(v, 3, LOAD_PAPER, &c, &err) == KS_OK);
		CHECK(corn_check(v, 3, LOAD_PAPER, &x, &err) == KS_OK);
		heave_closed(v, &c.cfg, fc);
		heave_closed(v, &x.cfg, fx);
		CHECK_NEAR(rec_get_num(r, "check.roll_deg", 0), 1.7295, 5e-5);
		CHECK_NEAR(rec_get_num(r, "check.heave_springs.front.rate_N_per_mm", 0), 50, 0);
		for (int k = 0; k < 4; k++) {
			snprintf(path, sizeof path, "check.heave_springs.front.%s", key[k]);
			CHECK_NEAR(rec_get_num(r, path, NAN), fx[k], 1e-8 * fmax(1, fabs(fx[k])));
			snprintf(path, sizeof path, "heave_springs.front.%s", key[k]);
			CHECK_NEAR(rec_get_num(r, path, NAN), fc[k], 1e-8 * fmax(1, fabs(fc[k])));
			snprintf(path, sizeof path, "difference.heave_springs.front.%s", key[k]);
			CHECK_NEAR(rec_get_num(r, path, NAN), fc[k] - fx[k], 1e-8 * fmax(1, fabs(fc[k])));
			CHECK(fabs(fx[k]) > 1); /* the spring works: 1.46 mm, -72.9 N, -15.18 and -13.45 deg */
		}
		CHECK(fabs(fx[2] - fx[3]) > 1); /* in roll the two rockers' angles differ */
		CHECK(rec_get(r, "check.heave_springs.rear") == NULL);
		CHECK(rec_get(r, "difference.heave_springs.rear") == NULL);
		rec_free(r);
	}
	TEST("brake 5 check: the check's heave spring and its difference, against the closure here") {
		static struct cornering c, x;
		const struct vehicle *v = &ses.model.veh;
		struct load_case lc;
		struct ks_err err;
		struct rec *r = run("brake 5 check");
		double fc[4], fx[4];
		corn_load_case(v, 0.0, -5.0, LOAD_PAPER, &lc);
		CHECK(corn_solve_lc(v, &lc, CORN_MAXITER, &c, &err) == KS_OK);
		CHECK(corn_check_lc(v, &lc, &x, &err) == KS_OK);
		heave_closed(v, &c.cfg, fc);
		heave_closed(v, &x.cfg, fx);
		CHECK_NEAR(rec_get_num(r, "check.heave_springs.front.force_N", NAN), fx[1], 1e-8 * fmax(1, fabs(fx[1])));
		CHECK_NEAR(rec_get_num(r, "difference.heave_springs.front.length_change_mm", NAN), fc[0] - fx[0], 1e-9);
		CHECK(fabs(fx[0]) > 0.1);
		rec_free(r);
	}
	TEST("roll table: the heave spring's row is its roll stiffness kh (h_L y_L + h_R y_R)^2: 0 on mirrored rockers, and on a heave spring whose right point is not the left's mirror a central difference of its energy over the body's roll, both wheels closed") {
		struct rec *r = run("corner 3");
		const struct rec *rear;
		struct roll_stiffness rs;
		struct ks_err err;
		double h = 1e-3, E[3], d2, row, before;
		CHECK(rec_get_num(r, "axles.front.heave_spring_Nm_per_deg", NAN) == 0);
		rear = rec_get(r, "axles.rear.heave_spring_Nm_per_deg");
		CHECK(rear && rear->type == REC_NULL); /* "none" */
		before = rec_get_num(r, "axles.front.roll_stiffness_Nm_per_deg", NAN);
		rec_free(r);
		rec_free(run("set front.heave_spring.right 1350 -330 700"));
		for (int k = 0; k < 3; k++)
			E[k] = roll_energy(&ses.model.veh, 1, (k - 1) * h);
		d2 = (E[0] - 2 * E[1] + E[2]) / (h * h) * 1e-3 * M_PI / 180.0; /* N mm/rad -> N m/deg */
		r = run("analyze");
		row = rec_get_num(r, "axles.front.heave_spring_Nm_per_deg", NAN);
		CHECK_NEAR(row, d2, 2e-3 * d2);
		CHECK(d2 > 100); /* 168.4 N m/deg */
		/* it is in the axle's roll stiffness (rigid tyres: the rows add up) */
		CHECK(roll_stiffness(&ses.model.veh, &rs, &err) == KS_OK);
		CHECK_NEAR(rec_get_num(r, "axles.front.roll_stiffness_Nm_per_deg", NAN), before + row, 1e-6 * before);
		CHECK_NEAR(rs.axle[KS_FRONT].total_Nm_per_deg, before + row, 1e-6 * before);
		rec_free(r);
		rec_free(run("undo"));
	}
	TEST("set completes the rocker's, the heave spring's points and rate where the corner has them") {
		static const char *const front[] = { "front.rocker.rod1", "FL.rocker.rod2", "FR.rocker.axis1",
			"front.rocker.axis2", "front.rocker.spring1", "FL.rocker.spring2", "front.heave_spring.rate",
			"front.heave_spring.left", "FR.heave_spring.right" };
		for (size_t k = 0; k < sizeof front / sizeof front[0]; k++)
			CHECK(set_offers(front[k]));
		CHECK(!set_offers("rear.rocker.rod1"));          /* the rear has no rocker */
		CHECK(!set_offers("RL.heave_spring.rate"));
		CHECK(!set_offers("front.ujoint.chassis"));      /* nor a spring on a link */
		CHECK(set_offers("front.antiroll_bar.pivot"));
	}
}

int main(void)
{
	load();
	test_bar();
	test_heave();
	test_compliance();
	test_records();
	return check_report();
}
