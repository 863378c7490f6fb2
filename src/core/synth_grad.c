/* synth_grad.c - exact derivatives of the design position's wheel geometry
 * by hardpoint coordinates, in forward mode (see synth_grad.h). */
#include "synth_grad.h"

#include "linalg.h"
#include "quantities.h"

#include <math.h>
#include <string.h>

#define DEG_OF_RAD (180.0 / M_PI)

/* ---- numbers with their rate along one direction ------------------------------ */

typedef struct {
	double v, d;
} dn;

static dn dn_c(double v) { return (dn){ v, 0 }; }
static dn dn_add(dn a, dn b) { return (dn){ a.v + b.v, a.d + b.d }; }
static dn dn_sub(dn a, dn b) { return (dn){ a.v - b.v, a.d - b.d }; }
static dn dn_mul(dn a, dn b) { return (dn){ a.v * b.v, a.d * b.v + a.v * b.d }; }
static dn dn_div(dn a, dn b) { return (dn){ a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v) }; }
static dn dn_scale(dn a, double k) { return (dn){ a.v * k, a.d * k }; }
static dn dn_sqrt(dn a)
{
	double s = sqrt(a.v);
	return (dn){ s, s > 0 ? a.d / (2 * s) : 0 };
}
static dn dn_asin(dn a)
{
	double c = sqrt(fmax(0.0, 1 - a.v * a.v));
	return (dn){ asin(fmax(-1.0, fmin(1.0, a.v))), c > 0 ? a.d / c : 0 };
}
static dn dn_atan2(dn y, dn x)
{
	double r2 = x.v * x.v + y.v * y.v;
	return (dn){ atan2(y.v, x.v), r2 > 0 ? (x.v * y.d - y.v * x.d) / r2 : 0 };
}
static dn dn_abs(dn a) { return a.v < 0 ? dn_scale(a, -1) : a; }

static void dv_sub(const dn a[3], const dn b[3], dn out[3])
{
	for (int i = 0; i < 3; i++)
		out[i] = dn_sub(a[i], b[i]);
}
static dn dv_dot(const dn a[3], const dn b[3])
{
	return dn_add(dn_add(dn_mul(a[0], b[0]), dn_mul(a[1], b[1])), dn_mul(a[2], b[2]));
}
static void dv_cross(const dn a[3], const dn b[3], dn out[3])
{
	dn c[3] = {
		dn_sub(dn_mul(a[1], b[2]), dn_mul(a[2], b[1])),
		dn_sub(dn_mul(a[2], b[0]), dn_mul(a[0], b[2])),
		dn_sub(dn_mul(a[0], b[1]), dn_mul(a[1], b[0])),
	};
	memcpy(out, c, sizeof c);
}
/* a / |a|; -1 for a zero vector */
static int dv_normalize(const dn a[3], dn out[3])
{
	dn n = dn_sqrt(dv_dot(a, a));
	if (!(n.v > 1e-12))
		return -1;
	for (int i = 0; i < 3; i++)
		out[i] = dn_div(a[i], n);
	return 0;
}

/* a unit line (wrench) through r along the unit s: [s; r x s] */
static void d_line(const dn r[3], const dn s[3], dn w[6])
{
	memcpy(w, s, 3 * sizeof *s);
	dv_cross(r, s, w + 3);
}

/* two unit vectors normal to the unit u and to each other, the reference
 * axis chosen by u's value as the closure's (suspension.c) chooses it */
static void d_normals(const dn u[3], dn p1[3], dn p2[3])
{
	dn ref[3] = { dn_c(0), dn_c(0), dn_c(0) };
	double x = fabs(u[0].v), y = fabs(u[1].v), z = fabs(u[2].v);
	ref[x <= y && x <= z ? 0 : y <= z ? 1 : 2] = dn_c(1);
	dv_cross(u, ref, p1);
	dv_normalize(p1, p1);
	dv_cross(u, p1, p2);
}

/* ---- one corner in the design position ---------------------------------------- */

