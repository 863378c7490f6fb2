/* suspension.c - corner layouts, constraint wrenches, S_H, K and closure. */
#include "suspension.h"

#include "linalg.h"
#include "rocker.h"
#include "ulink.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SCALE_L SUSP_SCALE_L

/* The corner types: one row each.  Points: pt[0] is the contact point P;
 * on_body marks the body's joints; the chains list the constraints. */
const char *const susp_spring_mounts[SPRING_NMOUNTS] = { "carrier", "lower_arm", "link" };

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
		/* no ball joints: the kingpin is virtual (geometry.h).  The toe
		 * link, which a rack steers and which defines that axis, is link 3
		 * (N8-N9): in the paper's rear (Table 3) the lateral link behind the
		 * wheel centre; links 1 and 2 share the carrier joint N4 = N6 and
		 * make the upper arm */
		.kingpin = { SUSP_NOPOINT, SUSP_NOPOINT }, .tie_rod = 2, .lower_arm = -1,
	},
	[SUSP_MACPHERSON] = {
		.name = "macpherson", .title = "MacPherson strut", .npts = 10,
		.pt = { "contact", "N1", "N3", "N6", "N7", "N8", "N91", "N92", "wheel_center", "spindle" },
		.alias = { "contact_point", "strut_lower", "top_mount", "tie_rod_outer", "tie_rod_inner",
			   "lower_ball_joint", "lower_arm_rear", "lower_arm_front", "wheel_centre", "spin_axis" },
		.on_body = { 0, 0, 1, 0, 1, 0, 1, 1, 0, 0 },
		.optional = { [8] = 1, [9] = 1 }, .wheel_center = 8, .spindle = 9,
		/* lower arm N8 | N91-N92, tie rod N6-N7, and the strut: its tube
		 * fixed to the carrier along N1 -> N3, its rod in the top mount N3
		 * (man/guide/macpherson.md) */
		.nchains = 3,
		.chain = { { CHAIN_ARM, 5, 6, 7 }, { CHAIN_ROD, 3, 4, 0 }, { CHAIN_SLIDER, 1, 2, 0 } },
		.strut = { 1, 2 }, .strut_chain = 2,
		.kingpin = { 5, 2 }, .tie_rod = 1, .lower_arm = 0,
	},
	/* the carrier is the arm, on a revolute about the body axis NA-NB (a
	 * trailing arm's parallel to Y, a semi-trailing arm's any way); the
	 * strut's lower point N1 is on the arm */
#define REVOLUTE_ARM(nm, tt, y) { \
		.name = nm, .title = tt, .npts = 7, \
		.pt = { "contact", "N1", "N3", "NA", "NB", "wheel_center", "spindle" }, \
		.alias = { "contact_point", "strut_lower", "strut_upper", "pivot_outer", "pivot_inner", "wheel_centre", \
			   "spin_axis" }, \
		.on_body = { 0, 0, 1, 1, 1, 0, 0 }, \
		.optional = { [5] = 1, [6] = 1 }, .wheel_center = 5, .spindle = 6, \
		.nchains = 1, .chain = { { CHAIN_REVOLUTE, 3, 4, 0 } }, \
		.strut = { 1, 2 }, .strut_chain = -1, \
		.kingpin = { SUSP_NOPOINT, SUSP_NOPOINT }, .tie_rod = -1, .lower_arm = -1, .axis_y = y }
	[SUSP_TRAILING_ARM] = REVOLUTE_ARM("trailing_arm", "trailing arm", 1),
	[SUSP_SEMI_TRAILING_ARM] = REVOLUTE_ARM("semi_trailing_arm", "semi-trailing arm", 0),
