/* save_patch.h - `save` over a vehicle file written by hand.
 *
 * A file that `save` wrote (its first line says so), an empty one or a new
 * one is written anew.  A vehicle file a person wrote keeps its comments,
 * layout and order: the numbers that differ from the model (hardpoints
 * written as NAME = {x, y, z}, spring, tyre_rate, bushing, spring_off,
 * mass, cg, the parts' points and rates) are rewritten in place; a part
 * added (an anti-roll bar, a tyre rate, bushings) is written into its
 * corner's table, in the table's own indentation, before its strut_box or
 * after its last entry (a last entry the file writes without ',' stays
 * the last without one); a part taken away is taken out with its ',' and
 * the comment lines that are its own; a right corner that no longer
 * mirrors the left, in a file that gives only the axle, is written in as a
 * corner of its own (FR = TYPE { ... }, as vfile_write writes it, in the
 * file's indentation) after the axle's entry, and taken out again when it
 * mirrors the left once more; every other byte stays.  The file so
 * changed must load to the model exactly; otherwise (a change the file has
 * no place for, numbers computed by expressions, a corner's table made by a
 * variable, a function or a loop, a file that is no vehicle file) the save
 * is refused, naming what could not be written and where, unless forced. */
#ifndef KS_SAVE_PATCH_H
#define KS_SAVE_PATCH_H

#include "vehicle.h"

/* The text to write over file, or *text NULL when the model is to be
 * written anew (vfile_write); *rewritten: the numbers changed in place,
 * *parts: the entries written in, rewritten whole or taken out.
 * Fails (KS_EINPUT, the message naming the file and what) when the file
 * would lose what a person wrote; force: never.  forcing: the words that
 * force it ("save FILE force"), for that message. */
enum ks_status save_plan(const char *file, const struct vehicle *now, int force, const char *forcing, char **text,
		int *rewritten, int *parts, struct ks_err *err);

#endif
