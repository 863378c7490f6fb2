/* suspension.c - corner layouts, constraint wrenches, S_H, K and closure. */
#include "suspension.h"

#include "linalg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Moments are scaled by 1/SCALE_L (mm) before an SVD or a solve so that
 * forces and moments weigh alike. */
#define SCALE_L 1000.0

/* The corner types: one row each.  Points: pt[0] is the contact point P;
 * on_body marks the body's joints; the chains list the constraints. */
const char *const susp_spring_mounts[SPRING_NMOUNTS] = { "carrier", "lower_arm" };

static const struct susp_layout layouts[] = {
	[SUSP_DOUBLE_WISHBONE] = {
		.name = "double_wishbone", .title = "double wishbone", .npts = 13,
		.pt = { "contact", "N1", "N3", "N4", "N51", "N52", "N6", "N7", "N8", "N91", "N92",
			"wheel_center", "spindle" },
		.alias = { "contact_point", "strut_lower", "strut_upper", "upper_ball_joint",
			   "upper_arm_rear", "upper_arm_front", "tie_rod_outer", "tie_rod_inner",
			   "lower_ball_joint", "lower_arm_rear", "lower_arm_front", "wheel_centre", "spin_axis" },
		.on_body = { 0, 0, 1, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0 },
		.optional = { [11] = 1, [12] = 1 }, .wheel_center = 11, .spindle = 12,
		/* upper arm N4 | N51-N52, lower arm N8 | N91-N92, tie rod N6-N7 */
		.nchains = 3,
		.chain = { { CHAIN_ARM, 3, 4, 5 }, { CHAIN_ARM, 8, 9, 10 }, { CHAIN_ROD, 6, 7, 0 } },
		.strut = { 1, 2 }, .strut_chain = -1,
		.kingpin = { 8, 3 }, .tie_rod = 2, .lower_arm = 1,
	},
	[SUSP_MULTILINK] = {
		.name = "multilink", .title = "multi-link", .npts = 15,
		.pt = { "contact", "N1", "N3", "N4", "N5", "N6", "N7", "N8", "N9", "N10", "N11", "N12", "N13",
			"wheel_center", "spindle" },
		.alias = { "contact_point", "strut_lower", "strut_upper", "link1_outer", "link1_inner",
			   "link2_outer", "link2_inner", "link3_outer", "link3_inner", "link4_outer",
			   "link4_inner", "link5_outer", "link5_inner", "wheel_centre", "spin_axis" },
		.on_body = { 0, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 0 },
		.optional = { [13] = 1, [14] = 1 }, .wheel_center = 13, .spindle = 14,
		.nchains = 5,
		.chain = { { CHAIN_ROD, 3, 4, 0 }, { CHAIN_ROD, 5, 6, 0 }, { CHAIN_ROD, 7, 8, 0 },
			   { CHAIN_ROD, 9, 10, 0 }, { CHAIN_ROD, 11, 12, 0 } },
		.strut = { 1, 2 }, .strut_chain = -1,
		.kingpin = { SUSP_NOPOINT, SUSP_NOPOINT }, .tie_rod = 1, .lower_arm = -1,
	},
#ifdef KS_TEST_LAYOUT
#include KS_TEST_LAYOUT /* a test build's extra row (tests/unit_layout.c) */
#endif
};

int susp_nkinds(void)
{
	return (int)(sizeof layouts / sizeof layouts[0]);
}

const struct susp_layout *susp_layout(enum susp_kind kind)
{
	return (unsigned)kind < (unsigned)susp_nkinds() ? &layouts[kind] : NULL;
}

int susp_kind_named(const char *name)
{
	for (int k = 0; name && k < susp_nkinds(); k++)
		if (!strcmp(name, layouts[k].name))
			return k;
	return -1;
}

int susp_point_index(enum susp_kind kind, const char *name)
{
	const struct susp_layout *L = susp_layout(kind);
	if (!L || !name)
		return -1;
	for (int i = 0; i < L->npts; i++)
		if (!strcmp(name, L->pt[i]) || !strcmp(name, L->alias[i]))
			return i;
	return -1;
}

int susp_chain_nwrenches(enum chain_kind kind)
{
	return kind == CHAIN_ROD ? 1 : 2;
}

