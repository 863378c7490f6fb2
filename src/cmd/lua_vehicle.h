/* lua_vehicle.h - the sandboxed vehicle-file loader and the writer. */
#ifndef KS_LUA_VEHICLE_H
#define KS_LUA_VEHICLE_H

#include "status.h"
#include "vehicle.h"

#include <stdio.h>

/* Load a vehicle file (Lua, see lua/vehicle.lua) in a sandbox without os,
 * io, require, load, loadfile, dofile and debug, under an instruction, a
 * time and a memory limit.  On failure *out is untouched and err names the file, line,
 * corner and hardpoint. */
enum ks_status vfile_load(const char *path, struct vehicle *out, struct ks_err *err);
/* The same for the text of a vehicle file, len bytes (any bytes), named
 * name in the messages as a file would be: what the fuzz target feeds. */
enum ks_status vfile_load_text(const char *name, const char *text, size_t len, struct vehicle *out,
		struct ks_err *err);

/* luaL_loadfilex(L, path, mode) for a study or a script (run, -s): the
 * file read as vfile_load reads one (sb_open_read: a FIFO, a device or a
 * directory is refused at once, /dev/stdin read), at most 256 MiB; a
 * failure pushes "cannot open PATH: why" and returns LUA_ERRFILE. */
struct lua_State;
int vfile_loadfile(struct lua_State *L, const char *path, const char *mode);

/* From a SIGINT handler: stop the vehicle file that is loading (the load
 * fails with "interrupted"); nothing when none is. */
void vfile_interrupt(void);

/* issue 13: a design of experiments as a Lua file of data (doe FILE.lua),
 * run in the same sandbox and under the same limits as a vehicle file,
 * without the constructors:
 *   return { factors = { {"front.N3.z", 650, 700, 10}, {"rear.N3.x", -1500, -1400} },
 *            lhs = 20, seed = 1, quantities = {"roll", "K_FL"} }
 * (lhs, seed and quantities optional; a factor's STEP may be left out with
 * lhs).  The words are checked by the command (doe), not here. */
#define DESIGN_MAXFACTORS 16
#define DESIGN_MAXQ 64 /* at least every quantity (cmd_study.c checks) */
struct design_file {
	int nfactors;
	struct { char coord[96]; double from, to, step; int has_step; } factor[DESIGN_MAXFACTORS];
	long lhs;                 /* 0: full factorial */
	double seed;              /* -1: not given */
	int nq;
	char quantity[DESIGN_MAXQ][32];
};
enum ks_status vfile_load_design(const char *path, struct design_file *out, struct ks_err *err);

/* Write v as a vehicle file that loads back to the identical model. */
int vfile_write(FILE *f, const struct vehicle *v);
/* the first line vfile_write writes: a file that starts with it is one
 * save wrote (save_patch.c writes such a file anew) */
#define VFILE_MARKER "-- kinestat vehicle file (written by kinestat save)"

#endif