/* what the quantities need of a corner, with their rates */
struct dcorner {
	int ok;                       /* T solved */
	dn T[6];                      /* the carrier's twist per mm of the wheel centre's rise */
	dn a[3], P[3], P_rate[3];     /* spin axis, contact point, P's velocity under T */
	dn camber, toe, camber_gain, bump_steer;
	int kingpin_ok;               /* through joints (or none: all 0) */
	dn caster, kpi, scrub;
	dn contact_rise;              /* the rise of the wheel's contact point per mm (HOLD_WHEEL_CIRCLE) */
	dn roll_dc, roll_dt;          /* camber's and toe's rates under the car's roll about X */
	int spring_ok;                /* the strut N1 -> N3 on the carrier, no rocker */
	dn ratio, K;
};

/* x of A x = b with its rate, A's rows the five wrenches and `row` (dual):
 * A dx = db - dA x.  The moments' columns scaled by 1/SUSP_SCALE_L, as the
 * closure's rows are.  0, or -1 when singular. */
static int d_solve(dn w[SUSP_NWRENCH][6], const dn row[6], const dn b[6], dn x[6])
{
	double A[36], r[6], xv[6];
	for (int k = 0; k < 6; k++) {
		for (int j = 0; j < 6; j++) {
			double a = k < 5 ? w[k][j].v : row[j].v;
			A[6 * k + j] = j < 3 ? a : a / SUSP_SCALE_L;
		}
		r[k] = b[k].v;
	}
	if (la_solve_small(A, 6, r, 1e-12))
		return -1;
	for (int j = 0; j < 6; j++)
		xv[j] = j < 3 ? r[j] : r[j] / SUSP_SCALE_L;
	for (int k = 0; k < 6; k++) {
		double s = b[k].d;
		for (int j = 0; j < 6; j++)
			s -= (k < 5 ? w[k][j].d : row[j].d) * xv[j];
		r[k] = s;
	}
	if (la_solve_small(A, 6, r, 1e-12))
		return -1;
	for (int j = 0; j < 6; j++)
		x[j] = (dn){ xv[j], j < 3 ? r[j] : r[j] / SUSP_SCALE_L };
	return 0;
}

/* The wrenches of the corner's chains, as the closure builds them
 * (suspension.c, chain_eval) in the design position: carrier and body
 * copies of a point coincide there.  0, or -1 for a chain of zero length. */
static int d_wrenches(const struct corner *c, dn pt[][3], dn w[SUSP_NWRENCH][6])
{
	const struct susp_layout *L = susp_layout(c->kind);
	int m = 0;
	for (int k = 0; k < L->nchains; k++) {
		const struct susp_chain *ch = &L->chain[k];
		const dn *a = pt[ch->a], *b = pt[ch->b];
		dn u[3], p[2][3], d[3];
		switch (ch->kind) {
		case CHAIN_ROD:
		case CHAIN_ARM:
			for (int j = 0; j < susp_chain_nwrenches(ch->kind); j++) {
				dv_sub(pt[j ? ch->c : ch->b], a, d);
				if (dv_normalize(d, u))
					return -1;
				d_line(a, u, w[m++]);
			}
			break;
		case CHAIN_SLIDER:
			/* forces through the top mount b normal to the axis a -> b */
			dv_sub(b, a, d);
			if (dv_normalize(d, u))
				return -1;
			d_normals(u, p[0], p[1]);
			for (int j = 0; j < 2; j++)
				d_line(b, p[j], w[m++]);
			break;
		case CHAIN_SPHERICAL:
		case CHAIN_REVOLUTE:
			for (int j = 0; j < 3; j++) {
				dn e[3] = { dn_c(0), dn_c(0), dn_c(0) };
				e[j] = dn_c(1);
				d_line(a, e, w[m++]);
			}
			if (ch->kind == CHAIN_SPHERICAL)
				break;
			/* two couples (b - a) x p_j, p_j normal to the axis, scaled to SUSP_SCALE_L */
			dv_sub(b, a, d);
			if (dv_normalize(d, u))
				return -1;
			d_normals(u, p[0], p[1]);
			for (int j = 0; j < 2; j++) {
				dn mo[3], l;
				dv_cross(d, p[j], mo);
				l = dn_sqrt(dv_dot(mo, mo));
				if (!(l.v > 1e-12))
					return -1;
				for (int i = 0; i < 3; i++) {
					w[m][i] = dn_c(0);
					w[m][3 + i] = dn_div(dn_scale(mo[i], SUSP_SCALE_L), l);
				}
				m++;
			}
			break;
		default:
			return -1;
		}
	}
	return m == SUSP_NWRENCH ? 0 : -1;
}

