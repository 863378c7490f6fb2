/* vehicle.c - Jacobians, stiffness matrix and the linear kinestatic step. */
#include "vehicle.h"

#include "antiroll.h"
#include "compliance.h"

#include "linalg.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


enum ks_status veh_kinematics_design(const struct vehicle *v, struct vehicle_kin *out, struct ks_err *err)
{
	struct vehicle_config cfg;
	enum ks_status st = veh_config_rest(v, &cfg, err);
	return st ? st : veh_kinematics(v, &cfg, out, err);
}

struct kept_name {
	struct kept_name *next;
	size_t len;
	char text[];
};
static struct kept_name *names;

const char *veh_name(const char *text, size_t len)
{
	struct kept_name *k;
	for (k = names; k; k = k->next)
		if (k->len == len && !memcmp(k->text, text, len))
			return k->text;
	if (!(k = malloc(sizeof *k + len + 1)))
		abort();
	memcpy(k->text, text, len);
	k->text[len] = 0;
	k->len = len;
	k->next = names;
	names = k;
	return k->text;
}

void veh_names_free(void)
{
	while (names) {
		struct kept_name *next = names->next;
		free(names);
		names = next;
	}
}

void veh_config_design(struct vehicle_config *cfg)
{
	pose_identity(&cfg->body);
	for (int i = 0; i < KS_NCORNERS; i++) {
		pose_identity(&cfg->carrier[i]);
		cfg->contact[i] = CONTACT_CARRIER;
	}
}

enum ks_status veh_box_check(const struct strut_box *b, int axle_index, struct ks_err *err)
{
	static const char axes[] = "xyz";
	static const char *const joints[2] = { "N1", "N3" };
	const char *axle = ks_axle_names[axle_index];
	int overlap = 1;
	for (int j = 0; j < 2; j++)
		for (int a = 0; a < 3; a++) {
			if (!isfinite(b->lo[j][a]) || !isfinite(b->hi[j][a]))
				return ks_fail(err, KS_EINPUT, "%s: strut_box.%s: axis %c: min and max must be finite numbers",
					axle, joints[j], axes[a]);
			if (fabs(b->lo[j][a]) > SUSP_MAX_COORD || fabs(b->hi[j][a]) > SUSP_MAX_COORD)
				return ks_fail(err, KS_EINPUT, "%s: strut_box.%s: axis %c: [%g, %g] mm is out of range (at "
					"most %g mm from O)", axle, joints[j], axes[a], b->lo[j][a], b->hi[j][a], SUSP_MAX_COORD);
			if (b->lo[j][a] > b->hi[j][a])
				return ks_fail(err, KS_EINPUT, "%s: strut_box.%s: axis %c: min %g > max %g",
					axle, joints[j], axes[a], b->lo[j][a], b->hi[j][a]);
		}
	for (int a = 0; a < 3; a++)
		if (b->lo[0][a] > b->hi[1][a] || b->lo[1][a] > b->hi[0][a])
			overlap = 0;
	if (overlap)
		return ks_fail(err, KS_EINPUT,
			"%s: strut_box: the boxes of N1 and N3 overlap on every axis (x [%g, %g] and [%g, %g], "
			"y [%g, %g] and [%g, %g], z [%g, %g] and [%g, %g]): N1 and N3 could coincide, a strut "
			"of zero length; separate them on at least one axis", axle,
			b->lo[0][0], b->hi[0][0], b->lo[1][0], b->hi[1][0],
			b->lo[0][1], b->hi[0][1], b->lo[1][1], b->hi[1][1],
			b->lo[0][2], b->hi[0][2], b->lo[1][2], b->hi[1][2]);
	return KS_OK;
}

enum ks_status veh_config_rest(const struct vehicle *v, struct vehicle_config *cfg, struct ks_err *err)
{
	struct vehicle_config out;
	veh_config_design(&out);
	for (int i = 0; i < KS_NCORNERS; i++) {
		enum ks_status st = susp_rest(&v->corner[i], &out.carrier[i], err);
		if (st) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			return st;
		}
		out.contact[i] = susp_rest_contact(&v->corner[i]);
	}
	*cfg = out;
	return KS_OK;
}

