/* compliance.c - the carrier's 6x6 stiffness from its bushings, strut and
 * bar, and the lateral force compliance. */
#include "compliance.h"

#include "antiroll.h"
#include "rocker.h"
#include "linalg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SCALE_L 1000.0 /* mm: moments and rotations scaled alike for the solve */
#define DEG (180.0 / M_PI)

const char *cmpl_bushing_key(const struct susp_layout *L, int k)
{
	int sub = 0;
	const struct susp_chain *ch = susp_wrench_chain(L, k, &sub);
	if (!ch)
		return "?";
	return L->pt[ch->kind == CHAIN_ARM && sub ? ch->c : ch->b];
}

int cmpl_has_bushings(const struct corner *c)
{
	for (int k = 0; k < SUSP_NWRENCH; k++)
		if (c->bushing[k] != 0)
			return 1;
	return 0;
}

static void add_row(double K[6][6], double k, const screw6 s)
{
	for (int a = 0; a < 6; a++)
		for (int b = 0; b < 6; b++)
			K[a][b] += k * s[a] * s[b];
}

/* q with q.T = the spring's lengthening (the strut's, or the rocker's spring's) for the carrier's twist T, body held:
 * the body's twist -T against the carrier */
static int strut_row(const struct corner *c, const struct corner_state *st, screw6 q)
{
	const struct susp_layout *L = susp_layout(c->kind);
	screw6 r_s;
	if (c->rocker.on) {
		/* the spring through the rocker: its lengthening under the body's
		 * unit twist e_j against the carrier (rocker.h), of the other sign
		 * for the carrier's (the design position closes: susp_validate) */
		for (int j = 0; j < 6; j++) {
			screw6 e = { 0, 0, 0, 0, 0, 0 };
			struct rocker_pos rp;
			double turn, rate;
			e[j] = 1;
			q[j] = susp_rocker(c, st, e, &rp, &turn, &rate) ? 0.0 : -rate;
		}
		return 0;
	}
	scr_line_through(st->pt[L->strut[0]], st->pt[L->strut[1]], r_s);
	if (c->spring_on == SPRING_ON_CARRIER || (c->spring_on == SPRING_ON_LOWER_ARM && L->lower_arm < 0)) {
		for (int j = 0; j < 6; j++)
			q[j] = -r_s[j];
		return 0;
	}
	/* N1 on the lower arm or on a link: it moves with its member, which
	 * follows the carrier (the arm about its pivots, the link on its
	 * universal joint) */
	for (int j = 0; j < 6; j++) {
		screw6 e = { 0, 0, 0, 0, 0, 0 };
		vec3 v1, v3;
		e[j] = 1;
		if (susp_strut_point_velocity(c, st->pt[L->strut[0]], st, e, v1))
			return -1;
		v3_cross(e + 3, st->pt[L->strut[1]], v3);
		v3_add(v3, e, v3);
		v3_sub(v3, v1, v3);
		q[j] = -v3_dot(r_s, v3);
	}
	return 0;
}

enum ks_status cmpl_stiffness(const struct corner *c, double K[6][6], struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct corner_state st;
	struct pose id;
	screw6 q, w[SUSP_NWRENCH];
	enum ks_status s;
	char name[48];

	memset(K, 0, 36 * sizeof(double));
	for (int k = 0; k < SUSP_NWRENCH; k++)
		if (!(c->bushing[k] > 0)) {
			susp_wrench_name(L, k, name, sizeof name);
			return ks_fail(err, KS_EINPUT, "bushing %s: no rate > 0 given (bushing = N/mm for every link, "
				"or bushings = { %s = ... })", name, cmpl_bushing_key(L, k));
		}
	pose_identity(&id);
	susp_place(c, &id, &id, &st);
	if ((s = susp_wrenches(c, &st, w, err)))
		return s;
	for (int k = 0; k < SUSP_NWRENCH; k++)
		add_row(K, c->bushing[k], w[k]);
	if (strut_row(c, &st, q))
		return ks_fail(err, KS_ESINGULAR, "spring_link: the link %s-%s lies in the plane of its universal joint's "
			"axes, so the joint does not hold its turn about its own line", L->pt[L->chain[c->ulink.chain].a],
			L->pt[L->chain[c->ulink.chain].b]);
	add_row(K, susp_rate(c), q);
	if (c->bar.on) {
		screw6 b;
		arb_carrier_row(c, &st, 0.0, b);
		add_row(K, arb_kt(&c->bar), b);
	}
	return KS_OK;
}

/* the bushing of the smallest rate, for the message of a singular K */
static int softest(const struct corner *c)
{
	int m = 0;
	for (int k = 1; k < SUSP_NWRENCH; k++)
		if (c->bushing[k] < c->bushing[m])
			m = k;
	return m;
}

void cmpl_load_wrench(const struct corner *c, enum cmpl_load load, screw6 w)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *P = c->pt[SUSP_CONTACT], *W = c->pt[L->wheel_center];
	double e = W[1] >= 0 ? 1 : -1;
	vec3 f = { 0, 0, 0 };
	const double *at = P;
	memset(w, 0, sizeof(screw6));
	switch (load) {
	case CMPL_LATERAL: f[1] = -e * CMPL_FORCE; break;
	case CMPL_LONG_P: f[0] = -CMPL_FORCE; break;
	case CMPL_LONG_W: f[0] = -CMPL_FORCE; at = W; break;
	case CMPL_ALIGNING: w[5] = e * CMPL_MOMENT; return;
	case CMPL_NLOADS: return;
	}
	v3_copy(f, w);
	v3_cross(at, f, w + 3);
}

