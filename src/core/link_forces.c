/* link_forces.c - the forces in a corner's links, spring and joints under
 * a load on the carrier: one 6 x 6 solve (link_forces.h). */
#include "link_forces.h"

#include "antiroll.h"
#include "linalg.h"
#include "rocker.h"
#include "ulink.h"

#include <math.h>
#include <string.h>

#define SCALE_L SUSP_SCALE_L

void lf_force_wrench(const vec3 f, const vec3 p, screw6 out)
{
	v3_copy(f, out);
	v3_cross(p, f, out + 3);
}

static void add_scaled(screw6 acc, double k, const screw6 s)
{
	for (int j = 0; j < 6; j++)
		acc[j] += k * s[j];
}

/* The wrench q of a load on a member of the corner, given as the force g
 * at its point X per unit of the spring's compression (q.T = -g.v_X for the
 * carrier's twist T, body held, v_X the member point's velocity): on the
 * carrier [g; X x g] reversed; on the arm chain ch a force through its ball
 * joint A normal to the arm's plane, q = k [t; A x t], t = e x (A - B),
 * k = (g.(e x (X - B))) / |t|^2 (the arm's balance about its pivots). */
static void member_wrench(const struct corner *c, const struct corner_state *st, int ch, const vec3 X,
		const vec3 g, screw6 q)
{
	const struct susp_layout *L = susp_layout(c->kind);
	if (ch >= 0) {
		const struct susp_chain *arm = &L->chain[ch];
		const double *A = st->pt[arm->a], *B = st->pt[arm->b];
		vec3 e, r, t, n;
		v3_sub(st->pt[arm->c], B, e);
		v3_normalize(e, e);
		v3_sub(A, B, r);
		v3_cross(e, r, t);
		v3_sub(X, B, r);
		v3_cross(e, r, n);
		v3_scale(t, v3_dot(g, n) / v3_dot(t, t), t);
		lf_force_wrench(t, A, q);
		return;
	}
	lf_force_wrench(g, X, q);
}

/* Where the spring's load enters the corner: the member (an arm chain, -1
 * the carrier), the point X and the force g on it per N of the spring's
 * compression: N1 and -u (u = N1 -> N3), or through a rocker the rod's end M
 * and the rod's push from the rocker's balance about its axis; sp the unit
 * line of the rod M -> R (of the spring -u without a rocker). */
static int spring_load(const struct corner *c, const struct corner_state *st, vec3 X, vec3 g, vec3 sp)
{
	const struct susp_layout *L = susp_layout(c->kind);
	if (c->rocker.on) {
		struct rocker_pos rp;
		vec3 sq, d, tr, tq;
		if (susp_rocker(c, st, NULL, &rp, NULL, NULL))
			return -3;
		v3_sub(rp.R, rp.M, sp);
		v3_normalize(sp, sp);
		v3_sub(rp.N, rp.Q, sq);
		v3_normalize(sq, sq);
		v3_sub(rp.R, rp.A, d);
		v3_cross(rp.e, d, tr);
		v3_sub(rp.Q, rp.A, d);
		v3_cross(rp.e, d, tq);
		/* the rod pushes M by -f_p s_p, f_p = f_s (s_q.tq) / (s_p.tr) */
		v3_scale(sp, -v3_dot(sq, tq) / v3_dot(sp, tr), g);
		v3_copy(rp.M, X);
		return susp_rocker_chain(c->kind, c->rocker.rod_on);
	}
	v3_copy(st->pt[L->strut[0]], X);
	v3_sub(st->pt[L->strut[1]], X, g);
	v3_normalize(g, g);
	v3_scale(g, -1, g);
	v3_copy(g, sp);
	return c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0 && L->strut_chain < 0 ? L->lower_arm : -1;
}

/* The bar's moment on its arm when it shares the load w with the spring by
 * their rates, the bar's other end held: the carrier moves by d T along its
 * free twist T (reciprocal to the links), w.T = (ks (q.T)^2 + kt (b.T)^2) d,
 * and the arm turns by d b.T against the bar.  Also refuses a load that
 * nothing holds (the spring off, no bar). */
