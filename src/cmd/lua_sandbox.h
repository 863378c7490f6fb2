/* lua_sandbox.h - the sandbox that vehicle files (lua_vehicle.h) and
 * design files (lua_design.h) run in: a Lua state with the base, math,
 * string and table functions a file of data needs (no os, io, require,
 * load, loadfile, dofile, debug, pattern matching or table.move; pcall
 * cannot catch a limit, setmetatable sets no finalizer), under an
 * instruction, a time (wall clock) and a memory limit, which the sandbox's
 * own library functions charge for their loops and bytes too. */
#ifndef KS_LUA_SANDBOX_H
#define KS_LUA_SANDBOX_H

#include "status.h"

#include <stddef.h>

struct lua_State;

#define SANDBOX_MEM_LIMIT (64u << 20)      /* bytes a file may allocate */
#define SANDBOX_FILE_MAX SANDBOX_MEM_LIMIT /* bytes of a vehicle or design file's text */

/* a state's limits and what it has used of them */
struct sandbox_budget {
	size_t used;
	long insns;      /* instructions, and the steps of library loops */
	long clock_at;   /* insns when the clock was last read */
	long polls;      /* the clock's readings (the test hook's polls, session.h) */
	double deadline; /* ks_now_ms */
	int denied;      /* an allocation was refused */
	int tripped;     /* a limit was hit: no pcall of the file may catch it */
	const char *what; /* "vehicle file" or "design file", for the messages (NULL: a vehicle file) */
};

/* A state under the budget b (zeroed by the caller) with the libraries the
 * sandbox copies from (utf8: the vocabulary's, not the file's), its stack
 * empty; NULL if out of memory. */
struct lua_State *sandbox_new(struct sandbox_budget *b, int utf8);
/* The text (len bytes) of the file at path run in the sandbox with the
 * table at index vocab as its constructors (what: "vehicle file", "design
 * file"); its value on top.  0, or the status with err set (the message
 * names the file).  Ctrl-C (vfile_interrupt) stops it until sandbox_close. */
enum ks_status sandbox_run(struct lua_State *L, struct sandbox_budget *b, const char *path, const char *text,
		size_t len, int vocab, const char *what, struct ks_err *err);
/* The wall-clock limit of every later sandbox_run, in ms (3000 unless set;
 * 0: none, the instruction and memory limits alone).  The tests' hook
 * KINESTAT_TEST_LOAD_MS sets it, so that a test of the memory or the
 * instruction limit cannot meet the clock first on a slow or loaded machine,
 * and a test of the clock can make it short. */
void sandbox_set_time_limit(long ms);
/* the end of a state of sandbox_new */
void sandbox_close(struct lua_State *L);
/* The text of the file a user named, at most max bytes, or NULL with err
 * set ("PATH: cannot open the WHAT: why"); never waits on a FIFO
 * (sb_open_read). */
char *sandbox_file_text(const char *path, size_t max, const char *what, size_t *len, struct ks_err *err);
/* The message m past its source "SRC:" (the path, or Lua's "..." and the
 * path's end when the path is longer than a chunk's name may be), or NULL
 * when m does not start with it. */
char *sandbox_past_source(char *m, const char *path);

/* luaL_loadfilex(L, path, mode) for a study or a script (run, -s): the
 * file read as vfile_load reads one (sb_open_read: a FIFO, a device or a
 * directory is refused at once, /dev/stdin read), at most 256 MiB; a
 * failure pushes "cannot open PATH: why" and returns LUA_ERRFILE. */
int vfile_loadfile(struct lua_State *L, const char *path, const char *mode);

/* From a SIGINT handler: stop the vehicle or design file that is loading
 * (the load fails with "interrupted"); nothing when none is. */
void vfile_interrupt(void);

#endif
