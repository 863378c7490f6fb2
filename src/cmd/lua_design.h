/* lua_design.h - the design file of doe FILE.lua. */
#ifndef KS_LUA_DESIGN_H
#define KS_LUA_DESIGN_H

#include "status.h"

/* A design of experiments as a Lua file of data (doe FILE.lua),
 * run in the same sandbox and under the same limits as a vehicle file,
 * without the constructors:
 *   return { factors = { {"front.N3.z", 650, 700, 10}, {"rear.N3.x", -1500, -1400} },
 *            lhs = 20, seed = 1, quantities = {"roll", "K_FL"} }
 * (lhs, seed and quantities optional; a factor's STEP may be left out with
 * lhs).  The words are checked by the command (doe), not here. */
#define DESIGN_MAXFACTORS 16
#define DESIGN_MAXQ 96 /* at least every quantity (cmd_doe.c checks) */
struct design_file {
	int nfactors;
	struct { char coord[96]; double from, to, step; int has_step; } factor[DESIGN_MAXFACTORS];
	long lhs;                 /* 0: full factorial */
	double seed;              /* -1: not given */
	int nq;
	char quantity[DESIGN_MAXQ][32];
};
enum ks_status design_file_load(const char *path, struct design_file *out, struct ks_err *err);

#endif
