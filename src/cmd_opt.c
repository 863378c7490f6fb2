/* cmd_opt.c - placeholder until the feature lands. */
#include "commands.h"
enum ks_status cmd_opt(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	(void)s; (void)argc; (void)argv; (void)out;
	return ks_fail(err, KS_EINPUT, "opt: not available yet");
}
