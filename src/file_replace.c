/* file_replace.c - write a file whole and rename it into place (see
 * file_replace.h). */
#include "file_replace.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

static const char *kind_name(mode_t m)
{
	return S_ISDIR(m) ? "a directory" : S_ISCHR(m) ? "a character device" : S_ISBLK(m) ? "a block device"
		: S_ISFIFO(m) ? "a FIFO (named pipe)" : S_ISSOCK(m) ? "a socket" : S_ISLNK(m) ? "a symbolic link"
		: "of another kind";
}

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

/* the descriptor that a name of the process's open files stands for
 * (/dev/stdout, /dev/fd/3, /proc/self/fd/3, through links), or -1 */
static int fd_name(const char *path)
{
	static const char *const std[] = { "/dev/stdin", "/dev/stdout", "/dev/stderr" };
	char cur[PATH_MAX], next[PATH_MAX], self[40];
	snprintf(cur, sizeof cur, "%s", path);
	snprintf(self, sizeof self, "/proc/%ld/fd/", (long)getpid());
	for (int hop = 0; hop < 40; hop++) {
		const char *num = NULL;
		ssize_t n;
		for (int i = 0; i < 3; i++)
			if (!strcmp(cur, std[i]))
				return i;
		if (!strncmp(cur, "/dev/fd/", 8))
			num = cur + 8;
		else if (!strncmp(cur, "/proc/self/fd/", 14))
			num = cur + 14;
		else if (!strncmp(cur, self, strlen(self)))
			num = cur + strlen(self);
		if (num) {
			char *end;
			long fd = strtol(num, &end, 10);
			return *num && !*end && fd >= 0 && fd < INT_MAX ? (int)fd : -1;
		}
		if ((n = readlink(cur, next, sizeof next - 1)) <= 0)
			return -1;
		next[n] = 0;
		memcpy(cur, next, (size_t)n + 1);
	}
	return -1;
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

enum ks_status file_replace(const char *path, unsigned flags, int (*fill)(FILE *f, void *ud), void *ud,
		struct ks_err *err)
{
	struct stat lst, st;
	char *real = NULL, *tmp = NULL;
	int exists = 1, fd;
	mode_t mode;
	FILE *f;
	enum ks_status rc = KS_EIO;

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
	if (exists && (flags & FILE_REPLACE_DEVICES) && (fd = fd_name(path)) >= 0)
		return to_descriptor(path, fd, fill, ud, err);
	if (exists && !S_ISREG(st.st_mode)) {
		if ((flags & FILE_REPLACE_DEVICES) && (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)))
			return in_place(path, st.st_mode, fill, ud, err);
		return ks_fail(err, KS_EIO, "cannot write '%s': it is %s, not a regular file (nothing was written)",
			path, kind_name(st.st_mode));
	}
	if (exists && fd_name(path) >= 0)
		return ks_fail(err, KS_EIO, "cannot write '%s': it is a file descriptor of this process, not a file "
			"to replace (nothing was written)", path);
	/* the file to replace: a symbolic link's target, else the name itself */
	if (exists && S_ISLNK(lst.st_mode)) {
		if (!(real = realpath(path, NULL)))
			return ks_fail(err, KS_EIO, "cannot write '%s': cannot resolve the symbolic link: %s", path,
				strerror(errno));
	} else if (!(real = strdup(path))) {
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	if (!(tmp = malloc(strlen(real) + 8))) {
		free(real);
		return ks_fail(err, KS_ENOMEM, "out of memory");
	}
	sprintf(tmp, "%s.XXXXXX", real);
	if ((fd = mkstemp(tmp)) < 0) {
		if (strcmp(real, path))
			ks_fail(err, KS_EIO, "cannot write '%s': cannot create a file beside '%s': %s", path, real,
				strerror(errno));
		else
			ks_fail(err, KS_EIO, "cannot write '%s': cannot create a file beside it: %s", path, strerror(errno));
		goto out;
	}
	if (exists) {
		/* keep the owner where that is allowed (root, or a group of ours) */
		if (fchown(fd, st.st_uid, st.st_gid) != 0 && fchown(fd, (uid_t)-1, st.st_gid) != 0)
			errno = 0; /* not ours to give: the new file is ours */
		mode = st.st_mode & 07777;
	} else {
		mode_t mask = umask(0);
		umask(mask);
		mode = 0666 & ~mask;
	}
	if (fchmod(fd, mode) != 0 || !(f = fdopen(fd, "w"))) {
		ks_fail(err, KS_EIO, "cannot write '%s': %s", path, strerror(errno));
		close(fd);
		unlink(tmp);
		goto out;
	}
	errno = 0;
	if (finish(f, fill(f, ud) != 0, 1)) {
		ks_fail(err, KS_EIO, "cannot write '%s': %s (the file is unchanged)", path, strerror(errno));
		unlink(tmp);
		goto out;
	}
	/* something else may have appeared there meanwhile */
	if (!lstat(real, &lst) && !S_ISREG(lst.st_mode)) {
		ks_fail(err, KS_EIO, "cannot write '%s': it is %s, not a regular file (nothing was written)", path,
			kind_name(lst.st_mode));
		unlink(tmp);
		goto out;
	}
	if (rename(tmp, real) != 0) {
		ks_fail(err, KS_EIO, "cannot write '%s': %s (the file is unchanged)", path, strerror(errno));
		unlink(tmp);
		goto out;
	}
	rc = KS_OK;
out:
	free(tmp);
	free(real);
	return rc;
}
