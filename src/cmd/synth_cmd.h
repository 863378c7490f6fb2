/* synth_cmd.h - opt points=... targets=... (cmd_synth.c) and its chart,
 * plot opt (plot_opt.c). */
#ifndef KS_SYNTH_CMD_H
#define KS_SYNTH_CMD_H

#include "commands.h"

/* the optimiser's monitor of both forms of opt (cmd_synth.c): every poll
 * goes to the front end, after the command's words; a Ctrl-C stops the run */
struct opt_poll_ctx {
	struct session *s;
	const char *cmd;   /* "opt strut front objective=roll" */
};
int opt_poll_session(void *ctx, double fraction, const char *what);

/* the synthesis form of opt */
enum ks_status cmd_opt_synth(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err);
/* keep a copy of the record r for plot opt (the last one's replaced) */
void synth_keep_record(struct session *s, const struct rec *r);
/* plot opt's chart record: each target's curve before and after (with
 * the target) against the range of the last opt points=... */
enum ks_status chart_opt(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err);

#endif
