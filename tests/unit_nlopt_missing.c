/* unit_nlopt_missing.c - NLopt not installed: the core and the command
 * layer linked with a loader that looks for a library of another name
 * (build/tests/out/nlopt_missing.o, the Makefile), so that opening it fails as on
 * a machine without libnlopt.  Every optimisation says so, naming the
 * library; the model stays as it was; everything else works. */
#include "check.h"
#include "commands.h"
#include "optimize.h"
#include "session.h"

#include <string.h>

int main(void)
{
	static struct session s;
	struct ks_err err;
	struct rec *r = NULL;

	session_init(&s);
	if (cmd_exec(&s, "load vehicles/zhou2020.lua", &r, &err)) {
		printf("cannot load the paper's vehicle: %s\n", err.msg);
		return 1;
	}
	rec_free(r);
	r = NULL;

	TEST("opt strut front without NLopt: an input/output error naming the library; the model as it was") {
		struct vehicle before = s.model.veh;
		int undo = s.model.nundo;
		CHECK(cmd_exec(&s, "opt strut front apply", &r, &err) == KS_EIO);
		CHECK(r == NULL);
		CHECK(strstr(err.msg, "NLopt cannot be loaded") != NULL);
		CHECK(strstr(err.msg, "libnlopt-missing.so.0") != NULL);
		CHECK(!memcmp(&before, &s.model.veh, sizeof before));
		CHECK(s.model.nundo == undo);
		printf("     %s\n", err.msg);
	}
	TEST("opt strut both objective=roll 3 without NLopt: the same message, asked twice (the loader tries once)") {
		CHECK(cmd_exec(&s, "opt strut both objective=roll 3", &r, &err) == KS_EIO);
		CHECK(strstr(err.msg, "NLopt cannot be loaded") != NULL);
		CHECK(strstr(err.msg, "libnlopt-missing.so.0") != NULL);
	}
	TEST("the rest works without NLopt: corner 3.0 rolls 3.0526 deg, as with NLopt") {
		CHECK(cmd_exec(&s, "corner 3.0", &r, &err) == KS_OK);
		CHECK(s.cornering && s.cornering->converged);
		if (s.cornering)
			CHECK_NEAR(s.cornering->final.roll * 180 / M_PI, 3.0526, 5e-5);
		rec_free(r);
		r = NULL;
	}
	session_free(&s);
	return check_report();
}
