/* repl.c - the workbench's command line: commands, and Lua for any line
 * that is not a command.  (Plain line mode; the readline and dashboard
 * front end replaces the reading loop in a terminal.) */
#include "frontend.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int repl_main(struct session *s, const struct options *o)
{
	char line[4096];
	int status = 0;
	while (!s->quit && fgets(line, sizeof line, stdin)) {
		struct ks_err err;
		struct rec *r = NULL;
		line[strcspn(line, "\n")] = 0;
		if (!*line)
			continue;
		if (cmd_is_command(line)) {
			if (cmd_exec(s, line, &r, &err)) {
				fe_error(&err);
				status = 1;
			} else {
				fe_print(r, o->json);
			}
			rec_free(r);
		} else {
			lapi_run_line(line);
		}
	}
	return status;
}
