/* main.c - options, batch mode (-e, -s) and the start of the workbench. */
#include "datadir.h"
#include "frontend.h"
#include "lua_sandbox.h"
#include "lua_vehicle.h"
#include "render.h"
#include "sbuf.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void usage(FILE *f)
{
	fprintf(f,
		"usage: kinestat [-v VEHICLE | VEHICLE] [-e COMMAND]... [--json] [--plain]\n"
		"       kinestat [-v VEHICLE] -s SCRIPT.lua [ARGS...]\n"
		"\n"
		"The kinestatic analysis of a full vehicle suspension by screw theory\n"
		"(Zhou, Kim & Choi 2020).  Without -e or -s it opens the workbench.\n"
		"\n"
		"  -v, --vehicle FILE  load the vehicle file FILE (a bare FILE does the same)\n"
		"  -e, --execute CMD   run one workbench command (repeatable, in order)\n"
		"  -s, --script FILE   run a Lua study; the words after it are its ARGS\n"
		"      --json          print each command's result as one line of JSON\n"
		"      --plain         line-by-line workbench without the dashboard\n");
	fprintf(f, "      --shard K/N     %s and %s solve the K-th of N contiguous shares\n"
		"                      (and kinestat.shard())\n", ks_commands[KC_MC].name, ks_commands[KC_DOE].name);
	fprintf(f, "      --help          show this help;  --version  show the version\n\n"
		"Commands (%s COMMAND in the workbench, or man kinestat):\n", ks_commands[KC_HELP].name);
	{ /* help's own list, as the table shows it (its first row, "commands", said above) */
		struct rec *r = cmd_list(NULL);
		char *t = rec_to_table(r);
		const char *rows = t ? strchr(t, '\n') : NULL;
		fputs(rows ? rows + 1 : "", f);
		free(t);
		rec_free(r);
	}
}

/* a descriptor 0, 1 or 2 that is closed is opened on /dev/null, read-only:
 * no file the program opens can take its place (and have the output
 * written into it), and writing to it fails as writing to a closed one */
static void keep_std_fds(void)
{
	for (int fd = 0; fd < 3; fd++)
		if (fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
			int n = open("/dev/null", O_RDONLY);
			if (n >= 0 && n != fd) {
				dup2(n, fd);
				close(n);
			}
		}
}

/* Ctrl-C in batch (-e and -s): the session's interrupted flag, which the
 * running command polls (mc, doe and sweep stop and keep their finished
 * rows; the others stop with KS_EINTR), and a running Lua chunk stops with
 * a traceback (lua.c's laction); a second Ctrl-C ends the process */
static volatile sig_atomic_t batch_sigint;

static void batch_on_sigint(int sig)
{
	(void)sig;
	batch_sigint = 1;
	lapi_interrupt();
}

/* on: the handler, the flag and (stderr a terminal) the progress line; off: none */
static void batch_signals(struct session *s, int on)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on ? batch_on_sigint : SIG_DFL;
	sa.sa_flags = on ? SA_RESETHAND : 0;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	s->interrupted = on ? &batch_sigint : NULL;
	s->progress = on && isatty(2) ? fe_progress_stderr : NULL;
}

static int run_study(struct session *s, const char *script, int argc, char **argv)
{
	int st;
	batch_signals(s, 1);
	st = lapi_run_file(script, argc, argv);
	batch_signals(s, 0);
	return st;
}

/* the -e lines in order, until one fails, quit, or Ctrl-C (then 130: the
 * output is what the interrupted line had finished) */
static int run_lines(struct session *s, const char **cmds, int ncmds, int json)
{
	int status = 0, i;
	batch_signals(s, 1);
	for (i = 0; i < ncmds && !status && !s->quit && !batch_sigint; i++) {
		struct ks_err err;
		struct rec *r = NULL;
		/* as in the workbench: a line that is not a command is Lua */
		if (!cmd_is_command(cmds[i])) {
			int lst = lapi_run_line(cmds[i]);
			if (lst == 2)
				fprintf(stderr, "kinestat: -e '%s': the Lua chunk is not complete\n", cmds[i]);
			status = lst != 0;
			continue;
		}
		if (cmd_exec(s, cmds[i], &r, &err)) {
			fe_error(&err);
			status = 1;
		} else if (fe_print(r, json)) {
			status = 1;
		}
		rec_free(r);
	}
	batch_signals(s, 0);
	if (batch_sigint) {
		fprintf(stderr, "kinestat: interrupted (Ctrl-C) in -e '%s'%s\n", cmds[i - 1],
			i < ncmds ? "; the lines after it were not run" : "");
		status = 130;
	}
	return status;
}

static int load_vehicle(struct session *s, const char *path)
{
	struct ks_err err;
	struct rec *r = NULL;
	char *argv[] = { (char *)ks_commands[KC_LOAD].name, (char *)path, NULL };
	if (cmd_execv(s, 2, argv, &r, &err)) {
		fe_error(&err);
		return -1;
	}
	rec_free(r);
	return 0;
}

