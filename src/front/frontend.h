/* frontend.h - what the front ends (batch, REPL, dashboard, Lua) share. */
#ifndef KS_FRONTEND_H
#define KS_FRONTEND_H

#include "clock.h"
#include "commands.h"

#define KS_VERSION "0.1.0"

struct options {
	int json;          /* --json: one JSON document per command */
	int plain;         /* --plain: no dashboard even in a terminal */
	const char *vehicle;
};

/* output.c: print a command's record to stdout as a table or as one line of JSON;
 * -1 if standard output cannot be written (said on stderr, once).  A warning
 * of the record (a string member whose key ends in "warning": not converged,
 * a wheel lifts off) is also said on stderr. */
int fe_print(const struct rec *r, int json);
/* standard output failed (the exit status is 1) */
extern int fe_output_failed;
/* flush standard output; -1 (said once) if it cannot be written */
int fe_output_check(void);
/* Print an error on stderr: "kinestat: message". */
void fe_error(const struct ks_err *err);
void fe_error_msg(const char *msg);
/* Set by the dashboard: errors go to its message line (and only a
 * traceback after the first line to standard error, the output panel). */
extern void (*fe_error_hook)(const char *msg);

/* a test hook's value: the environment variable name as a number >= 0,
 * else -1 (unset, empty or not a number) */
long fe_test_env(const char *name);
/* A command's progress (session_progress) at the pace a person can read:
 * shown through show() once a run has taken 0.3 s, then every 0.05 s; the
 * end (what NULL) shows "done" if anything was shown.  For the tests
 * (man/guide/contributing.md, the tests' hooks), from the environment:
 * KINESTAT_TEST_PROGRESS_MS=N shows it after N ms and then every N ms (0:
 * at every poll); KINESTAT_TEST_STOP_AT=K stops the process (SIGSTOP) at
 * the K-th report of a run, once it is shown, for the test to look at the
 * screen and resume it (SIGCONT); once in the process.  (main reads one
 * more: KINESTAT_TEST_LOAD_MS=N, the vehicle and design files' wall-clock
 * limit in ms, 0 for none: sandbox_set_time_limit.) */
void fe_progress_paced(double fraction, const char *what, void (*show)(double fraction, const char *what));
/* A session's progress hook: fe_progress_paced on one line of stderr,
 * "what NN%" redrawn in place, cleared at the end (a terminal's stderr:
 * batch mode and the plain line mode). */
void fe_progress_stderr(struct session *s, double fraction, const char *what);
/* when main() started (ks_now_ms), for the start-up figure */
extern double fe_start_ms;

/* The interactive workbench (repl.c); returns the exit status. */
int repl_main(struct session *s, const struct options *o);

/* The Lua scripting state (lua_api.c). */
int  lapi_init(struct session *s);
/* --json: the values of Lua lines and print's text as lines of JSON (before
 * the first Lua runs) */
void lapi_json(int on);
void lapi_close(void);
/* Run a study: kinestat -s SCRIPT.lua ARGS; returns 0 or 1 (error printed). */
int  lapi_run_file(const char *path, int argc, char **argv);
/* The REPL's Lua line: 0 ran, 1 error (printed), 2 incomplete chunk. */
int  lapi_run_line(const char *chunk);
/* The input ended inside the unfinished chunk (lapi_run_line gave 2): say
 * so, with Lua's message (which line is missing what). */
void lapi_incomplete(const char *chunk);
/* From a SIGINT handler: stop the running Lua chunk (lua.c's laction);
 * does nothing when no Lua code runs. */
void lapi_interrupt(void);

#endif
