/* status.h - status codes and the error message buffer of the numeric core.
 *
 * The core never prints: a failing function returns a status code and
 * writes one sentence into a struct ks_err, which the front end shows. */
#ifndef KS_STATUS_H
#define KS_STATUS_H

#include <stddef.h>

#define KS_STATUS_LIST(_)                                   \
	_(OK,        "ok")                                  \
	_(EINPUT,    "bad input")                           \
	_(ESINGULAR, "singular geometry")                   \
	_(ECLOSE,    "a corner cannot close")               \
	_(ENOCONV,   "no convergence")                      \
	_(ENOMEM,    "out of memory")                       \
	_(EIO,       "input/output error")                  \
	_(EINTR,     "interrupted")

enum ks_status {
#define KS_ENUM(name, text) KS_##name,
	KS_STATUS_LIST(KS_ENUM)
#undef KS_ENUM
};

struct ks_err {
	char msg[2048]; /* a sentence; an accepted-words list of every quantity is about 1100 */
};

/* Format a message into err (if not NULL) and return st. */
enum ks_status ks_fail(struct ks_err *err, enum ks_status st, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

/* Prefix an existing message: "PREFIX: old message". */
void ks_err_prefix(struct ks_err *err, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

#endif
