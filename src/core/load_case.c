/* load_case.c - what a steady load case puts on the car: the tyre forces
 * of AY and AX, and the springs' static forces under the weight
 * (cornering.h). */
#include "cornering.h"

#include "linalg.h"

#include <math.h>
#include <string.h>

void corn_tyre_forces(const struct vehicle *v, double ay, double F[KS_NCORNERS])
{
	double Fc = v->mass * ay;
	double xf = 0.5 * (v->corner[KS_FL].pt[SUSP_CONTACT][0] + v->corner[KS_FR].pt[SUSP_CONTACT][0]);
	double xr = 0.5 * (v->corner[KS_RL].pt[SUSP_CONTACT][0] + v->corner[KS_RR].pt[SUSP_CONTACT][0]);
	double Ff = Fc * (-xr) / (xf - xr), Fr = Fc * xf / (xf - xr);
	F[KS_FL] = F[KS_FR] = 0.5 * Ff;
	F[KS_RL] = F[KS_RR] = 0.5 * Fr;
}

void corn_load_case(const struct vehicle *v, double ay, double ax, enum load_model model, struct load_case *lc)
{
	memset(lc, 0, sizeof *lc);
	lc->ay = ay;
	lc->ax = ax;
	lc->model = model;
	lc->bias = veh_brake_bias(v);
	lc->drive_front = veh_drive_front(v);
	for (int a = 0; a < KS_NAXLES; a++)
		lc->brakes[a] = v->drive.brakes[a];
	lc->gravity = v->drive.gravity != 0;
}

enum ks_status corn_load_case_check(const struct load_case *lc, struct ks_err *err)
{
	if (!isfinite(lc->ay))
		return ks_fail(err, KS_EINPUT, "the lateral acceleration must be a finite number (m/s^2)");
	if (!isfinite(lc->ax))
		return ks_fail(err, KS_EINPUT, "the longitudinal acceleration must be a finite number (m/s^2)");
	if (!(lc->bias >= 0 && lc->bias <= 1))
		return ks_fail(err, KS_EINPUT, "the brake bias (the front share of the braking force) must be 0 .. 1");
	if (!(lc->drive_front >= 0 && lc->drive_front <= 1))
		return ks_fail(err, KS_EINPUT, "the front share of the traction force must be 0 .. 1");
	if ((unsigned)lc->model >= LOAD_NMODELS || (unsigned)lc->brakes[0] >= KS_NBRAKES ||
	    (unsigned)lc->brakes[1] >= KS_NBRAKES)
		return ks_fail(err, KS_EINPUT, "the load model or the brakes are not one of the known kinds");
	return KS_OK;
}

void corn_tyre_loads(const struct vehicle *v, const struct load_case *lc, struct tyre_forces *t)
{
	double Fx = v->mass * lc->ax; /* the ground's push on the car, + forward */
	memset(t, 0, sizeof *t);
	corn_tyre_forces(v, lc->ay, t->fy);
	for (int a = 0; a < KS_NAXLES; a++) {
		int braking = Fx < 0;
		double share = braking ? (a == KS_FRONT ? lc->bias : 1.0 - lc->bias)
				       : (a == KS_FRONT ? lc->drive_front : 1.0 - lc->drive_front);
		for (int s = 0; s < 2; s++) {
			int i = ks_corner_at(a, s);
			t->fx[i] = 0.5 * share * Fx;
			/* inboard brakes and the drive shafts hold the wheel's torque:
			 * the force reaches the carrier at the wheel centre */
			t->at_w[i] = t->fx[i] != 0 && (!braking || lc->brakes[a] == KS_BRAKES_INBOARD);
		}
	}
}

enum ks_status corn_preload(const struct vehicle *v, const struct vehicle_kin *k, double F0[KS_NCORNERS],
		double N0[KS_NCORNERS], struct ks_err *err)
{
	/* heave: sum F0_a ratio_i = m g; pitch about O: sum F0_a ratio_i Px_i
	 * = m g x_cg (r_H's moment about Y is -Px) */
	double A[4] = { 0 }, b[2], W = v->mass * KS_G;
	for (int i = 0; i < KS_NCORNERS; i++) {
		int a = ks_axle_of(i);
		double rho = susp_rate(&v->corner[i]) > 0 ? k->c[i].ratio : 0.0;
		A[a] += rho;
		A[2 + a] += rho * -k->c[i].r_H[4];
	}
	b[0] = W;
	b[1] = W * v->cg[0];
	for (int a = 0; a < KS_NAXLES; a++)
		if (A[a] == 0)
			return ks_fail(err, KS_EINPUT, "gravity: the %s axle has no spring on to carry the weight",
				ks_axle_names[a]);
	if (la_solve(A, 2, b, 1e-12))
		return ks_fail(err, KS_ESINGULAR, "gravity: the axles' springs cannot carry the weight in pitch "
			"(both axles' contact points at one x)");
	for (int i = 0; i < KS_NCORNERS; i++) {
		int on = susp_rate(&v->corner[i]) > 0;
		F0[i] = on ? b[ks_axle_of(i)] : 0.0;
		N0[i] = F0[i] * (on ? k->c[i].ratio : 0.0);
	}
	return KS_OK;
}
