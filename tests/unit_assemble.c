/* unit_assemble.c - a corner assembled from its parts at the design
 * wheel-centre height (assemble.h): the paper's front-left with a body
 * mount moved and the parts kept, against the figures (exact closure) and
 * against an assembly of the test's own (Gauss-Newton on the closure
 * equations in a rotation-vector parametrisation about W, the wheel
 * centre's height held); the multi-link rear, the MacPherson strut and the
 * semi-trailing arm against the same; the study's deviations of a link's
 * length and of a carrier point; what is refused. */
#include "assemble.h"
#include "check.h"
#include "fixtures.h"
#include "model_edit.h"

#define DEG (180.0 / M_PI)

static struct vehicle zhou, mac, semi;

/* ---- the test's own assembly ------------------------------------------------ */

/* x -> Rot(phi) (x - W0) + W0 + t (Rodrigues) */
static void carry(const double q[6], const vec3 W0, const vec3 x, vec3 out)
{
	double th = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]), k[3] = { 0, 0, 0 }, d[3], kxd[3], kd;
	if (th > 0)
		for (int i = 0; i < 3; i++)
			k[i] = q[i] / th;
	for (int i = 0; i < 3; i++)
		d[i] = x[i] - W0[i];
	kxd[0] = k[1] * d[2] - k[2] * d[1];
	kxd[1] = k[2] * d[0] - k[0] * d[2];
	kxd[2] = k[0] * d[1] - k[1] * d[0];
	kd = k[0] * d[0] + k[1] * d[1] + k[2] * d[2];
	for (int i = 0; i < 3; i++)
		out[i] = d[i] * cos(th) + kxd[i] * sin(th) + k[i] * kd * (1 - cos(th)) + W0[i] + q[3 + i];
}

static void turn(const double q[6], const vec3 x, vec3 out)
{
	const vec3 o = { 0, 0, 0 };
	double q0[6] = { q[0], q[1], q[2], 0, 0, 0 };
	carry(q0, o, x, out);
}

struct built {
	const struct corner *c; /* the design: the lengths, the arms */
	vec3 mount[SUSP_MAXPTS];
	vec3 part[SUSP_MAXPTS]; /* the points as the carrier holds them */
};

/* the equations of the built corner: up to 7 (a strut gives 3 for its 2) */
static int eqs(const struct built *B, const double q[6], double *r)
{
	const struct corner *c = B->c;
	const struct susp_layout *L = susp_layout(c->kind);
	const double *W0 = c->pt[L->wheel_center];
	int m = 0;
	vec3 a, u, u0, d;
	for (int k = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		carry(q, W0, B->part[ch->a], a);
		switch (ch->kind) {
		case CHAIN_ARM: {
			/* a rigid arm on the axis through its mounts b -> c, held along it
			 * at b: the ball's offset along the axis and its radius kept */
			vec3 ub, e0, e1;
			double s0, s1;
			v3_sub(c->pt[ch->c], c->pt[ch->b], u0);
			v3_normalize(u0, u0);
			v3_sub(B->mount[ch->c], B->mount[ch->b], ub);
			v3_normalize(ub, ub);
			v3_sub(c->pt[ch->a], c->pt[ch->b], e0);
			v3_sub(a, B->mount[ch->b], e1);
			s0 = v3_dot(e0, u0);
			s1 = v3_dot(e1, ub);
			r[m++] = s1 - s0;
			r[m++] = sqrt(v3_dot(e1, e1) - s1 * s1) - sqrt(v3_dot(e0, e0) - s0 * s0);
			break;
		}
		case CHAIN_ROD:
			r[m++] = v3_dist(a, B->mount[ch->b]) - v3_dist(c->pt[ch->a], c->pt[ch->b]);
			break;
		case CHAIN_SLIDER:
			/* (b - a) x u = 0, u the strut's design axis turned with the carrier */
			v3_sub(B->part[ch->b], B->part[ch->a], u0);
			v3_normalize(u0, u0);
			turn(q, u0, u);
			v3_sub(B->mount[ch->b], a, d);
			r[m++] = d[1] * u[2] - d[2] * u[1];
			r[m++] = d[2] * u[0] - d[0] * u[2];
			r[m++] = d[0] * u[1] - d[1] * u[0];
			break;
		case CHAIN_REVOLUTE: {
			/* the pivot on the carrier at the body's, the axis along the body's */
			vec3 ub;
			for (int j = 0; j < 3; j++)
				r[m++] = a[j] - B->mount[ch->a][j];
			v3_sub(B->part[ch->b], B->part[ch->a], u0);
			v3_normalize(u0, u0);
			turn(q, u0, u);
			v3_sub(B->mount[ch->b], B->mount[ch->a], ub);
			v3_normalize(ub, ub);
			r[m++] = 1000 * (u[1] * ub[2] - u[2] * ub[1]);
			r[m++] = 1000 * (u[2] * ub[0] - u[0] * ub[2]);
			r[m++] = 1000 * (u[0] * ub[1] - u[1] * ub[0]);
			break;
		}
		default:
			printf("the test does not assemble chain kind %d\n", ch->kind);
			exit(1);
		}
	}
	carry(q, W0, W0, a);
	r[m++] = a[2] - W0[2];
	return m;
}