/* --shard K/N: mc and doe solve the K-th of N contiguous shares (a
 * study split over processes or machines); 1 <= K <= N */
static int parse_shard(const char *w, struct session *s)
{
	char *end;
	long k = strtol(w, &end, 10), n = 0;
	if (end != w && *end == '/') {
		const char *p = end + 1;
		n = strtol(p, &end, 10);
		if (end == p || *end)
			n = 0;
	} else {
		k = 0;
	}
	if (n < 1 || n > 1000000 || k < 1 || k > n) {
		fprintf(stderr, "kinestat: --shard %s: must be K/N with 1 <= K <= N (shard K of N), e.g. --shard 2/4\n", w);
		return -1;
	}
	s->shard_k = (int)k;
	s->shard_n = (int)n;
	return 0;
}

/* Every way out goes through the end of main(), which frees what there is. */
int main(int argc, char **argv)
{
	struct options o = { 0 };
	static struct session s;
	const char **cmds = NULL;
	const char *script = NULL;
	int ncmds = 0, status = 0, sargc = 0, done = 0;
	char **sargv = NULL;

	fe_start_ms = ks_now_ms();
	keep_std_fds();
	session_init(&s);
	{ /* the tests' hook (frontend.h): the files' wall-clock limit */
		long ms = fe_test_env("KINESTAT_TEST_LOAD_MS");
		if (ms >= 0)
			sandbox_set_time_limit(ms);
	}
	cmds = calloc((size_t)argc + 1, sizeof *cmds);
	if (!cmds) {
		fprintf(stderr, "kinestat: out of memory\n");
		status = 1;
		goto out;
	}
	for (int i = 1; i < argc && !done; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			usage(stdout);
			done = 1;
		} else if (!strcmp(a, "--version")) {
			printf("kinestat %s\n", KS_VERSION);
			done = 1;
		} else if (!strcmp(a, "--help-roff")) { /* the man page's command list */
			char *r = cmd_roff();
			fputs(r, stdout);
			free(r);
			done = 1;
		} else if (!strcmp(a, "--json")) {
			o.json = 1;
		} else if (!strcmp(a, "--plain")) {
			o.plain = 1;
		} else if (!strcmp(a, "--shard") && i + 1 < argc) {
			if (parse_shard(argv[++i], &s)) {
				status = 1;
				done = 1;
			}
		} else if ((!strcmp(a, "-v") || !strcmp(a, "--vehicle")) && i + 1 < argc) {
			o.vehicle = argv[++i];
		} else if ((!strcmp(a, "-e") || !strcmp(a, "--execute")) && i + 1 < argc) {
			cmds[ncmds++] = argv[++i];
		} else if ((!strcmp(a, "-s") || !strcmp(a, "--script")) && i + 1 < argc) {
			script = argv[++i];
			sargc = argc - i - 1;
			sargv = argv + i + 1;
			break;
		} else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "kinestat: unknown option '%s' or missing argument\n", a);
			usage(stderr);
			status = 2;
			done = 1;
		} else if (!o.vehicle) {
			o.vehicle = a;
		} else {
			fprintf(stderr, "kinestat: one vehicle at a time ('%s' and '%s')\n", o.vehicle, a);
			status = 2;
			done = 1;
		}
	}
	if (done)
		goto out;
	if (o.vehicle && load_vehicle(&s, o.vehicle)) {
		status = 1;
		goto out;
	}
	lapi_json(o.json);
	if (lapi_init(&s)) {
		fprintf(stderr, "kinestat: cannot start Lua\n");
		status = 1;
		goto out;
	}
	/* the tests' hook (man/guide/contributing.md, the tests' hooks): a run interrupted at a
	 * known step; armed after the vehicle given on the command line has
	 * loaded, where no Ctrl-C is handled yet, for the runs of the -e
	 * lines, the study or the workbench, each under its SIGINT handler */
	session_interrupt_at(fe_test_env("KINESTAT_TEST_INTERRUPT_AT"));
	if (ncmds)
		status = run_lines(&s, cmds, ncmds, o.json);
	/* quit (an -e command) ends the session: no study, no workbench after it */
	if (!status && !s.quit && script) {
		char found[1024]; /* a shipped script or lesson by name (datadir.h) */
		status = run_study(&s, ks_find_file(script, KS_FIND_SCRIPT, found, sizeof found), sargc, sargv);
	}
	if (!status && !s.quit && !ncmds && !script)
		status = repl_main(&s, &o);
out:
	lapi_close();
	session_free(&s);
	free(cmds);
	veh_names_free();
	/* what Lua printed, and the help, count too */
	errno = 0;
	if (fe_output_check())
		status = 1;
	return status;
}