/* the rates of camber and toe of the spin axis a under T (geo_angle_rates) */
static void d_angle_rates(const dn a[3], const dn T[6], dn *camber_rate, dn *toe_rate)
{
	dn ad[3], cg = dn_sqrt(dn_sub(dn_c(1), dn_mul(a[2], a[2])));
	dn axy = dn_add(dn_mul(a[0], a[0]), dn_mul(a[1], a[1]));
	double sy = a[1].v >= 0 ? 1 : -1;
	dv_cross(T + 3, a, ad);
	*camber_rate = cg.v > 0 ? dn_scale(dn_div(ad[2], cg), -1) : dn_c(0);
	*toe_rate = axy.v > 0 ? dn_div(dn_sub(dn_mul(dn_abs(a[1]), ad[0]), dn_scale(dn_mul(a[0], ad[1]), sy)), axy)
		: dn_c(0);
}

/* corner c with its points moving at dpt (mm per mm of the offset) */
static void d_corner(const struct corner *c, const double dpt[SUSP_MAXPTS][3], struct dcorner *g)
{
	const struct susp_layout *L = susp_layout(c->kind);
	dn pt[SUSP_MAXPTS][3], w[SUSP_NWRENCH][6], row[6];
	const double e = c->pt[L->wheel_center][1] >= 0 ? 1 : -1;
	const dn *Wc, *P;

	memset(g, 0, sizeof *g);
	for (int i = 0; i < L->npts; i++)
		for (int k = 0; k < 3; k++)
			pt[i][k] = (dn){ c->pt[i][k], dpt[i][k] };
	if (c->rack != 0 || d_wrenches(c, pt, w))
		return;
	/* the wheel centre's rise relative to the body: [e_z; W x e_z] */
	Wc = pt[L->wheel_center];
	row[0] = row[1] = dn_c(0);
	row[2] = dn_c(1);
	row[3] = Wc[1];
	row[4] = dn_scale(Wc[0], -1);
	row[5] = dn_c(0);
	{
		dn up[6] = { dn_c(0), dn_c(0), dn_c(0), dn_c(0), dn_c(0), dn_c(1) };
		if (d_solve(w, row, up, g->T))
			return;
	}
	g->ok = 1;

	/* the wheel: spin axis spindle -> W; in the design position P is the
	 * file's contact point itself (susp_wheel) */
	{
		dn d[3];
		dv_sub(Wc, pt[L->spindle], d);
		if (dv_normalize(d, g->a)) {
			g->ok = 0;
			return;
		}
	}
	P = pt[SUSP_CONTACT];
	memcpy(g->P, P, sizeof g->P);
	g->camber = dn_asin(dn_scale(g->a[2], -1));
	g->toe = dn_atan2(g->a[0], dn_abs(g->a[1]));
	d_angle_rates(g->a, g->T, &g->camber_gain, &g->bump_steer);
	dv_cross(g->T + 3, P, g->P_rate);
	for (int i = 0; i < 3; i++)
		g->P_rate[i] = dn_add(g->P_rate[i], g->T[i]);

	/* the kingpin: through its joints, lower -> upper; else (a tie rod, no
	 * ball joints) the instant axis of the carrier's twist T2 when the tie
	 * rod's body joint moves along Y with the wheel centre's height held
	 * (susp_path_twist): [W; row] T2 = the tie rod's direction's y at its
	 * row; the axis along w through w x v / w.w (scr_twist_axis) */
	if (L->kingpin[0] != SUSP_NOPOINT || L->tie_rod >= 0) {
		dn k[3], lo[3], t, Gy;
		int bad = 0;
		if (L->kingpin[0] != SUSP_NOPOINT) {
			memcpy(lo, pt[L->kingpin[0]], sizeof lo);
			dv_sub(pt[L->kingpin[1]], lo, k);
			bad = dv_normalize(k, k);
		} else {
			dn b2[6] = { dn_c(0), dn_c(0), dn_c(0), dn_c(0), dn_c(0), dn_c(0) }, T2[6], ww;
			int kr = 0;
			for (int ch = 0; ch < L->tie_rod; ch++)
				kr += susp_chain_nwrenches(L->chain[ch].kind);
			b2[kr] = w[kr][1];
			if (d_solve(w, row, b2, T2))
				bad = 1;
			else {
				ww = dv_dot(T2 + 3, T2 + 3);
				if (!(ww.v > 1e-24))
					bad = 1;
				else {
					dv_cross(T2 + 3, T2, lo);
					for (int j = 0; j < 3; j++)
						lo[j] = dn_div(lo[j], ww);
					bad = dv_normalize(T2 + 3, k);
				}
			}
		}
		if (!bad) {
			if (k[2].v < 0)
				for (int j = 0; j < 3; j++)
					k[j] = dn_scale(k[j], -1);
			if (k[2].v > 0) {
				g->caster = dn_atan2(dn_scale(k[0], -1), k[2]);
				g->kpi = dn_atan2(dn_scale(k[1], -e), k[2]);
				t = dn_div(dn_sub(P[2], lo[2]), k[2]);
				Gy = dn_add(lo[1], dn_mul(t, k[1]));
				g->scrub = dn_scale(dn_sub(P[1], Gy), e);
				g->kingpin_ok = 1;
			}
		}
	} else {
		g->kingpin_ok = 1; /* no kingpin: its quantities are 0 */
	}

	/* the rise of the wheel circle's lowest point under T (susp_hold_row,
	 * HOLD_WHEEL_CIRCLE), R = W_z - P_z of the design; the angles' rates
	 * under the car's roll about X */
	{
		dn h = dn_sqrt(dn_sub(dn_c(1), dn_mul(g->a[2], g->a[2]))), R = dn_sub(Wc[2], P[2]), kk, rc[6];
		const dn turn[6] = { dn_c(0), dn_c(0), dn_c(0), dn_c(1), dn_c(0), dn_c(0) };
		kk = h.v > 1e-12 ? dn_div(dn_mul(R, g->a[2]), h) : dn_c(0);
		rc[0] = rc[1] = rc[5] = dn_c(0);
		rc[2] = dn_c(1);
		rc[3] = dn_add(Wc[1], dn_mul(kk, g->a[1]));
		rc[4] = dn_scale(dn_add(Wc[0], dn_mul(kk, g->a[0])), -1);
		g->contact_rise = dn_c(0);
		for (int j = 0; j < 6; j++)
			g->contact_rise = dn_add(g->contact_rise, dn_mul(rc[j], g->T[j]));
		d_angle_rates(g->a, turn, &g->roll_dc, &g->roll_dt);
	}

	/* the spring: ratio = the strut's lengthening rate over r_H.T, K = ks
	 * ratio^2; the rate r_s.T with N1 on the carrier, s.(v3 - v1) with N1
	 * on the lower arm, which turns about its pivots B -> C so that its
	 * ball joint A stays with the carrier (susp_arm_velocity) */
	if (!c->rocker.on && (c->spring_on == SPRING_ON_CARRIER || (c->spring_on == SPRING_ON_LOWER_ARM &&
			L->lower_arm >= 0 && L->chain[L->lower_arm].kind == CHAIN_ARM))) {
		const dn *N1 = pt[L->strut[0]], *N3 = pt[L->strut[1]];
		dn s[3], rsT = dn_c(0), rHT;
		dv_sub(N3, N1, s);
		if (!dv_normalize(s, s)) {
			if (c->spring_on == SPRING_ON_CARRIER) {
				dn rs[6];
				d_line(N1, s, rs);
				for (int j = 0; j < 6; j++)
					rsT = dn_add(rsT, dn_mul(rs[j], g->T[j]));
			} else {
				const struct susp_chain *ch = &L->chain[L->lower_arm];
				dn ea[3], vA[3], rA[3], t[3], tt, rate, v1[3], v3[3], rq[3], t1[3], dv[3];
				dv_sub(pt[ch->c], pt[ch->b], ea);
				dv_normalize(ea, ea);
				dv_cross(g->T + 3, pt[ch->a], vA);
				dv_cross(g->T + 3, N1, v1);
				dv_cross(g->T + 3, N3, v3);
				for (int j = 0; j < 3; j++) {
					vA[j] = dn_add(vA[j], g->T[j]);
					v1[j] = dn_add(v1[j], g->T[j]);
					v3[j] = dn_add(v3[j], g->T[j]);
				}
				dv_sub(pt[ch->a], pt[ch->b], rA);
				dv_cross(ea, rA, t);
				tt = dv_dot(t, t);
				rate = tt.v > 0 ? dn_scale(dn_div(dv_dot(vA, t), tt), -1) : dn_c(0);
				dv_sub(N1, pt[ch->b], rq);
				dv_cross(ea, rq, t1);
				for (int j = 0; j < 3; j++)
					v1[j] = dn_add(v1[j], dn_mul(rate, t1[j]));
				dv_sub(v3, v1, dv);
				rsT = dv_dot(s, dv);
			}
			/* r_H = [0 0 1; P_y -P_x 0] */
			rHT = dn_add(dn_add(g->T[2], dn_mul(P[1], g->T[3])), dn_scale(dn_mul(P[0], g->T[4]), -1));
			if (fabs(rHT.v) > 1e-12) {
				g->ratio = dn_div(rsT, rHT);
				g->K = dn_scale(dn_mul(g->ratio, g->ratio), susp_rate(c));
				g->spring_ok = 1;
			}
		}
	}
}

