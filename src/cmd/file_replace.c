/* file_replace.c - write a file whole and rename it into place (see
 * file_replace.h). */
#include "file_replace.h"
#include "sbuf.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

/* after the data (bad: its writing failed): flush, sync and close f;
 * nonzero with errno on any failure */
static int finish(FILE *f, int bad, int sync)
{
	int e = 0;
	if (bad || ferror(f))
		e = errno ? errno : EIO;
	if (fflush(f) != 0 && !e)
		e = errno;
	if (sync && !e && fsync(fileno(f)) != 0)
		e = errno;
	if (fclose(f) != 0 && !e)
		e = errno;
	errno = e;
	return e != 0;
}

static enum ks_status fill_fd(const char *path, int fd, int (*fill)(FILE *, void *), void *ud,
		struct ks_err *err)
{
	FILE *f;
	if (!(f = fdopen(fd, "w"))) {
		int e = errno;
		close(fd);
		return ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(e));
	}
	errno = 0;
	if (finish(f, fill(f, ud) != 0, 0))
		return ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(errno));
	return KS_OK;
}

/* a character device or a FIFO, written as it is (a FIFO without a reader
 * fails instead of hanging) */
static enum ks_status in_place(const char *path, mode_t mode, int (*fill)(FILE *, void *), void *ud,
		struct ks_err *err)
{
	int fd = open(path, O_WRONLY | O_NONBLOCK | O_NOCTTY), fl;
	if (fd < 0) {
		if (errno == ENXIO && S_ISFIFO(mode))
			return ks_fail(err, KS_EIO, "cannot write '%s': no process is reading the FIFO", path);
		return ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(errno));
	}
	if ((fl = fcntl(fd, F_GETFL)) != -1)
		fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
	return fill_fd(path, fd, fill, ud, err);
}

/* an open file of the process: written at its offset, after what the
 * process has written there so far */
static enum ks_status to_descriptor(const char *path, int fd, int (*fill)(FILE *, void *), void *ud,
		struct ks_err *err)
{
	int d;
	fflush(NULL);
	if ((d = dup(fd)) < 0)
		return ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(errno));
	return fill_fd(path, d, fill, ud, err);
}

/* the directory part of path ("." for none, "/" for "/x") */
static char *dir_of(const char *path)
{
	const char *slash = strrchr(path, '/');
	char *d;
	if (!slash)
		return strdup(".");
	if (slash == path)
		return strdup("/");
	if ((d = malloc((size_t)(slash - path) + 1))) {
		memcpy(d, path, (size_t)(slash - path));
		d[slash - path] = 0;
	}
	return d;
}

/* the checks of a regular file that is to be replaced: lst and st its
 * lstat and stat, exists whether there is one */
static enum ks_status check_target(const char *path, int exists, const struct stat *st, struct ks_err *err)
{
	if (!exists)
		return KS_OK;
	if (!(st->st_mode & 0222))
		return ks_fail(err, KS_EIO, "cannot write '%s': it is read-only (mode %04o; nothing was written)", path,
			(unsigned)(st->st_mode & 07777));
	if (access(path, W_OK) != 0)
		return ks_fail(err, KS_EIO, "cannot write '%s': %s (nothing was written)", path, strerror(errno));
	return KS_OK;
}

enum ks_status file_replace_begin(const char *path, struct file_new *fn, struct ks_err *err)
{
	struct stat lst, st;
	int exists = 1, fd;
	mode_t mode;
	char *dir;
	enum ks_status rc;

