/* assemble.c - a corner built from its parts and closed at the design
 * wheel-centre height (see assemble.h).  Newton on the carrier's pose: six
 * equations (the five of the chains, the height of W), their Jacobian by
 * central differences of the pose. */
#include "assemble.h"

#include "linalg.h"
#include "model_edit.h"
#include "rocker.h"
#include "ulink.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* the distance of a from the line through b and c */
static double axis_distance(const vec3 a, const vec3 b, const vec3 c)
{
	vec3 u, d, x;
	v3_sub(c, b, u);
	v3_normalize(u, u);
	v3_sub(a, b, d);
	v3_cross(u, d, x);
	return v3_norm(x);
}

void asm_parts_design(const struct corner *c, struct asm_parts *p)
{
	const struct susp_layout *L = susp_layout(c->kind);
	unsigned char link[SUSP_NWRENCH][2];
	memset(p, 0, sizeof *p);
	for (int i = 0; i < L->npts; i++) {
		v3_copy(c->pt[i], p->mount[i]);
		v3_copy(c->pt[i], p->part[i]);
	}
	p->nlinks = susp_links(L, link);
	v3_copy(c->rocker.axis[0], p->rocker_axis[0]);
	v3_copy(c->rocker.axis[1], p->rocker_axis[1]);
	v3_copy(c->rocker.spring[1], p->rocker_mount);
	p->rod_len = v3_dist(c->rocker.rod[0], c->rocker.rod[1]);
	for (int k = 0, li = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		if (ch->kind == CHAIN_ROD || ch->kind == CHAIN_ARM)
			p->len[li++] = v3_dist(c->pt[ch->a], c->pt[ch->b]);
		if (ch->kind == CHAIN_ARM)
			p->len[li++] = axis_distance(c->pt[ch->a], c->pt[ch->b], c->pt[ch->c]);
	}
}

/* two unit normals of the unit vector u, from X (or Y near X) */
static void normals(const vec3 u, vec3 p1, vec3 p2)
{
	const vec3 ref = { fabs(u[0]) < 0.9, fabs(u[0]) >= 0.9, 0 };
	v3_cross(u, ref, p1);
	v3_normalize(p1, p1);
	v3_cross(u, p1, p2);
}

/* the six residuals of the carrier at pose cp (mm; the revolute's axis
 * directions scaled by 1000 mm); the chain of each in who[] (5: the height) */
static void residuals(const struct corner *c, const struct asm_parts *p, const struct pose *cp, double r[6],
		int who[6])
{
	const struct susp_layout *L = susp_layout(c->kind);
	int m = 0, li = 0;
	vec3 a, d, u, q[2];
	for (int k = 0; k < L->nchains && m < 5; k++) {
		const struct susp_chain *ch = &L->chain[k];
		pose_apply(cp, p->part[ch->a], a);
		switch (ch->kind) {
		case CHAIN_ROD:
			who[m] = k;
			r[m++] = v3_dist(a, p->mount[ch->b]) - p->len[li++];
			break;
		case CHAIN_ARM:
			/* the arm turns about the axis through its mounts b -> c: the ball
			 * joint at its distance from b and from the axis */
			who[m] = k;
			r[m++] = v3_dist(a, p->mount[ch->b]) - p->len[li++];
			if (m < 5) {
				who[m] = k;
				r[m++] = axis_distance(a, p->mount[ch->b], p->mount[ch->c]) - p->len[li++];
			}
			break;
		case CHAIN_SLIDER:
			/* the mount b on the carrier's strut axis (its tube's a -> b) */
			v3_sub(p->part[ch->b], p->part[ch->a], d);
			pose_rotate(cp, d, u);
			v3_normalize(u, u);
			normals(u, q[0], q[1]);
			v3_sub(p->mount[ch->b], a, d);
			for (int j = 0; j < 2 && m < 5; j++) {
				who[m] = k;
				r[m++] = v3_dot(q[j], d);
			}
			break;
		case CHAIN_SPHERICAL:
		case CHAIN_REVOLUTE:
			for (int j = 0; j < 3 && m < 5; j++) {
				who[m] = k;
				r[m++] = p->mount[ch->a][j] - a[j];
			}
			if (ch->kind == CHAIN_REVOLUTE) {
				/* the carrier's pivot axis along the body's */
				vec3 db, dc;
				v3_sub(p->mount[ch->b], p->mount[ch->a], db);
				v3_normalize(db, db);
				v3_sub(p->part[ch->b], p->part[ch->a], d);
				pose_rotate(cp, d, dc);
				v3_normalize(dc, dc);
				normals(db, q[0], q[1]);
				for (int j = 0; j < 2 && m < 5; j++) {
					who[m] = k;
					r[m++] = 1000.0 * v3_dot(q[j], dc);
				}
			}
			break;
		default:
			break;
		}
	}
	while (m < 5) {
		who[m] = -1;
		r[m++] = 0;
	}
	pose_apply(cp, p->part[L->wheel_center], a);
	who[5] = 5;
	r[5] = a[2] - c->pt[L->wheel_center][2];
}