const struct susp_chain *susp_wrench_chain(const struct susp_layout *L, int k, int *sub)
{
	for (int c = 0; c < L->nchains; c++) {
		int n = susp_chain_nwrenches(L->chain[c].kind);
		if (k < n) {
			if (sub)
				*sub = k;
			return &L->chain[c];
		}
		k -= n;
	}
	return NULL;
}

int susp_links(const struct susp_layout *L, unsigned char link[SUSP_NWRENCH][2])
{
	int n = 0;
	for (int c = 0; c < L->nchains; c++) {
		const struct susp_chain *ch = &L->chain[c];
		if (ch->kind == CHAIN_SLIDER)
			continue;
		link[n][0] = ch->a;
		link[n++][1] = ch->b;
		if (ch->kind == CHAIN_ARM) {
			link[n][0] = ch->a;
			link[n++][1] = ch->c;
		}
	}
	return n;
}

void susp_wrench_name(const struct susp_layout *L, int k, char *buf, size_t n)
{
	int sub;
	const struct susp_chain *ch = susp_wrench_chain(L, k, &sub);
	if (!ch)
		snprintf(buf, n, "?");
	else if (ch->kind == CHAIN_SLIDER)
		snprintf(buf, n, "strut %s-%s at %s", L->pt[ch->a], L->pt[ch->b], L->pt[ch->b]);
	else
		snprintf(buf, n, "%s-%s", L->pt[ch->a], L->pt[sub ? ch->c : ch->b]);
}

double susp_rate(const struct corner *c) { return c->spring_off ? 0.0 : c->ks; }

void susp_mirror(const struct corner *c, struct corner *out)
{
	struct corner m = *c;
	for (int i = 0; i < SUSP_MAXPTS; i++)
		m.pt[i][1] = -m.pt[i][1];
	*out = m;
}

void susp_wheel_defaults(struct corner *c, double vehicle_radius)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *P = c->pt[SUSP_CONTACT];
	double e = P[1] >= 0 ? 1 : -1;
	if (!(c->given & (1u << L->wheel_center))) {
		double R = c->tyre_radius > 0 ? c->tyre_radius : vehicle_radius > 0 ? vehicle_radius : SUSP_TYRE_RADIUS;
		v3_set(c->pt[L->wheel_center], P[0], P[1], P[2] + R);
	}
	if (!(c->given & (1u << L->spindle))) {
		const double *W = c->pt[L->wheel_center];
		e = W[1] >= 0 ? 1 : -1;
		v3_set(c->pt[L->spindle], W[0], W[1] - 100 * e, W[2]);
	}
}

double susp_tyre_radius(const struct corner *c)
{
	const struct susp_layout *L = susp_layout(c->kind);
	return c->pt[L->wheel_center][2] - c->pt[SUSP_CONTACT][2];
}

/* Place the points of st that move with the carrier (the body's are in
 * place): the carrier's by its pose, a strut joint on the lower arm by the
 * arm's turn; only those of the mask `only` (bit i: point i) if not 0. */
static void place_carrier(const struct corner *c, const struct pose *carrier, unsigned only,
		struct corner_state *st)
{
	const struct susp_layout *L = susp_layout(c->kind);
	for (int i = 0; i < L->npts; i++)
		if (!L->on_body[i] && (!only || only & (1u << i)))
			pose_apply(carrier, c->pt[i], st->pt[i]);
	st->carrier = *carrier;
	if ((!only || only & (1u << L->strut[0])) && c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0)
		susp_arm_place(c, L->lower_arm, c->pt[L->strut[0]], st, st->pt[L->strut[0]]);
}

void susp_place(const struct corner *c, const struct pose *body, const struct pose *carrier,
		struct corner_state *out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	for (int i = 0; i < L->npts; i++)
		if (L->on_body[i])
			pose_apply(body, c->pt[i], out->pt[i]);
	out->body = *body;
	place_carrier(c, carrier, 0, out);
}

double susp_strut_length(const struct corner *c, const struct pose *body, const struct pose *carrier)
{
	const struct susp_layout *L = susp_layout(c->kind);
	vec3 a, b;
	pose_apply(body, c->pt[L->strut[1]], b);
	if (c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0) {
		struct corner_state st;
		susp_place(c, body, carrier, &st);
		return v3_dist(st.pt[L->strut[0]], b);
	}
	pose_apply(L->on_body[L->strut[0]] ? body : carrier, c->pt[L->strut[0]], a);
	return v3_dist(a, b);
}

/* ---- the chains ----------------------------------------------------------- */

