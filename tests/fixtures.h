/* fixtures.h - what the C tests share: a vehicle file loaded (or the test
 * stops), the design position's kinematics, a text file written, and the
 * round trip of save (vfile_write, then load it back). */
#ifndef KS_FIXTURES_H
#define KS_FIXTURES_H

#include "lua_vehicle.h"

#include <stdio.h>
#include <stdlib.h>

static inline void fixture_load(const char *path, struct vehicle *v)
{
	struct ks_err err;
	if (vfile_load(path, v, &err)) {
		printf("cannot load %s: %s\n", path, err.msg);
		exit(1);
	}
}

static inline void fixture_design_kin(const struct vehicle *v, struct vehicle_kin *k)
{
	struct vehicle_config cfg;
	struct ks_err err;
	veh_config_design(&cfg);
	if (veh_kinematics(v, &cfg, k, &err)) {
		printf("kinematics failed: %s\n", err.msg);
		exit(1);
	}
}

static inline int fixture_write(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	if (!f)
		return -1;
	fputs(text, f);
	return fclose(f);
}

/* v saved to path and loaded back into back: KS_OK, the load's status, or
 * KS_EIO when it could not be written */
static inline enum ks_status fixture_round_trip(const struct vehicle *v, const char *path, struct vehicle *back)
{
	struct ks_err err;
	FILE *f = fopen(path, "w");
	int bad = !f || vfile_write(f, v) != 0;
	if (f && fclose(f))
		bad = 1;
	if (bad)
		return KS_EIO;
	return vfile_load(path, back, &err);
}

#endif
