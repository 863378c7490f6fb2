/* file_replace.h - write a file whole and put it in place, for `save` and
 * `export`.
 *
 * The data goes to a new temporary file (mkstemp) beside the file, which
 * (named .kinestat.XXXXXX, so a name of any length will do) is renamed
 * over it once it is written, flushed and synced: a failure at any point
 * leaves the old file as it was.  A symbolic link is followed: the file it
 * points to is replaced, the link stays.  The new file keeps the old one's
 * permission bits, owner and group; a file that is read-only (no write
 * bit at all, even for root), that we may not write, or whose owner or
 * group the new file could not keep (another user's file in a directory we
 * may write) is refused.  A new file gets 0666 & ~umask.  Something that is not a regular file (a
 * directory, a device, a FIFO, a socket) is never replaced: it is refused,
 * or with FILE_REPLACE_DEVICES a character device or a FIFO (/dev/stdout,
 * a named pipe) is written in place.  A name that leads to an open file of
 * the process (/dev/stdout, /dev/fd/N redirected to a file) is likewise
 * refused, or with FILE_REPLACE_DEVICES appended to. */
#ifndef KS_FILE_REPLACE_H
#define KS_FILE_REPLACE_H

#include "status.h"

#include <stdio.h>

#define FILE_REPLACE_DEVICES 1u /* write a character device, a FIFO or /dev/stdout in place */

/* Write path with fill(f, ud), which returns nonzero on failure (with
 * errno set, or ferror(f)).  Fails with KS_EIO and a message that names the
 * file (prefix it with the command); then nothing was changed. */
enum ks_status file_replace(const char *path, unsigned flags, int (*fill)(FILE *f, void *ud), void *ud,
		struct ks_err *err);

/* The same in two steps, for a file another program writes (gnuplot):
 * begin checks path and opens the new file (fd, which the writer may use
 * through /dev/fd/N); commit syncs it and renames it into place; abort
 * removes it.  Regular files only.  After a failed begin or commit there is
 * nothing to abort. */
struct file_new {
	const char *path;  /* as given, for messages */
	char *real;        /* the file replaced (a link's target) */
	char *tmp;         /* the new file */
	int fd;            /* open on tmp, for writing */
};
enum ks_status file_replace_begin(const char *path, struct file_new *fn, struct ks_err *err);
enum ks_status file_replace_commit(struct file_new *fn, struct ks_err *err);
void file_replace_abort(struct file_new *fn);

#endif
