/* status.c - message formatting for the core. */
#include "status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

enum ks_status ks_fail(struct ks_err *err, enum ks_status st, const char *fmt, ...)
{
	if (err) {
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(err->msg, sizeof err->msg, fmt, ap);
		va_end(ap);
	}
	return st;
}

void ks_err_prefix(struct ks_err *err, const char *fmt, ...)
{
	char old[sizeof err->msg];
	size_t n;
	va_list ap;
	if (!err)
		return;
	memcpy(old, err->msg, sizeof old);
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	n = strlen(err->msg);
	if (n + 2 < sizeof err->msg) {
		memcpy(err->msg + n, ": ", 2);
		n += 2;
		memcpy(err->msg + n, old, sizeof err->msg - n - 1);
		err->msg[sizeof err->msg - 1] = 0;
	}
}
