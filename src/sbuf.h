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
/* The whole file at path, NUL-terminated (its length in *len), or NULL
 * when it cannot be opened. */
char *sb_read_file(const char *path, size_t *len);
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