/* two unit vectors normal to the unit vector u, and to each other */
static void normals(const vec3 u, vec3 p1, vec3 p2)
{
	vec3 ref = { 0, 0, 0 };
	int k = fabs(u[0]) <= fabs(u[1]) && fabs(u[0]) <= fabs(u[2]) ? 0 : fabs(u[1]) <= fabs(u[2]) ? 1 : 2;
	ref[k] = 1;
	v3_cross(u, ref, p1);
	v3_normalize(p1, p1);
	v3_cross(u, p1, p2);
}

/* The wrenches of one chain in the configuration st, and (e not NULL) its
 * closure residuals against the design c, each with the factor g of its
 * rate: de = -g w.T.  Returns the count, or -1 for a chain of zero length. */
static int chain_eval(const struct corner *c, const struct susp_chain *ch, const struct corner_state *st,
		screw6 *w, double *e, double *g)
{
	const double *a = st->pt[ch->a], *b = st->pt[ch->b];

	switch (ch->kind) {
	case CHAIN_ROD:
	case CHAIN_ARM:
		/* a rod a-b; an arm is two, a-b and a-c */
		for (int j = 0; j < susp_chain_nwrenches(ch->kind); j++) {
			int o = j ? ch->c : ch->b;
			vec3 d;
			double l;
			/* the unit line a -> o (scr_line_through, its length kept) */
			v3_sub(st->pt[o], a, d);
			l = v3_norm(d);
			if (!(l > 1e-12))
				return -1;
			v3_scale(d, 1.0 / l, w[j]);
			v3_cross(a, w[j], w[j] + 3);
			if (e) { /* (l^2 - L^2) / 2L, whose rate is -(l / L) w.T */
				double L = v3_dist(c->pt[ch->a], c->pt[o]);
				e[j] = (l * l - L * L) / (2 * L);
				g[j] = l / L;
			}
		}
		return susp_chain_nwrenches(ch->kind);
	case CHAIN_SLIDER: {
		/* the axis is fixed in the carrier: its design direction, turned */
		vec3 u0, u, p[2], d;
		v3_sub(c->pt[ch->b], c->pt[ch->a], u0);
		if (v3_normalize(u0, u0))
			return -1;
		for (int i = 0; i < 3; i++)
			u[i] = st->carrier.R[3 * i] * u0[0] + st->carrier.R[3 * i + 1] * u0[1] +
			       st->carrier.R[3 * i + 2] * u0[2];
		normals(u, p[0], p[1]);
		v3_sub(b, a, d);
		for (int j = 0; j < 2; j++) {
			scr_line(b, p[j], w[j]);
			if (e) {
				e[j] = v3_dot(p[j], d);
				g[j] = 1;
			}
		}
		return 2;
	}
	default:
		return -1;
	}
}

/* The five wrenches of the corner (and residuals); -1 and the chain's
 * first point if a chain has zero length. */
static int corner_wrenches(const struct corner *c, const struct corner_state *st, screw6 w[SUSP_NWRENCH],
		double e[SUSP_NWRENCH], double g[SUSP_NWRENCH], int *bad)
{
	const struct susp_layout *L = susp_layout(c->kind);
	int m = 0;
	for (int k = 0; k < L->nchains; k++) {
		int n = chain_eval(c, &L->chain[k], st, w + m, e ? e + m : NULL, g ? g + m : NULL);
		if (n < 0) {
			*bad = m;
			return -1;
		}
		m += n;
	}
	return m;
}

/* ---- points of an arm ------------------------------------------------------ */

/* r minus its component along the unit vector e */
static void normal_part(const vec3 r, const vec3 e, vec3 out)
{
	double k = v3_dot(r, e);
	for (int i = 0; i < 3; i++)
		out[i] = r[i] - k * e[i];
}