#undef REVOLUTE_ARM
	[SUSP_THREE_LINK] = {
		.name = "three_link", .title = "three-link", .npts = 10,
		.pt = { "contact", "N1", "N3", "NA", "N4", "N5", "N6", "N7", "wheel_center", "spindle" },
		.alias = { "contact_point", "strut_lower", "strut_upper", "arm_pivot", "upper_link_outer",
			   "upper_link_inner", "lower_link_outer", "lower_link_inner", "wheel_centre", "spin_axis" },
		.on_body = { 0, 0, 1, 1, 0, 1, 0, 1, 0, 0 },
		.optional = { [8] = 1, [9] = 1 }, .wheel_center = 8, .spindle = 9,
		/* the carrier is a trailing arm on a ball joint NA at the body,
		 * held by the upper link N4-N5 and the lower link N6-N7 */
		.nchains = 3,
		.chain = { { CHAIN_SPHERICAL, 3, 3, 0 }, { CHAIN_ROD, 4, 5, 0 }, { CHAIN_ROD, 6, 7, 0 } },
		.strut = { 1, 2 }, .strut_chain = -1,
		.kingpin = { SUSP_NOPOINT, SUSP_NOPOINT }, .tie_rod = -1, .lower_arm = -1,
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

int susp_point_words(const struct susp_layout *L, const char *out[2 * SUSP_MAXPTS])
{
	int n = 0;
	for (int i = 0; i < L->npts; i++) {
		out[n++] = L->pt[i];
		if (strcmp(L->alias[i], L->pt[i]))
			out[n++] = L->alias[i];
	}
	return n;
}

int susp_chain_nwrenches(enum chain_kind kind)
{
	static const int n[CHAIN_NKINDS] = { [CHAIN_ROD] = 1, [CHAIN_ARM] = 2, [CHAIN_SLIDER] = 2,
		[CHAIN_SPHERICAL] = 3, [CHAIN_REVOLUTE] = 5 };
	return (unsigned)kind < CHAIN_NKINDS ? n[kind] : 0;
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
		if (ch->kind == CHAIN_SLIDER || ch->kind == CHAIN_SPHERICAL || ch->kind == CHAIN_REVOLUTE)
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
		snprintf(buf, n, "strut %s-%s at %s (%d)", L->pt[ch->a], L->pt[ch->b], L->pt[ch->b], sub + 1);
	else if (ch->kind == CHAIN_SPHERICAL)
		snprintf(buf, n, "ball joint %s (%c)", L->pt[ch->a], "xyz"[sub]);
	else if (ch->kind == CHAIN_REVOLUTE && sub < 3)
		snprintf(buf, n, "revolute %s-%s at %s (%c)", L->pt[ch->a], L->pt[ch->b], L->pt[ch->a], "xyz"[sub]);
	else if (ch->kind == CHAIN_REVOLUTE)
		snprintf(buf, n, "revolute %s-%s couple (%d)", L->pt[ch->a], L->pt[ch->b], sub - 2);
	else
		snprintf(buf, n, "%s-%s", L->pt[ch->a], L->pt[sub ? ch->c : ch->b]);
}

double susp_rate(const struct corner *c) { return c->spring_off ? 0.0 : c->ks; }

void susp_mirror(const struct corner *c, struct corner *out)
{
	struct corner m = *c;
	for (int i = 0; i < SUSP_MAXPTS; i++)
		m.pt[i][1] = -m.pt[i][1];
	if (m.bar.on) { /* (no bar: its zeroes stay +0, as a bar taken away leaves them) */
		m.bar.pivot[1] = -m.bar.pivot[1];
		m.bar.arm[1] = -m.bar.arm[1];
		m.bar.link[1] = -m.bar.link[1];
	}
	rocker_mirror(&m.rocker);
	m.ulink.chassis[1] = -m.ulink.chassis[1];
	m.ulink.link[1] = -m.ulink.link[1];
	*out = m;
}

int susp_corner_same_points(const struct corner *a, const struct corner *b)
{
	const struct susp_layout *L = susp_layout(a->kind);
	if (a->kind != b->kind)
		return 0;
	for (int j = 0; j < L->npts; j++)
		if (memcmp(a->pt[j], b->pt[j], sizeof(vec3)))
			return 0;
	return 1;
}

int susp_corner_equal(const struct corner *a, const struct corner *b)
{
	return susp_corner_same_points(a, b) && a->given == b->given && a->ks == b->ks && a->spring_off == b->spring_off &&
	       a->spring_on == b->spring_on && a->tyre_radius == b->tyre_radius && a->tyre_rate == b->tyre_rate &&
	       !memcmp(a->bushing, b->bushing, sizeof a->bushing) && a->bushing_each == b->bushing_each &&
	       a->bar.on == b->bar.on && !memcmp(a->bar.pivot, b->bar.pivot, sizeof a->bar.pivot) &&
	       !memcmp(a->bar.arm, b->bar.arm, sizeof a->bar.arm) && !memcmp(a->bar.link, b->bar.link, sizeof a->bar.link) &&
	       a->bar.link_on == b->bar.link_on && a->bar.rate == b->bar.rate && a->bar.diameter == b->bar.diameter &&
	       a->bar.active_length == b->bar.active_length && a->rack == b->rack && rocker_equal(&a->rocker, &b->rocker) &&
	       a->bar.link_rocker == b->bar.link_rocker && a->heave.on == b->heave.on &&
	       (!a->heave.on || (a->heave.rate == b->heave.rate && !memcmp(a->heave.left, b->heave.left, sizeof(vec3)) &&
				  !memcmp(a->heave.right, b->heave.right, sizeof(vec3)))) &&
	       (a->spring_on != SPRING_ON_LINK || (a->ulink.chain == b->ulink.chain &&
		!memcmp(a->ulink.chassis, b->ulink.chassis, sizeof(vec3)) && !memcmp(a->ulink.link, b->ulink.link, sizeof(vec3))));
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
	st->rocker_ok = 0; /* (the rocker is placed by susp_place) */
	if ((!only || only & (1u << L->strut[0])) && c->spring_on != SPRING_ON_CARRIER)
		susp_strut_point(c, c->pt[L->strut[0]], st, st->pt[L->strut[0]]);
}

int susp_strut_point(const struct corner *c, const vec3 q, const struct corner_state *st, vec3 out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	if (c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0) {
		susp_arm_place(c, L->lower_arm, q, st, out);
		return 0;
	}
	if (c->spring_on == SPRING_ON_LINK && (unsigned)c->ulink.chain < (unsigned)L->nchains &&
	    L->chain[c->ulink.chain].kind == CHAIN_ROD) {
		if (!ulink_place(c, &L->chain[c->ulink.chain], q, st, out))
			return 0;
		pose_apply(&st->carrier, q, out); /* (out of the joint's reach: the caller fails on the rate) */
		return -1;
	}
	pose_apply(&st->carrier, q, out);
	return 0;
}

int susp_strut_point_velocity(const struct corner *c, const vec3 q_now, const struct corner_state *st,
		const screw6 S, vec3 out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	if (c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0) {
		susp_arm_velocity(c, L->lower_arm, q_now, st, S, out);
		return 0;
	}
	if (c->spring_on == SPRING_ON_LINK && (unsigned)c->ulink.chain < (unsigned)L->nchains &&
	    L->chain[c->ulink.chain].kind == CHAIN_ROD)
		return ulink_velocity(c, &L->chain[c->ulink.chain], q_now, st, S, out);
	v3_set(out, 0, 0, 0); /* a point of the carrier, which is held */
	return 0;
}

static int rocker_close(const struct corner *c, const struct corner_state *st, struct rocker_pos *out);

/* susp_place without the rocker (for the closure's steps, which never read it) */
static void place_points(const struct corner *c, const struct pose *body, const struct pose *carrier,
		struct corner_state *out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	for (int i = 0; i < L->npts; i++)
		if (L->on_body[i])
			pose_apply(body, c->pt[i], out->pt[i]);
	if (c->rack != 0 && L->tie_rod >= 0) {
		/* the rack moves the tie rod's body joint along the body's Y */
		int b = L->chain[L->tie_rod].b;
		vec3 q = { c->pt[b][0], c->pt[b][1] + c->rack, c->pt[b][2] };
		pose_apply(body, q, out->pt[b]);
	}
	out->body = *body;
	place_carrier(c, carrier, 0, out);
}

void susp_place(const struct corner *c, const struct pose *body, const struct pose *carrier,
		struct corner_state *out)
{
	place_points(c, body, carrier, out);
	if (c->rocker.on) {
		out->rocker_ok = rocker_close(c, out, &out->rocker) ? -1 : 1;
		/* a bar's drop link or a heave spring on the rocker: their points turn with it */
		if (out->rocker_ok == 1 && ((c->bar.on && c->bar.link_rocker) || c->heave.on))
			rocker_pos_turn(&out->rocker);
	}
}

/* The lowest point of the circle of radius R about W normal to the unit
 * axis a: W + R d, d = -(z - a_z a) / |z - a_z a| (|z - a_z a| =
 * sqrt(1 - a_z^2)).  0, or -1 when a is vertical (then W - R z). */
static int circle_lowest(const vec3 W, const vec3 a, double R, vec3 out)
{
	double h = sqrt(fmax(0.0, 1 - a[2] * a[2]));
	vec3 d;
	if (!(h > 1e-12)) {
		v3_set(out, W[0], W[1], W[2] - R);
		return -1;
	}
	v3_set(d, a[2] * a[0] / h, a[2] * a[1] / h, -(1 - a[2] * a[2]) / h);
	for (int i = 0; i < 3; i++)
		out[i] = W[i] + R * d[i];
	return 0;
}

int susp_wheel(const struct corner *c, const struct corner_state *st, vec3 W, vec3 a, vec3 P)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *W0 = c->pt[L->wheel_center];
	double R = susp_tyre_radius(c);
	vec3 a0, low, low0;
	int r;
	v3_copy(st->pt[L->wheel_center], W);
	v3_sub(W, st->pt[L->spindle], a);
	v3_normalize(a, a);
	r = circle_lowest(W, a, R, low);
	/* the design's circle, whose lowest point the file's contact point
	 * stands beside: P moves as the lowest point moves */
	v3_sub(W0, c->pt[L->spindle], a0);
	v3_normalize(a0, a0);
	circle_lowest(W0, a0, R, low0);
	for (int i = 0; i < 3; i++)
		P[i] = c->pt[SUSP_CONTACT][i] + (low[i] - low0[i]);
	return r;
}

