/* lua_vehicle.h - the vehicle-file loader (in the sandbox of lua_sandbox.h)
 * and the writer. */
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

/* Write v as a vehicle file that loads back to the identical model. */
int vfile_write(FILE *f, const struct vehicle *v);
/* One corner as vfile_write writes it, `  key = TYPE {` to `  },` (each
 * line indented by two spaces a level): a right corner of its own. */
int vfile_write_corner(FILE *f, const char *key, const struct corner *c);
/* the first line vfile_write writes: a file that starts with it is one
 * save wrote (save_patch.c writes such a file anew) */
#define VFILE_MARKER "-- kinestat vehicle file (written by kinestat save)"

#endif