/* the point q of the arm chain ch carried from the design's frame of the arm
 * (ball a0, pivots b0, c0) to the built one (a1, b1, c1) */
static void arm_carry(const vec3 a0, const vec3 b0, const vec3 c0, const vec3 a1, const vec3 b1, const vec3 c1,
		const vec3 q, vec3 out)
{
	vec3 e0[3], e1[3], d, t;
	const double *A[2] = { a0, a1 }, *B[2] = { b0, b1 }, *C[2] = { c0, c1 };
	vec3 *E[2] = { e0, e1 };
	double l[3];
	for (int s = 0; s < 2; s++) {
		/* x along the pivot axis, z normal to the arm's plane */
		v3_sub(C[s], B[s], E[s][0]);
		v3_normalize(E[s][0], E[s][0]);
		v3_sub(A[s], B[s], t);
		v3_cross(E[s][0], t, E[s][2]);
		v3_normalize(E[s][2], E[s][2]);
		v3_cross(E[s][2], E[s][0], E[s][1]);
	}
	v3_sub(q, b0, d);
	for (int i = 0; i < 3; i++)
		l[i] = v3_dot(d, e0[i]);
	for (int i = 0; i < 3; i++)
		out[i] = b1[i] + l[0] * e1[0][i] + l[1] * e1[1][i] + l[2] * e1[2][i];
}

/* The rocker's point q (design) set rigidly on the built axis: the least
 * rotation taking the design axis A0 -> B0 to the built A1 -> B1, A0 to A1. */
static void rocker_set(const struct susp_rocker *r, const vec3 A1, const vec3 B1, const vec3 q, vec3 out)
{
	vec3 e0, e1, k, w, d;
	double R[9];
	v3_sub(r->axis[1], r->axis[0], e0);
	v3_sub(B1, A1, e1);
	v3_normalize(e0, e0);
	v3_normalize(e1, e1);
	/* the rotation vector along e0 x e1, its angle atan2(|e0 x e1|, e0.e1) */
	v3_cross(e0, e1, k);
	v3_scale(k, atan2(v3_norm(k), v3_dot(e0, e1)) / fmax(v3_norm(k), 1e-300), w);
	rot_from_vector(w, R);
	v3_sub(q, r->axis[0], d);
	for (int i = 0; i < 3; i++)
		out[i] = A1[i] + R[3 * i] * d[0] + R[3 * i + 1] * d[1] + R[3 * i + 2] * d[2];
}

/* The built rocker of the corner next (its carrier and arms assembled; c
 * the design, p the parts): the rod's member point carried with its
 * member, the rocker set on its axis and turned until the rod closes at its
 * length, its points (the spring's, the heave spring's on this side, a
 * bar's drop link's) turned with it.  The new design's rocker is the built
 * one (its angle 0 there). */