/* the front-view roll centre's height (geometry.c, roll_centre): the lines
 * through each P normal to its velocity; 0 when they are not parallel */
static int d_rc_height(const struct dcorner *L, const struct dcorner *R, dn *h)
{
	dn a = L->P_rate[1], b = L->P_rate[2], c = R->P_rate[1], d = R->P_rate[2];
	dn r1 = dn_add(dn_mul(a, L->P[1]), dn_mul(b, L->P[2])), r2 = dn_add(dn_mul(c, R->P[1]), dn_mul(d, R->P[2]));
	dn det = dn_sub(dn_mul(a, d), dn_mul(b, c));
	dn gy = dn_sub(L->P[1], R->P[1]), gz = dn_sub(L->P[2], R->P[2]);
	dn gn = dn_sqrt(dn_add(dn_mul(gy, gy), dn_mul(gz, gz))), qy, qz;
	double nL = hypot(a.v, b.v), nR = hypot(c.v, d.v);
	if (!(gn.v > 0) || !(nL > 0) || !(nR > 0) || fabs(det.v) <= 1e-12 * nL * nR)
		return -1;
	gy = dn_div(gy, gn);
	gz = dn_div(gz, gn);
	qy = dn_div(dn_sub(dn_mul(r1, d), dn_mul(b, r2)), det);
	qz = dn_div(dn_sub(dn_mul(a, r2), dn_mul(r1, c)), det);
	*h = dn_sub(dn_mul(gy, dn_sub(qz, R->P[2])), dn_mul(gz, dn_sub(qy, R->P[1])));
	return 0;
}