	memset(fn, 0, sizeof *fn);
	fn->fd = -1;
	fn->path = path;
	if (!path || !*path)
		return ks_fail(err, KS_EINPUT, "no file name");
	if (lstat(path, &lst) != 0) {
		if (errno != ENOENT)
			return ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(errno));
		exists = 0;
	} else if (stat(path, &st) != 0) {
		if (S_ISLNK(lst.st_mode) && errno == ENOENT)
			return ks_fail(err, KS_EIO, "cannot write '%s': it is a symbolic link to a file that does not "
				"exist", path);
		return ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(errno));
	}
	if (exists && !S_ISREG(st.st_mode))
		return ks_fail(err, KS_EIO, "cannot write '%s': it is %s, not a regular file (nothing was written)",
			path, sb_kind_name(st.st_mode));
	if (exists && sb_fd_name(path) >= 0)
		return ks_fail(err, KS_EIO, "cannot write '%s': it is a file descriptor of this process, not a file "
			"to replace (nothing was written)", path);
	if ((rc = check_target(path, exists, &st, err)))
		return rc;
	/* the file to replace: a symbolic link's target, else the name itself */
	if (exists && S_ISLNK(lst.st_mode)) {
		if (!(fn->real = realpath(path, NULL)))
			return ks_fail(err, KS_EIO, "cannot write '%s': cannot resolve the symbolic link: %s", path,
				strerror(errno));
	} else if (!(fn->real = strdup(path))) {
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	/* the new file: a short name in the same directory, whatever the
	 * length of the file's own name */
	if (!(dir = dir_of(fn->real)) || !(fn->tmp = malloc(strlen(dir) + sizeof "/.kinestat.XXXXXX"))) {
		free(dir);
		file_replace_abort(fn);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	sprintf(fn->tmp, "%s/.kinestat.XXXXXX", dir);
	free(dir);
	if ((fd = mkstemp(fn->tmp)) < 0) {
		if (strcmp(fn->real, path))
			ks_fail(err, KS_EIO, "cannot write '%s': cannot create a file beside '%s': %s", path, fn->real,
				strerror(errno));
		else
			ks_fail(err, KS_EIO, "cannot write '%s': cannot create a file beside it: %s", path, strerror(errno));
		free(fn->tmp);
		fn->tmp = NULL;
		file_replace_abort(fn);
		return KS_EIO;
	}
	fn->fd = fd;
	if (exists) {
		/* the new file keeps the owner and group, or it is not written:
		 * renaming it into place would give another user's file to us */
		if (fchown(fd, st.st_uid, st.st_gid) != 0) {
			ks_fail(err, KS_EIO, "cannot write '%s': it belongs to user %ld, group %ld, which the new file cannot "
				"keep (nothing was written)", path, (long)st.st_uid, (long)st.st_gid);
			file_replace_abort(fn);
			return KS_EIO;
		}
		mode = st.st_mode & 07777;
	} else {
		mode_t mask = umask(0);
		umask(mask);
		mode = 0666 & ~mask;
	}
	if (fchmod(fd, mode) != 0) {
		ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(errno));
		file_replace_abort(fn);
		return KS_EIO;
	}
	return KS_OK;
}

void file_replace_abort(struct file_new *fn)
{
	if (fn->fd >= 0)
		close(fn->fd);
	if (fn->tmp)
		unlink(fn->tmp);
	free(fn->tmp);
	free(fn->real);
	fn->fd = -1;
	fn->tmp = fn->real = NULL;
}

enum ks_status file_replace_commit(struct file_new *fn, struct ks_err *err)
{
	struct stat lst;
	const char *path = fn->path;
	if (fn->fd >= 0) {
		int e = fsync(fn->fd) != 0 ? errno : 0;
		if (close(fn->fd) != 0 && !e)
			e = errno;
		fn->fd = -1;
		if (e) {
			ks_fail(err, KS_EIO, "cannot write '%s': %s (the file is unchanged)", path, strerror(e));
			file_replace_abort(fn);
			return KS_EIO;
		}
	}
	/* something else may have appeared there meanwhile */
	if (!lstat(fn->real, &lst) && !S_ISREG(lst.st_mode)) {
		ks_fail(err, KS_EIO, "cannot write '%s': it is %s, not a regular file (nothing was written)", path,
			sb_kind_name(lst.st_mode));
		file_replace_abort(fn);
		return KS_EIO;
	}
	if (rename(fn->tmp, fn->real) != 0) {
		ks_fail(err, KS_EIO, "cannot write '%s': %s (the file is unchanged)", path, strerror(errno));
		file_replace_abort(fn);
		return KS_EIO;
	}
	free(fn->tmp);
	fn->tmp = NULL;
	file_replace_abort(fn);
	return KS_OK;
}

enum ks_status file_replace(const char *path, unsigned flags, int (*fill)(FILE *f, void *ud), void *ud,
		struct ks_err *err)
{
	struct stat st;
	struct file_new fn;
	enum ks_status rc;
	FILE *f;
	int fd;

	if (path && *path && (flags & FILE_REPLACE_DEVICES) && stat(path, &st) == 0) {
		if ((fd = sb_fd_name(path)) >= 0)
			return to_descriptor(path, fd, fill, ud, err);
		if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))
			return in_place(path, st.st_mode, fill, ud, err);
	}
	if ((rc = file_replace_begin(path, &fn, err)))
		return rc;
	if (!(f = fdopen(fn.fd, "w"))) {
		ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(errno));
		file_replace_abort(&fn);
		return KS_EIO;
	}
	fn.fd = -1; /* f has it now */
	errno = 0;
	if (finish(f, fill(f, ud) != 0, 1)) {
		ks_fail(err, KS_EIO, "cannot write '%s': %s (the file is unchanged)", path, strerror(errno));
		file_replace_abort(&fn);
		return KS_EIO;
	}
	return file_replace_commit(&fn, err);
}

/* ---- which files a command may replace ------------------------------------ */

static const struct {
	const char *ext[4];  /* the endings accepted */
	const char *what;    /* for the message of a name without one */
} kinds[] = {
	[FILE_ROWS] = { { ".csv", ".jsonl" }, "the rows are written as CSV (.csv) or JSON lines (.jsonl)" },
	[FILE_CSV] = { { ".csv" }, "the data is written as CSV (.csv)" },
	[FILE_CHART] = { { ".png", ".svg", ".pdf" }, "a chart is written as PNG (.png), SVG (.svg) or PDF (.pdf)" },
	[FILE_REPORT] = { { ".pdf", ".html" }, "a report is written as PDF (.pdf) or HTML (.html)" },
};