static enum ks_status rocker_build(const struct corner *c, const struct asm_parts *p, const struct pose *cp,
		struct corner *next, struct asm_info *info, struct ks_err *err)
{
	const struct susp_rocker *r = &c->rocker;
	struct susp_rocker t = *r;
	struct rocker_pos pos;
	struct pose id;
	int ch = susp_rocker_chain(c->kind, r->rod_on);
	vec3 M, d;
	double L;
	for (int j = 0; j < 3; j++)
		if (!isfinite(p->rocker_axis[0][j]) || !isfinite(p->rocker_axis[1][j]) || !isfinite(p->rocker_mount[j]))
			return ks_fail(err, KS_EINPUT, "rocker: a mount's coordinate %c is not a finite number", "xyz"[j]);
	if (!(p->rod_len > 0) || !isfinite(p->rod_len))
		return ks_fail(err, KS_EINPUT, "rocker.rod: the rod's length must be > 0 mm");
	if (!(v3_dist(p->rocker_axis[0], p->rocker_axis[1]) > 1e-6))
		return ks_fail(err, KS_EINPUT, "rocker.axis: its two mounts coincide, so the rocker's axis is undefined");
	/* the rod's point on its member: an arm's turned with the arm, else the carrier's */
	if (ch >= 0) {
		const struct susp_chain *a = &susp_layout(c->kind)->chain[ch];
		arm_carry(c->pt[a->a], c->pt[a->b], c->pt[a->c], next->pt[a->a], next->pt[a->b], next->pt[a->c], r->rod[0],
			M);
	} else {
		pose_apply(cp, r->rod[0], M);
	}
	/* the rocker set on its built axis as made */
	v3_copy(p->rocker_axis[0], t.axis[0]);
	v3_copy(p->rocker_axis[1], t.axis[1]);
	rocker_set(r, t.axis[0], t.axis[1], r->rod[1], t.rod[1]);
	rocker_set(r, t.axis[0], t.axis[1], r->spring[0], t.spring[0]);
	v3_copy(p->rocker_mount, t.spring[1]);
	/* the rod of its length from the rocker's point towards M, so that
	 * rocker_place closes it at that length on the design's branch */
	v3_sub(M, t.rod[1], d);
	L = v3_norm(d);
	if (!(L > 0))
		return ks_fail(err, KS_ECLOSE, "cannot assemble: the rod's member point lies on the rocker's point");
	for (int i = 0; i < 3; i++)
		t.rod[0][i] = t.rod[1][i] + d[i] * p->rod_len / L;
	pose_identity(&id);
	if (rocker_place(&t, &id, M, &pos))
		return ks_fail(err, KS_ECLOSE, "cannot assemble: the rocker's rod (%.6g mm) cannot reach the rocker from "
			"its member with these parts", p->rod_len);
	next->rocker = t;
	v3_copy(M, next->rocker.rod[0]);
	v3_copy(pos.R, next->rocker.rod[1]);
	v3_copy(pos.Q, next->rocker.spring[0]);
	if (c->heave.on) {
		const double *h = p->right ? c->heave.right : c->heave.left;
		vec3 hs;
		rocker_set(r, t.axis[0], t.axis[1], h, hs);
		rocker_point(&t, &id, pos.angle, hs, p->right ? next->heave.right : next->heave.left);
	}
	if (c->bar.on && c->bar.link_rocker) {
		vec3 bs;
		rocker_set(r, t.axis[0], t.axis[1], c->bar.link, bs);
		rocker_point(&t, &id, pos.angle, bs, next->bar.link);
	}
	if (info) {
		info->rocker_angle = pos.angle;
		info->spring_length = pos.spring_length;
	}
	return KS_OK;
}

/* The link of a spring on a link (ulink.h) moved to the built position
 * with its shape: its point q (design) placed, the joint's centre at its
 * mount b1 and its ball at a1.  0, or -1 when the joint cannot hold its
 * axes' angle there. */
static int link_carry(const struct corner *c, const struct susp_chain *ch, const vec3 a1, const vec3 b1,
		const vec3 q, vec3 out)
{
	struct corner sh = *c;
	struct corner_state st;
	vec3 off, qs;
	/* the design link translated to the mount, then turned by ulink's rotation */
	v3_sub(b1, c->pt[ch->b], off);
	v3_copy(b1, sh.pt[ch->b]);
	v3_add(c->pt[ch->a], off, sh.pt[ch->a]);
	memset(&st, 0, sizeof st);
	pose_identity(&st.body);
	pose_identity(&st.carrier);
	v3_copy(a1, st.pt[ch->a]);
	v3_add(q, off, qs);
	return ulink_place(&sh, ch, qs, &st, out);
}

