/* quantities.c - the scalar results of a vehicle (see quantities.h). */
#include "quantities.h"

#include "anti.h"
#include "geometry.h"
#include "link_forces.h"
#include "ride.h"
#include "roll_stiffness.h"
#include "wheel_loads.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEG_OF_RAD (180.0 / M_PI)

#define CORNER_Q(c) \
	{ "K_" #c, "N/mm", "K, wheel rate " #c, QTY_KIN, KS_##c, QK_K, "K_" #c "_N_per_mm" }, \
	{ "ratio_" #c, NULL, "motion ratio " #c, QTY_KIN, KS_##c, QK_RATIO, "ratio_" #c }
#define GEO_Q(c) \
	{ "camber_gain_" #c, "deg/mm", "camber gain " #c, QTY_GEO, KS_##c, QK_CAMBER_GAIN, "camber_gain_" #c "_deg_per_mm" }, \
	{ "bump_steer_" #c, "deg/mm", "bump steer " #c " (+ toe-in in bump)", QTY_GEO, KS_##c, QK_BUMP_STEER, \
	  "bump_steer_" #c "_deg_per_mm" }, \
	{ "caster_" #c, "deg", "caster " #c, QTY_GEO, KS_##c, QK_CASTER, "caster_" #c "_deg" }, \
	{ "kpi_" #c, "deg", "kingpin inclination " #c, QTY_GEO, KS_##c, QK_KPI, "kpi_" #c "_deg" }, \
	{ "scrub_" #c, "mm", "scrub radius " #c, QTY_GEO, KS_##c, QK_SCRUB, "scrub_" #c "_mm" }

#define ALIGN_Q(c) \
	{ "camber_" #c, "deg", "camber " #c " (+ top outboard)", QTY_GEO, KS_##c, QK_CAMBER, "camber_" #c "_deg" }, \
	{ "toe_" #c, "deg", "toe " #c " (+ toe-in)", QTY_GEO, KS_##c, QK_TOE, "toe_" #c "_deg" }
#define KC_Q(c) \
	{ "roll_steer_" #c, "deg/deg", "roll steer " #c " (+ in per deg of roll)", QTY_GEO, KS_##c, \
	  QK_ROLL_STEER, "roll_steer_" #c "_deg_per_deg" }, \
	{ "roll_camber_" #c, "deg/deg", "roll camber " #c " (+ out per deg of roll)", QTY_GEO, \
	  KS_##c, QK_ROLL_CAMBER, "roll_camber_" #c "_deg_per_deg" }, \
	{ "ride_frequency_" #c, "Hz", "ride frequency " #c, QTY_GEO, KS_##c, \
	  QK_RIDE_FREQUENCY, "ride_frequency_" #c "_Hz" }
#define LOAD_Q(c) \
	{ "wheel_load_" #c, "N", "wheel load " #c " at AY (static + change)", QTY_CORNER, KS_##c, QK_WHEEL_LOAD, \
	  "wheel_load_" #c "_N" }
#define FORCE_Q(c) \
	{ "spring_force_" #c, "N", "spring's force " #c " at AY (compression +)", QTY_CORNER, KS_##c, \
	  QK_SPRING_FORCE, "spring_force_" #c "_N" }, \
	{ "max_link_force_" #c, "N", "largest |link force| " #c " at AY", QTY_CORNER, \
	  KS_##c, QK_MAX_LINK_FORCE, "max_link_force_" #c "_N" }
#define LOAD_AX_Q(c) \
	{ "wheel_load_ax_" #c, "N", "wheel load " #c " at AX (static + change)", QTY_LONG, KS_##c, \
	  QK_WHEEL_LOAD_AX, "wheel_load_ax_" #c "_N" }

const struct qty_def qty_table[QTY_COUNT] = {
	{ "roll", "deg", "roll at AY (equilibrium)", QTY_CORNER, -1, QK_ROLL, "roll_deg" },
	{ "pitch", "deg", "pitch at AY (equilibrium)", QTY_CORNER, -1, QK_PITCH, "pitch_deg" },
	{ "heave", "mm", "heave at AY (equilibrium)", QTY_CORNER, -1, QK_HEAVE, "heave_mm" },
	{ "roll_linear", "deg", "roll at AY (linear kinestatics)", QTY_LINEAR, -1, QK_ROLL_LINEAR, "roll_linear_deg" },
	CORNER_Q(FL), CORNER_Q(FR), CORNER_Q(RL), CORNER_Q(RR),
	/* the roll stiffness and the wheel geometry, for the studies beyond the paper's K */
	{ "roll_gradient", "deg/g", "roll gradient (linear, design position)", QTY_ROLL, -1, QK_ROLL_GRADIENT,
	  "roll_gradient_deg_per_g" },
	{ "front_roll_share", "%", "front share of the roll stiffness", QTY_ROLL, -1, QK_FRONT_SHARE,
	  "front_roll_share_pct" },
	{ "rc_height_front", "mm", "roll-centre height, front", QTY_GEO, KS_FRONT, QK_RC_HEIGHT, "rc_height_front_mm" },
	{ "rc_height_rear", "mm", "roll-centre height, rear", QTY_GEO, KS_REAR, QK_RC_HEIGHT, "rc_height_rear_mm" },
	GEO_Q(FL), GEO_Q(FR), GEO_Q(RL), GEO_Q(RR),
	ALIGN_Q(FL), ALIGN_Q(FR), ALIGN_Q(RL), ALIGN_Q(RR),
	{ "roll_stiffness_front", "N m/deg", "roll stiffness, front", QTY_ROLL, KS_FRONT, QK_AXLE_ROLL,
	  "roll_stiffness_front_Nm_per_deg" },
	{ "roll_stiffness_rear", "N m/deg", "roll stiffness, rear", QTY_ROLL, KS_REAR, QK_AXLE_ROLL,
	  "roll_stiffness_rear_Nm_per_deg" },
	LOAD_Q(FL), LOAD_Q(FR), LOAD_Q(RL), LOAD_Q(RR),
	{ "load_transfer_front", "N", "lateral load transfer, front (+ right)", QTY_CORNER,
	  KS_FRONT, QK_LOAD_TRANSFER, "load_transfer_front_N" },
	{ "load_transfer_rear", "N", "lateral load transfer, rear (+ right)", QTY_CORNER,
	  KS_REAR, QK_LOAD_TRANSFER, "load_transfer_rear_N" },
	{ "anti_braking_front", "%", "anti-dive, front (braking)", QTY_GEO, KS_FRONT, QK_ANTI_BRAKING,
	  "anti_braking_front_pct" },
	{ "anti_braking_rear", "%", "anti-lift, rear (braking)", QTY_GEO, KS_REAR, QK_ANTI_BRAKING,
	  "anti_braking_rear_pct" },
	{ "anti_traction_front", "%", "anti-lift, front (traction)", QTY_GEO, KS_FRONT,
	  QK_ANTI_TRACTION, "anti_traction_front_pct" },
	{ "anti_traction_rear", "%", "anti-squat, rear (traction)", QTY_GEO, KS_REAR,
	  QK_ANTI_TRACTION, "anti_traction_rear_pct" },
	KC_Q(FL), KC_Q(FR), KC_Q(RL), KC_Q(RR),
	FORCE_Q(FL), FORCE_Q(FR), FORCE_Q(RL), FORCE_Q(RR),
	/* braking (AX < 0) or traction (AX > 0), as brake and accel solve it */
	{ "pitch_ax", "deg", "pitch at AX (equilibrium, + nose down)", QTY_LONG, -1, QK_PITCH_AX, "pitch_ax_deg" },
	{ "heave_ax", "mm", "heave at AX (equilibrium, + up)", QTY_LONG, -1, QK_HEAVE_AX, "heave_ax_mm" },
	LOAD_AX_Q(FL), LOAD_AX_Q(FR), LOAD_AX_Q(RL), LOAD_AX_Q(RR),
};
const int qty_count = QTY_COUNT;

const char *const qty_names[QTY_COUNT] = {
	"roll", "pitch", "heave", "roll_linear",
	"K_FL", "ratio_FL", "K_FR", "ratio_FR", "K_RL", "ratio_RL", "K_RR", "ratio_RR",
	"roll_gradient", "front_roll_share", "rc_height_front", "rc_height_rear",
#define GEO_N(c) "camber_gain_" #c, "bump_steer_" #c, "caster_" #c, "kpi_" #c, "scrub_" #c
	GEO_N(FL), GEO_N(FR), GEO_N(RL), GEO_N(RR),
#undef GEO_N
#define ALIGN_N(c) "camber_" #c, "toe_" #c
	ALIGN_N(FL), ALIGN_N(FR), ALIGN_N(RL), ALIGN_N(RR),
#undef ALIGN_N
	"roll_stiffness_front", "roll_stiffness_rear",
	"wheel_load_FL", "wheel_load_FR", "wheel_load_RL", "wheel_load_RR",
	"load_transfer_front", "load_transfer_rear",
	"anti_braking_front", "anti_braking_rear", "anti_traction_front", "anti_traction_rear",
#define KC_N(c) "roll_steer_" #c, "roll_camber_" #c, "ride_frequency_" #c
	KC_N(FL), KC_N(FR), KC_N(RL), KC_N(RR),
#undef KC_N
#define FORCE_N(c) "spring_force_" #c, "max_link_force_" #c
	FORCE_N(FL), FORCE_N(FR), FORCE_N(RL), FORCE_N(RR),
#undef FORCE_N
	"pitch_ax", "heave_ax", "wheel_load_ax_FL", "wheel_load_ax_FR", "wheel_load_ax_RL", "wheel_load_ax_RR",
};

int qty_find(const char *name)
{
	for (int i = 0; name && i < qty_count; i++)
		if (!strcmp(qty_table[i].name, name))
			return i;
	return -1;
}

enum ks_status qty_eval(const struct vehicle *v, const struct qty_case *c, const int *idx, int n, double *out,
		struct cornering *work, struct ks_err *err)
{
	int need[QTY_NSOURCES] = { 0 }, need_loads = 0, need_anti = 0, need_ride = 0, need_lf[KS_NCORNERS] = { 0 };
	struct lf_case lf[KS_NCORNERS];
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	struct geo_vehicle geo;
	struct anti anti;
	struct ride ride;
	struct roll_stiffness rs;
	struct wheel_loads wl;
	struct cornering *corn = work;
	double pitch_ax = NAN, heave_ax = NAN, load_ax[KS_NCORNERS];
	enum ks_status st = KS_OK;

	for (int i = 0; i < n; i++) {
		if (idx[i] < 0 || idx[i] >= qty_count)
			return ks_fail(err, KS_EINPUT, "no such quantity (%d)", idx[i]);
		need[qty_table[idx[i]].source] = 1;
		need_loads |= qty_table[idx[i]].kind == QK_WHEEL_LOAD || qty_table[idx[i]].kind == QK_LOAD_TRANSFER;
		need_anti |= qty_table[idx[i]].kind == QK_ANTI_BRAKING || qty_table[idx[i]].kind == QK_ANTI_TRACTION;
		need_ride |= qty_table[idx[i]].kind == QK_RIDE_FREQUENCY;
		if (qty_table[idx[i]].kind == QK_SPRING_FORCE || qty_table[idx[i]].kind == QK_MAX_LINK_FORCE)
			need_lf[qty_table[idx[i]].corner] = 1;
	}
	if ((need[QTY_KIN] || need[QTY_LINEAR]) &&
	    ((st = veh_config_rest(v, &cfg, err)) || (st = veh_kinematics(v, &cfg, &k, err))))
		return st;
	if (need[QTY_LINEAR]) {
		screw6 w;
		veh_cornering_wrench(v, c->ay, w);
		if ((st = veh_kinestatic(&k, w, &ks, err)))
			return st;
	}
	if (need[QTY_GEO] && (st = geo_vehicle_rest(v, &geo, err)))
		return st;
	if ((need_anti && (st = anti_vehicle(v, &geo, &anti, err))) || (need_ride && (st = ride_vehicle(v, &geo, &ride, err))))
		return st;
	if (need[QTY_ROLL] && (st = roll_stiffness(v, &rs, err)))
		return st;
	if ((need[QTY_CORNER] || need[QTY_LONG]) && !corn && !(corn = malloc(sizeof *corn)))
		return ks_fail(err, KS_ENOMEM, "out of memory");
	if (need[QTY_LONG]) {
		/* the load case of brake and accel (AY = 0, the vehicle's own bias,
		 * drive, brakes and gravity), solved first: its figures are kept
		 * and the buffer serves the cornering after it */
		struct load_case lc;
		struct wheel_loads wx;
		corn_load_case(v, 0.0, c->ax, c->model, &lc);
		st = corn_solve_lc(v, &lc, CORN_MAXITER, corn, err);
		if (!st && !corn->converged)
			st = ks_fail(err, KS_ENOCONV, "did not converge in %d iterations", corn->iterations);
		if (!st && !(st = wload_fill(v, corn->fz, &wx, err))) {
			pitch_ax = corn->final.pitch * DEG_OF_RAD;
			heave_ax = corn->final.heave;
			memcpy(load_ax, wx.load_N, sizeof load_ax);
		}
		if (st) {
			ks_err_prefix(err, "the equilibrium at AX = %g m/s^2", c->ax);
			if (corn != work)
				free(corn);
			return st;
		}
	}
	if (need[QTY_CORNER]) {
		st = corn_solve(v, c->ay, c->model, corn, err);
		if (!st && !corn->converged)
			st = ks_fail(err, KS_ENOCONV, "the cornering did not converge in %d iterations", corn->iterations);
		if (!st && need_loads)
			st = wload_fill(v, corn->fz, &wl, err);
		/* the corner's parts in the equilibrium, as `forces` after `corner` */
		for (int i = 0; !st && i < KS_NCORNERS; i++)
			if (need_lf[i] && (st = lf_load_case(v, corn, i, &lf[i], err)))
				ks_err_prefix(err, "the forces of %s", ks_corner_label(i));
		if (st) {
			if (corn != work)
				free(corn);
			return st;
		}
	}
	for (int i = 0; i < n; i++) {
		const struct qty_def *q = &qty_table[idx[i]];
		int axle_q = q->kind == QK_RC_HEIGHT || q->kind == QK_ANTI_BRAKING || q->kind == QK_ANTI_TRACTION;
		const struct geo_corner *g = q->source == QTY_GEO && !axle_q ? &geo.c[q->corner] : NULL;
		const struct geo_axle *ga = q->source == QTY_GEO && !axle_q ? &geo.axle[ks_axle_of(q->corner)] : NULL;
		double x = NAN;
		switch (q->kind) {
		case QK_ROLL: x = corn->final.roll * DEG_OF_RAD; break;
		case QK_PITCH: x = corn->final.pitch * DEG_OF_RAD; break;
		case QK_HEAVE: x = corn->final.heave; break;
		case QK_ROLL_LINEAR: x = ks.Dr[3] * DEG_OF_RAD; break;
		case QK_K: x = k.c[q->corner].K; break;
		case QK_RATIO: x = k.c[q->corner].ratio; break;
		case QK_CAMBER_GAIN: x = g->camber_gain * DEG_OF_RAD; break;
		case QK_BUMP_STEER: x = g->bump_steer * DEG_OF_RAD; break;
		case QK_CASTER: x = g->caster * DEG_OF_RAD; break;
		case QK_KPI: x = g->kpi * DEG_OF_RAD; break;
		case QK_SCRUB: x = g->scrub; break;
		case QK_RC_HEIGHT: x = geo.axle[q->corner].rc_height; break;
		case QK_ROLL_GRADIENT: x = rs.gradient_deg_per_g; break;
		case QK_FRONT_SHARE: x = rs.front_share_pct; break;
		case QK_CAMBER: x = g->camber * DEG_OF_RAD; break;
		case QK_TOE: x = g->toe * DEG_OF_RAD; break;
		case QK_AXLE_ROLL: x = rs.axle[q->corner].total_Nm_per_deg; break;
		case QK_WHEEL_LOAD: x = wl.load_N[q->corner]; break;
		case QK_LOAD_TRANSFER: x = wl.transfer_N[q->corner]; break;
		case QK_ANTI_BRAKING: x = anti.axle[q->corner].braking_pct; break;
		case QK_ANTI_TRACTION: x = anti.axle[q->corner].traction_pct; break;
		case QK_ROLL_STEER: x = ga->roll_steer[ks_is_right(q->corner)]; break;
		case QK_ROLL_CAMBER: x = ga->roll_camber[ks_is_right(q->corner)]; break;
		case QK_RIDE_FREQUENCY: x = ride.c[q->corner].frequency; break;
		case QK_SPRING_FORCE: x = lf[q->corner].f.spring; break;
		case QK_PITCH_AX: x = pitch_ax; break;
		case QK_HEAVE_AX: x = heave_ax; break;
		case QK_WHEEL_LOAD_AX: x = load_ax[q->corner]; break;
		case QK_MAX_LINK_FORCE:
			for (int j = 0; j < lf[q->corner].f.nlinks; j++)
				if (lf[q->corner].f.two_force[j])
					x = isnan(x) ? fabs(lf[q->corner].f.force[j]) : fmax(x, fabs(lf[q->corner].f.force[j]));
			if (isnan(x)) {
				if (corn != work)
					free(corn);
				return ks_fail(err, KS_EINPUT, "%s: the %s has no two-force link (joints at the body hold its "
					"carrier: forces gives their loads)", q->name, ks_corner_label(q->corner));
			}
			break;
		}
		if (!isfinite(x)) {
			if (corn != work)
				free(corn);
			return ks_fail(err, KS_ESINGULAR, "%s: not a finite number", q->name);
		}
		out[i] = x;
	}
	if (corn != work)
		free(corn);
	return KS_OK;
}
