/* ulink.c - a spring on a link held by a universal joint (see ulink.h). */
#include "ulink.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* a link whose line is within this (the sine) of the plane of the joint's
 * two axes: the joint does not hold its roll */
#define ROLL_FREE 1e-3

static void mat_vec(const double R[9], const vec3 x, vec3 out)
{
	for (int i = 0; i < 3; i++)
		out[i] = R[3 * i] * x[0] + R[3 * i + 1] * x[1] + R[3 * i + 2] * x[2];
}

/* The rotation R (body frame) of the link in st, and its body point b.
 * 0, or -1 when no roll holds the axes' angle. */
static int link_rotation(const struct corner *c, const struct susp_chain *ch, const struct corner_state *st,
		double R[9])
{
	const double *b = c->pt[ch->b];
	vec3 d0, d, k, u, w, ax, lk, ch_;
	double s, cth, p, a, bb, kk, rho, phi, al, psi, R1[9], Rr[9];
	v3_sub(c->pt[ch->a], b, d0);
	pose_invert_apply(&st->body, st->pt[ch->a], d);
	v3_sub(d, b, d);
	if (v3_normalize(d0, d0) || v3_normalize(d, d) || v3_normalize(c->ulink.link, lk) ||
	    v3_normalize(c->ulink.chassis, ch_))
		return -1;
	/* R1: the least rotation d0 -> d */
	v3_cross(d0, d, k);
	s = v3_norm(k);
	cth = v3_dot(d0, d);
	if (s > 1e-15)
		v3_scale(k, atan2(s, cth) / s, ax);
	else
		v3_set(ax, 0, 0, 0);
	rot_from_vector(ax, R1);
	/* the roll psi about d: (Rot(d, psi) u).c = l0.c, u = R1 l0:
	 * (u.d)(d.c) + cos psi (u.c - (u.d)(d.c)) + sin psi (d x u).c */
	mat_vec(R1, lk, u);
	p = v3_dot(u, d);
	v3_cross(d, u, w);
	a = v3_dot(u, ch_) - p * v3_dot(d, ch_);
	bb = v3_dot(w, ch_);
	kk = v3_dot(lk, ch_) - p * v3_dot(d, ch_);
	rho = hypot(a, bb);
	if (!(rho > 1e-12) || fabs(kk) > rho * (1 + 1e-12))
		return -1;
	phi = atan2(bb, a);
	al = acos(fmax(-1.0, fmin(1.0, kk / rho)));
	{
		double p1 = remainder(phi + al, 2 * M_PI), p2 = remainder(phi - al, 2 * M_PI);
		psi = fabs(p1) <= fabs(p2) ? p1 : p2;
	}
	v3_scale(d, psi, ax);
	rot_from_vector(ax, Rr);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			R[3 * i + j] = Rr[3 * i] * R1[j] + Rr[3 * i + 1] * R1[3 + j] + Rr[3 * i + 2] * R1[6 + j];
	return 0;
}

int ulink_place(const struct corner *c, const struct susp_chain *ch, const vec3 q, const struct corner_state *st,
		vec3 out)
{
	const double *b = c->pt[ch->b];
	double R[9];
	vec3 r, qb;
	if (link_rotation(c, ch, st, R))
		return -1;
	v3_sub(q, b, r);
	mat_vec(R, r, qb);
	v3_add(qb, b, qb);
	pose_apply(&st->body, qb, out);
	return 0;
}

/* l x c, the joint's axes placed in st: the link's turned by its rotation
 * and the body, the chassis's by the body.  0, or -1 (link_rotation) */
static int joint_normal(const struct corner *c, const struct susp_chain *ch, const struct corner_state *st,
		vec3 n)
{
	double R[9];
	vec3 l0, l, cb;
	if (link_rotation(c, ch, st, R))
		return -1;
	v3_normalize(c->ulink.link, l0);
	mat_vec(R, l0, l);
	pose_rotate(&st->body, l, l);
	v3_normalize(c->ulink.chassis, cb);
	pose_rotate(&st->body, cb, cb);
	v3_cross(l, cb, n);
	return 0;
}

int ulink_rate(const struct corner *c, const struct susp_chain *ch, const struct corner_state *st, const screw6 S,
		vec3 om)
{
	const double *A = st->pt[ch->a], *B = st->pt[ch->b];
	double rr, den, lam;
	vec3 r, d, u, n;
	if (joint_normal(c, ch, st, n))
		return -1;
	/* Omega x r = u, u = -(v + w x A): the ball stays with the carrier */
	v3_sub(A, B, r);
	rr = v3_dot(r, r);
	v3_scale(r, 1 / sqrt(rr), d);
	v3_cross(S + 3, A, u);
	v3_add(u, S, u);
	v3_scale(u, -1, u);
	v3_cross(r, u, om);
	v3_scale(om, 1 / rr, om);
	/* and Omega . (l x c) = 0: the axes keep their angle */
	den = v3_dot(d, n);
	if (!(fabs(den) > ROLL_FREE * v3_norm(n)))
		return -1;
	lam = -v3_dot(om, n) / den;
	for (int i = 0; i < 3; i++)
		om[i] += lam * d[i];
	return 0;
}