static enum ks_status link_build(const struct corner *c, const struct asm_parts *p, struct corner *next,
		struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const struct susp_chain *ch;
	const double *a1, *b1;
	vec3 tip, o;
	if ((unsigned)c->ulink.chain >= (unsigned)L->nchains || L->chain[c->ulink.chain].kind != CHAIN_ROD)
		return ks_fail(err, KS_EINPUT, "spring_link: the spring's link is not one of the %s's rods", L->title);
	ch = &L->chain[c->ulink.chain];
	a1 = next->pt[ch->a];
	b1 = next->pt[ch->b];
	if (link_carry(c, ch, a1, b1, p->part[L->strut[0]], next->pt[L->strut[0]]))
		return ks_fail(err, KS_ECLOSE, "cannot assemble: the spring's link %s-%s turns out of its universal "
			"joint's reach with these parts", L->pt[ch->a], L->pt[ch->b]);
	if (c->bar.on && !c->bar.link_rocker && c->bar.link_on == SPRING_ON_LINK)
		link_carry(c, ch, a1, b1, c->bar.link, next->bar.link);
	/* the joint's axis fixed in the link turns with it */
	v3_add(c->pt[ch->b], c->ulink.link, tip);
	link_carry(c, ch, a1, b1, tip, o);
	v3_sub(o, b1, next->ulink.link);
	return KS_OK;
}

enum ks_status asm_corner(const struct corner *c, const struct asm_parts *p, struct corner *out,
		struct ks_err *err)
{
	return asm_corner_info(c, p, out, NULL, err);
}