static enum ks_status shared_load(const struct corner *c, const struct corner_state *st, const screw6 w,
		const screw6 q, const screw6 b, double *moment, struct ks_err *err)
{
	struct corner_kin kin;
	enum ks_status s;
	double kt = c->bar.on ? arb_kt(&c->bar) : 0, qT, bT, wT, den, scale;
	*moment = 0;
	if ((s = susp_kinematics(c, st, &kin, err)))
		return s;
	qT = scr_dot(q, kin.S_H);
	bT = scr_dot(b, kin.S_H);
	wT = scr_dot(w, kin.S_H);
	den = susp_rate(c) * qT * qT + kt * bT * bT;
	scale = v3_norm(w) * v3_norm(kin.S_H) + v3_norm(w + 3) * v3_norm(kin.S_H + 3);
	if (!(den > 0)) {
		if (fabs(wT) <= 1e-12 * scale)
			return KS_OK;
		return ks_fail(err, KS_EINPUT, "the strut spring is off (it carries no load) and nothing else holds "
			"the wheel against this load");
	}
	*moment = -kt * bT * wT / den;
	return KS_OK;
}

/* the index of chain k's first constraint wrench */
static int first_wrench(const struct susp_layout *L, int k)
{
	int n = 0;
	for (int j = 0; j < k; j++)
		n += susp_chain_nwrenches(L->chain[j].kind);
	return n;
}

/* the body's reactions on the arm chain ch at its pivots B, C, the arm
 * loaded by its ball joint (-F on it) and the force P at X (the spring's or
 * the rocker's rod's): their sum R = F - P, and about B
 * (C - B) x R_C = (A - B) x F - (X - B) x P =: M, so R_C normal to the
 * axis d = C - B is M x d / |d|^2; along the axis only the sum is known */
static void arm_pivots(const struct corner *c, const struct corner_state *st, int ch_k, const vec3 F,
		const vec3 X, const vec3 P, struct lf_corner *r)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const struct susp_chain *ch = &L->chain[ch_k];
	const double *A = st->pt[ch->a], *B = st->pt[ch->b], *C = st->pt[ch->c];
	vec3 R, M, m, d, e, rc;
	double dd;
	v3_sub(F, P, R);
	v3_sub(A, B, d);
	v3_cross(d, F, M);
	v3_sub(X, B, d);
	v3_cross(d, P, m);
	v3_sub(M, m, M);
	v3_sub(C, B, d);
	dd = v3_dot(d, d);
	v3_scale(d, 1 / sqrt(dd), e);
	v3_cross(M, d, rc);
	v3_scale(rc, 1 / dd, rc);
	r->pivot_axial = v3_dot(R, e);
	for (int j = 0; j < 3; j++) {
		r->pivot_radial[1][j] = rc[j];
		r->pivot_radial[0][j] = R[j] - r->pivot_axial * e[j] - rc[j];
	}
	r->pivot[0] = ch->b;
	r->pivot[1] = ch->c;
	r->pivots = 1;
}

/* the link k's universal joint does not hold its roll here */
static enum ks_status link_free(const struct corner *c, int k, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	return ks_fail(err, KS_ESINGULAR, "spring_link: the universal joint of the link %s-%s cannot hold its turn "
		"about its own line in this position", L->pt[L->chain[k].a], L->pt[L->chain[k].b]);
}

/* The link chain k (on its universal joint) loaded by the spring (fs g at
 * X) and the drop link (the bar's moment mb at theta): the loads on it, and
 * the body's force and couple on it at the joint, its rod's axial force fa
 * along the unit line s (on the carrier) included: the carrier pulls the
 * link by -fa s at its ball, the body holds it by +fa s at the joint. */
