/* output.c - what every front end prints, in one place: a command's
 * record (a table or one line of JSON), errors, the clock, and the pace of
 * progress reports. */
#include "frontend.h"
#include "render.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

double fe_start_ms;
void (*fe_error_hook)(const char *msg);

double fe_now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

void fe_print(const struct rec *r, int json)
{
	char *s = json ? rec_to_json(r) : rec_to_table(r);
	fputs(s, stdout);
	if (json)
		fputc('\n', stdout);
	fflush(stdout);
	free(s);
}

void fe_error_msg(const char *msg)
{
	fprintf(stderr, "kinestat: %s\n", msg);
	fflush(stderr);
	if (fe_error_hook)
		fe_error_hook(msg);
}

void fe_error(const struct ks_err *err)
{
	fe_error_msg(err->msg);
}

/* a run shows its progress once it has taken this long, then this often */
#define PROGRESS_AFTER_MS 300
#define PROGRESS_EVERY_MS 50

void fe_progress_paced(double fraction, const char *what, void (*show)(double fraction, const char *what))
{
	static double next;
	static int running, shown;
	double t = fe_now_ms();
	if (!what) { /* the end */
		if (shown)
			show(1.0, "done");
		running = shown = 0;
		return;
	}
	if (!running) {
		running = 1;
		next = t + PROGRESS_AFTER_MS;
	}
	if (t >= next) {
		show(fraction, what);
		next = t + PROGRESS_EVERY_MS;
		shown = 1;
	}
}