enum ks_status veh_check(const struct vehicle *v, struct veh_fault *where, struct ks_err *err)
{
	struct vehicle_config cfg;
	struct vehicle_kin k;
	enum ks_status st;
	where->corner = where->axle = -1;
	if (!isfinite(v->mass) || v->mass <= 0)
		return ks_fail(err, KS_EINPUT, "mass: must be a finite number > 0 kg");
	for (int j = 0; j < 3; j++)
		if (!isfinite(v->cg[j]))
			return ks_fail(err, KS_EINPUT, "cg: coordinate %c is not a finite number", "xyz"[j]);
	if (v->drive.has_bias && !(v->drive.brake_bias >= 0 && v->drive.brake_bias <= 1))
		return ks_fail(err, KS_EINPUT, "brake_bias: the front share of the braking force must be 0 .. 1");
	if (v->drive.has_drive_front && !(v->drive.drive_front >= 0 && v->drive.drive_front <= 1))
		return ks_fail(err, KS_EINPUT, "drive_front: the front share of the traction force must be 0 .. 1");
	if ((unsigned)v->drive.drive >= KS_NDRIVES || (unsigned)v->drive.brakes[0] >= KS_NBRAKES ||
	    (unsigned)v->drive.brakes[1] >= KS_NBRAKES)
		return ks_fail(err, KS_EINPUT, "drive or brakes: not one of the known kinds");
	for (int i = 0; i < KS_NCORNERS; i++) {
		/* the linkage, then the bar's end and the bushings on it */
		if ((st = susp_validate(&v->corner[i], err)) || (st = arb_validate(&v->corner[i], err)) ||
		    (st = cmpl_validate(&v->corner[i], err))) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			where->corner = i;
			return st;
		}
	}
	for (int a = 0; a < KS_NAXLES; a++)
		if (v->box[a].set && (st = veh_box_check(&v->box[a], a, err))) {
			where->axle = a;
			return st;
		}
	for (int a = 0; a < KS_NAXLES; a++)
		if ((st = veh_bar_check(v, a, err)) || (st = veh_heave_check(v, a, err))) {
			where->axle = a;
			return st;
		}
	/* the position at rest closes (a steered corner's) */
	veh_config_design(&cfg);
	for (int i = 0; i < KS_NCORNERS; i++)
		if ((st = susp_rest(&v->corner[i], &cfg.carrier[i], err))) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			where->corner = i;
			return st;
		}
	return veh_kinematics(v, &cfg, &k, err);
}

enum ks_status veh_validate(const struct vehicle *v, struct ks_err *err)
{
	struct veh_fault where;
	return veh_check(v, &where, err);
}

void veh_cornering_wrench(const struct vehicle *v, double ay, screw6 w)
{
	screw6 c = { 0, 0, 0, v->mass * ay * v->cg[2], 0, 0 };
	scr_copy(c, w);
}

void veh_cg(const struct vehicle *v, const struct vehicle_config *cfg, vec3 out)
{
	pose_apply(&cfg->body, v->cg, out);
}

/* coefficients (a, b, c) of r_H . (a S3 + b S4 + c S5) */
static void heave_roll_pitch_row(const screw6 rH, double row[3])
{
	row[0] = rH[2];
	row[1] = rH[3];
	row[2] = rH[4];
}

enum ks_status veh_kinematics(const struct vehicle *v, const struct vehicle_config *cfg,
		struct vehicle_kin *out, struct ks_err *err)
{
	double A[9], b[3];
	struct corner_state st[KS_NCORNERS];
	memset(out, 0, sizeof *out);
	for (int i = 0; i < KS_NCORNERS; i++) {
		enum ks_status s;
		susp_place(&v->corner[i], &cfg->body, &cfg->carrier[i], &st[i]);
		s = susp_kinematics_at(&v->corner[i], &st[i], cfg->contact[i], &out->c[i], err);
		if (s) {
			ks_err_prefix(err, "%s", ks_corner_label(i));
			return s;
		}
	}
	for (int i = 0; i < 3; i++)
		scr_copy(out->c[i].r_H, out->Jp[i]);
	/* eq. 27: the r_H live in the 3-space of (f_z, m_x, m_y) */
	for (int r = 0; r < 3; r++) {
		for (int i = 0; i < 3; i++)
			A[3 * r + i] = out->Jp[i][2 + r];
		b[r] = out->c[3].r_H[2 + r];
	}
	if (la_solve(A, 3, b, 1e-12))
		return ks_fail(err, KS_ESINGULAR, "the contact points are collinear: r_H1..r_H3 are dependent");
	memcpy(out->n, b, sizeof b);
	/* R_Hi = a S3 + b S4 + c S5 reciprocal to r_Hj, j != i: (a, b, c) is
	 * normal to the two rows (f_z, m_x, m_y) of r_Hj, their cross product */
	for (int i = 0; i < 3; i++) {
		double r1[3], r2[3], nul[3], nb;
		heave_roll_pitch_row(out->Jp[(i + 1) % 3], r1);
		heave_roll_pitch_row(out->Jp[(i + 2) % 3], r2);
		v3_cross(r1, r2, nul);
		nb = hypot(nul[1], nul[2]);
		if (!(nb > 1e-9 * v3_norm(nul)) || !(nb > 0))
			return ks_fail(err, KS_ESINGULAR, "the reciprocal Jacobian is singular");
		/* unit twist |w| = 1, its heave component positive */
		if (nul[0] < 0 || (nul[0] == 0 && nul[1] < 0))
			nb = -nb;
		{
			screw6 R = { 0, 0, nul[0] / nb, nul[1] / nb, nul[2] / nb, 0 };
			scr_copy(R, out->Jrp[i]);
		}
		out->rR[i] = scr_reciprocal(out->Jp[i], out->Jrp[i]);
	}
	{
		const double *n = out->n;
		double K4 = out->c[3].K;
		for (int r = 0; r < 3; r++)
			for (int c = 0; c < 3; c++)
				out->Kmat[r][c] = n[r] * n[c] * K4 + (r == c ? out->c[r].K : 0.0);
	}
	return veh_springs(v, st, out, err); /* the bars and tyres, if any */
}