/* ---- the quantities -------------------------------------------------------------- */

/* the corners a quantity reads: a corner's own (1), an axle's two (2); 0
 * for a quantity of the whole vehicle (or one not exact here) */
static int qty_corners(int qi, int out[2])
{
	const struct qty_def *q = &qty_table[qi];
	switch (q->kind) {
	case QK_CAMBER_GAIN: case QK_BUMP_STEER: case QK_CASTER: case QK_KPI: case QK_SCRUB:
	case QK_CAMBER: case QK_TOE: case QK_K: case QK_RATIO:
		out[0] = q->corner;
		return q->corner >= 0 ? 1 : 0;
	case QK_RC_HEIGHT: case QK_ROLL_STEER: case QK_ROLL_CAMBER: {
		int axle = q->kind == QK_RC_HEIGHT ? q->corner : ks_axle_of(q->corner);
		if (q->corner < 0)
			return 0;
		out[0] = ks_corner_at(axle, 0);
		out[1] = ks_corner_at(axle, 1);
		return 2;
	}
	default:
		return 0;
	}
}

int sgrad_depends(int q, const struct study_coord *coord, int n)
{
	int cs[2], nc = qty_corners(q, cs);
	if (!nc)
		return 1;
	for (int i = 0; i < n; i++)
		for (int k = 0; k < coord[i].ncorners; k++)
			for (int m = 0; m < nc; m++)
				if (coord[i].corner[k] == cs[m])
					return 1;
	return 0;
}