static enum ks_status link_joint(const struct corner *c, const struct corner_state *st, int k, int spring,
		double fs, const vec3 X, const vec3 g, int bar, double mb, double theta, double fa, const screw6 s,
		struct lf_corner *r, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	vec3 F;
	int n = 0;
	if (spring) {
		v3_copy(X, r->link_load_point[n]);
		v3_scale(g, fs, r->link_load[n++]);
	}
	if (bar) {
		arb_link_force(c, st, theta, mb, r->link_load_point[n], r->link_load[n]);
		n++;
	}
	if (ulink_transfer(c, &L->chain[k], st, n, (const vec3 *)r->link_load_point, (const vec3 *)r->link_load, F,
			r->ujoint_force, r->ujoint_couple))
		return link_free(c, k, err);
	for (int j = 0; j < 3; j++)
		r->ujoint_force[j] += fa * s[j];
	r->ujoint = 1;
	r->ujoint_chain = k;
	r->ujoint_point = L->chain[k].b;
	r->link_nloads = n;
	return KS_OK;
}

enum ks_status lf_solve(const struct corner *c, const struct pose *body, const struct pose *carrier,
		const screw6 w, const double *bar_moment, struct lf_corner *out, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct corner_state st;
	screw6 wr[SUSP_NWRENCH], q, b = { 0, 0, 0, 0, 0, 0 }, known, res;
	double A[36], x[6], mb = 0;
	struct lf_corner r;
	enum ks_status s;
	int spring_arm, bar_arm, spring_link, bar_link;
	double theta = 0;
	vec3 X, g, sp;

	for (int j = 0; j < 6; j++)
		if (!isfinite(w[j]))
			return ks_fail(err, KS_EINPUT, "the load is not a finite number");
	memset(&r, 0, sizeof r);
	scr_copy(w, r.load);
	susp_place(c, body, carrier, &st);
	if ((s = susp_wrenches(c, &st, wr, err)))
		return s;
	if ((spring_arm = spring_load(c, &st, X, g, sp)) == -3)
		return ks_fail(err, KS_ECLOSE, "rocker: the rod cannot reach the rocker in this position");
	spring_link = !c->rocker.on && c->spring_on == SPRING_ON_LINK ? c->ulink.chain : -1;
	bar_link = c->bar.on && !c->bar.link_rocker && c->bar.link_on == SPRING_ON_LINK ? c->ulink.chain : -1;
	if (spring_link >= 0) {
		/* the link passes the spring's load on to the carrier through its
		 * ball, its universal joint taking the rest (ulink.h) */
		vec3 F, Fj, M;
		if (ulink_transfer(c, &L->chain[spring_link], &st, 1, (const vec3 *)&X, (const vec3 *)&g, F, Fj, M))
			return link_free(c, spring_link, err);
		lf_force_wrench(F, st.pt[L->chain[spring_link].a], q);
	} else
		member_wrench(c, &st, spring_arm, X, g, q);
	if (c->bar.on) {
		if ((s = arb_angle(c, &st, &theta, err)))
			return s;
		arb_carrier_row(c, &st, theta, b);
		r.bar = 1;
	}
	if (bar_moment)
		mb = c->bar.on ? *bar_moment : 0;
	else if ((s = shared_load(c, &st, w, q, b, &mb, err)))
		return s;
	r.bar_moment = mb;

	/* columns: the five constraint lines and the spring; moments by 1/L */
	scr_copy(w, known);
	add_scaled(known, mb, b);
	for (int i = 0; i < 6; i++) {
		double k = i < 3 ? 1 : 1 / SCALE_L;
		for (int j = 0; j < SUSP_NWRENCH; j++)
			A[6 * i + j] = wr[j][i] * k;
		A[6 * i + 5] = q[i] * k;
		x[i] = -known[i] * k;
	}
	if (la_solve_small(A, 6, x, 1e-12))
		return ks_fail(err, KS_ESINGULAR, "the links and the spring cannot hold the carrier here: their lines "
			"are dependent (a singular linkage, or a spring whose line does not resist the wheel's travel: "
			"motion ratio 0)");
	for (int j = 0; j < 6; j++)
		if (!isfinite(x[j]))
			return ks_fail(err, KS_EINPUT, "the forces overflow: the load is too large");
	r.spring = x[5];

	/* the residual of the carrier's equilibrium */
	scr_copy(known, res);
	for (int j = 0; j < SUSP_NWRENCH; j++)
		add_scaled(res, x[j], wr[j]);
	add_scaled(res, x[5], q);
	r.residual_force = v3_norm(res);
	r.residual_moment = v3_norm(res + 3);

	/* the links, the strut's side load, the joints */
	bar_arm = c->bar.on && c->bar.link_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0 ? L->lower_arm : -1;
	r.arm_loaded = spring_arm >= 0 || bar_arm >= 0;
	r.arm_chain = spring_arm >= 0 ? spring_arm : L->lower_arm;
	if (c->rocker.on) {
		r.rocker = 1;
		r.rod_chain = spring_arm;
		v3_copy(X, r.rod_point);
		v3_scale(g, x[5], r.rod_member_force);
		/* g = -(f_p / f_s) s_p: compression + pushes M away from the rocker */
		r.rod_force = x[5] * v3_norm(g) * (v3_dot(g, sp) > 0 ? -1 : 1);
	}
	r.nlinks = susp_links(L, r.link);
	for (int k = 0, m = 0, n = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		int nw = susp_chain_nwrenches(ch->kind);
		if (ch->kind == CHAIN_SLIDER) {
			r.strut = 1;
			r.mount = ch->b;
			for (int j = 0; j < 3; j++)
				r.side_load[j] = x[m] * wr[m][j] + x[m + 1] * wr[m + 1][j];
			for (int j = 0; j < 3; j++)
				r.mount_force[j] = r.side_load[j] + x[5] * q[j];
		} else if (ch->kind == CHAIN_SPHERICAL || ch->kind == CHAIN_REVOLUTE) {
			/* a joint at the body: its forces through a, a revolute's couples */
			int jt = r.njoints++;
			r.joint[jt] = ch->a;
			r.joint_chain[jt] = (unsigned char)k;
			for (int l = 0; l < nw; l++)
				for (int j = 0; j < 3; j++) {
					r.joint_force[jt][j] += x[m + l] * wr[m + l][j];
					if (l >= 3)
						r.joint_moment[jt][j] += x[m + l] * wr[m + l][3 + j];
				}
		} else {
			int lo = k == spring_arm || k == bar_arm || k == spring_link || k == bar_link, jt = 0;
			while (jt < r.njoints && r.joint[jt] != ch->a)
				jt++;
			if (jt == r.njoints) {
				r.joint_chain[jt] = (unsigned char)k;
				r.joint[r.njoints++] = ch->a;
			}
			for (int l = 0; l < nw; l++, n++) {
				r.force[n] = lo ? 0 : x[m + l];
				r.two_force[n] = !lo;
				for (int j = 0; j < 3; j++)
					r.joint_force[jt][j] += x[m + l] * wr[m + l][j];
			}
			if (lo) {
				/* all the arm passes on to the carrier goes through its ball joint */
				for (int j = 0; j < 3; j++)
					r.joint_force[jt][j] += (k == spring_arm || k == spring_link ? x[5] * q[j] : 0) +
						(k == bar_arm || k == bar_link ? mb * b[j] : 0);
				if (k == r.arm_chain)
					r.arm_ball = ch->a;
				if (k == spring_arm && k != bar_arm) {
					vec3 P;
					v3_scale(g, x[5], P);
					arm_pivots(c, &st, k, r.joint_force[jt], X, P, &r);
				}
				if ((k == spring_link || k == bar_link) &&
				    (s = link_joint(c, &st, k, k == spring_link, x[5], X, g, k == bar_link, mb, theta, x[m], wr[m],
					&r, err)))
					return s;
			}
		}
		m += nw;
	}
	if (L->tie_rod >= 0) {
		/* the tie rod pulls its body joint towards the carrier: -f s */
		const struct susp_chain *ch = &L->chain[L->tie_rod];
		int n = first_wrench(L, L->tie_rod);
		vec3 yb = { body->R[1], body->R[4], body->R[7] };
		r.rack = 1;
		r.tie_rod[0] = ch->a;
		r.tie_rod[1] = ch->b;
		r.rack_force = -x[n] * v3_dot(wr[n], yb);
	}
	*out = r;
	return KS_OK;
}

