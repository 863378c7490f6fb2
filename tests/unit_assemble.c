/* unit_assemble.c - a corner assembled from its parts at the design
 * wheel-centre height (assemble.h): the paper's front-left with a body
 * mount moved and the parts kept, against the figures (exact closure) and
 * against an assembly of the test's own (Gauss-Newton on the closure
 * equations in a rotation-vector parametrisation about W, the wheel
 * centre's height held); the multi-link rear, the MacPherson strut and the
 * semi-trailing arm against the same; the study's deviations of a link's
 * length and of a carrier point; a spring through a rocker (the rocker's
 * angle by the test's own closure of the pushrod at its length, turning
 * the rocker about its axis) and a spring on a link (the link's shape
 * kept); what is refused. */
#include "assemble.h"
#include "check.h"
#include "fixtures.h"
#include "model_edit.h"

#include <unistd.h>

#define DEG (180.0 / M_PI)

static struct vehicle zhou, mac, semi, fs, ulk, rk;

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

/* ---- a spring through a rocker, a spring on a link ---------------------------- */

/* x turned by th about the axis through A along the unit e (Rodrigues) */
static void turn_about(const vec3 A, const vec3 e, double th, const vec3 x, vec3 out)
{
	vec3 d, exd;
	double ed;
	v3_sub(x, A, d);
	v3_cross(e, d, exd);
	ed = v3_dot(e, d);
	for (int i = 0; i < 3; i++)
		out[i] = A[i] + d[i] * cos(th) + exd[i] * sin(th) + e[i] * ed * (1 - cos(th));
}

/* the test's own rocker: the rocker (its points R0, Q0 as they sit on its
 * axis A -> B) turned about its axis until |R - M| = len (Newton from 0);
 * the angle, R, Q and the spring's length to its body point N */
struct own_rocker {
	double angle, spring;
	vec3 R, Q;
};
static void own_rocker_close(const vec3 A, const vec3 B, const vec3 R0, const vec3 Q0, const vec3 N, const vec3 M,
		double len, struct own_rocker *o)
{
	vec3 e, R;
	double th = 0;
	v3_sub(B, A, e);
	v3_normalize(e, e);
	for (int it = 0; it < 50; it++) {
		vec3 Rp, Rm;
		double f, df, h = 1e-7;
		turn_about(A, e, th, R0, R);
		f = v3_dist(R, M) - len;
		if (fabs(f) < 1e-12)
			break;
		turn_about(A, e, th + h, R0, Rp);
		turn_about(A, e, th - h, R0, Rm);
		df = (v3_dist(Rp, M) - v3_dist(Rm, M)) / (2 * h);
		th -= f / df;
	}
	o->angle = th;
	turn_about(A, e, th, R0, o->R);
	turn_about(A, e, th, Q0, o->Q);
	o->spring = v3_dist(o->Q, N);
}

/* the arm b -> c turned about its (unmoved) axis so that its ball goes from a0 to a1: where its point q0 goes */
static void own_arm_turn(const vec3 a0, const vec3 b, const vec3 c, const vec3 a1, const vec3 q0, vec3 out)
{
	vec3 e, r0, r1, x;
	v3_sub(c, b, e);
	v3_normalize(e, e);
	v3_sub(a0, b, r0);
	v3_sub(a1, b, r1);
	/* the radial parts' angle about e */
	v3_scale(e, v3_dot(r0, e), x);
	v3_sub(r0, x, r0);
	v3_scale(e, v3_dot(r1, e), x);
	v3_sub(r1, x, r1);
	v3_cross(r0, r1, x);
	turn_about(b, e, atan2(v3_dot(x, e), v3_dot(r0, r1)), q0, out);
}

/* the test's own carrier of corner ci with the mount `point` moved by d: the pose q */
static void own_carrier(const struct corner *c, const char *point, const vec3 d, double q[6])
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct built B = { c, { { 0 } }, { { 0 } } };
	for (int i = 0; i < L->npts; i++) {
		v3_copy(c->pt[i], B.mount[i]);
		v3_copy(c->pt[i], B.part[i]);
	}
	if (point)
		v3_add(B.mount[susp_point_index(c->kind, point)], d, B.mount[susp_point_index(c->kind, point)]);
	own_assemble(&B, q);
}