static int all_finite(const double *x, int n)
{
	for (int i = 0; i < n; i++)
		if (!isfinite(x[i]))
			return 0;
	return 1;
}

static enum ks_status too_large(struct ks_err *err)
{
	return ks_fail(err, KS_EINPUT, "the load is too large to compute (its wrench, forces or displacement overflow)");
}

enum ks_status veh_kinestatic(const struct vehicle_kin *k, const screw6 w, struct kinestatic *out,
		struct ks_err *err)
{
	return veh_kinestatic_tyres(k, w, NULL, out, err);
}

enum ks_status veh_kinestatic_tyres(const struct vehicle_kin *k, const screw6 w, const double rho[4],
		struct kinestatic *out, struct ks_err *err)
{
	double dl[3];
	memset(out, 0, sizeof *out);
	if (!all_finite(w, 6) || (rho && !all_finite(rho, 4)))
		return too_large(err);
	for (int i = 0; i < 3; i++)
		out->lambda[i] = scr_dot(k->Jrp[i], w) / k->rR[i];      /* eq. 31 */
	memcpy(dl, out->lambda, sizeof dl);
	if (rho)
		veh_tyre_load(k, rho, dl);
	if (la_solve(&k->Kmat[0][0], 3, dl, 1e-13))
		return ks_fail(err, KS_ESINGULAR,
			"the stiffness matrix is singular: the springs left on cannot hold the body");
	for (int i = 0; i < 3; i++) {
		out->dl[i] = dl[i];
		for (int j = 0; j < 6; j++)
			out->Dr[j] += k->Jrp[i][j] * dl[i] / k->rR[i];    /* eq. 34 */
	}
	out->dl[3] = scr_dot(k->c[3].r_H, out->Dr);
	/* every figure of the result, not the displacement alone: a load can
	 * overflow the forces or the spring changes first */
	if (!all_finite(out->lambda, 3) || !all_finite(out->dl, 4) || !all_finite(out->Dr, 6))
		return too_large(err);
	if (veh_spring_step(k, rho, out)) {
		/* (veh_springs solved the same system: what fails here overflowed) */
		if (!all_finite(out->tyre_dz, 4) || !all_finite(out->force, 4))
			return too_large(err);
		return ks_fail(err, KS_ESINGULAR, "the tyres' series stiffness is singular");
	}
	out->axis_kind = scr_twist_axis(out->Dr, out->axis_dir, out->axis_point, &out->axis_pitch);
	if (!all_finite(out->bar_twist, KS_NAXLES) || !all_finite(out->bar_torque, KS_NAXLES) ||
	    !all_finite(out->axis_dir, 3) || !all_finite(out->axis_point, 3) || isnan(out->axis_pitch))
		return too_large(err);
	return KS_OK;
}

double veh_brake_bias(const struct vehicle *v)
{
	return v->drive.has_bias ? v->drive.brake_bias : VEH_BRAKE_BIAS;
}

double veh_drive_front(const struct vehicle *v)
{
	switch (v->drive.drive) {
	case KS_DRIVE_FRONT: return 1.0;
	case KS_DRIVE_ALL: return v->drive.has_drive_front ? v->drive.drive_front : VEH_DRIVE_FRONT_ALL;
	default: return 0.0;
	}
}