enum ks_status asm_corner_info(const struct corner *c, const struct asm_parts *p, struct corner *out,
		struct asm_info *info, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose cp;
	struct corner next;
	double worst = 0;
	int wk = 0, who[6];

	enum ks_status st;

	if (info)
		info->rocker_angle = info->spring_length = 0;
	for (int i = 0; i < L->npts; i++)
		for (int j = 0; j < 3; j++)
			if (!isfinite(p->mount[i][j]) || !isfinite(p->part[i][j]))
				return ks_fail(err, KS_EINPUT, "%s: coordinate %c is not a finite number", L->pt[i], "xyz"[j]);
	for (int k = 0; k < p->nlinks; k++)
		if (!(p->len[k] > 0) || !isfinite(p->len[k]))
			return ks_fail(err, KS_EINPUT, "a link's length must be > 0 mm");
	pose_identity(&cp);
	for (int it = 0; it < 60; it++) {
		double r[6], J[36], rp[6], rm[6];
		residuals(c, p, &cp, r, who);
		worst = 0;
		for (int k = 0; k < 6; k++)
			if (fabs(r[k]) > worst) {
				worst = fabs(r[k]);
				wk = k;
			}
		if (worst < 1e-10)
			break;
		/* the Jacobian by central differences: 1e-4 mm, 1e-7 rad */
		for (int j = 0; j < 6; j++) {
			struct pose pp = cp, pm = cp;
			screw6 h = { 0, 0, 0, 0, 0, 0 };
			double hj = j < 3 ? 1e-4 : 1e-7;
			int dummy[6];
			h[j] = hj;
			pose_displace(&pp, h);
			h[j] = -hj;
			pose_displace(&pm, h);
			residuals(c, p, &pp, rp, dummy);
			residuals(c, p, &pm, rm, dummy);
			for (int k = 0; k < 6; k++)
				J[6 * k + j] = (rp[k] - rm[k]) / (2 * hj) * (j < 3 ? 1.0 : 1.0 / SUSP_SCALE_L);
		}
		for (int k = 0; k < 6; k++)
			r[k] = -r[k];
		if (susp_newton_step(J, r, &cp))
			return ks_fail(err, KS_ECLOSE, "cannot assemble: the linkage is singular with these parts");
	}
	if (worst >= 1e-10) {
		if (who[wk] == 5)
			return ks_fail(err, KS_ECLOSE, "cannot assemble: the wheel centre cannot reach its design height "
				"(%.3g mm off)", worst);
		if (who[wk] >= 0) {
			const struct susp_chain *ch = &L->chain[who[wk]];
			return ks_fail(err, KS_ECLOSE, "cannot assemble: the chain %s-%s cannot reach with these parts "
				"(%.3g mm off)", L->pt[ch->a], L->pt[ch->b], worst);
		}
	}
	next = *c;
	for (int i = 0; i < L->npts; i++) {
		if (L->on_body[i])
			v3_copy(p->mount[i], next.pt[i]);
		else
			pose_apply(&cp, p->part[i], next.pt[i]);
	}
	/* the wheel stands on the ground where it stood */
	next.pt[SUSP_CONTACT][2] = c->pt[SUSP_CONTACT][2];
	if (L->lower_arm >= 0 && L->chain[L->lower_arm].kind == CHAIN_ARM) {
		const struct susp_chain *ch = &L->chain[L->lower_arm];
		const double *a0 = c->pt[ch->a], *b0 = c->pt[ch->b], *c0 = c->pt[ch->c];
		const double *a1 = next.pt[ch->a], *b1 = next.pt[ch->b], *c1 = next.pt[ch->c];
		if (c->spring_on == SPRING_ON_LOWER_ARM)
			arm_carry(a0, b0, c0, a1, b1, c1, p->part[L->strut[0]], next.pt[L->strut[0]]);
		if (c->bar.on && c->bar.link_on == SPRING_ON_LOWER_ARM && !c->bar.link_rocker)
			arm_carry(a0, b0, c0, a1, b1, c1, c->bar.link, next.bar.link);
	}
	if (c->bar.on && c->bar.link_on == SPRING_ON_CARRIER && !c->bar.link_rocker)
		pose_apply(&cp, c->bar.link, next.bar.link);
	if (c->spring_on == SPRING_ON_LINK && !c->rocker.on && (st = link_build(c, p, &next, err)))
		return st;
	if (c->rocker.on && (st = rocker_build(c, p, &cp, &next, info, err)))
		return st;
	*out = next;
	return KS_OK;
}

/* An axle's heave spring is held by both corners alike: each side's point
 * is its own rocker's, so the left corner's left point and the right's
 * right point go to both. */
static void heave_share(struct vehicle *v)
{
	for (int a = 0; a < KS_NAXLES; a++) {
		struct corner *l = &v->corner[ks_corner_at(a, 0)], *r = &v->corner[ks_corner_at(a, 1)];
		if (l->heave.on && r->heave.on) {
			v3_copy(l->heave.left, r->heave.left);
			v3_copy(r->heave.right, l->heave.right);
		}
	}
}