/* the first column of every CSV kinestat writes: the rows files' item
 * (mc's sample, doe's variant) and each chart's abscissa (corner's
 * iteration, gradient's and loads' ay, travel's travel_mm, steer's
 * rack_mm, geometry's element, an mc histogram's value, a point sweep's
 * coordinate, the ax of sweep ax and of the charts pitch and gg) */
static const char *const csv_first[] = { "sample", "variant", "iteration", "ay", "travel_mm", "rack_mm", "element",
	"value", "x_mm", "y_mm", "z_mm", "ax" };

/* whether the first n bytes of a file (NUL-terminated) are what kinestat
 * writes as kind */
static int ours(const char *head, size_t n, enum file_kind kind)
{
	if (kind == FILE_REPORT) /* a PDF, or the HTML page report writes */
		return (n >= 5 && !memcmp(head, "%PDF-", 5)) || !strncmp(head, REPORT_HTML_HEAD, strlen(REPORT_HTML_HEAD));
	if (kind == FILE_CHART)
		return (n >= 8 && !memcmp(head, "\x89PNG\r\n\x1a\n", 8)) || (n >= 5 && !memcmp(head, "%PDF-", 5)) ||
			((!strncmp(head, "<?xml", 5) || !strncmp(head, "<svg", 4)) && strstr(head, "<svg"));
	if (n >= 10 && (!memcmp(head, "{\"sample\":", 10) || (n >= 11 && !memcmp(head, "{\"variant\":", 11))))
		return 1;
	for (size_t i = 0; i < sizeof csv_first / sizeof csv_first[0]; i++) {
		size_t k = strlen(csv_first[i]);
		if (n > k && !memcmp(head, csv_first[i], k) && head[k] == ',')
			return 1;
	}
	return 0;
}

static int has_ending(const char *path, enum file_kind kind)
{
	size_t n = strlen(path);
	for (int i = 0; i < 4 && kinds[kind].ext[i]; i++) {
		size_t k = strlen(kinds[kind].ext[i]);
		if (n > k && path[n - k - 1] != '/' && !strcasecmp(path + n - k, kinds[kind].ext[i]))
			return 1;
	}
	return 0;
}

enum ks_status file_may_write(const char *path, enum file_kind kind, const char *keep, struct ks_err *err)
{
	struct stat lst, st, ks;
	char head[1024], why[128];
	enum ks_status rc;
	int exists, fd;
	ssize_t n;

	if (!path || !*path)
		return ks_fail(err, KS_EINPUT, "no file name");
	if ((exists = !lstat(path, &lst)) && stat(path, &st) != 0)
		return KS_OK; /* (a dangling link: file_replace says so) */
	/* a device, a FIFO, the process's own output: written in place; what
	 * else is not a regular file, file_replace refuses by name */
	if (sb_fd_name(path) >= 0 || (exists && !S_ISREG(st.st_mode)))
		return KS_OK;
	if (!has_ending(path, kind)) {
		char ends[64] = "";
		for (int i = 0; i < 4 && kinds[kind].ext[i]; i++)
			snprintf(ends + strlen(ends), sizeof ends - strlen(ends), "%s%s", i ? " or " : "", kinds[kind].ext[i]);
		return ks_fail(err, KS_EINPUT, "'%s': %s; give a name that ends in %s (nothing was written)", path,
			kinds[kind].what, ends);
	}
	if (!exists)
		return KS_OK;
	if ((rc = check_target(path, 1, &st, err)))
		return rc;
	if (keep && *keep && !stat(keep, &ks) && ks.st_dev == st.st_dev && ks.st_ino == st.st_ino)
		return ks_fail(err, KS_EINPUT, "'%s' is the file of the vehicle loaded: nothing was written; give another "
			"name", path);
	if (st.st_size == 0)
		return KS_OK;
	if ((fd = sb_open_read(path, why, sizeof why)) < 0)
		return ks_fail(err, KS_EIO, "cannot write '%s': it exists and cannot be read to tell whether kinestat "
			"wrote it (%s; nothing was written)", path, why);
	while ((n = read(fd, head, sizeof head - 1)) < 0 && errno == EINTR)
		;
	close(fd);
	if (n > 0 && (head[n] = 0, ours(head, (size_t)n, kind)))
		return KS_OK;
	return ks_fail(err, KS_EINPUT, "'%s' exists and kinestat did not write it (%s): nothing was written; give "
		"another name, or remove the file to replace it", path, kind == FILE_CHART ?
		"it is not a PNG, SVG or PDF file" : kind == FILE_REPORT ? "it is not a PDF file or kinestat's HTML report" : "its first line is not the header of kinestat's CSV or JSON lines");
}

enum ks_status file_write_named(const char *path, enum file_kind kind, const char *keep,
		int (*fill)(FILE *f, void *ud), void *ud, struct ks_err *err)
{
	enum ks_status st = file_may_write(path, kind, keep, err);
	return st ? st : file_replace(path, FILE_REPLACE_DEVICES, fill, ud, err);
}
