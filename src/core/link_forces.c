/* link_forces.c - the forces in a corner's links, spring and joints under
 * a load on the carrier: one 6 x 6 solve (link_forces.h). */
#include "link_forces.h"

#include "antiroll.h"
#include "linalg.h"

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

/* The spring's wrench q (q.T = its lengthening for the carrier's twist T,
 * body held): -r_s for N1 on the carrier; for N1 on the lower arm a force
 * through the ball joint A normal to the arm's plane (link_forces.h). */
static void spring_wrench(const struct corner *c, const struct corner_state *st, screw6 q)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *N1 = st->pt[L->strut[0]], *N3 = st->pt[L->strut[1]];
	vec3 u;
	v3_sub(N3, N1, u);
	v3_normalize(u, u);
	if (c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0 && L->strut_chain < 0) {
		const struct susp_chain *ch = &L->chain[L->lower_arm];
		const double *A = st->pt[ch->a], *B = st->pt[ch->b];
		vec3 e, r, t, n;
		double k;
		v3_sub(st->pt[ch->c], B, e);
		v3_normalize(e, e);
		v3_sub(A, B, r);
		v3_cross(e, r, t);
		v3_sub(N1, B, r);
		v3_cross(e, r, n);
		k = -v3_dot(u, n) / v3_dot(t, t);
		v3_scale(t, k, t);
		lf_force_wrench(t, A, q);
		return;
	}
	v3_scale(u, -1, u);
	lf_force_wrench(u, N1, q);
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

/* the body's reactions on the lower arm at its pivots B, C, the arm loaded
 * by the ball joint (-F on it) and the spring at N1 (f_s u, u = N1 -> N3 on
 * it pushed by -f_s u): their sum R = F + f_s u, and about B
 * (C - B) x R_C = (A - B) x F + (N1 - B) x f_s u =: M, so R_C normal to the
 * axis d = C - B is M x d / |d|^2; along the axis only the sum is known */
static void arm_pivots(const struct corner *c, const struct corner_state *st, const vec3 F, double fs,
		struct lf_corner *r)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const struct susp_chain *ch = &L->chain[L->lower_arm];
	const double *A = st->pt[ch->a], *B = st->pt[ch->b], *C = st->pt[ch->c];
	const double *N1 = st->pt[L->strut[0]], *N3 = st->pt[L->strut[1]];
	vec3 u, R, M, m, d, e, rc;
	double dd;
	v3_sub(N3, N1, u);
	v3_normalize(u, u);
	v3_scale(u, fs, u);
	v3_add(F, u, R);
	v3_sub(A, B, d);
	v3_cross(d, F, M);
	v3_sub(N1, B, d);
	v3_cross(d, u, m);
	v3_add(M, m, M);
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

enum ks_status lf_solve(const struct corner *c, const struct pose *body, const struct pose *carrier,
		const screw6 w, const double *bar_moment, struct lf_corner *out, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct corner_state st;
	screw6 wr[SUSP_NWRENCH], q, b = { 0, 0, 0, 0, 0, 0 }, known, res;
	double A[36], x[6], mb = 0;
	struct lf_corner r;
	enum ks_status s;
	int arm_spring, arm_bar;

	for (int j = 0; j < 6; j++)
		if (!isfinite(w[j]))
			return ks_fail(err, KS_EINPUT, "the load is not a finite number");
	for (int k = 0; k < L->nchains; k++) {
		/* a joint at the body carries a resultant, no force along a line */
		const struct susp_chain *ch = &L->chain[k];
		if (ch->kind == CHAIN_SPHERICAL)
			return ks_fail(err, KS_EINPUT, "link forces: a %s's ball joint %s at the body is a joint, not a "
				"two-force link: its loads are not computed", L->title, L->pt[ch->a]);
		if (ch->kind == CHAIN_REVOLUTE)
			return ks_fail(err, KS_EINPUT, "link forces: a %s's revolute %s-%s at the body is a joint, not a "
				"two-force link: its loads are not computed", L->title, L->pt[ch->a], L->pt[ch->b]);
	}
	memset(&r, 0, sizeof r);
	scr_copy(w, r.load);
	susp_place(c, body, carrier, &st);
	if ((s = susp_wrenches(c, &st, wr, err)))
		return s;
	spring_wrench(c, &st, q);
	if (c->bar.on) {
		double theta;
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
	arm_spring = c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0 && L->strut_chain < 0;
	arm_bar = c->bar.on && c->bar.link_on == SPRING_ON_LOWER_ARM && L->lower_arm >= 0;
	r.arm_loaded = arm_spring || arm_bar;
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
		} else {
			int lo = k == L->lower_arm && r.arm_loaded, jt = 0;
			while (jt < r.njoints && r.joint[jt] != ch->a)
				jt++;
			if (jt == r.njoints)
				r.joint[r.njoints++] = ch->a;
			for (int l = 0; l < nw; l++, n++) {
				r.force[n] = lo ? 0 : x[m + l];
				r.two_force[n] = !lo;
				for (int j = 0; j < 3; j++)
					r.joint_force[jt][j] += x[m + l] * wr[m + l][j];
			}
			if (lo) {
				/* all the arm passes on to the carrier goes through its ball joint */
				for (int j = 0; j < 3; j++)
					r.joint_force[jt][j] += (arm_spring ? x[5] * q[j] : 0) + (arm_bar ? mb * b[j] : 0);
				r.arm_ball = ch->a;
				if (!arm_bar)
					arm_pivots(c, &st, r.joint_force[jt], x[5], &r);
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
