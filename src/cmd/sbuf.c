/* sbuf.c - growable string buffer. */
#include "sbuf.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void reserve(struct sbuf *b, size_t extra)
{
	if (b->len + extra + 1 <= b->cap)
		return;
	size_t cap = b->cap ? b->cap : 256;
	while (cap < b->len + extra + 1)
		cap *= 2;
	char *s = realloc(b->s, cap);
	if (!s)
		abort();
	b->s = s;
	b->cap = cap;
}

void sb_printf(struct sbuf *b, const char *fmt, ...)
{
	va_list ap;
	int n;
	/* once into the room there is; a second time only if it did not fit */
	reserve(b, 64);
	va_start(ap, fmt);
	n = vsnprintf(b->s + b->len, b->cap - b->len, fmt, ap);
	va_end(ap);
	if (n < 0) {
		b->s[b->len] = 0;
		return;
	}
	if ((size_t)n >= b->cap - b->len) {
		reserve(b, (size_t)n);
		va_start(ap, fmt);
		vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
		va_end(ap);
	}
	b->len += (size_t)n;
}

void sb_putn(struct sbuf *b, const char *s, size_t n)
{
	reserve(b, n);
	memcpy(b->s + b->len, s, n);
	b->len += n;
	b->s[b->len] = 0;
}

void sb_puts(struct sbuf *b, const char *s)
{
	size_t n = strlen(s);
	reserve(b, n);
	memcpy(b->s + b->len, s, n + 1);
	b->len += n;
}

void sb_putc(struct sbuf *b, char c)
{
	reserve(b, 1);
	b->s[b->len++] = c;
	b->s[b->len] = 0;
}

char *sb_take(struct sbuf *b)
{
	char *s = b->s;
	if (!s) {
		s = malloc(1);
		if (!s)
			abort();
		*s = 0;
	}
	b->s = NULL;
	b->len = b->cap = 0;
	return s;
}

int utf8_char_len(const char *str)
{
	const unsigned char *s = (const unsigned char *)str;
	int n;
	unsigned long c;
	if (s[0] < 0x80)
		return 1;
	if (s[0] < 0xc2 || s[0] > 0xf4)
		return 0;
	n = s[0] < 0xe0 ? 2 : s[0] < 0xf0 ? 3 : 4;
	for (int i = 1; i < n; i++)
		if ((s[i] & 0xc0) != 0x80)
			return 0;
	c = utf8_code(str, n);
	if ((n == 3 && c < 0x800) || (n == 4 && (c < 0x10000 || c > 0x10ffff)) || (c >= 0xd800 && c <= 0xdfff))
		return 0;
	return n;
}

unsigned long utf8_code(const char *str, int len)
{
	const unsigned char *s = (const unsigned char *)str;
	unsigned long c = len == 1 ? s[0] : len == 2 ? s[0] & 0x1fu : len == 3 ? s[0] & 0x0fu : s[0] & 0x07u;
	for (int i = 1; i < len; i++)
		c = c << 6 | (s[i] & 0x3fu);
	return c;
}

void sb_put_visible(struct sbuf *b, const char *s, int flags)
{
	while (*s) {
		unsigned char c = (unsigned char)*s;
		int n = utf8_char_len(s);
		unsigned long code = n ? utf8_code(s, n) : 0;
		if ((flags & SB_KEEP_LINES) && (c == '\n' || c == '\t')) {
			sb_putc(b, *s++);
		} else if (!n || code < 0x20 || (code >= 0x7f && code < 0xa0)) {
			for (int i = 0; i < (n ? n : 1); i++)
				sb_printf(b, "\\%03d", (unsigned char)s[i]);
			s += n ? n : 1;
		} else {
			for (int i = 0; i < n; i++)
				sb_putc(b, *s++);
		}
	}
}

/* a decimal of at most 15 digits is the 15-digit rounding of the double it
 * reads as, and the nearest decimal of 16 digits reads back whenever any
 * does: the first of 15, 16, 17 digits that reads back is the shortest */
const char *num_shortest(char buf[32], double x)
{
	for (int digits = 15; digits <= 17; digits++) {
		snprintf(buf, 32, "%.*g", digits, x);
		if (strtod(buf, NULL) == x)
			break;
	}
	return buf;
}

/* the decimals of x as num_shortest writes it (0 for an integer; 7 for
 * 1e-07) */
static int shortest_decimals(double x)
{
	char buf[32];
	const char *e, *dot;
	int dec;
	num_shortest(buf, x);
	e = strchr(buf, 'e');
	dot = strchr(buf, '.');
	dec = dot ? (int)((e ? e : buf + strlen(buf)) - dot - 1) : 0;
	if (e)
		dec -= atoi(e + 1);
	return dec > 0 ? dec : 0;
}