/* Gauss-Newton (normal equations, 6x6 by Gaussian elimination) */
static void own_assemble(const struct built *B, double q[6])
{
	for (int i = 0; i < 6; i++)
		q[i] = 0;
	for (int it = 0; it < 40; it++) {
		double r[8], J[8][6], A[6][7];
		int m = eqs(B, q, r);
		for (int j = 0; j < 6; j++) {
			double qp[6], qm[6], rp[8], rm[8], h = j < 3 ? 1e-7 : 1e-5;
			memcpy(qp, q, sizeof qp);
			memcpy(qm, q, sizeof qm);
			qp[j] += h;
			qm[j] -= h;
			eqs(B, qp, rp);
			eqs(B, qm, rm);
			for (int k = 0; k < m; k++)
				J[k][j] = (rp[k] - rm[k]) / (2 * h);
		}
		for (int i = 0; i < 6; i++) {
			for (int j = 0; j < 6; j++) {
				A[i][j] = 0;
				for (int k = 0; k < m; k++)
					A[i][j] += J[k][i] * J[k][j];
			}
			A[i][6] = 0;
			for (int k = 0; k < m; k++)
				A[i][6] -= J[k][i] * r[k];
		}
		for (int i = 0; i < 6; i++) {
			int p = i;
			for (int k = i + 1; k < 6; k++)
				if (fabs(A[k][i]) > fabs(A[p][i]))
					p = k;
			for (int j = 0; j < 7; j++) {
				double t = A[i][j];
				A[i][j] = A[p][j];
				A[p][j] = t;
			}
			for (int k = 0; k < 6; k++)
				if (k != i) {
					double f = A[k][i] / A[i][i];
					for (int j = i; j < 7; j++)
						A[k][j] -= f * A[i][j];
				}
		}
		for (int i = 0; i < 6; i++)
			q[i] += A[i][6] / A[i][i];
	}
}

struct angles {
	double toe, camber, caster, kpi;
};

/* from the points of the carrier: W, S and the kingpin's joints */
static void angles_of(const struct susp_layout *L, const vec3 W, const vec3 S, const vec3 klo, const vec3 kup,
		struct angles *g)
{
	vec3 a, k;
	v3_sub(W, S, a);
	v3_normalize(a, a);
	g->toe = atan2(a[0], fabs(a[1])) * DEG;
	g->camber = asin(-a[2]) * DEG;
	g->caster = g->kpi = NAN;
	if (L->kingpin[0] != SUSP_NOPOINT) {
		v3_sub(kup, klo, k);
		g->caster = atan2(-k[0], k[2]) * DEG;
		g->kpi = atan2(-k[1], k[2]) * DEG; /* a left corner */
	}
}

