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
char *sb_take(struct sbuf *b); /* the string (never NULL); the buffer is reset */

#endif