/* the built corner's kinematics in its design position: the rocker's angle and the spring's length there */
static void built_design_kin(const struct vehicle *v, int ci, double *angle, double *spring, double *ratio)
{
	static struct vehicle_kin k;
	struct ks_err err;
	if (veh_kinematics_design(v, &k, &err)) {
		printf("kinematics of the built vehicle: %s\n", err.msg);
		exit(1);
	}
	*angle = k.c[ci].rocker_angle;
	*spring = k.c[ci].strut_length;
	*ratio = k.c[ci].ratio;
}

static void test_rocker(void)
{
	const struct corner *c = &fs.corner[KS_FL];
	const struct susp_layout *L = susp_layout(c->kind);
	const struct susp_chain *lo = &L->chain[L->lower_arm];
	const double *W0 = c->pt[L->wheel_center];
	double ratio0, a0, s0;
	built_design_kin(&fs, KS_FL, &a0, &s0, &ratio0);
	TEST("assemble: fs_pushrod FL, the design's parts: the rocker as designed (angle 0, its points kept to 1e-9 mm)") {
		struct asm_parts P;
		struct corner out;
		struct asm_info in;
		struct ks_err err;
		asm_parts_design(c, &P);
		CHECK(asm_corner_info(c, &P, &out, &in, &err) == KS_OK);
		CHECK_NEAR(in.rocker_angle, 0, 1e-12);
		CHECK_NEAR(in.spring_length, v3_dist(c->rocker.spring[0], c->rocker.spring[1]), 1e-9);
		CHECK(v3_dist(out.rocker.rod[1], c->rocker.rod[1]) < 1e-9 && v3_dist(out.rocker.spring[0], c->rocker.spring[0]) < 1e-9);
	}
	TEST("assemble: fs_pushrod FL, N51 +1 mm z (parts kept): the rocker's angle and the spring's length as the test's own closure") {
		const vec3 dz = { 0, 0, 1 };
		vec3 x, a1, M;
		double q[6], ang, spr, ratio;
		struct own_rocker o;
		struct vehicle out;
		struct asm_parts P;
		struct asm_info in;
		struct corner oc;
		struct ks_err err;
		int n51 = susp_point_index(c->kind, "N51");
		/* the test's: the carrier, the lower arm turned to its ball, the pushrod closed */
		own_carrier(c, "N51", dz, q);
		carry(q, W0, c->pt[lo->a], a1);
		own_arm_turn(c->pt[lo->a], c->pt[lo->b], c->pt[lo->c], a1, c->rocker.rod[0], M);
		own_rocker_close(c->rocker.axis[0], c->rocker.axis[1], c->rocker.rod[1], c->rocker.spring[0],
			c->rocker.spring[1], M, v3_dist(c->rocker.rod[0], c->rocker.rod[1]), &o);
		/* the code's, by set keep=parts's route and by the parts */
		v3_add(c->pt[n51], dz, x);
		CHECK(asm_set_mount(&fs, ks_target_of_corner(KS_FL), "N51", x, &out, &err) == KS_OK);
		asm_parts_design(c, &P);
		v3_copy(x, P.mount[n51]);
		CHECK(asm_corner_info(c, &P, &oc, &in, &err) == KS_OK);
		CHECK(fabs(o.angle) > 1e-4); /* the rocker did turn */
		CHECK_NEAR(in.rocker_angle, o.angle, 1e-9);
		CHECK_NEAR(in.spring_length, o.spring, 1e-7);
		CHECK(v3_dist(out.corner[KS_FL].rocker.rod[0], M) < 1e-7);
		CHECK(v3_dist(out.corner[KS_FL].rocker.rod[1], o.R) < 1e-7);
		CHECK(v3_dist(out.corner[KS_FL].rocker.spring[0], o.Q) < 1e-7);
		CHECK(fabs(o.spring - v3_dist(c->rocker.spring[0], c->rocker.spring[1])) > 1e-3);
		/* the built corner is the new design: its rocker at angle 0, the spring at its installed length */
		built_design_kin(&out, KS_FL, &ang, &spr, &ratio);
		CHECK_NEAR(ang, 0, 1e-12);
		CHECK_NEAR(spr, o.spring, 1e-7);
		CHECK(fabs(ratio - ratio0) > 1e-5);
		CHECK(susp_corner_equal(&out.corner[KS_FR], &fs.corner[KS_FR]));
	}
	TEST("assemble: fs_pushrod FL, the pushrod 1 mm longer: the rocker's angle and the spring's length as the test's own") {
		struct asm_parts P;
		struct asm_info in;
		struct corner oc;
		struct own_rocker o;
		struct ks_err err;
		double len = v3_dist(c->rocker.rod[0], c->rocker.rod[1]) + 1;
		asm_parts_design(c, &P);
		P.rod_len = len;
		CHECK(asm_corner_info(c, &P, &oc, &in, &err) == KS_OK);
		/* the carrier as designed: the rod's member point stays */
		own_rocker_close(c->rocker.axis[0], c->rocker.axis[1], c->rocker.rod[1], c->rocker.spring[0],
			c->rocker.spring[1], c->rocker.rod[0], len, &o);
		CHECK(fabs(o.angle) > 1e-3);
		CHECK_NEAR(in.rocker_angle, o.angle, 1e-9);
		CHECK_NEAR(in.spring_length, o.spring, 1e-7);
		CHECK(v3_dist(oc.rocker.rod[1], o.R) < 1e-7 && v3_dist(oc.rocker.spring[0], o.Q) < 1e-7);
		CHECK_NEAR(v3_dist(oc.rocker.rod[0], oc.rocker.rod[1]), len, 1e-9);
		/* the rocker does not constrain the wheel: the carrier as designed */
		CHECK(v3_dist(oc.pt[L->spindle], c->pt[L->spindle]) < 1e-9);
	}
	TEST("assemble: fs_pushrod RL (a pullrod on the upper arm), the rocker's mounts 1 mm up: as the test's own") {
		const struct corner *r = &fs.corner[KS_RL];
		const vec3 up = { 0, 0, 1 };
		struct asm_parts P;
		struct asm_info in;
		struct corner oc;
		struct own_rocker o;
		struct ks_err err;
		vec3 A, B, R0, Q0;
		asm_parts_design(r, &P);
		v3_add(P.rocker_axis[0], up, P.rocker_axis[0]);
		v3_add(P.rocker_axis[1], up, P.rocker_axis[1]);
		CHECK(asm_corner_info(r, &P, &oc, &in, &err) == KS_OK);
		/* the rocker as made set 1 mm up on its bearing, the spring's body point not */
		v3_add(r->rocker.axis[0], up, A);
		v3_add(r->rocker.axis[1], up, B);
		v3_add(r->rocker.rod[1], up, R0);
		v3_add(r->rocker.spring[0], up, Q0);
		own_rocker_close(A, B, R0, Q0, r->rocker.spring[1], r->rocker.rod[0], v3_dist(r->rocker.rod[0], r->rocker.rod[1]),
			&o);
		CHECK(fabs(o.angle) > 1e-3);
		CHECK_NEAR(in.rocker_angle, o.angle, 1e-9);
		CHECK_NEAR(in.spring_length, o.spring, 1e-7);
		CHECK(v3_dist(oc.rocker.rod[1], o.R) < 1e-7 && v3_dist(oc.rocker.spring[0], o.Q) < 1e-7);
		CHECK(v3_dist(oc.rocker.axis[0], A) < 1e-12);
	}
	TEST("assemble: fs_pushrod RL, the rocker's mount B 1 mm up (its axis tilts): set by the least rotation, as the test's own") {
		const struct corner *r = &fs.corner[KS_RL];
		struct asm_parts P;
		struct asm_info in;
		struct corner oc;
		struct own_rocker o;
		struct ks_err err;
		vec3 e0, e1, k, R0, Q0;
		asm_parts_design(r, &P);
		P.rocker_axis[1][2] += 1;
		CHECK(asm_corner_info(r, &P, &oc, &in, &err) == KS_OK);
		/* the test's: the rocker turned about e0 x e1 through A by the angle between the axes */
		v3_sub(r->rocker.axis[1], r->rocker.axis[0], e0);
		v3_sub(P.rocker_axis[1], P.rocker_axis[0], e1);
		v3_normalize(e0, e0);
		v3_normalize(e1, e1);
		v3_cross(e0, e1, k);
		v3_normalize(k, k);
		turn_about(r->rocker.axis[0], k, acos(v3_dot(e0, e1)), r->rocker.rod[1], R0);
		turn_about(r->rocker.axis[0], k, acos(v3_dot(e0, e1)), r->rocker.spring[0], Q0);
		own_rocker_close(P.rocker_axis[0], P.rocker_axis[1], R0, Q0, r->rocker.spring[1], r->rocker.rod[0],
			v3_dist(r->rocker.rod[0], r->rocker.rod[1]), &o);
		CHECK_NEAR(in.rocker_angle, o.angle, 1e-9);
		CHECK_NEAR(in.spring_length, o.spring, 1e-7);
		CHECK(v3_dist(oc.rocker.rod[1], o.R) < 1e-7 && v3_dist(oc.rocker.spring[0], o.Q) < 1e-7);
		CHECK(v3_dist(oc.rocker.axis[1], P.rocker_axis[1]) == 0);
	}
	TEST("assemble: the rockers' bar and heave spring (tests/data), FL.N51 +1 mm z: their rocker points turn with FL's rocker") {
		const struct corner *cf = &rk.corner[KS_FL];
		const struct susp_layout *Lf = susp_layout(cf->kind);
		const struct susp_chain *lf = &Lf->chain[Lf->lower_arm];
		const vec3 dz = { 0, 0, 1 };
		struct own_rocker o;
		struct vehicle out;
		struct ks_err err;
		vec3 x, a1, M, e, h, b;
		double q[6];
		int n51 = susp_point_index(cf->kind, "N51");
		CHECK(cf->heave.on && cf->bar.on && cf->bar.link_rocker);
		own_carrier(cf, "N51", dz, q);
		carry(q, cf->pt[Lf->wheel_center], cf->pt[lf->a], a1);
		own_arm_turn(cf->pt[lf->a], cf->pt[lf->b], cf->pt[lf->c], a1, cf->rocker.rod[0], M);
		own_rocker_close(cf->rocker.axis[0], cf->rocker.axis[1], cf->rocker.rod[1], cf->rocker.spring[0],
			cf->rocker.spring[1], M, v3_dist(cf->rocker.rod[0], cf->rocker.rod[1]), &o);
		v3_sub(cf->rocker.axis[1], cf->rocker.axis[0], e);
		v3_normalize(e, e);
		turn_about(cf->rocker.axis[0], e, o.angle, cf->heave.left, h);
		turn_about(cf->rocker.axis[0], e, o.angle, cf->bar.link, b);
		v3_add(cf->pt[n51], dz, x);
		CHECK(asm_set_mount(&rk, ks_target_of_corner(KS_FL), "N51", x, &out, &err) == KS_OK);
		CHECK(fabs(o.angle) > 1e-5);
		CHECK(v3_dist(out.corner[KS_FL].heave.left, h) < 1e-7);
		CHECK(v3_dist(out.corner[KS_FR].heave.left, h) < 1e-7); /* both corners hold the axle's heave spring */
		CHECK(v3_dist(out.corner[KS_FR].heave.right, cf->heave.right) == 0);
		CHECK(v3_dist(out.corner[KS_FL].heave.right, cf->heave.right) == 0);
		CHECK(v3_dist(out.corner[KS_FL].bar.link, b) < 1e-7);
		CHECK(v3_dist(out.corner[KS_FR].bar.link, rk.corner[KS_FR].bar.link) == 0);
	}
	TEST("assemble: the rockers' heave spring, an axle's mount front.N51 +1 mm z: each side's point turns with its own rocker") {
		const struct corner *cf = &rk.corner[KS_FL];
		struct vehicle out, one;
		struct ks_err err;
		vec3 x;
		int n51 = susp_point_index(cf->kind, "N51");
		v3_add(cf->pt[n51], (const double[3]){ 0, 0, 1 }, x);
		CHECK(asm_set_mount(&rk, ks_target_of_axle(KS_FRONT), "N51", x, &out, &err) == KS_OK);
		CHECK(asm_set_mount(&rk, ks_target_of_corner(KS_FL), "N51", x, &one, &err) == KS_OK);
		/* the right rocker mirrors the left: its point the left's mirrored */
		CHECK(fabs(out.corner[KS_FL].heave.right[1] + out.corner[KS_FL].heave.left[1]) < 1e-9);
		CHECK(fabs(out.corner[KS_FL].heave.right[2] - out.corner[KS_FL].heave.left[2]) < 1e-9);
		CHECK(v3_dist(out.corner[KS_FL].heave.left, one.corner[KS_FL].heave.left) < 1e-12);
		CHECK(v3_dist(out.corner[KS_FR].heave.right, cf->heave.right) > 1e-5);
		CHECK(!memcmp(out.corner[KS_FR].heave.right, out.corner[KS_FL].heave.right, sizeof(vec3)));
	}
	TEST("assemble: a study's rocker rod 1 mm longer (ASM_ROD_LENGTH) on FR: its rocker as the parts' rod_len, FL untouched") {
		struct study_coord sc = { { KS_FR, KS_FR }, 1, 0, ASM_ROD_LENGTH, 1 };
		const struct corner *r = &fs.corner[KS_FR];
		double d = 1, len = v3_dist(r->rocker.rod[0], r->rocker.rod[1]) + 1;
		struct vehicle out;
		struct asm_parts P;
		struct corner oc;
		struct own_rocker o;
		struct ks_err err;
		CHECK(asm_study_apply(&fs, &sc, &d, 1, &out, &err) == KS_OK);
		asm_parts_design(r, &P);
		P.rod_len = len;
		CHECK(asm_corner(r, &P, &oc, &err) == KS_OK);
		own_rocker_close(r->rocker.axis[0], r->rocker.axis[1], r->rocker.rod[1], r->rocker.spring[0],
			r->rocker.spring[1], r->rocker.rod[0], len, &o);
		CHECK(v3_dist(out.corner[KS_FR].rocker.rod[1], o.R) < 1e-7);
		CHECK(v3_dist(out.corner[KS_FR].rocker.spring[0], oc.rocker.spring[0]) < 1e-12);
		CHECK_NEAR(v3_dist(out.corner[KS_FR].rocker.rod[0], out.corner[KS_FR].rocker.rod[1]), len, 1e-9);
		CHECK(susp_corner_equal(&out.corner[KS_FL], &fs.corner[KS_FL]));
	}
	TEST("assemble: a study's rocker mounts (ASM_ROCKER) on an axle: the spring's body mount moved, y mirrored; an axis mount moved, the rocker rigid on it and the rod kept") {
		/* the spring's body mount, z +1 and y +1 on the front axle: the
		 * right's y mirrored, the rocker and the rod as designed */
		struct study_coord sc[2] = { { { KS_FL, KS_FR }, 2, 0, ASM_ROCKER + 3 * 2 + 2, 1 },
			{ { KS_FL, KS_FR }, 2, 0, ASM_ROCKER + 3 * 2 + 1, 1 } };
		double d[2] = { 1, 1 };
		struct vehicle out;
		struct ks_err err;
		CHECK(asm_study_apply(&fs, sc, d, 2, &out, &err) == KS_OK);
		for (int i = KS_FL; i <= KS_FR; i++) {
			const struct susp_rocker *r0 = &fs.corner[i].rocker, *r1 = &out.corner[i].rocker;
			double want[3] = { r0->spring[1][0], r0->spring[1][1] + (i == KS_FR ? -1 : 1), r0->spring[1][2] + 1 };
			CHECK(v3_dist(r1->spring[1], want) < 1e-12);
			CHECK(v3_dist(r1->rod[1], r0->rod[1]) < 1e-9 && v3_dist(r1->spring[0], r0->spring[0]) < 1e-9);
			CHECK(v3_dist(r1->axis[0], r0->axis[0]) < 1e-12 && v3_dist(r1->axis[1], r0->axis[1]) < 1e-12);
		}
		CHECK(susp_corner_equal(&out.corner[KS_RL], &fs.corner[KS_RL]));
		/* the axis's first mount, x +1 on RL alone: the mount moved, the
		 * rocker's points as far from it as in the design (the rocker a
		 * rigid part turning on its axis), the rod's length kept, its
		 * member's point where it was */
		struct study_coord ax = { { KS_RL, KS_RL }, 1, 0, ASM_ROCKER + 0, 1 };
		double one = 1;
		CHECK(asm_study_apply(&fs, &ax, &one, 1, &out, &err) == KS_OK);
		const struct susp_rocker *r0 = &fs.corner[KS_RL].rocker, *r1 = &out.corner[KS_RL].rocker;
		double want[3] = { r0->axis[0][0] + 1, r0->axis[0][1], r0->axis[0][2] };
		CHECK(v3_dist(r1->axis[0], want) < 1e-12 && v3_dist(r1->axis[1], r0->axis[1]) < 1e-12);
		CHECK_NEAR(v3_dist(r1->rod[1], r1->axis[0]), v3_dist(r0->rod[1], r0->axis[0]), 1e-9);
		CHECK_NEAR(v3_dist(r1->spring[0], r1->axis[0]), v3_dist(r0->spring[0], r0->axis[0]), 1e-9);
		CHECK_NEAR(v3_dist(r1->rod[1], r1->spring[0]), v3_dist(r0->rod[1], r0->spring[0]), 1e-9);
		CHECK_NEAR(v3_dist(r1->rod[0], r1->rod[1]), v3_dist(r0->rod[0], r0->rod[1]), 1e-9);
		CHECK(v3_dist(r1->rod[0], r0->rod[0]) < 1e-9);
		CHECK(v3_dist(r1->rod[1], r0->rod[1]) > 1e-3);
		CHECK(susp_corner_equal(&out.corner[KS_RR], &fs.corner[KS_RR]));
	}
	TEST("assemble: fs_pushrod, a study's deviation on every corner: the motion ratio scatters, each rocker's rod kept") {
		struct study_coord sc[4];
		double d[4] = { 0.5, -0.5, 0.5, -0.5 };
		struct vehicle out;
		struct ks_err err;
		for (int i = 0; i < 4; i++)
			sc[i] = (struct study_coord){ { i, i }, 1, L->wheel_center, 2, 0.5 };
		CHECK(asm_study_apply(&fs, sc, d, 4, &out, &err) == KS_OK);
		for (int i = 0; i < 4; i++) {
			double ang, spr, ratio, a, s, r0;
			built_design_kin(&fs, i, &a, &s, &r0);
			built_design_kin(&out, i, &ang, &spr, &ratio);
			CHECK(fabs(ratio - r0) > 1e-5);
			CHECK_NEAR(v3_dist(out.corner[i].rocker.rod[0], out.corner[i].rocker.rod[1]),
				v3_dist(fs.corner[i].rocker.rod[0], fs.corner[i].rocker.rod[1]), 1e-9);
		}
	}
}