void susp_arm_place(const struct corner *c, int chain, const vec3 q, const struct corner_state *st, vec3 out)
{
	const struct susp_chain *ch = &susp_layout(c->kind)->chain[chain];
	const double *B = c->pt[ch->b];
	vec3 e, A, r0, r1, n, qr, rot;
	double th;
	/* in body coordinates (the design frame): the pivot axis stays, the
	 * ball joint moved from its design position to A */
	v3_sub(c->pt[ch->c], B, e);
	v3_normalize(e, e);
	pose_invert_apply(&st->body, st->pt[ch->a], A);
	v3_sub(c->pt[ch->a], B, r0);
	v3_sub(A, B, r1);
	normal_part(r0, e, r0);
	normal_part(r1, e, r1);
	v3_cross(r0, r1, n);
	th = atan2(v3_dot(n, e), v3_dot(r0, r1));
	/* q turned by th about the axis through B along e */
	v3_scale(e, th, rot);
	{
		double R[9];
		vec3 d;
		rot_from_vector(rot, R);
		v3_sub(q, B, d);
		for (int i = 0; i < 3; i++)
			qr[i] = B[i] + R[3 * i] * d[0] + R[3 * i + 1] * d[1] + R[3 * i + 2] * d[2];
	}
	pose_apply(&st->body, qr, out);
}

void susp_arm_velocity(const struct corner *c, int chain, const vec3 q_now, const struct corner_state *st,
		const screw6 S, vec3 out)
{
	const struct susp_chain *ch = &susp_layout(c->kind)->chain[chain];
	const double *A = st->pt[ch->a], *B = st->pt[ch->b];
	vec3 e, rA, t, vA, rq, vq;
	double rate, tt;
	v3_sub(st->pt[ch->c], B, e);
	v3_normalize(e, e);
	/* the body's velocity field v + w x p; the arm turns relative to the
	 * body at the rate that stops the ball joint: vA + rate e x rA = 0 */
	v3_cross(S + 3, A, vA);
	v3_add(vA, S, vA);
	v3_sub(A, B, rA);
	v3_cross(e, rA, t);
	tt = v3_dot(t, t);
	rate = tt > 0 ? -v3_dot(vA, t) / tt : 0;
	v3_cross(S + 3, q_now, vq);
	v3_add(vq, S, vq);
	v3_sub(q_now, B, rq);
	v3_cross(e, rq, t);
	for (int i = 0; i < 3; i++)
		out[i] = vq[i] + rate * t[i];
}

/* Rank of the scaled wrench rows, leaving out row `skip` (-1: none). */
static int wrench_rank(const screw6 w[SUSP_NWRENCH], int skip, double *null, double *sv)
{
	double A[6 * SUSP_NWRENCH];
	int m = 0;
	for (int k = 0; k < SUSP_NWRENCH; k++) {
		if (k == skip)
			continue;
		for (int j = 0; j < 6; j++)
			A[6 * m + j] = j < 3 ? w[k][j] : w[k][j] / SCALE_L;
		m++;
	}
	return la_nullspace(A, m, 6, 1e-9, null, sv);
}

int susp_wrench_sv(const struct corner_kin *k, double sv[SUSP_NWRENCH])
{
	return wrench_rank(k->wrench, -1, NULL, sv);
}

enum ks_status susp_kinematics(const struct corner *c, const struct corner_state *st,
		struct corner_kin *out, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	double null[36], rHS;
	char name[48];
	const double *P = st->pt[SUSP_CONTACT];
	int bad = 0;

	memset(out, 0, sizeof *out);
	if (corner_wrenches(c, st, out->wrench, NULL, NULL, &bad) != SUSP_NWRENCH) {
		susp_wrench_name(L, bad, name, sizeof name);
		return ks_fail(err, KS_EINPUT, "link %s has zero length", name);
	}
	out->rank = wrench_rank(out->wrench, -1, null, NULL);
	if (out->rank < 0)
		return ks_fail(err, KS_ESINGULAR, "LAPACK failed on the constraint wrenches");
	if (out->rank < SUSP_NWRENCH) {
		char list[256] = "";
		for (int k = 0; k < SUSP_NWRENCH; k++) {
			if (wrench_rank(out->wrench, k, NULL, NULL) == out->rank) {
				susp_wrench_name(L, k, name, sizeof name);
				if (*list)
					strncat(list, ", ", sizeof list - strlen(list) - 1);
				strncat(list, name, sizeof list - strlen(list) - 1);
			}
		}
		return ks_fail(err, KS_ESINGULAR,
			"singular linkage: the constraint wrenches have rank %d, not 5 (dependent lines: %s)",
			out->rank, list);
	}
	{
		screw6 T = { null[0], null[1], null[2], null[3] / SCALE_L, null[4] / SCALE_L, null[5] / SCALE_L };
		scr_twist_normalize(T, out->S_H);
	}
	{
		screw6 rH = { 0, 0, 1, P[1], -P[0], 0 };
		scr_copy(rH, out->r_H);
	}
	rHS = scr_reciprocal(out->r_H, out->S_H);
	if (fabs(rHS) < 1e-6)
		return ks_fail(err, KS_ESINGULAR,
			"the wheel cannot move vertically (r_H.S_H = 0): the contact point lies on the screw axis");
	if (rHS < 0)
		for (int j = 0; j < 6; j++)
			out->S_H[j] = -out->S_H[j];
	rHS = fabs(rHS);
	if (scr_line_through(st->pt[L->strut[0]], st->pt[L->strut[1]], out->r_s))
		return ks_fail(err, KS_EINPUT, "strut %s-%s has zero length", L->pt[L->strut[0]], L->pt[L->strut[1]]);
	out->strut_length = v3_dist(st->pt[L->strut[0]], st->pt[L->strut[1]]);
	if (c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0) {
		/* the strut's ends: N3 moves with the body, N1 with the arm */
		vec3 v1, v3, s;
		susp_arm_velocity(c, L->lower_arm, st->pt[L->strut[0]], st, out->S_H, v1);
		v3_cross(out->S_H + 3, st->pt[L->strut[1]], v3);
		v3_add(v3, out->S_H, v3);
		v3_sub(v3, v1, v3);
		v3_copy(out->r_s, s);
		out->strut_rate = v3_dot(s, v3);
	} else {
		out->strut_rate = scr_reciprocal(out->r_s, out->S_H);
	}
	out->ratio = out->strut_rate / rHS;
	out->K = susp_rate(c) * out->ratio * out->ratio;
	return KS_OK;
}