/* the test's angles of c with the body point `point` moved by d (the parts kept) */
static void own_angles(const struct corner *c, const char *point, const vec3 d, struct angles *g)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct built B = { c, { { 0 } }, { { 0 } } };
	int p = susp_point_index(c->kind, point);
	double q[6];
	vec3 W, S, lo, up;
	const double *W0 = c->pt[L->wheel_center];
	for (int i = 0; i < L->npts; i++) {
		v3_copy(c->pt[i], B.mount[i]);
		v3_copy(c->pt[i], B.part[i]);
	}
	v3_add(B.mount[p], d, B.mount[p]);
	own_assemble(&B, q);
	carry(q, W0, c->pt[L->wheel_center], W);
	carry(q, W0, c->pt[L->spindle], S);
	if (L->kingpin[0] != SUSP_NOPOINT) {
		/* a kingpin joint on the body (a strut's top mount) is the mount */
		for (int j = 0; j < 2; j++) {
			int kp = L->kingpin[j];
			double *o = j ? up : lo;
			if (L->on_body[kp])
				v3_copy(B.mount[kp], o);
			else
				carry(q, W0, c->pt[kp], o);
		}
	}
	angles_of(L, W, S, lo, up, g);
}

/* the code's: asm_set_mount, then the angles of the assembled design */
static struct vehicle code_v;
static void code_angles(const struct vehicle *v, int corner, const char *point, const vec3 d, struct angles *g)
{
	const struct corner *c = &v->corner[corner];
	const struct susp_layout *L = susp_layout(c->kind);
	int p = susp_point_index(c->kind, point);
	vec3 x;
	struct ks_err err;
	v3_add(c->pt[p], d, x);
	if (asm_set_mount(v, ks_target_of_corner(corner), point, x, &code_v, &err)) {
		printf("asm_set_mount %s: %s\n", point, err.msg);
		exit(1);
	}
	c = &code_v.corner[corner];
	angles_of(L, c->pt[L->wheel_center], c->pt[L->spindle],
		L->kingpin[0] != SUSP_NOPOINT ? c->pt[L->kingpin[0]] : x,
		L->kingpin[0] != SUSP_NOPOINT ? c->pt[L->kingpin[1]] : x, g);
}

