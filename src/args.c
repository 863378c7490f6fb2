/* args.c - argument parsing shared by the commands: numbers and load
 * models, with messages that name the command and what is accepted. */
#include "commands.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum ks_status arg_number(const char *cmd, const char *what, const char *word, double *out, struct ks_err *err)
{
	char *end;
	double x;
	if (!word || !*word)
		return ks_fail(err, KS_EINPUT, "%s: %s is missing", cmd, what);
	x = strtod(word, &end);
	if (*end || end == word || !isfinite(x))
		return ks_fail(err, KS_EINPUT, "%s: %s must be a finite number, not '%s'", cmd, what, word);
	*out = x;
	return KS_OK;
}

enum ks_status arg_model(const char *cmd, const char *word, enum load_model *out, struct ks_err *err)
{
	for (int k = 0; k < LOAD_NMODELS; k++)
		if (!strcmp(word, corn_model_names[k])) {
			*out = (enum load_model)k;
			return KS_OK;
		}
	return ks_fail(err, KS_EINPUT, "%s: unknown model '%s' (accepted: paper, linkage)", cmd, word);
}
