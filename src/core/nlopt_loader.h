/* nlopt_loader.h - NLopt, loaded when an optimisation first needs it.
 *
 * The library is opened (dlopen) at the first call, not at every start: a
 * process that optimises nothing, as most batch runs, does not pay for
 * loading it (a fifth of a millisecond; man/guide/speed.md). */
#ifndef KS_NLOPT_LOADER_H
#define KS_NLOPT_LOADER_H

#include "status.h"

#include <nlopt.h>

/* the NLopt routines the optimiser calls, typed by NLopt's own header */
struct nlopt_fns {
	__typeof__(nlopt_create) *create;
	__typeof__(nlopt_destroy) *destroy;
	__typeof__(nlopt_optimize) *optimize;
	__typeof__(nlopt_force_stop) *force_stop;
	__typeof__(nlopt_set_lower_bounds) *set_lower_bounds;
	__typeof__(nlopt_set_upper_bounds) *set_upper_bounds;
	__typeof__(nlopt_set_max_objective) *set_max_objective;
	__typeof__(nlopt_set_min_objective) *set_min_objective;
	__typeof__(nlopt_set_initial_step) *set_initial_step;
	__typeof__(nlopt_set_xtol_abs1) *set_xtol_abs1;
	__typeof__(nlopt_set_ftol_rel) *set_ftol_rel;
	__typeof__(nlopt_set_ftol_abs) *set_ftol_abs;
	__typeof__(nlopt_set_maxeval) *set_maxeval;
	/* the hardpoint synthesis's constraints (synth.c) */
	__typeof__(nlopt_add_inequality_constraint) *add_inequality_constraint;
	__typeof__(nlopt_remove_inequality_constraints) *remove_inequality_constraints;
};

/* NLopt's routines, the library opened at the first call (from any
 * thread, once); NULL, with err naming the library and the reason, if it
 * cannot be opened or lacks one of them */
const struct nlopt_fns *nlopt_fns(struct ks_err *err);

#endif