/* quantity qi's value with its rate from the corners' (their index: KS_*) */
static int d_value(int qi, const struct dcorner *g, dn *x)
{
	const struct qty_def *q = &qty_table[qi];
	const struct dcorner *c = q->corner >= 0 && q->kind != QK_RC_HEIGHT ? &g[q->corner] : NULL;
	switch (q->kind) {
	case QK_CAMBER_GAIN: *x = dn_scale(c->camber_gain, DEG_OF_RAD); return c->ok;
	case QK_BUMP_STEER: *x = dn_scale(c->bump_steer, DEG_OF_RAD); return c->ok;
	case QK_CAMBER: *x = dn_scale(c->camber, DEG_OF_RAD); return c->ok;
	case QK_TOE: *x = dn_scale(c->toe, DEG_OF_RAD); return c->ok;
	case QK_CASTER: *x = dn_scale(c->caster, DEG_OF_RAD); return c->ok && c->kingpin_ok;
	case QK_KPI: *x = dn_scale(c->kpi, DEG_OF_RAD); return c->ok && c->kingpin_ok;
	case QK_SCRUB: *x = c->scrub; return c->ok && c->kingpin_ok;
	case QK_K: *x = c->K; return c->ok && c->spring_ok;
	case QK_RATIO: *x = c->ratio; return c->ok && c->spring_ok;
	case QK_RC_HEIGHT: {
		const struct dcorner *l = &g[ks_corner_at(q->corner, 0)], *r = &g[ks_corner_at(q->corner, 1)];
		return l->ok && r->ok && !d_rc_height(l, r, x);
	}
	case QK_ROLL_STEER:
	case QK_ROLL_CAMBER: {
		/* geometry.c, roll_rates: the wheels' opposite travel s, -s per rad
		 * of the body's roll, s = -track / (rise_L + rise_R) */
		int axle = ks_axle_of(q->corner), side = ks_is_right(q->corner);
		const struct dcorner *l = &g[ks_corner_at(axle, 0)], *r = &g[ks_corner_at(axle, 1)];
		dn sum, track, sp;
		if (!l->ok || !r->ok)
			return 0;
		sum = dn_add(l->contact_rise, r->contact_rise);
		track = dn_sub(l->P[1], r->P[1]);
		if (!(fabs(sum.v) > 1e-9) || !(fabs(track.v) > 1e-9))
			return 0;
		sp = dn_scale(dn_div(track, sum), side ? 1 : -1);
		*x = q->kind == QK_ROLL_STEER ? dn_add(dn_mul(c->bump_steer, sp), c->roll_dt)
			: dn_add(dn_mul(c->camber_gain, sp), c->roll_dc);
		*x = dn_scale(*x, side ? 1 : -1);
		return 1;
	}
	default:
		return 0;
	}
}

void sgrad_eval(const struct vehicle *v, const struct study_coord *coord, const int *var_of, int ncoord, int nvar,
		const int *idx, int n, double *jac, int *ok)
{
	int need[KS_NCORNERS] = { 0 };
	struct dcorner g[KS_NCORNERS];
	memset(jac, 0, sizeof *jac * (size_t)n * (size_t)nvar);
	for (int i = 0; i < n; i++) {
		int cs[2], nc = qty_corners(idx[i], cs);
		ok[i] = nc > 0;
		for (int m = 0; ok[i] && m < nc; m++)
			need[cs[m]] = 1;
	}
	for (int j = 0; j < nvar; j++) {
		for (int ci = 0; ci < KS_NCORNERS; ci++) {
			double dpt[SUSP_MAXPTS][3];
			if (!need[ci])
				continue;
			memset(dpt, 0, sizeof dpt);
			for (int i = 0; i < ncoord; i++) {
				if (var_of[i] != j)
					continue;
				for (int k = 0; k < coord[i].ncorners; k++)
					if (coord[i].corner[k] == ci)
						dpt[coord[i].pt][coord[i].axis] +=
							coord[i].ncorners == 2 && k == 1 && coord[i].axis == 1 ? -1 : 1;
			}
			d_corner(&v->corner[ci], dpt, &g[ci]);
		}
		for (int i = 0; i < n; i++) {
			dn x;
			if (!ok[i])
				continue;
			if (!d_value(idx[i], g, &x) || !isfinite(x.d))
				ok[i] = 0;
			else
				jac[(size_t)i * nvar + j] = x.d;
		}
	}
	for (int i = 0; i < n; i++)
		if (!ok[i])
			for (int j = 0; j < nvar; j++)
				jac[(size_t)i * nvar + j] = 0;
}
