/* vocab.c - the value sets of the command table's words (commands.c), for
 * the commands that switch on them; the model's own names are in names.c. */
#include "commands.h"

const char *const ks_show_topics[SHOW_NTOPICS] = { "hardpoints", "corners", "vehicle", "result",
	"iterations" };
const char *const ks_chart_names[CH_NKINDS] = { "roll", "springs", "cg", "gradient", "geometry", "sweep" };
const char *const ks_objective_names[OBJ_N] = { "K", "roll" };
const char *const ks_opt_axle_names[KS_NAXLES + 1] = { "front", "rear", "both" };
const char *const ks_spring_settings[SPRING_NSETTINGS] = { "off", "on" };
const char *const ks_plot_dests[DEST_N] = { "window", "terminal" };
/* issue 14 */
const char *const ks_explain_topics[EXPLAIN_NTOPICS] = { "analyze", "corner", "opt" };
const char *const ks_plot_views[4] = { "3d", "front", "side", "top" };
const char *const ks_geometry_command = "geometry";