/* the link of the paper's rear with spring_on = "link": its shape kept as it moves */
static void check_link_shape(const struct corner *c, const struct corner *b, int *ok_)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const struct susp_chain *ch = &L->chain[c->ulink.chain];
	int n1 = L->strut[0], ok = 1;
	vec3 d0, d1, l0, l1, ch0, q0, q1, x0, x1;
	v3_sub(c->pt[ch->a], c->pt[ch->b], d0);
	v3_sub(b->pt[ch->a], b->pt[ch->b], d1);
	v3_normalize(d0, d0);
	v3_normalize(d1, d1);
	v3_normalize(c->ulink.link, l0);
	v3_copy(b->ulink.link, l1);
	v3_normalize(c->ulink.chassis, ch0);
	v3_sub(c->pt[n1], c->pt[ch->b], q0);
	v3_sub(b->pt[n1], b->pt[ch->b], q1);
	/* a rigid link: the seat's place in the frame of its line and its joint axis, the axis's angle to the line */
	ok &= fabs(v3_norm(l1) - 1) < 1e-9;
	ok &= fabs(v3_dot(l1, d1) - v3_dot(l0, d0)) < 1e-9;
	v3_cross(d0, l0, x0);
	v3_cross(d1, l1, x1);
	ok &= fabs(v3_dot(q1, d1) - v3_dot(q0, d0)) < 1e-7;
	ok &= fabs(v3_dot(q1, l1) - v3_dot(q0, l0)) < 1e-7;
	ok &= fabs(v3_dot(q1, x1) - v3_dot(q0, x0)) < 1e-7;
	/* the universal joint: the link's axis at its angle to the body's, which stays */
	ok &= fabs(v3_dot(l1, ch0) - v3_dot(l0, ch0)) < 1e-9;
	ok &= v3_dist(b->ulink.chassis, c->ulink.chassis) == 0;
	*ok_ = ok;
}

