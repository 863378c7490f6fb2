/* output.c - what every front end prints, in one place: a command's
 * record (a table or one line of JSON), errors, and the pace of
 * progress reports. */
#include "frontend.h"
#include "render.h"
#include "sbuf.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double fe_start_ms;
void (*fe_error_hook)(const char *msg);
int fe_output_failed;

/* standard output could not be written (a full disk, a closed descriptor):
 * said once, and the exit status is 1 */
int fe_output_check(void)
{
	if (fflush(stdout) == 0 && !ferror(stdout))
		return 0;
	if (!fe_output_failed) {
		char m[160];
		snprintf(m, sizeof m, "cannot write to standard output%s%s", errno ? ": " : " (a write failed)",
			errno ? strerror(errno) : "");
		fe_output_failed = 1;
		fe_error_msg(m);
	}
	return -1;
}

/* the record's warnings, on stderr (after its output) */
static void print_warnings(const struct rec *r)
{
	static const char suffix[] = "warning";
	for (const struct rec *c = r && r->type == REC_OBJ ? r->first : NULL; c; c = c->next) {
		size_t n = c->key ? strlen(c->key) : 0;
		struct sbuf b = { 0 };
		char *m;
		if (c->type != REC_STR || n < sizeof suffix - 1 || strcmp(c->key + n - (sizeof suffix - 1), suffix))
			continue;
		sb_put_visible(&b, c->str, 0);
		m = sb_take(&b);
		fprintf(stderr, "kinestat: warning: %s\n", m);
		free(m);
	}
	fflush(stderr);
}

int fe_print(const struct rec *r, int json)
{
	char *s = json ? rec_to_json(r) : rec_to_table(r);
	int st;
	errno = 0;
	fputs(s, stdout);
	if (json)
		fputc('\n', stdout);
	free(s);
	st = fe_output_check();
	print_warnings(r);
	return st;
}

/* messages may carry what a file or a script said: control characters are
 * escaped (sb_put_visible), so that none reaches the terminal */
void fe_error_msg(const char *msg)
{
	struct sbuf b = { 0 };
	char *m;
	sb_put_visible(&b, msg ? msg : "(no message)", SB_KEEP_LINES);
	m = sb_take(&b);
	if (fe_error_hook) {
		/* the dashboard: the message line says it; each error once, so the
		 * output panel gets only what follows its first line (a traceback) */
		const char *nl = strchr(m, '\n');
		fe_error_hook(m);
		if (nl && nl[1])
			fprintf(stderr, "%s\n", nl + 1);
	} else {
		fprintf(stderr, "kinestat: %s\n", m);
	}
	fflush(stderr);
	free(m);
}

void fe_error(const struct ks_err *err)
{
	fe_error_msg(err->msg);
}

/* a run shows its progress once it has taken this long, then this often */
#define PROGRESS_AFTER_MS 300
#define PROGRESS_EVERY_MS 50

long fe_test_env(const char *name)
{
	const char *v = getenv(name);
	char *end;
	long n;
	if (!v || !*v)
		return -1;
	errno = 0;
	n = strtol(v, &end, 10);
	return *end || errno || n < 0 ? -1 : n;
}

void fe_progress_paced(double fraction, const char *what, void (*show)(double fraction, const char *what))
{
	static double next, after = -1, every;
	static int running, shown;
	static long reports, stop_at = -1;
	double t = ks_now_ms();
	if (after < 0) { /* the tests' hooks (frontend.h) */
		long ms = fe_test_env("KINESTAT_TEST_PROGRESS_MS");
		after = ms >= 0 ? (double)ms : PROGRESS_AFTER_MS;
		every = ms >= 0 ? (double)ms : PROGRESS_EVERY_MS;
		stop_at = fe_test_env("KINESTAT_TEST_STOP_AT");
	}
	if (!what) { /* the end */
		if (shown)
			show(1.0, "done");
		running = shown = 0;
		reports = 0;
		return;
	}
	if (!running) {
		running = 1;
		next = t + after;
	}
	if (t >= next) {
		show(fraction, what);
		next = t + every;
		shown = 1;
	}
	if (++reports == stop_at) { /* once: the test looks, then resumes the process */
		stop_at = -1;
		raise(SIGSTOP);
	}
}

static void show_stderr(double fraction, const char *what)
{
	if (fraction >= 0)
		fprintf(stderr, "\r%s %3.0f%%\033[K", what ? what : "", 100 * fraction);
	else
		fprintf(stderr, "\r%s\033[K", what ? what : "");
	fputs(fraction >= 1 ? "\r\033[K" : "", stderr);
	fflush(stderr);
}

void fe_progress_stderr(struct session *s, double fraction, const char *what)
{
	(void)s;
	fe_progress_paced(fraction, what, show_stderr);
}
