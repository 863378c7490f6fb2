/* names.c - the model's own words (see names.h). */
#include "names.h"

#include <string.h>

const char *const ks_corner_names[KS_NCORNERS] = { "FL", "FR", "RL", "RR" };
const char *const ks_axle_names[KS_NAXLES] = { "front", "rear" };
const char *const ks_target_names[KS_NTARGETS] = { "front", "rear", "FL", "FR", "RL", "RR" };
const char *const ks_load_model_names[KS_NLOAD_MODELS] = { "paper", "linkage" };

int ks_target_corners(int target, int corners[2])
{
	if (target < 0 || target >= KS_NTARGETS)
		return 0;
	if (ks_target_is_axle(target)) {
		corners[0] = ks_corner_at(target, 0);
		corners[1] = ks_corner_at(target, 1);
		return 2;
	}
	corners[0] = target - KS_NAXLES;
	return 1;
}

int ks_target_corner(int target)
{
	int cs[2];
	return ks_target_corners(target, cs) ? cs[0] : 0;
}

const char *ks_corner_label(int corner)
{
	static const char *const label[KS_NCORNERS] = { "front corner FL", "front corner FR", "rear corner RL",
		"rear corner RR" };
	return corner >= 0 && corner < KS_NCORNERS ? label[corner] : "corner ?";
}

const char *const ks_part_names[KS_NPARTS] = { "tyre_rate", "bushing", "bushings", "antiroll_bar.rate",
	"heave_spring.rate", "antiroll_bar.pivot", "antiroll_bar.arm", "antiroll_bar.link", "rocker.rod1",
	"rocker.rod2", "rocker.axis1", "rocker.axis2", "rocker.spring1", "rocker.spring2", "heave_spring.left",
	"heave_spring.right", "ujoint.chassis", "ujoint.link" };

int ks_part_find(const char *name, const char **key)
{
	size_t n = strlen(ks_part_names[KS_PART_BUSHINGS]);
	*key = NULL;
	for (int p = 0; p < KS_NPARTS; p++)
		if (p != KS_PART_BUSHINGS && !strcmp(name, ks_part_names[p]))
			return p;
	if (!strncmp(name, ks_part_names[KS_PART_BUSHINGS], n) && name[n] == '.' && name[n + 1]) {
		*key = name + n + 1;
		return KS_PART_BUSHINGS;
	}
	return -1;
}

const char *ks_part_unit(int part)
{
	return part == KS_PART_BAR_RATE ? "N m/deg" : part >= KS_PART_UJOINT_CHASSIS ? "" :
		ks_part_values(part) == 3 ? "mm" : "N/mm";
}

const char *const ks_drive_names[KS_NDRIVES] = { "rear", "front", "all" };
const char *const ks_brakes_names[KS_NBRAKES] = { "outboard", "inboard" };
