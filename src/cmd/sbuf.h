/* sbuf.h - a growable string buffer for the renderers. */
#ifndef KS_SBUF_H
#define KS_SBUF_H

#include <stddef.h>

struct sbuf {
	char *s;
	size_t len, cap;
};

void sb_printf(struct sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void sb_puts(struct sbuf *b, const char *s);
void sb_putc(struct sbuf *b, char c);
void sb_putn(struct sbuf *b, const char *s, size_t n);
char *sb_take(struct sbuf *b); /* the string (never NULL); the buffer is reset */
/* The file a user names, opened for reading: a regular file, opened with
 * O_NONBLOCK and checked with fstat (so that a FIFO no one writes, a
 * device or a directory is refused at once, never waited for in open),
 * then read as usual; or a name of an open file of the process
 * (/dev/stdin, /dev/fd/N, /proc/self/fd/N, through links: a pipe the
 * shell gave), read from a duplicate of that descriptor.  The descriptor,
 * or -1 with why (n bytes) saying why: strerror's text, or "it is a FIFO
 * (named pipe), not a regular file". */
int sb_open_read(const char *path, char *why, size_t n);
/* The whole of such a file, NUL-terminated (its length in *len), or NULL
 * with why as sb_open_read's, or "it is larger than M MiB" beyond max
 * bytes (0: no limit). */
char *sb_read_path(const char *path, size_t max, size_t *len, char *why, size_t n);
/* sb_read_path without a limit or a reason */
char *sb_read_file(const char *path, size_t *len);
/* The descriptor that a name of the process's open files stands for
 * (/dev/stdin, /dev/stdout, /dev/fd/3, /proc/self/fd/3, through links), or -1. */
int sb_fd_name(const char *path);
/* "a directory", "a FIFO (named pipe)", ... of a file's st_mode */
const char *sb_kind_name(unsigned mode);
/* The rest of what fd reads, NUL-terminated (its length in *len when len
 * is not NULL). */
char *sb_read_fd(int fd, size_t *len);

/* The bytes of the UTF-8 character at s (1 to 4), or 0 if s does not start
 * with one (a stray byte, an overlong form, a surrogate, beyond U+10FFFF). */
int utf8_char_len(const char *s);
/* The code point of the UTF-8 character of len bytes at s. */
unsigned long utf8_code(const char *s, int len);
/* s as it may go to a terminal: a control character (C0, DEL, C1) and a
 * byte that is not UTF-8 become a decimal escape \ddd of the byte (as
 * in Lua), so nothing a name or a message holds can drive the terminal;
 * SB_KEEP_LINES keeps newlines and tabs (a traceback). */
#define SB_KEEP_LINES 1
void sb_put_visible(struct sbuf *b, const char *s, int flags);
/* A finite x as the fewest significant digits (15, 16 or 17) that read back
 * as the very same double, in buf (returned): save and the JSON hold the
 * model exactly. */
const char *num_shortest(char buf[32], double x);
/* a + b as the sum of the decimals the two are written as (num_shortest):
 * 205.1 + 0.2 is 205.3, not 205.29999999999998 (which save would write),
 * when their decimals and the digits before the point come to at most 14;
 * else a + b as computed. */
double num_decimal_sum(double a, double b);
/* x with dec decimals into buf (of n bytes), never "-0.000" (a negative
 * that rounds to zero shows as 0); returns buf */
const char *num_fixed(char *buf, size_t n, double x, int dec);

#endif
