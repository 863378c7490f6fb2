/* quantities.c - the scalar results of a vehicle (see quantities.h). */
#include "quantities.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEG_OF_RAD (180.0 / M_PI)

#define CORNER_Q(c) \
	{ "K_" #c, "N/mm", "K, wheel rate " #c, QTY_KIN, KS_##c }, \
	{ "ratio_" #c, NULL, "motion ratio " #c, QTY_KIN, KS_##c }

const struct qty_def qty_table[] = {
	{ "roll", "deg", "roll at AY (equilibrium)", QTY_CORNER, -1 },
	{ "pitch", "deg", "pitch at AY (equilibrium)", QTY_CORNER, -1 },
	{ "heave", "mm", "heave at AY (equilibrium)", QTY_CORNER, -1 },
	{ "roll_linear", "deg", "roll at AY (linear kinestatics)", QTY_LINEAR, -1 },
	CORNER_Q(FL), CORNER_Q(FR), CORNER_Q(RL), CORNER_Q(RR),
};
const int qty_count = (int)(sizeof qty_table / sizeof qty_table[0]);

const char *const qty_names[] = {
	"roll", "pitch", "heave", "roll_linear",
	"K_FL", "ratio_FL", "K_FR", "ratio_FR", "K_RL", "ratio_RL", "K_RR", "ratio_RR",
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
	int need[3] = { 0, 0, 0 };
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	struct cornering *corn = work;
	enum ks_status st = KS_OK;

	for (int i = 0; i < n; i++) {
		if (idx[i] < 0 || idx[i] >= qty_count)
			return ks_fail(err, KS_EINPUT, "no such quantity (%d)", idx[i]);
		need[qty_table[idx[i]].source] = 1;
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
	if (need[QTY_CORNER]) {
		if (!corn && !(corn = malloc(sizeof *corn)))
			return ks_fail(err, KS_ENOMEM, "out of memory");
		st = corn_solve(v, c->ay, c->model, corn, err);
		if (!st && !corn->converged)
			st = ks_fail(err, KS_ENOCONV, "the cornering did not converge in %d iterations", corn->iterations);
		if (st) {
			if (corn != work)
				free(corn);
			return st;
		}
	}
	for (int i = 0; i < n; i++) {
		const struct qty_def *q = &qty_table[idx[i]];
		double x = NAN;
		if (!strcmp(q->name, "roll"))
			x = corn->final.roll * DEG_OF_RAD;
		else if (!strcmp(q->name, "pitch"))
			x = corn->final.pitch * DEG_OF_RAD;
		else if (!strcmp(q->name, "heave"))
			x = corn->final.heave;
		else if (!strcmp(q->name, "roll_linear"))
			x = ks.Dr[3] * DEG_OF_RAD;
		else if (q->name[0] == 'K')
			x = k.c[q->corner].K;
		else
			x = k.c[q->corner].ratio;
		out[i] = x;
	}
	if (corn != work)
		free(corn);
	return KS_OK;
}
