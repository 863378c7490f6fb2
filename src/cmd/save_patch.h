/* save_patch.h - `save` over a vehicle file written by hand.
 *
 * A file that `save` wrote (its first line says so), an empty one or a new
 * one is written anew.  A vehicle file a person wrote keeps its comments,
 * layout and order: the numbers that differ from the model (hardpoints
 * written as NAME = {x, y, z}, spring, tyre_rate, spring_off, mass, cg)
 * are rewritten in place and nothing else, provided the file so changed
 * loads to the model exactly; otherwise (a change the file has no place
 * for, numbers computed by expressions, a file that is no vehicle file)
 * the save is refused, naming what could not be written, unless forced. */
#ifndef KS_SAVE_PATCH_H
#define KS_SAVE_PATCH_H

#include "vehicle.h"

/* The text to write over file, or *text NULL when the model is to be
 * written anew (vfile_write); *rewritten: the numbers changed in place.
 * Fails (KS_EINPUT, the message naming the file and what) when the file
 * would lose what a person wrote; force: never.  forcing: the words that
 * force it ("save FILE force"), for that message. */
enum ks_status save_plan(const char *file, const struct vehicle *now, int force, const char *forcing, char **text,
		int *rewritten, struct ks_err *err);

#endif
