/* cmd_plot.c - placeholder until the feature lands. */
#include "commands.h"
enum ks_status cmd_sweep(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	(void)s; (void)argc; (void)argv; (void)out;
	return ks_fail(err, KS_EINPUT, "sweep: not available yet");
}
enum ks_status cmd_plot(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	(void)s; (void)argc; (void)argv; (void)out;
	return ks_fail(err, KS_EINPUT, "plot: not available yet");
}
enum ks_status cmd_export(struct session *s, int argc, char **argv, struct rec **out, struct ks_err *err)
{
	(void)s; (void)argc; (void)argv; (void)out;
	return ks_fail(err, KS_EINPUT, "export: not available yet");
}