static void test_link_spring(void)
{
	const struct corner *c = &ulk.corner[KS_RL];
	const struct susp_layout *L = susp_layout(c->kind);
	TEST("assemble: the paper's rear with its spring on the link N12-N13, N9 +1 mm y: the link keeps its shape") {
		int n9 = susp_point_index(c->kind, "N9"), n1 = L->strut[0], ok = 0;
		const struct susp_chain *ch = &L->chain[c->ulink.chain];
		struct vehicle out;
		struct ks_err err;
		vec3 x, carried;
		double q[6];
		const vec3 dy = { 0, 1, 0 };
		CHECK(c->spring_on == SPRING_ON_LINK);
		v3_add(c->pt[n9], dy, x);
		CHECK(asm_set_mount(&ulk, ks_target_of_corner(KS_RL), "N9", x, &out, &err) == KS_OK);
		check_link_shape(c, &out.corner[KS_RL], &ok);
		CHECK(ok);
		/* the link's ball is the carrier's (the test's own assembly); N1 is not carried with the carrier */
		own_carrier(c, "N9", dy, q);
		carry(q, c->pt[L->wheel_center], c->pt[ch->a], x);
		CHECK(v3_dist(out.corner[KS_RL].pt[ch->a], x) < 1e-7);
		carry(q, c->pt[L->wheel_center], c->pt[n1], carried);
		CHECK(v3_dist(out.corner[KS_RL].pt[n1], carried) > 1e-3);
		CHECK(v3_dist(out.corner[KS_RL].pt[n1], c->pt[n1]) > 1e-3);
	}
	TEST("assemble: the link's own mount N13 +1 mm z: the link keeps its shape, its joint's axis turned with it") {
		int n13 = susp_point_index(c->kind, "N13"), ok = 0;
		struct vehicle out;
		struct ks_err err;
		vec3 x;
		const vec3 dz = { 0, 0, 1 };
		v3_add(c->pt[n13], dz, x);
		CHECK(asm_set_mount(&ulk, ks_target_of_corner(KS_RL), "N13", x, &out, &err) == KS_OK);
		check_link_shape(c, &out.corner[KS_RL], &ok);
		CHECK(ok);
		CHECK(v3_dist(out.corner[KS_RL].ulink.link, c->ulink.link) > 1e-5);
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
	TEST("assemble: a rocker's rod too short to reach it is refused, naming the rod; out untouched") {
		const struct corner *c = &fs.corner[KS_FL];
		struct asm_parts P;
		struct corner oc = *c;
		asm_parts_design(c, &P);
		P.rod_len = 20;
		oc.ks = -1;
		CHECK(asm_corner(c, &P, &oc, &err) == KS_ECLOSE);
		CHECK(strstr(err.msg, "rocker's rod") != NULL);
		CHECK(oc.ks == -1);
	}
}

/* the paper's vehicle with its rear spring on the link N12-N13 (a universal joint at N13) */
static void load_link_spring(struct vehicle *v)
{
	static char text[1 << 16], path[] = "/tmp/unit_assemble_linkXXXXXX";
	const char *key = "  rear = multilink {\n";
	FILE *f = fopen("vehicles/zhou2020.lua", "r");
	size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
	char *at, out[sizeof text + 256];
	int fd;
	if (f)
		fclose(f);
	text[n] = 0;
	if (!(at = strstr(text, key))) {
		printf("vehicles/zhou2020.lua has no multi-link rear\n");
		exit(1);
	}
	snprintf(out, sizeof out, "%.*s  rear = multilink { spring_on = \"link\", spring_link = \"N12\", ujoint = { chassis "
		"= {-0.54, 0.84, 0}, link = {0, 0, 1} },\n%s", (int)(at - text), text, at + strlen(key));
	if ((fd = mkstemp(path)) < 0 || close(fd) || fixture_write(path, out)) {
		printf("cannot write %s\n", path);
		exit(1);
	}
	fixture_load(path, v);
	remove(path);
}

int main(void)
{
	fixture_load("vehicles/zhou2020.lua", &zhou);
	fixture_load("vehicles/macpherson.lua", &mac);
	fixture_load("vehicles/semi_trailing.lua", &semi);
	fixture_load("vehicles/fs_pushrod.lua", &fs);
	fixture_load("tests/data/zhou2020_rockers.lua", &rk);
	load_link_spring(&ulk);
	test_paper_front_left();
	test_other_types();
	test_study();
	test_carrier_copies();
	test_rocker();
	test_link_spring();
	test_refused();
	return check_report();
}
