/* suspension.c - corner layouts, constraint wrenches, S_H, K and closure. */
#include "suspension.h"

#include "linalg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Moments are scaled by 1/SCALE_L (mm) before an SVD or a solve so that
 * forces and moments weigh alike. */
#define SCALE_L 1000.0

static const struct susp_layout layouts[SUSP_NKINDS] = {
	[SUSP_DOUBLE_WISHBONE] = {
		.name = "double_wishbone", .title = "double wishbone", .npts = 11,
		.pt = { "contact", "N1", "N3", "N4", "N51", "N52", "N6", "N7", "N8", "N91", "N92" },
		.alias = { "contact_point", "strut_lower", "strut_upper", "upper_ball_joint",
			   "upper_arm_rear", "upper_arm_front", "tie_rod_outer", "tie_rod_inner",
			   "lower_ball_joint", "lower_arm_rear", "lower_arm_front" },
		.on_body = { 0, 0, 1, 0, 1, 1, 0, 1, 0, 1, 1 },
		/* RS chains N5-N4 and N9-N8 give two lines each, SS chain N6-N7 one */
		.link = { { 3, 4 }, { 3, 5 }, { 8, 9 }, { 8, 10 }, { 6, 7 } },
		.strut = { 1, 2 },
		.naxes = 2, .axis = { { 4, 5 }, { 9, 10 } },
	},
	[SUSP_MULTILINK] = {
		.name = "multilink", .title = "multi-link", .npts = 13,
		.pt = { "contact", "N1", "N3", "N4", "N5", "N6", "N7", "N8", "N9", "N10", "N11", "N12", "N13" },
		.alias = { "contact_point", "strut_lower", "strut_upper", "link1_outer", "link1_inner",
			   "link2_outer", "link2_inner", "link3_outer", "link3_inner", "link4_outer",
			   "link4_inner", "link5_outer", "link5_inner" },
		.on_body = { 0, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1 },
		.link = { { 3, 4 }, { 5, 6 }, { 7, 8 }, { 9, 10 }, { 11, 12 } },
		.strut = { 1, 2 },
		.naxes = 0,
	},
};

const struct susp_layout *susp_layout(enum susp_kind kind)
{
	return (unsigned)kind < SUSP_NKINDS ? &layouts[kind] : NULL;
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

double corner_rate(const struct corner *c) { return c->spring_off ? 0.0 : c->ks; }

void corner_mirror(const struct corner *c, struct corner *out)
{
	struct corner m = *c;
	for (int i = 0; i < SUSP_MAXPTS; i++)
		m.pt[i][1] = -m.pt[i][1];
	*out = m;
}

void susp_place(const struct corner *c, const struct pose *body, const struct pose *carrier,
		struct corner_state *out)
{
	const struct susp_layout *L = susp_layout(c->kind);
	for (int i = 0; i < L->npts; i++)
		pose_apply(L->on_body[i] ? body : carrier, c->pt[i], out->pt[i]);
}

static void link_name(const struct susp_layout *L, int k, char *buf, size_t n)
{
	snprintf(buf, n, "%s-%s", L->pt[L->link[k][0]], L->pt[L->link[k][1]]);
}

/* Rank of the scaled wrench rows, leaving out row `skip` (-1: none). */
static int wrench_rank(const screw6 w[5], int skip, double *null, double *sv)
{
	double A[30];
	int m = 0;
	for (int k = 0; k < 5; k++) {
		if (k == skip)
			continue;
		for (int j = 0; j < 6; j++)
			A[6 * m + j] = j < 3 ? w[k][j] : w[k][j] / SCALE_L;
		m++;
	}
	return la_nullspace(A, m, 6, 1e-9, null, sv);
}

enum ks_status susp_kinematics(const struct corner *c, const struct corner_state *st,
		struct corner_kin *out, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	double null[36], rHS;
	char name[32];
	const double *P = st->pt[SUSP_CONTACT];

	memset(out, 0, sizeof *out);
	for (int k = 0; k < 5; k++) {
		if (scr_line_through(st->pt[L->link[k][0]], st->pt[L->link[k][1]], out->wrench[k])) {
			link_name(L, k, name, sizeof name);
			return ks_fail(err, KS_EINPUT, "link %s has zero length", name);
		}
	}
	out->rank = wrench_rank(out->wrench, -1, null, out->sv);
	if (out->rank < 0)
		return ks_fail(err, KS_ESINGULAR, "LAPACK failed on the constraint wrenches");
	if (out->rank < 5) {
		char list[256] = "";
		for (int k = 0; k < 5; k++) {
			if (wrench_rank(out->wrench, k, NULL, NULL) == out->rank) {
				link_name(L, k, name, sizeof name);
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
	out->ratio = scr_reciprocal(out->r_s, out->S_H) / rHS;
	out->K = corner_rate(c) * out->ratio * out->ratio;
	return KS_OK;
}

enum ks_status susp_validate(const struct corner *c, struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	static const char axes[] = "xyz";
	struct corner_state st;
	struct corner_kin kin;
	struct pose id;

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
	for (int a = 0; a < L->naxes; a++)
		if (v3_dist(c->pt[L->axis[a][0]], c->pt[L->axis[a][1]]) < 1e-6)
			return ks_fail(err, KS_EINPUT, "joints %s and %s coincide: the revolute axis through them is undefined",
				L->pt[L->axis[a][0]], L->pt[L->axis[a][1]]);
	for (int k = 0; k < 5; k++)
		if (v3_dist(c->pt[L->link[k][0]], c->pt[L->link[k][1]]) < 1e-6)
			return ks_fail(err, KS_EINPUT, "joints %s and %s coincide: link %s-%s has zero length",
				L->pt[L->link[k][0]], L->pt[L->link[k][1]], L->pt[L->link[k][0]], L->pt[L->link[k][1]]);
	if (v3_dist(c->pt[L->strut[0]], c->pt[L->strut[1]]) < 1e-6)
		return ks_fail(err, KS_EINPUT, "joints %s and %s coincide: the strut has zero length",
			L->pt[L->strut[0]], L->pt[L->strut[1]]);
	pose_identity(&id);
	susp_place(c, &id, &id, &st);
	return susp_kinematics(c, &st, &kin, err);
}

enum ks_status susp_close(const struct corner *c, const struct pose *body, struct pose *carrier,
		struct ks_err *err)
{
	const struct susp_layout *L = susp_layout(c->kind);
	struct pose cp = *carrier;
	double len[5], worst = 0;
	int wk = 0;

	for (int k = 0; k < 5; k++)
		len[k] = v3_dist(c->pt[L->link[k][0]], c->pt[L->link[k][1]]);
	for (int it = 0; it < 60; it++) {
		struct corner_state st;
		double J[36], e[6], step = 0;
		screw6 T;

		susp_place(c, body, &cp, &st);
		worst = 0;
		for (int k = 0; k < 5; k++) {
			const double *a = st.pt[L->link[k][0]], *b = st.pt[L->link[k][1]];
			vec3 d, bxa;
			v3_sub(a, b, d);
			v3_cross(b, a, bxa);
			e[k] = (v3_dot(d, d) - len[k] * len[k]) / (2 * len[k]);
			for (int j = 0; j < 3; j++) {
				J[6 * k + j] = d[j] / len[k];
				J[6 * k + 3 + j] = bxa[j] / len[k] / SCALE_L;
			}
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
		char name[32];
		link_name(L, wk, name, sizeof name);
		return ks_fail(err, KS_ECLOSE, "cannot close: link %s cannot reach (%.3g mm off)", name, worst);
	}
}