enum ks_status asm_study_apply(const struct vehicle *base, const struct study_coord *c, const double *delta,
		int n, struct vehicle *out, struct ks_err *err)
{
	struct asm_parts P[KS_NCORNERS];
	unsigned touched = 0;
	enum ks_status st;
	*out = *base;
	for (int i = 0; i < n; i++)
		for (int k = 0; k < c[i].ncorners; k++) {
			int ci = c[i].corner[k];
			const struct corner *cn = &base->corner[ci];
			const struct susp_layout *L = susp_layout(cn->kind);
			double d = c[i].ncorners == 2 && k == 1 && c[i].axis == 1 ? -delta[i] : delta[i];
			if (!(touched & 1u << ci)) {
				asm_parts_design(cn, &P[ci]);
				P[ci].right = ks_is_right(ci);
			}
			touched |= 1u << ci;
			if (c[i].axis == ASM_LENGTH) {
				if (c[i].pt >= 0 && c[i].pt < P[ci].nlinks)
					P[ci].len[c[i].pt] += delta[i];
			} else if (c[i].axis >= ASM_ROCKER) {
				int m = (c[i].axis - ASM_ROCKER) / 3, j = (c[i].axis - ASM_ROCKER) % 3;
				double *x = m < 2 ? P[ci].rocker_axis[m] : P[ci].rocker_mount;
				x[j] += c[i].ncorners == 2 && k == 1 && j == 1 ? -delta[i] : delta[i];
			} else if (c[i].axis == ASM_ROD_LENGTH) {
				P[ci].rod_len += delta[i];
			} else if (c[i].axis >= ASM_ON_CARRIER) {
				d = c[i].ncorners == 2 && k == 1 && c[i].axis == ASM_ON_CARRIER + 1 ? -delta[i] : delta[i];
				P[ci].part[c[i].pt][c[i].axis - ASM_ON_CARRIER] += d;
			} else if (L->on_body[c[i].pt])
				P[ci].mount[c[i].pt][c[i].axis] += d;
			else
				P[ci].part[c[i].pt][c[i].axis] += d;
			if (c[i].axis < ASM_LENGTH && L->optional[c[i].pt])
				out->corner[ci].given |= 1u << c[i].pt;
		}
	for (int ci = 0; ci < KS_NCORNERS; ci++)
		if (touched & 1u << ci) {
			unsigned given = out->corner[ci].given;
			if ((st = asm_corner(&base->corner[ci], &P[ci], &out->corner[ci], err))) {
				ks_err_prefix(err, "%s", ks_corner_label(ci));
				return st;
			}
			out->corner[ci].given = given;
		}
	heave_share(out);
	return veh_validate(out, err);
}

unsigned asm_carrier_copies(const struct corner *c)
{
	const struct susp_layout *L = susp_layout(c->kind);
	unsigned m = 0;
	for (int k = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		if (ch->kind == CHAIN_SPHERICAL || ch->kind == CHAIN_REVOLUTE)
			m |= 1u << ch->a;
		if (ch->kind == CHAIN_REVOLUTE || ch->kind == CHAIN_SLIDER)
			m |= 1u << ch->b;
	}
	return m;
}

enum ks_status asm_study_check(const struct vehicle *v, const struct study_coord *c, int n, struct ks_err *err)
{
	for (int i = 0; i < n; i++)
		for (int k = 0; k < c[i].ncorners; k++) {
			const struct corner *cn = &v->corner[c[i].corner[k]];
			struct asm_parts P;
			struct corner out;
			enum ks_status st;
			asm_parts_design(cn, &P);
			P.right = ks_is_right(c[i].corner[k]);
			if ((st = asm_corner(cn, &P, &out, err))) {
				ks_err_prefix(err, "%s", ks_corner_label(c[i].corner[k]));
				return st;
			}
		}
	return KS_OK;
}

enum ks_status asm_set_mount(const struct vehicle *v, int target, const char *point, const double xyz[3],
		struct vehicle *out, struct ks_err *err)
{
	int cs[2], n = ks_target_corners(target, cs);
	struct vehicle moved, next = *v;
	enum ks_status st;
	/* the point moved in the design: its name, the mirror, the numbers checked */
	if ((st = model_set_point(v, target, point, xyz, &moved, err)))
		return st;
	for (int k = 0; k < n; k++) {
		const struct corner *c = &v->corner[cs[k]];
		const struct susp_layout *L = susp_layout(c->kind);
		int idx = susp_point_index(c->kind, point);
		struct asm_parts P;
		if (!L->on_body[idx])
			return ks_fail(err, KS_EINPUT, "%s.%s is a point of the wheel carrier, not a mount on the body: "
				"with the parts kept it cannot move", ks_corner_names[cs[k]], L->pt[idx]);
		asm_parts_design(c, &P);
		P.right = ks_is_right(cs[k]);
		v3_copy(moved.corner[cs[k]].pt[idx], P.mount[idx]);
		if ((st = asm_corner(c, &P, &next.corner[cs[k]], err))) {
			if (n == 2) /* (the caller names the target) */
				ks_err_prefix(err, "%s", ks_corner_names[cs[k]]);
			return st;
		}
	}
	heave_share(&next);
	if ((st = veh_validate(&next, err)))
		return st;
	*out = next;
	return KS_OK;
}