/* the twist of the carrier under each load: K T = w, K' = D K D,
 * D = diag(1, 1, 1, 1/L, 1/L, 1/L) so that forces and moments weigh alike,
 * w' = D w, T = D T'; 0, or -1 when K is singular */
static int solve_loads(const struct corner *c, const double K[6][6], screw6 T[CMPL_NLOADS])
{
	double Ks[36], x[6 * CMPL_NLOADS];
	for (int i = 0; i < 6; i++)
		for (int j = 0; j < 6; j++)
			Ks[6 * i + j] = K[i][j] / ((i < 3 ? 1 : SCALE_L) * (j < 3 ? 1 : SCALE_L));
	for (int l = 0; l < CMPL_NLOADS; l++) {
		screw6 w;
		cmpl_load_wrench(c, (enum cmpl_load)l, w);
		for (int i = 0; i < 6; i++)
			x[i] = i < 3 ? w[i] : w[i] / SCALE_L;
		if (la_solve_spd(Ks, 6, x, 1e-12))
			return -1;
		for (int i = 0; i < 6; i++)
			T[l][i] = i < 3 ? x[i] : x[i] / SCALE_L;
	}
	return 0;
}

/* toe, camber and the contact point's motion under the twist T */
static void measure(const struct corner *c, const screw6 T, struct cmpl_case *out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	const double *P = c->pt[SUSP_CONTACT], *W = c->pt[L->wheel_center], *S = c->pt[L->spindle];
	vec3 a, da, w;
	/* the spin axis turns by w x a; toe = atan2(a_x, |a_y|), camber = asin(-a_z) */
	v3_sub(W, S, a);
	v3_normalize(a, a);
	v3_copy(T + 3, w);
	v3_cross(w, a, da);
	scr_copy(T, out->twist);
	out->toe_deg = (fabs(a[1]) * da[0] - a[0] * (a[1] >= 0 ? da[1] : -da[1])) / (a[0] * a[0] + a[1] * a[1]) * DEG;
	out->camber_deg = -da[2] / sqrt(fmax(1e-300, 1 - a[2] * a[2])) * DEG;
	v3_cross(w, P, out->P_motion);
	v3_add(out->P_motion, T, out->P_motion);
}

enum ks_status cmpl_corner(const struct corner *c, struct cmpl_corner *out, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	double e = c->pt[L->wheel_center][1] >= 0 ? 1 : -1;
	screw6 T[CMPL_NLOADS];
	struct cmpl_corner r;
	enum ks_status s;

	memset(&r, 0, sizeof r);
	if ((s = cmpl_stiffness(c, r.K, err)))
		return s;
	if (!(susp_rate(c) > 0))
		return ks_fail(err, KS_ESINGULAR, "the strut spring carries no load (rate 0), so nothing "
			"holds the wheel's travel against a side force");
	if (solve_loads(c, (const double (*)[6])r.K, T)) {
		char name[48];
		int k = softest(c);
		double kmax = 0;
		for (int j = 0; j < SUSP_NWRENCH; j++)
			kmax = fmax(kmax, c->bushing[j]);
		susp_wrench_name(L, k, name, sizeof name);
		return ks_fail(err, KS_ESINGULAR, "bushing %s: its rate %g N/mm makes the carrier's compliance "
			"singular (the stiffest link %g N/mm, the strut %g N/mm)", name, c->bushing[k], kmax, susp_rate(c));
	}
	for (int l = 0; l < CMPL_NLOADS; l++)
		for (int i = 0; i < 6; i++)
			if (!isfinite(T[l][i]))
				return ks_fail(err, KS_ESINGULAR, "the carrier's twist overflows (the bushings are too soft)");
	for (int l = 0; l < CMPL_NLOADS; l++)
		measure(c, T[l], &r.load[l]);
	scr_copy(T[CMPL_LATERAL], r.twist);
	r.toe_deg_per_kN = r.load[CMPL_LATERAL].toe_deg;
	r.camber_deg_per_kN = r.load[CMPL_LATERAL].camber_deg;
	r.lateral_mm_per_kN = -e * r.load[CMPL_LATERAL].P_motion[1];
	*out = r;
	return KS_OK;
}

enum ks_status cmpl_vehicle(const struct vehicle *v, struct cmpl_corner out[KS_NCORNERS], struct ks_err *err)
{
	struct cmpl_corner r[KS_NCORNERS];
	for (int i = 0; i < KS_NCORNERS; i++) {
		enum ks_status s = cmpl_corner(&v->corner[i], &r[i], err);
		if (s) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			return s;
		}
	}
	memcpy(out, r, sizeof r);
	return KS_OK;
}

enum ks_status cmpl_validate(const struct corner *c, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct cmpl_corner r;
	char name[48];
	if (!cmpl_has_bushings(c))
		return KS_OK;
	for (int k = 0; k < SUSP_NWRENCH; k++) {
		char what[64];
		enum ks_status st;
		susp_wrench_name(L, k, name, sizeof name);
		snprintf(what, sizeof what, "bushing %s", name);
		if ((st = susp_rate_check(what, c->bushing[k], "N/mm", SUSP_MAX_RATE, err)))
			return st;
	}
	return susp_rate(c) > 0 ? cmpl_corner(c, &r, err) : KS_OK;
}
