/* warnings.c - the plausibility warnings in a record (see warnings.h). */
#include "warnings.h"
#include "record.h"

void rec_plausibility(struct rec *parent, const struct vehicle *v, const struct vehicle_kin *k)
{
	struct plausibility p;
	struct vehicle_kin own;
	struct vehicle_config cfg;
	struct ks_err e;
	if (!k && !veh_config_rest(v, &cfg, &e) && !veh_kinematics(v, &cfg, &own, &e))
		k = &own;
	veh_plausibility(v, k, &p);
	if (p.n) {
		struct rec *w = rec_label(rec_arr(parent, "warnings"), "warnings");
		for (int i = 0; i < p.n; i++)
			rec_str(w, NULL, p.msg[i]);
	}
}