enum ks_status lf_rest(const struct vehicle *v, int i, const vec3 F, struct lf_corner *out, vec3 P,
		struct ks_err *err)
{
	const struct corner *c = &v->corner[i];
	struct pose body, carrier;
	struct corner_state st;
	enum ks_status s;
	screw6 w;
	vec3 W, a;
	for (int j = 0; j < 3; j++)
		if (!isfinite(F[j]) || fabs(F[j]) > LF_MAX_FORCE)
			return ks_fail(err, KS_EINPUT, "the tyre force must be finite, at most %g N", LF_MAX_FORCE);
	pose_identity(&body);
	if ((s = susp_rest(c, &carrier, err)))
		return s;
	susp_place(c, &body, &carrier, &st);
	if (susp_rest_contact(c) == CONTACT_WHEEL)
		susp_wheel(c, &st, W, a, P);
	else
		v3_copy(st.pt[SUSP_CONTACT], P);
	lf_force_wrench(F, P, w);
	return lf_solve(c, &body, &carrier, w, NULL, out, err);
}

/* The carrier's point at the contact point of the load case: the file's P,
 * or for a steered corner the carrier's point at the steered wheel's
 * contact point at rest (which the solvers hold on the ground). */
static enum ks_status case_contact(const struct corner *c, vec3 local, struct ks_err *err)
{
	struct pose body, carrier;
	struct corner_state st;
	enum ks_status s;
	vec3 W, a, P;
	if (c->rack == 0) {
		v3_copy(c->pt[SUSP_CONTACT], local);
		return KS_OK;
	}
	pose_identity(&body);
	if ((s = susp_rest(c, &carrier, err)))
		return s;
	susp_place(c, &body, &carrier, &st);
	susp_wheel(c, &st, W, a, P);
	pose_invert_apply(&carrier, P, local);
	return KS_OK;
}