static void test_paper_front_left(void)
{
	struct angles g0, own, code;
	const vec3 zero = { 0, 0, 0 }, y1 = { 0, 1, 0 }, z1 = { 0, 0, 1 };
	const struct corner *c = &zhou.corner[KS_FL];
	own_angles(c, "N7", zero, &g0);
	TEST("assemble: the design's parts and mounts assemble to the design itself, to 1e-9 mm") {
		struct asm_parts P;
		struct corner out;
		struct ks_err err;
		double worst = 0;
		asm_parts_design(c, &P);
		CHECK(asm_corner(c, &P, &out, &err) == KS_OK);
		for (int i = 0; i < susp_layout(c->kind)->npts; i++)
			worst = fmax(worst, v3_dist(out.pt[i], c->pt[i]));
		CHECK(worst < 1e-9);
	}
	TEST("assemble: paper FL, N7 +1 mm in y with the parts kept: toe +0.4402 deg, camber -0.0263 deg (both ways)") {
		own_angles(c, "N7", y1, &own);
		code_angles(&zhou, KS_FL, "N7", y1, &code);
		CHECK_NEAR(own.toe - g0.toe, 0.4402, 5e-5);
		CHECK_NEAR(own.camber - g0.camber, -0.0263, 5e-5);
		CHECK_NEAR(code.toe, own.toe, 1e-7);
		CHECK_NEAR(code.camber, own.camber, 1e-7);
		CHECK_NEAR(code.caster, own.caster, 1e-7);
	}
	TEST("assemble: paper FL, N7 +1 mm in z: toe +0.0057 deg (both ways)") {
		own_angles(c, "N7", z1, &own);
		code_angles(&zhou, KS_FL, "N7", z1, &code);
		CHECK_NEAR(own.toe - g0.toe, 0.0057, 5e-5);
		CHECK_NEAR(code.toe, own.toe, 1e-7);
	}
	TEST("assemble: paper FL, N92 +1 mm in y: toe -0.3065, camber -0.1073, caster 3.3473, KPI 8.5914 deg") {
		own_angles(c, "N92", y1, &own);
		code_angles(&zhou, KS_FL, "N92", y1, &code);
		CHECK_NEAR(own.toe - g0.toe, -0.3065, 5e-5);
		CHECK_NEAR(own.camber - g0.camber, -0.1073, 5e-5);
		CHECK_NEAR(own.caster, 3.3473, 5e-5);
		CHECK_NEAR(own.kpi, 8.5914, 5e-5);
		CHECK_NEAR(code.toe, own.toe, 1e-7);
		CHECK_NEAR(code.camber, own.camber, 1e-7);
		CHECK_NEAR(code.caster, own.caster, 1e-7);
		CHECK_NEAR(code.kpi, own.kpi, 1e-7);
	}
	TEST("assemble: the assembled corner keeps the tie rod's length, each arm's ball to its first pivot, W's height") {
		const struct corner *a = &code_v.corner[KS_FL];
		const struct susp_layout *L = susp_layout(a->kind);
		static const char *const keep[3][2] = { { "N6", "N7" }, { "N8", "N91" }, { "N4", "N51" } };
		double worst = 0;
		for (int k = 0; k < 3; k++) {
			int i = susp_point_index(a->kind, keep[k][0]), j = susp_point_index(a->kind, keep[k][1]);
			worst = fmax(worst, fabs(v3_dist(a->pt[i], a->pt[j]) - v3_dist(c->pt[i], c->pt[j])));
		}
		CHECK(worst < 1e-9);
		CHECK_NEAR(a->pt[L->wheel_center][2], c->pt[L->wheel_center][2], 1e-9);
		CHECK_NEAR(a->pt[SUSP_CONTACT][2], c->pt[SUSP_CONTACT][2], 0);
		/* W - S: the carrier is one part */
		CHECK_NEAR(v3_dist(a->pt[L->wheel_center], a->pt[L->spindle]),
			v3_dist(c->pt[L->wheel_center], c->pt[L->spindle]), 1e-9);
	}
	TEST("assemble: an axle's mount moves both sides, the right mirrored: FR's toe as FL's") {
		struct vehicle out;
		struct ks_err err;
		const struct corner *l, *r;
		vec3 x, al, ar;
		v3_add(c->pt[susp_point_index(c->kind, "N7")], y1, x);
		CHECK(asm_set_mount(&zhou, ks_target_of_axle(KS_FRONT), "N7", x, &out, &err) == KS_OK);
		l = &out.corner[KS_FL], r = &out.corner[KS_FR];
		v3_sub(l->pt[11], l->pt[12], al);
		v3_sub(r->pt[11], r->pt[12], ar);
		CHECK_NEAR(atan2(al[0], fabs(al[1])), atan2(ar[0], fabs(ar[1])), 1e-12);
		CHECK_NEAR(atan2(al[0], fabs(al[1])) * DEG - g0.toe, 0.4402, 5e-5);
	}
}

/* the code against the test's own assembly: every mount of the corner, 1 mm along each axis */
static void check_every_mount(const struct vehicle *v, int corner, double *worst)
{
	const struct corner *c = &v->corner[corner];
	const struct susp_layout *L = susp_layout(c->kind);
	*worst = 0;
	for (int p = 0; p < L->npts; p++) {
		if (!L->on_body[p])
			continue;
		for (int ax = 0; ax < 3; ax++) {
			vec3 d = { 0, 0, 0 };
			struct angles own, code;
			d[ax] = 1;
			own_angles(c, L->pt[p], d, &own);
			code_angles(v, corner, L->pt[p], d, &code);
			*worst = fmax(*worst, fmax(fabs(own.toe - code.toe), fabs(own.camber - code.camber)));
			if (L->kingpin[0] != SUSP_NOPOINT)
				*worst = fmax(*worst, fmax(fabs(own.caster - code.caster), fabs(own.kpi - code.kpi)));
		}
	}
}

