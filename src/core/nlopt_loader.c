/* nlopt_loader.c - NLopt, opened at the first optimisation (nlopt_loader.h). */
#include "nlopt_loader.h"

#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

/* the library's name as the dynamic linker knows it (its SONAME, which the
 * Makefile reads from the installed libnlopt.so) */
#ifndef KS_NLOPT_SONAME
#define KS_NLOPT_SONAME "libnlopt.so.0"
#endif

static struct nlopt_fns fns;
static int loaded;
static char why[400];
static pthread_once_t once = PTHREAD_ONCE_INIT;

/* dlsym's object pointer into a function pointer (as POSIX has it) */
static int sym(void *lib, const char *name, void *fn, size_t size)
{
	void *p = dlsym(lib, name);
	if (!p) {
		snprintf(why, sizeof why, "NLopt (%s) has no %s: a version older than 2.4?", KS_NLOPT_SONAME, name);
		return -1;
	}
	memcpy(fn, &p, size);
	return 0;
}

#define SYM(field) sym(lib, "nlopt_" #field, &fns.field, sizeof fns.field)

static void load(void)
{
	void *lib = dlopen(KS_NLOPT_SONAME, RTLD_NOW | RTLD_LOCAL);
	if (!lib) {
		const char *e = dlerror();
		snprintf(why, sizeof why, "NLopt cannot be loaded: %s (install libnlopt0, or run make deps)",
			e ? e : KS_NLOPT_SONAME);
		return;
	}
	if (SYM(create) || SYM(destroy) || SYM(optimize) || SYM(force_stop) || SYM(set_lower_bounds) ||
			SYM(set_upper_bounds) || SYM(set_max_objective) || SYM(set_min_objective) ||
			SYM(set_initial_step) || SYM(set_xtol_abs1) || SYM(set_ftol_rel) || SYM(set_ftol_abs) ||
			SYM(set_maxeval) || SYM(add_inequality_constraint) || SYM(remove_inequality_constraints)) {
		dlclose(lib);
		return;
	}
	loaded = 1; /* (the library stays open: its routines are called until the end) */
}

const struct nlopt_fns *nlopt_fns(struct ks_err *err)
{
	pthread_once(&once, load);
	if (!loaded) {
		ks_fail(err, KS_EIO, "%s", why);
		return NULL;
	}
	return &fns;
}