/* two joints of a chain that must not coincide */
static enum ks_status distinct(const struct susp_layout *L, const struct corner *c, int i, int j,
		const char *what, struct ks_err *err)
{
	if (v3_dist(c->pt[i], c->pt[j]) < 1e-6)
		return ks_fail(err, KS_EINPUT, "joints %s and %s coincide: %s", L->pt[i], L->pt[j], what);
	return KS_OK;
}

enum ks_status susp_validate(const struct corner *c, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	static const char axes[] = "xyz";
	struct corner_state st;
	struct corner_kin kin;
	struct pose id;
	enum ks_status s;
	char what[96];

	if (!L)
		return ks_fail(err, KS_EINPUT, "unknown suspension type");
	for (int i = 0; i < L->npts; i++)
		for (int j = 0; j < 3; j++) {
			if (!isfinite(c->pt[i][j]))
				return ks_fail(err, KS_EINPUT, "%s: coordinate %c is not a finite number", L->pt[i], axes[j]);
			if (fabs(c->pt[i][j]) > SUSP_MAX_COORD)
				return ks_fail(err, KS_EINPUT, "%s: coordinate %c = %g mm is out of range (at most %g mm from O)",
					L->pt[i], axes[j], c->pt[i][j], SUSP_MAX_COORD);
		}
	if (!isfinite(c->ks) || c->ks < 0 || c->ks > SUSP_MAX_RATE)
		return ks_fail(err, KS_EINPUT, "spring: the rate must be a number from 0 to %g N/mm", SUSP_MAX_RATE);
	for (int k = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		if (ch->kind == CHAIN_ARM &&
		    (s = distinct(L, c, ch->b, ch->c, "the revolute axis through them is undefined", err)))
			return s;
		snprintf(what, sizeof what, ch->kind == CHAIN_SLIDER ? "the strut's axis %s-%s is undefined" :
			"link %s-%s has zero length", L->pt[ch->a], L->pt[ch->b]);
		if ((s = distinct(L, c, ch->a, ch->b, what, err)))
			return s;
		if (ch->kind == CHAIN_ARM) {
			snprintf(what, sizeof what, "link %s-%s has zero length", L->pt[ch->a], L->pt[ch->c]);
			if ((s = distinct(L, c, ch->a, ch->c, what, err)))
				return s;
		}
	}
	if ((s = distinct(L, c, L->strut[0], L->strut[1], "the strut has zero length", err)))
		return s;
	if ((unsigned)c->spring_on >= SPRING_NMOUNTS || (c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm < 0))
		return ks_fail(err, KS_EINPUT, "spring_on: a %s has no lower arm to carry the strut (accepted: %s)",
			L->title, susp_spring_mounts[SPRING_ON_CARRIER]);
	{
		/* the wheel: a spin axis S -> W within 45 degrees of the outboard Y */
		const double *W = c->pt[L->wheel_center], *S = c->pt[L->spindle];
		vec3 a;
		double e = W[1] >= 0 ? 1 : -1, ang;
		v3_sub(W, S, a);
		if (v3_normalize(a, a))
			return ks_fail(err, KS_EINPUT, "spindle: it coincides with wheel_center, so the spin axis is undefined "
				"(give a point on the spin axis, inboard of the wheel centre)");
		ang = acos(fmax(-1.0, fmin(1.0, e * a[1]))) * 180 / M_PI;
		if (ang > 45)
			return ks_fail(err, KS_EINPUT, "spindle: the spin axis spindle -> wheel_center is %.1f deg from the "
				"outboard Y axis (at most 45; the spindle lies inboard of the wheel centre)", ang);
		if (!(W[2] - c->pt[SUSP_CONTACT][2] > 0))
			return ks_fail(err, KS_EINPUT, "wheel_center: it must lie above the contact point (the tyre radius "
				"W_z - P_z is %g mm)", W[2] - c->pt[SUSP_CONTACT][2]);
	}
	pose_identity(&id);
	susp_place(c, &id, &id, &st);
	return susp_kinematics(c, &st, &kin, err);
}