static void test_other_types(void)
{
	double worst;
	TEST("assemble: double wishbone FL, every mount 1 mm along each axis: the code as the test's own, 1e-7 deg") {
		check_every_mount(&zhou, KS_FL, &worst);
		CHECK(worst < 1e-7);
	}
	TEST("assemble: multi-link RL, every mount 1 mm along each axis: the code as the test's own, 1e-7 deg") {
		check_every_mount(&zhou, KS_RL, &worst);
		CHECK(worst < 1e-7);
	}
	TEST("assemble: MacPherson FL (the strut's top mount on the carrier's axis), every mount: 1e-7 deg") {
		check_every_mount(&mac, KS_FL, &worst);
		CHECK(worst < 1e-7);
	}
	TEST("assemble: MacPherson FL, the top mount N3 +1 mm in y moves camber (the strut leans)") {
		struct angles g0, g1;
		const vec3 zero = { 0, 0, 0 }, y1 = { 0, 1, 0 };
		own_angles(&mac.corner[KS_FL], "N3", zero, &g0);
		code_angles(&mac, KS_FL, "N3", y1, &g1);
		CHECK(fabs(g1.camber - g0.camber) > 0.01);
	}
	TEST("assemble: semi-trailing arm RL (a revolute arm: its pivots and points on the arm), every mount: 1e-7 deg") {
		check_every_mount(&semi, KS_RL, &worst);
		CHECK(worst < 1e-7);
	}
}

static void test_study(void)
{
	TEST("assemble: a study's link-length deviation: the tie rod 1 mm longer turns the wheel, W's height kept") {
		const struct corner *c = &zhou.corner[KS_FL];
		const struct susp_layout *L = susp_layout(c->kind);
		unsigned char link[SUSP_NWRENCH][2];
		int n = susp_links(L, link), tie = -1;
		struct vehicle out;
		struct ks_err err;
		for (int k = 0; k < n; k++)
			if (link[k][1] == L->chain[L->tie_rod].b)
				tie = k;
		struct study_coord sc = { { KS_FL, KS_FL }, 1, tie, ASM_LENGTH, 1 };
		double d = 1;
		CHECK(tie >= 0);
		CHECK(asm_study_apply(&zhou, &sc, &d, 1, &out, &err) == KS_OK);
		CHECK_NEAR(v3_dist(out.corner[KS_FL].pt[link[tie][0]], out.corner[KS_FL].pt[link[tie][1]]),
			v3_dist(c->pt[link[tie][0]], c->pt[link[tie][1]]) + 1, 1e-9);
		CHECK_NEAR(out.corner[KS_FL].pt[L->wheel_center][2], c->pt[L->wheel_center][2], 1e-9);
		CHECK(fabs(out.corner[KS_FL].pt[L->spindle][0] - c->pt[L->spindle][0]) > 1e-3);
		CHECK(susp_corner_equal(&out.corner[KS_FR], &zhou.corner[KS_FR]));
	}
	TEST("assemble: a study's carrier point: W 1 mm up on the carrier lowers the carrier 1 mm") {
		const struct corner *c = &zhou.corner[KS_FL];
		const struct susp_layout *L = susp_layout(c->kind);
		struct study_coord sc = { { KS_FL, KS_FL }, 1, L->wheel_center, 2, 1 };
		double d = 1;
		struct vehicle out;
		struct ks_err err;
		int n4 = susp_point_index(c->kind, "N4");
		CHECK(asm_study_apply(&zhou, &sc, &d, 1, &out, &err) == KS_OK);
		CHECK_NEAR(out.corner[KS_FL].pt[L->wheel_center][2], c->pt[L->wheel_center][2], 1e-9);
		CHECK(out.corner[KS_FL].pt[n4][2] < c->pt[n4][2] - 0.9);
	}
}