double num_decimal_sum(double a, double b)
{
	double s = a + b, big = fmax(fabs(a), fabs(b)), t;
	int da = shortest_decimals(a), db = shortest_decimals(b), dec = da > db ? da : db;
	int digits = big >= 1 ? (int)floor(log10(big)) + 1 : 1;
	char buf[64];
	/* (within 14 digits the binary errors of a, b and their sum stay below
	 * half a unit of the last decimal: the sum rounded there is exact) */
	if (!isfinite(s) || dec + digits > 14)
		return s;
	snprintf(buf, sizeof buf, "%.*f", dec, s);
	t = strtod(buf, NULL);
	return t == 0 ? 0.0 : t;
}

const char *num_fixed(char *buf, size_t n, double x, int dec)
{
	snprintf(buf, n, "%.*f", dec, x);
	if (strspn(buf, "-0.") == strlen(buf)) /* -0.0000 */
		snprintf(buf, n, "%.*f", dec, 0.0);
	return buf;
}

const char *sb_kind_name(unsigned mode)
{
	mode_t m = (mode_t)mode;
	return S_ISDIR(m) ? "a directory" : S_ISCHR(m) ? "a character device" : S_ISBLK(m) ? "a block device"
		: S_ISFIFO(m) ? "a FIFO (named pipe)" : S_ISSOCK(m) ? "a socket" : S_ISLNK(m) ? "a symbolic link"
		: "of another kind";
}

int sb_fd_name(const char *path)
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

int sb_open_read(const char *path, char *why, size_t n)
{
	struct stat st;
	int fd, fl, bad;
	if ((fd = sb_fd_name(path)) >= 0) {
		if ((fd = fcntl(fd, F_DUPFD_CLOEXEC, 0)) < 0 && why)
			snprintf(why, n, "%s", strerror(errno));
		return fd;
	}
	/* O_NONBLOCK: open returns at once on a FIFO no one writes (and on a
	 * device that would wait for a carrier); fstat of what was opened
	 * then says what it is, whatever was renamed there meanwhile */
	if ((fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)) < 0) {
		if (why)
			snprintf(why, n, "%s", strerror(errno));
		return -1;
	}
	if ((bad = fstat(fd, &st) != 0 ? errno : 0) || !S_ISREG(st.st_mode)) {
		if (why && bad)
			snprintf(why, n, "%s", strerror(bad));
		else if (why)
			snprintf(why, n, "it is %s, not a regular file", sb_kind_name(st.st_mode));
		close(fd);
		return -1;
	}
	if ((fl = fcntl(fd, F_GETFL)) != -1)
		fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
	return fd;
}

/* what fd reads until its end or an error (*e its errno, else 0), at most
 * max bytes (0: any; a byte more: *e EFBIG) */
static char *read_upto(int fd, size_t max, size_t *len, int *e)
{
	struct sbuf b = { 0 };
	char buf[8192];
	ssize_t got;
	*e = 0;
	for (;;) {
		size_t want = sizeof buf;
		if (max && max - b.len + 1 < want) /* (one byte more tells a file longer than max) */
			want = max - b.len + 1;
		if ((got = read(fd, buf, want)) < 0 && errno == EINTR)
			continue;
		if (got < 0)
			*e = errno;
		if (got <= 0)
			break;
		sb_putn(&b, buf, (size_t)got);
		if (max && b.len > max) {
			*e = EFBIG;
			break;
		}
	}
	if (len)
		*len = b.len;
	return sb_take(&b);
}

char *sb_read_fd(int fd, size_t *len)
{
	int e;
	return read_upto(fd, 0, len, &e);
}

char *sb_read_path(const char *path, size_t max, size_t *len, char *why, size_t n)
{
	int fd = sb_open_read(path, why, n), e = 0;
	struct stat st;
	char *s = NULL;
	if (fd < 0)
		return NULL;
	if (max && !fstat(fd, &st) && S_ISREG(st.st_mode) && (uintmax_t)st.st_size > max)
		e = EFBIG;
	else
		s = read_upto(fd, max, len, &e);
	close(fd);
	if (e) {
		free(s);
		if (why && e == EFBIG)
			snprintf(why, n, "it is larger than %zu MiB", max >> 20);
		else if (why)
			snprintf(why, n, "%s", strerror(e));
		return NULL;
	}
	return s;
}

char *sb_read_file(const char *path, size_t *len)
{
	return sb_read_path(path, 0, len, NULL, 0);
}