int ulink_velocity(const struct corner *c, const struct susp_chain *ch, const vec3 q_now,
		const struct corner_state *st, const screw6 S, vec3 out)
{
	vec3 om, rq, t;
	if (ulink_rate(c, ch, st, S, om))
		return -1;
	v3_cross(S + 3, q_now, out);
	v3_add(out, S, out);
	v3_sub(q_now, st->pt[ch->b], rq);
	v3_cross(om, rq, t);
	v3_add(out, t, out);
	return 0;
}

int ulink_transfer(const struct corner *c, const struct susp_chain *ch, const struct corner_state *st, int n,
		const vec3 *X, const vec3 *P, vec3 F, vec3 F_joint, vec3 couple)
{
	const double *A = st->pt[ch->a], *B = st->pt[ch->b];
	double rr, den, M;
	vec3 r, m, nn, t, sum = { 0, 0, 0 };
	if (joint_normal(c, ch, st, nn))
		return -1;
	v3_normalize(nn, nn);
	v3_sub(A, B, r);
	rr = v3_dot(r, r);
	/* the loads' moment about the joint's centre */
	v3_set(m, 0, 0, 0);
	for (int i = 0; i < n; i++) {
		v3_sub(X[i], B, t);
		v3_cross(t, P[i], t);
		v3_add(m, t, m);
		v3_add(sum, P[i], sum);
	}
	/* about B: r x F = m + M n, solvable when (m + M n).r = 0 */
	den = v3_dot(nn, r);
	if (!(fabs(den) > ROLL_FREE * sqrt(rr)))
		return -1;
	M = -v3_dot(m, r) / den;
	for (int i = 0; i < 3; i++)
		m[i] += M * nn[i];
	v3_cross(m, r, F);
	v3_scale(F, 1 / rr, F);
	v3_scale(nn, M, couple);
	/* the link's forces: -F from the carrier, the loads, F_joint from the body */
	v3_sub(F, sum, F_joint);
	return 0;
}

enum ks_status ulink_check(const struct susp_layout *L, const struct corner *c, struct ks_err *err)
{
	const struct susp_ulink *u = &c->ulink;
	const char *nm[2] = { "ujoint.chassis", "ujoint.link" };
	const double *ax[2] = { u->chassis, u->link };
	vec3 e[2], d0, n;
	double ang;
	char rods[160] = "";
	int ok = (unsigned)u->chain < (unsigned)L->nchains && L->chain[u->chain].kind == CHAIN_ROD;
	for (int k = 0; k < L->nchains; k++)
		if (L->chain[k].kind == CHAIN_ROD)
			snprintf(rods + strlen(rods), sizeof rods - strlen(rods), "%s%s", *rods ? ", " : "",
				L->pt[L->chain[k].a]);
	if (!ok)
		return ks_fail(err, KS_EINPUT, "spring_link: the spring's link must be one of the %s's rods, named by its "
			"carrier point (accepted: %s)", L->title, *rods ? rods : "none");
	for (int k = 0; k < 2; k++) {
		for (int j = 0; j < 3; j++)
			if (!isfinite(ax[k][j]) || fabs(ax[k][j]) > SUSP_MAX_COORD)
				return ks_fail(err, KS_EINPUT, "%s: component %c is not a finite number within %g", nm[k],
					"xyz"[j], SUSP_MAX_COORD);
		if (v3_norm(ax[k]) < 1e-9 || v3_normalize(ax[k], e[k]))
			return ks_fail(err, KS_EINPUT, "%s: the axis is zero, so the universal joint has no %s axis", nm[k],
				k ? "link" : "chassis");
	}
	ang = acos(fmax(-1.0, fmin(1.0, v3_dot(e[0], e[1])))) * 180 / M_PI;
	if (fabs(ang - 90) > ULINK_NORMAL_TOL)
		return ks_fail(err, KS_EINPUT, "ujoint: the chassis and link axes are %.3f deg apart, not normal (a universal "
			"joint keeps them at 90 deg, within %g)", ang, ULINK_NORMAL_TOL);
	v3_sub(c->pt[L->chain[u->chain].a], c->pt[L->chain[u->chain].b], d0);
	if (v3_normalize(d0, d0))
		return ks_fail(err, KS_EINPUT, "spring_link: the link %s-%s has zero length", L->pt[L->chain[u->chain].a],
			L->pt[L->chain[u->chain].b]);
	v3_cross(e[1], e[0], n);
	if (fabs(v3_dot(d0, n)) < ROLL_FREE)
		return ks_fail(err, KS_EINPUT, "ujoint: the link %s-%s lies in the plane of the joint's two axes, so the "
			"joint does not hold the link's turn about its own line", L->pt[L->chain[u->chain].a],
			L->pt[L->chain[u->chain].b]);
	return KS_OK;
}