static void test_carrier_copies(void)
{
	TEST("assemble: semi-trailing RL, the arm's pivots on the arm (NA +1 mm z, NB +1 mm x): W and S as the test's own") {
		const struct corner *c = &semi.corner[KS_RL];
		const struct susp_layout *L = susp_layout(c->kind);
		int na = susp_point_index(c->kind, "NA"), nb = susp_point_index(c->kind, "NB");
		struct study_coord on[2] = { { { KS_RL, KS_RL }, 1, na, ASM_ON_CARRIER + 2, 1 },
			{ { KS_RL, KS_RL }, 1, nb, ASM_ON_CARRIER + 0, 1 } };
		double d[2] = { 1, 1 }, q[6];
		struct built B = { c, { { 0 } }, { { 0 } } };
		struct vehicle a;
		struct ks_err err;
		vec3 W, S;
		for (int i = 0; i < L->npts; i++) {
			v3_copy(c->pt[i], B.mount[i]);
			v3_copy(c->pt[i], B.part[i]);
		}
		B.part[na][2] += 1;
		B.part[nb][0] += 1;
		own_assemble(&B, q);
		carry(q, c->pt[L->wheel_center], c->pt[L->wheel_center], W);
		carry(q, c->pt[L->wheel_center], c->pt[L->spindle], S);
		CHECK(asm_carrier_copies(c) == (1u << na | 1u << nb));
		CHECK(asm_study_apply(&semi, on, d, 2, &a, &err) == KS_OK);
		CHECK(v3_dist(a.corner[KS_RL].pt[L->wheel_center], W) < 1e-7);
		CHECK(v3_dist(a.corner[KS_RL].pt[L->spindle], S) < 1e-7);
		CHECK(fabs(S[0] - c->pt[L->spindle][0]) > 1e-3); /* the arm turned */
		CHECK_NEAR(a.corner[KS_RL].pt[na][2], c->pt[na][2], 0); /* the mounts stay */
	}
	TEST("assemble: the copies of a MacPherson's top mount (its tube's axis) and of a double wishbone (none)") {
		int n3 = susp_point_index(mac.corner[KS_FL].kind, "N3");
		CHECK(asm_carrier_copies(&mac.corner[KS_FL]) == 1u << n3);
		CHECK(asm_carrier_copies(&zhou.corner[KS_FL]) == 0);
	}
}

static void test_refused(void)
{
	struct vehicle out;
	struct ks_err err;
	const double x[3] = { 1350, 500, 300 };
	TEST("assemble: a carrier point with the parts kept is refused, naming it; out untouched") {
		out = zhou;
		out.mass = -1;
		CHECK(asm_set_mount(&zhou, ks_target_of_corner(KS_FL), "N4", x, &out, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "FL.N4") && strstr(err.msg, "wheel carrier"));
		CHECK(out.mass == -1);
	}
	TEST("assemble: a mount out of the links' reach is refused, naming the point and the chain") {
		const double far[3] = { 1350, 0, 300 };
		CHECK(asm_set_mount(&zhou, ks_target_of_corner(KS_FL), "N7", far, &out, &err) == KS_ECLOSE);
		CHECK(strstr(err.msg, "cannot assemble: the chain") != NULL);
	}
	TEST("assemble: a corner whose spring acts through a rocker is refused (not modelled)") {
		struct vehicle r = zhou;
		struct asm_parts P;
		r.corner[KS_FL].rocker.on = 1;
		asm_parts_design(&r.corner[KS_FL], &P);
		CHECK(asm_corner(&r.corner[KS_FL], &P, &out.corner[KS_FL], &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "rocker") != NULL);
	}
}

int main(void)
{
	fixture_load("vehicles/zhou2020.lua", &zhou);
	fixture_load("vehicles/macpherson.lua", &mac);
	fixture_load("vehicles/semi_trailing.lua", &semi);
	test_paper_front_left();
	test_other_types();
	test_study();
	test_carrier_copies();
	test_refused();
	return check_report();
}
