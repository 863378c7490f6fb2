/* file_replace.h - write a file whole and put it in place, for `save`,
 * `export`, plot's charts and the rows files of mc and doe, and the rule
 * of which files a command may replace (file_may_write).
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

/* What a command writes to a file the user names (rows=, export, plot
 * to FILE), for file_may_write. */
enum file_kind {
	FILE_ROWS,  /* mc's and doe's rows: CSV (.csv) or JSON lines (.jsonl) */
	FILE_CSV,   /* export's data: CSV (.csv) */
	FILE_CHART, /* plot's chart: PNG (.png), SVG (.svg) or PDF (.pdf) */
	FILE_REPORT, /* report's: PDF (.pdf) or HTML (.html) */
};

/* Whether path may take a file of kind, before anything is computed or
 * written.  Refused (KS_EINPUT, the message naming the file and saying
 * how to go on; nothing is written):
 *   - a name that does not end in one of the kind's endings
 *     (case-insensitive);
 *   - the file of the vehicle loaded, keep (the same file by device and
 *     inode, through links; NULL or "": none);
 *   - an existing regular file that is not empty and that kinestat did
 *     not write, as its first bytes tell: kinestat's CSV (export's and the
 *     rows files') starts with a header of keys whose first is one of the
 *     first columns kinestat writes (sample, variant, iteration, ay,
 *     travel_mm, rack_mm, element, value, x_mm, y_mm, z_mm), its JSON lines
 *     with {"sample": or {"variant":; a chart is a PNG, an SVG or a PDF
 *     (gnuplot's charts carry no mark of their own).  Another name, or
 *     the file removed, goes on.
 * A character device, a FIFO or a descriptor of the process (/dev/stdout,
 * /dev/null, a named pipe) is taken whatever its name: it is written in
 * place, nothing there is replaced.  What is not a regular file
 * otherwise is left to file_replace, which refuses it by name; a
 * read-only file is refused (KS_EIO) as file_replace refuses it. */
/* how report's HTML page starts, which tells it is one */
#define REPORT_HTML_HEAD "<!DOCTYPE html>\n<!-- kinestat report -->\n"
enum ks_status file_may_write(const char *path, enum file_kind kind, const char *keep, struct ks_err *err);
/* file_may_write, then file_replace with FILE_REPLACE_DEVICES: the writer
 * of a file the user names (checked again as it is written) */
enum ks_status file_write_named(const char *path, enum file_kind kind, const char *keep,
		int (*fill)(FILE *f, void *ud), void *ud, struct ks_err *err);

#endif