enum ks_status lf_load_case(const struct vehicle *v, const struct cornering *c, int i, struct lf_case *out,
		struct ks_err *err)
{
	const struct corner *k = &v->corner[i];
	const struct pose *carrier = &c->cfg.carrier[i];
	int axle = ks_axle_of(i);
	struct lf_case r;
	enum ks_status s;
	screw6 w, wx;
	vec3 local, f;
	double tau = c->final.bar_torque[axle], mb = ks_is_right(i) ? tau : -tau;

	memset(&r, 0, sizeof r);
	if ((s = case_contact(k, local, err)))
		return s;
	pose_apply(carrier, local, r.P);
	pose_apply(carrier, k->pt[susp_layout(k->kind)->wheel_center], r.W);
	r.at_w = c->tyre.at_w[i] != 0;
	v3_set(r.F, c->tyre.fx[i], c->tyre.fy[i], c->fz[i] + (c->lc.gravity ? c->N0[i] : 0));
	r.case_spring = (c->lc.gravity ? c->F0[i] : 0) + c->final.force[i];
	/* the lateral and vertical force at P, the longitudinal at P or W */
	v3_set(f, 0, r.F[1], r.F[2]);
	lf_force_wrench(f, r.P, w);
	v3_set(f, r.F[0], 0, 0);
	lf_force_wrench(f, r.at_w ? r.W : r.P, wx);
	add_scaled(w, 1, wx);
	if ((s = lf_solve(k, &c->cfg.body, carrier, w, &mb, &r.f, err)))
		return s;
	*out = r;
	return KS_OK;
}