double susp_strut_length(const struct corner *c, const struct pose *body, const struct pose *carrier)
{
	const struct susp_layout *L = susp_layout(c->kind);
	vec3 a, b;
	if (c->rocker.on) {
		/* the spring acts through the rocker: its length by the rocker's closure */
		struct corner_state st;
		struct rocker_pos rp;
		susp_place(c, body, carrier, &st);
		return susp_rocker(c, &st, NULL, &rp, NULL, NULL) ? NAN : rp.spring_length;
	}
	pose_apply(body, c->pt[L->strut[1]], b);
	if (c->spring_on != SPRING_ON_CARRIER) {
		struct corner_state st;
		susp_place(c, body, carrier, &st);
		if (c->spring_on == SPRING_ON_LINK && susp_strut_point(c, c->pt[L->strut[0]], &st, a))
			return NAN;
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
	case CHAIN_SPHERICAL:
	case CHAIN_REVOLUTE: {
		/* the carrier's copy of a: forces along X, Y, Z through it */
		vec3 ac;
		pose_apply(&st->carrier, c->pt[ch->a], ac);
		for (int j = 0; j < 3; j++) {
			vec3 u = { 0, 0, 0 };
			u[j] = 1;
			scr_line(ac, u, w[j]);
			if (e) {
				e[j] = a[j] - ac[j];
				g[j] = 1;
			}
		}
		if (ch->kind == CHAIN_SPHERICAL)
			return 3;
		{
			/* the axis b - a in the body and in the carrier: the couples
			 * d_c x p turn the carrier's axis off the body's */
			vec3 db, d0, dc, u, p[2];
			double l;
			v3_sub(b, a, db);
			v3_sub(c->pt[ch->b], c->pt[ch->a], d0);
			for (int i = 0; i < 3; i++)
				dc[i] = st->carrier.R[3 * i] * d0[0] + st->carrier.R[3 * i + 1] * d0[1] +
					st->carrier.R[3 * i + 2] * d0[2];
			if (v3_normalize(db, u))
				return -1;
			normals(u, p[0], p[1]);
			for (int j = 0; j < 2; j++) {
				vec3 m;
				v3_cross(dc, p[j], m);
				l = v3_norm(m);
				if (!(l > 1e-12))
					return -1;
				v3_set(w[3 + j], 0, 0, 0);
				v3_scale(m, SCALE_L / l, w[3 + j] + 3);
				if (e) {
					e[3 + j] = v3_dot(p[j], db) - v3_dot(p[j], dc);
					g[3 + j] = l / SCALE_L;
				}
			}
		}
		return 5;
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

int susp_constraint_wrenches(const struct corner *c, const struct corner_state *st, screw6 w[SUSP_NWRENCH])
{
	int bad;
	return corner_wrenches(c, st, w, NULL, NULL, &bad) == SUSP_NWRENCH ? 0 : -1;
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

int susp_rocker_chain(enum susp_kind kind, enum rocker_member m)
{
	const struct susp_layout *L = susp_layout(kind);
	if (m == ROCKER_ON_CARRIER)
		return -1;
	if (m == ROCKER_ON_LOWER_ARM)
		return L->lower_arm >= 0 ? L->lower_arm : -2;
	if (m == ROCKER_ON_UPPER_ARM)
		for (int k = 0; k < L->nchains; k++)
			if (L->chain[k].kind == CHAIN_ARM && k != L->lower_arm)
				return k;
	return -2;
}

/* the rocker by exact closure for the points of st: 0, or -1 when the rod cannot reach it */
static int rocker_close(const struct corner *c, const struct corner_state *st, struct rocker_pos *out)
{
	int ch = susp_rocker_chain(c->kind, c->rocker.rod_on);
	vec3 M;
	/* the rod's member point: on an arm turned with it, else on the carrier */
	if (ch >= 0)
		susp_arm_place(c, ch, c->rocker.rod[0], st, M);
	else
		pose_apply(&st->carrier, c->rocker.rod[0], M);
	return rocker_place(&c->rocker, &st->body, M, out);
}

int susp_rocker(const struct corner *c, const struct corner_state *st, const screw6 T, struct rocker_pos *out,
		double *turn, double *spring_rate)
{
	int ch;
	const double *M;
	vec3 vm, vb;
	/* closed once per configuration, by susp_place */
	if (st->rocker_ok == -1)
		return -1;
	if (st->rocker_ok == 1)
		*out = st->rocker;
	else if (rocker_close(c, st, out))
		return -1;
	if (!T)
		return 0;
	ch = susp_rocker_chain(c->kind, c->rocker.rod_on);
	M = out->M;
	/* its velocity relative to the body: an arm's turn about its pivots
	 * (its velocity under T less the body's there), the carrier's -T */
	v3_cross(T + 3, M, vb);
	v3_add(vb, T, vb);
	if (ch >= 0) {
		susp_arm_velocity(c, ch, M, st, T, vm);
		v3_sub(vm, vb, vm);
	} else {
		v3_scale(vb, -1, vm);
	}
	return rocker_rates(out, vm, turn, spring_rate) ? -2 : 0;
}

/* the checks of a spring through a rocker: the member, spring_on, the rocker's own */
static enum ks_status rocker_validate(const struct corner *c, const struct susp_layout *L, struct ks_err *err)
{
	const struct susp_rocker *r = &c->rocker;
	if ((unsigned)r->rod_on >= ROCKER_NMEMBERS || susp_rocker_chain(c->kind, r->rod_on) == -2)
		return ks_fail(err, KS_EINPUT, "rocker.rod_on: a %s has no %s to carry the rod (accepted: %s%s%s)", L->title,
			(unsigned)r->rod_on < ROCKER_NMEMBERS ? rocker_members[r->rod_on] : "such member",
			susp_rocker_chain(c->kind, ROCKER_ON_LOWER_ARM) >= 0 ? "lower_arm, " : "",
			susp_rocker_chain(c->kind, ROCKER_ON_UPPER_ARM) >= 0 ? "upper_arm, " : "",
			rocker_members[ROCKER_ON_CARRIER]);
	if (c->spring_on != SPRING_ON_CARRIER)
		return ks_fail(err, KS_EINPUT, "rocker: the spring acts through the rocker, so spring_on (where the strut's "
			"N1 sits) does not apply: leave spring_on out");
	return rocker_check(r, err);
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

static enum ks_status kin_from_twist(const struct corner *c, const struct corner_state *st, const screw6 T,
		enum susp_contact contact, struct corner_kin *out, struct ks_err *err);

/* out cleared and its five wrenches; fails naming a link of zero length */
static enum ks_status kin_wrenches(const struct corner *c, const struct corner_state *st, struct corner_kin *out,
		struct ks_err *err)
{
	char name[48];
	int bad = 0;
	memset(out, 0, sizeof *out);
	if (corner_wrenches(c, st, out->wrench, NULL, NULL, &bad) != SUSP_NWRENCH) {
		susp_wrench_name(susp_layout(c->kind), bad, name, sizeof name);
		return ks_fail(err, KS_EINPUT, "link %s has zero length", name);
	}
	return KS_OK;
}

int susp_wrench_sv(const struct corner_kin *k, double sv[SUSP_NWRENCH])
{
	return wrench_rank(k->wrench, -1, NULL, sv);
}

enum ks_status susp_kinematics(const struct corner *c, const struct corner_state *st,
		struct corner_kin *out, struct ks_err *err)
{
	return susp_kinematics_at(c, st, CONTACT_CARRIER, out, err);
}

enum ks_status susp_kinematics_at(const struct corner *c, const struct corner_state *st, enum susp_contact contact,
		struct corner_kin *out, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	double null[36];
	char name[48];
	enum ks_status s;

	if ((s = kin_wrenches(c, st, out, err)))
		return s;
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
			"singular linkage: the constraint wrenches have rank %d, not 5: the wheel has %d degrees of "
			"freedom, not 1 (dependent lines: %s)", out->rank, 6 - out->rank, list);
	}
	{
		screw6 T = { null[0], null[1], null[2], null[3] / SCALE_L, null[4] / SCALE_L, null[5] / SCALE_L };
		return kin_from_twist(c, st, T, contact, out, err);
	}
}

enum ks_status susp_kinematics_twist(const struct corner *c, const struct corner_state *st, const screw6 T,
		enum susp_contact contact, struct corner_kin *out, struct ks_err *err)
{
	enum ks_status s = kin_wrenches(c, st, out, err);
	if (s)
		return s;
	out->rank = SUSP_NWRENCH;
	return kin_from_twist(c, st, T, contact, out, err);
}

/* S_H from the twist T (normalised, r_H.S_H > 0), r_H, r_s, ratio and K.
 * r_H.S_H is the vertical speed of the carrier's point at P, the contact
 * point `contact` names: the ratio is the strut's change per mm the wheel
 * rises there (the virtual work of a vertical load at P).  Where P is the
 * lowest point of the wheel circle, whose tangent is level there, that is
 * also the speed of P itself as the wheel moves and turns: the strut's
 * change per mm of the contact point's height. */
static enum ks_status kin_from_twist(const struct corner *c, const struct corner_state *st, const screw6 T,
		enum susp_contact contact, struct corner_kin *out, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *P = st->pt[SUSP_CONTACT];
	vec3 W, a, Pw;
	double rHS;
	if ((unsigned)contact >= CONTACT_NKINDS)
		return ks_fail(err, KS_EINPUT, "unknown contact point %d", (int)contact);
	if (contact == CONTACT_WHEEL) {
		if (susp_wheel(c, st, W, a, Pw))
			return ks_fail(err, KS_ESINGULAR, "spindle: the spin axis is vertical in this position, the wheel lies "
				"flat");
		P = Pw;
	}
	if (scr_twist_normalize(T, out->S_H))
		return ks_fail(err, KS_ESINGULAR, "the instantaneous twist S_H is zero");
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
	out->rocker_angle = out->rocker_rate = out->rocker_turn = 0;
	if (c->rocker.on) {
		/* the spring acts through the rocker (rocker.h): its length and
		 * rate, the rocker's angle by closure and its turn under S_H */
		struct rocker_pos rp;
		double turn;
		int bad = susp_rocker(c, st, out->S_H, &rp, &turn, &out->strut_rate);
		if (bad == -1)
			return ks_fail(err, KS_ECLOSE, "rocker: the rod cannot reach the rocker in this position");
		if (bad)
			return ks_fail(err, KS_ESINGULAR, "rocker: the rod is normal to its rocker point's path in this "
				"position (a toggle: the rocker locks)");
		out->strut_length = rp.spring_length;
		out->rocker_angle = rp.angle;
		/* S_H raises the body over the wheel: the wheel's rise turns it by -turn */
		out->rocker_rate = -turn / rHS;
		out->rocker_turn = turn;
	} else if (c->spring_on != SPRING_ON_CARRIER) {
		/* the strut's ends: N3 moves with the body, N1 with the arm or the link */
		vec3 v1, v3, s;
		if (susp_strut_point_velocity(c, st->pt[L->strut[0]], st, out->S_H, v1))
			return ks_fail(err, KS_ESINGULAR, "spring_link: the universal joint of the link %s-%s cannot hold "
				"its turn about its own line in this position",
				L->pt[L->chain[c->ulink.chain].a], L->pt[L->chain[c->ulink.chain].b]);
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

enum ks_status susp_wrenches(const struct corner *c, const struct corner_state *st, screw6 out[SUSP_NWRENCH],
		struct ks_err *err)
{
	int bad = 0;
	if (corner_wrenches(c, st, out, NULL, NULL, &bad) != SUSP_NWRENCH) {
		char name[48];
		susp_wrench_name(susp_layout(c->kind), bad, name, sizeof name);
		return ks_fail(err, KS_EINPUT, "link %s has zero length", name);
	}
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

enum ks_status susp_rate_check(const char *name, double value, const char *unit, double max, struct ks_err *err)
{
	if (isfinite(value) && value > 0 && value <= max)
		return KS_OK;
	return ks_fail(err, KS_EINPUT, "%s: %g %s is not a rate > 0 up to %g %s", name, value, unit, max, unit);
}

enum ks_status susp_validate(const struct corner *c, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	static const char axes[] = "xyz";
	struct corner_state st;
	struct corner_kin kin;
	struct pose id;
	enum ks_status s;
	char what[160];

	if (!L)
		return ks_fail(err, KS_EINPUT, "unknown suspension type");
	if (c->rocker.on && (s = rocker_validate(c, L, err)))
		return s;
	for (int i = 0; i < L->npts; i++)
		for (int j = 0; j < 3; j++) {
			if (!isfinite(c->pt[i][j]))
				return ks_fail(err, KS_EINPUT, "%s: coordinate %c is not a finite number", L->pt[i], axes[j]);
			if (fabs(c->pt[i][j]) > SUSP_MAX_COORD)
				return ks_fail(err, KS_EINPUT, "%s: coordinate %c = %g mm is out of range (at most %g mm from O)",
					L->pt[i], axes[j], c->pt[i][j], SUSP_MAX_COORD);
		}
	if (!isfinite(c->ks) || c->ks < 0 || c->ks > SUSP_MAX_RATE)
		return ks_fail(err, KS_EINPUT, "the spring rate must be a number from 0 to %g N/mm", SUSP_MAX_RATE);
	for (int k = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		if (ch->kind == CHAIN_SPHERICAL)
			continue;
		if (ch->kind == CHAIN_REVOLUTE) {
			vec3 u;
			double off;
			snprintf(what, sizeof what, "the revolute axis %s-%s through them is undefined (about one "
				"pivot the carrier turns every way: not one degree of freedom)",
				L->pt[ch->a], L->pt[ch->b]);
			if ((s = distinct(L, c, ch->a, ch->b, what, err)))
				return s;
			v3_sub(c->pt[ch->b], c->pt[ch->a], u);
			v3_normalize(u, u);
			off = acos(fmin(1.0, fabs(u[1]))) * 180 / M_PI;
			if (L->axis_y && off > SUSP_AXIS_Y_TOL)
				return ks_fail(err, KS_EINPUT, "%s, %s: the pivot axis %s-%s of a %s must be parallel to Y, but it is "
					"%.2f deg from it (at most %g; an axis swept in plan or rear view is a semi_trailing_arm)",
					L->pt[ch->a], L->pt[ch->b], L->pt[ch->a], L->pt[ch->b], L->title, off, SUSP_AXIS_Y_TOL);
			continue;
		}
		if (ch->kind == CHAIN_ARM &&
		    (s = distinct(L, c, ch->b, ch->c, "the revolute axis through them is undefined", err)))
			return s;
		if (ch->kind == CHAIN_SLIDER)
			snprintf(what, sizeof what, "the top mount (%s) sits on the strut's lower point (%s), so the "
				"strut's axis %s -> %s is undefined", L->pt[ch->b], L->pt[ch->a], L->pt[ch->a], L->pt[ch->b]);
		else
			snprintf(what, sizeof what, "link %s-%s has zero length", L->pt[ch->a], L->pt[ch->b]);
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
	if (c->spring_on == SPRING_ON_LINK && L->strut_chain >= 0)
		return ks_fail(err, KS_EINPUT, "spring_on: the spring of a %s acts along the strut, whose lower point %s "
			"is fixed to the carrier (accepted: %s)", L->title, L->pt[L->strut[0]],
			susp_spring_mounts[SPRING_ON_CARRIER]);
	if (c->spring_on == SPRING_ON_LINK && (s = ulink_check(L, c, err)))
		return s;
	if (c->bar.on && !c->bar.link_rocker && c->bar.link_on == SPRING_ON_LINK && c->spring_on != SPRING_ON_LINK)
		return ks_fail(err, KS_EINPUT, "antiroll_bar.link_on: \"link\" puts the drop link on the spring's link, "
			"but this corner's spring is not on a link (give spring_on = \"link\", spring_link and ujoint, or "
			"link_on \"carrier\")");
	if (c->spring_on == SPRING_ON_LOWER_ARM && L->strut_chain >= 0)
		return ks_fail(err, KS_EINPUT, "spring_on: the spring of a %s acts along the strut, whose lower point %s "
			"is fixed to the carrier (accepted: %s)", L->title, L->pt[L->strut[0]],
			susp_spring_mounts[SPRING_ON_CARRIER]);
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
	if (c->tyre_rate != 0 && (s = susp_rate_check("tyre_rate", c->tyre_rate, "N/mm", SUSP_MAX_RATE, err)))
		return s; /* (0: a rigid tyre) */
	if (L->kingpin[0] != SUSP_NOPOINT) {
		const char *lo = L->pt[L->kingpin[0]], *up = L->pt[L->kingpin[1]];
		vec3 k;
		double tilt;
		v3_sub(c->pt[L->kingpin[1]], c->pt[L->kingpin[0]], k);
		if (v3_normalize(k, k))
			return ks_fail(err, KS_EINPUT, "joints %s and %s coincide: the kingpin axis through them is undefined",
				lo, up);
		tilt = acos(fmin(1.0, fabs(k[2]))) * 180 / M_PI;
		if (tilt > SUSP_KINGPIN_MAX_TILT)
			return ks_fail(err, KS_EINPUT, "%s: the kingpin axis %s-%s is %.1f deg from the vertical, nearly parallel "
				"to the ground (at most %g deg): %s belongs well above %s", up, lo, up, tilt, SUSP_KINGPIN_MAX_TILT,
				up, lo);
	}
	if (!isfinite(c->rack) || fabs(c->rack) > SUSP_MAX_COORD)
		return ks_fail(err, KS_EINPUT, "rack: the rack travel must be a finite number of mm (at most %g)", SUSP_MAX_COORD);
	if (c->rack != 0 && L->tie_rod < 0)
		return ks_fail(err, KS_EINPUT, "rack: a %s has no tie rod to steer", L->title);
	/* the linkage in its design position (a steered corner's rest is
	 * checked by veh_check, which closes it: veh_config_rest) */
	pose_identity(&id);
	susp_place(c, &id, &id, &st);
	return susp_kinematics(c, &st, &kin, err);
}

double susp_hold_height(const struct corner *c, const struct corner_state *st, enum susp_hold hold)
{
	const struct susp_layout *L = susp_layout(c->kind);
	vec3 W, a, P;
	switch (hold) {
	case HOLD_WHEEL_CENTRE:
		pose_invert_apply(&st->body, st->pt[L->wheel_center], W);
		return W[2];
	case HOLD_WHEEL_CIRCLE:
		susp_wheel(c, st, W, a, P);
		return P[2];
	default:
		return st->pt[SUSP_CONTACT][2];
	}
}

void susp_hold_row(const struct corner *c, const struct corner_state *st, enum susp_hold hold, screw6 row)
{
	const struct susp_layout *L = susp_layout(c->kind);
	vec3 W, a, P, ez, m;
	switch (hold) {
	case HOLD_WHEEL_CENTRE: {
		/* e.(v + w x W) along the body's z axis e */
		const double *R = st->body.R;
		v3_set(ez, R[2], R[5], R[8]);
		v3_cross(st->pt[L->wheel_center], ez, m);
		row[0] = ez[0], row[1] = ez[1], row[2] = ez[2];
		row[3] = m[0], row[4] = m[1], row[5] = m[2];
		return;
	}
	case HOLD_WHEEL_CIRCLE: {
		/* P_z = W_z - R cos(camber) + the design offset's z, cos(camber) = sqrt(1 - a_z^2), a' = w x a */
		double h, k;
		susp_wheel(c, st, W, a, P);
		h = sqrt(fmax(0.0, 1 - a[2] * a[2]));
		k = h > 1e-12 ? susp_tyre_radius(c) * a[2] / h : 0;
		row[0] = 0, row[1] = 0, row[2] = 1;
		row[3] = W[1] + k * a[1], row[4] = -(W[0] + k * a[0]), row[5] = 0;
		return;
	}
	default: {
		const double *p = st->pt[SUSP_CONTACT];
		row[0] = 0, row[1] = 0, row[2] = 1;
		row[3] = p[1], row[4] = -p[0], row[5] = 0;
		return;
	}
	}
}

int susp_newton_step(const double *J, double *r, struct pose *cp)
{
	screw6 T;
	double step;
	if (la_solve_small(J, 6, r, 1e-12))
		return -1;
	for (int j = 0; j < 3; j++) {
		T[j] = r[j];
		T[3 + j] = r[3 + j] / SCALE_L;
	}
	/* damp wild steps: at most 0.2 rad and 200 mm at a time */
	step = fmax(v3_norm(T + 3) / 0.2, v3_norm(T) / 200.0);
	if (step > 1)
		for (int j = 0; j < 6; j++)
			T[j] /= step;
	pose_displace(cp, T);
	return 0;
}

enum ks_status susp_close(const struct corner *c, const struct pose *body, struct pose *carrier,
		struct ks_err *err)
{
	return susp_close_held(c, body, HOLD_CONTACT, 0.0, carrier, err);
}

enum ks_status susp_close_held(const struct corner *c, const struct pose *body, enum susp_hold hold,
		double height, struct pose *carrier, struct ks_err *err)
{
	static const char *const held[HOLD_NKINDS] = { "the contact point cannot reach the ground",
		"the wheel centre cannot reach its height", "the wheel cannot reach the ground" };
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose cp = *carrier;
	double worst = 0;
	int wk = 0, bad = 0;

	if ((unsigned)hold >= HOLD_NKINDS || !isfinite(height))
		return ks_fail(err, KS_EINPUT, "cannot close: the held height must be a finite number");
	struct corner_state st;
	unsigned used = 1u << SUSP_CONTACT; /* the points the closure reads */

	for (int k = 0; k < L->nchains; k++)
		used |= 1u << L->chain[k].a | 1u << L->chain[k].b |
			(L->chain[k].kind == CHAIN_ARM ? 1u << L->chain[k].c : 0);
	if (hold != HOLD_CONTACT) /* the wheel's points */
		used |= 1u << L->wheel_center | 1u << L->spindle;
	/* the body is held: its points are placed once, the carrier's each step */
	place_points(c, body, &cp, &st);
	for (int it = 0; it < 60; it++) {
		double J[36], e[6], g[SUSP_NWRENCH];
		screw6 w[SUSP_NWRENCH], row;

		if (it)
			place_carrier(c, &cp, used, &st);
		if (corner_wrenches(c, &st, w, e, g, &bad) != SUSP_NWRENCH)
			return ks_fail(err, KS_ECLOSE, "cannot close: a link has zero length in this position");
		worst = 0;
		/* de = -g w.T for the chains; the held height: dh = row.T */
		for (int k = 0; k < SUSP_NWRENCH; k++) {
			for (int j = 0; j < 6; j++)
				J[6 * k + j] = -g[k] * (j < 3 ? w[k][j] : w[k][j] / SCALE_L);
			if (fabs(e[k]) > worst) {
				worst = fabs(e[k]);
				wk = k;
			}
		}
		susp_hold_row(c, &st, hold, row);
		for (int j = 0; j < 6; j++)
			J[30 + j] = j < 3 ? row[j] : row[j] / SCALE_L;
		e[5] = susp_hold_height(c, &st, hold) - height;
		if (fabs(e[5]) > worst) {
			worst = fabs(e[5]);
			wk = 5;
		}
		if (worst < 1e-10) {
			*carrier = cp;
			return KS_OK;
		}
		for (int j = 0; j < 6; j++)
			e[j] = -e[j];
		if (susp_newton_step(J, e, &cp))
			return ks_fail(err, KS_ECLOSE, "cannot close: the linkage is singular in this position (%s)",
				hold == HOLD_CONTACT ? "the wheel cannot reach the ground" : held[hold]);
	}
	if (wk == 5)
		return ks_fail(err, KS_ECLOSE, "cannot close: %s (%.3g mm off)", held[hold], worst);
	{
		char name[48];
		int sub;
		const struct susp_chain *ch = susp_wrench_chain(L, wk, &sub);
		if (ch && ch->kind == CHAIN_SLIDER)
			return ks_fail(err, KS_ECLOSE, "cannot close: the strut's axis %s -> %s cannot reach the top mount %s "
				"(%.3g mm off)", L->pt[ch->a], L->pt[ch->b], L->pt[ch->b], worst);
		susp_wrench_name(L, wk, name, sizeof name);
		return ks_fail(err, KS_ECLOSE, "cannot close: link %s cannot reach (%.3g mm off)", name, worst);
	}
}

enum ks_status susp_close_ground(const struct corner *c, const struct pose *body, double ground_z,
		struct pose *carrier, struct ks_err *err)
{
	struct pose b = *body, cp = *carrier;
	enum ks_status st;
	if (ground_z == 0)
		return susp_close(c, body, carrier, err);
	b.t[2] -= ground_z;
	cp.t[2] -= ground_z;
	if ((st = susp_close(c, &b, &cp, err)))
		return st;
	cp.t[2] += ground_z;
	*carrier = cp;
	return KS_OK;
}