enum ks_status susp_close(const struct corner *c, const struct pose *body, struct pose *carrier,
		struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose cp = *carrier;
	double worst = 0;
	int wk = 0, bad = 0;

	struct corner_state st;
	unsigned used = 1u << SUSP_CONTACT; /* the points the closure reads */

	for (int k = 0; k < L->nchains; k++)
		used |= 1u << L->chain[k].a | 1u << L->chain[k].b |
			(L->chain[k].kind == CHAIN_ARM ? 1u << L->chain[k].c : 0);
	/* the body is held: its points are placed once, the carrier's each step */
	susp_place(c, body, &cp, &st);
	for (int it = 0; it < 60; it++) {
		double J[36], e[6], g[SUSP_NWRENCH];
		screw6 w[SUSP_NWRENCH], T;
		double step;

		if (it)
			place_carrier(c, &cp, used, &st);
		if (corner_wrenches(c, &st, w, e, g, &bad) != SUSP_NWRENCH)
			return ks_fail(err, KS_ECLOSE, "cannot close: a link has zero length in this position");
		worst = 0;
		/* de = -g w.T for the chains; the contact point's height: dPz = rH.T */
		for (int k = 0; k < SUSP_NWRENCH; k++) {
			for (int j = 0; j < 6; j++)
				J[6 * k + j] = -g[k] * (j < 3 ? w[k][j] : w[k][j] / SCALE_L);
			if (fabs(e[k]) > worst) {
				worst = fabs(e[k]);
				wk = k;
			}
		}
		{
			const double *P = st.pt[SUSP_CONTACT];
			double row[6] = { 0, 0, 1, P[1] / SCALE_L, -P[0] / SCALE_L, 0 };
			memcpy(J + 30, row, sizeof row);
			e[5] = P[2];
			if (fabs(e[5]) > worst) {
				worst = fabs(e[5]);
				wk = 5;
			}
		}
		if (worst < 1e-10) {
			*carrier = cp;
			return KS_OK;
		}
		for (int j = 0; j < 6; j++)
			e[j] = -e[j];
		if (la_solve(J, 6, e, 1e-12))
			return ks_fail(err, KS_ECLOSE,
				"cannot close: the linkage is singular in this position (the wheel cannot reach the ground)");
		for (int j = 0; j < 3; j++) {
			T[j] = e[j];
			T[3 + j] = e[3 + j] / SCALE_L;
		}
		/* damp wild steps: at most 0.2 rad and 200 mm at a time */
		step = fmax(v3_norm(T + 3) / 0.2, v3_norm(T) / 200.0);
		if (step > 1)
			for (int j = 0; j < 6; j++)
				T[j] /= step;
		pose_displace(&cp, T);
	}
	if (wk == 5)
		return ks_fail(err, KS_ECLOSE, "cannot close: the contact point cannot reach the ground (%.3g mm off)", worst);
	{
		char name[48];
		susp_wrench_name(L, wk, name, sizeof name);
		return ks_fail(err, KS_ECLOSE, "cannot close: link %s cannot reach (%.3g mm off)", name, worst);
	}
}
