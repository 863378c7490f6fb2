/* chrono_json.h - reading Chrono's JSON files (private to chrono.c): a
 * file parsed by json-c, its typed members named in messages by their key
 * path ("\"Spring\".\"Spring Coefficient\""), and the note of the keys
 * that were not read, grouped by what they are. */
#ifndef KS_CHRONO_JSON_H
#define KS_CHRONO_JSON_H

#include "screw.h"
#include "status.h"

#include <json.h>
#include <stddef.h>

#define CJ_MAX_TAKEN 128

/* A parsed file and the keys read from it. */
struct cj_doc {
	const char *path;
	json_object *root;
	int ntaken;
	const json_object *tobj[CJ_MAX_TAKEN];
	const char *tkey[CJ_MAX_TAKEN];
};

/* Read and parse path (comments allowed, as Chrono allows them); the top
 * level must be an object.  Messages: "PATH:LINE:COL: not JSON (...)". */
enum ks_status cj_load(const char *path, struct cj_doc *d, struct ks_err *err);
void cj_free(struct cj_doc *d);

/* Mark obj[key] as read. */
void cj_take(struct cj_doc *d, const json_object *obj, const char *key);
/* "a string", "an array", ... for messages */
const char *cj_type(json_object *v);
/* obj[key]: 1 and *v if present (JSON null is present, *v NULL), marked read; else 0 */
int cj_member(struct cj_doc *d, json_object *obj, const char *key, json_object **v);
/* ctx is the key path of obj ("" at the top); what says what the value is */
enum ks_status cj_object(struct cj_doc *d, json_object *obj, const char *ctx, const char *key,
		json_object **out, struct ks_err *err);
/* a finite number; when not required and absent, *present = 0 */
enum ks_status cj_number(struct cj_doc *d, json_object *obj, const char *ctx, const char *key,
		const char *what, int required, double *out, int *present, struct ks_err *err);
enum ks_status cj_string(struct cj_doc *d, json_object *obj, const char *ctx, const char *key,
		const char *what, const char **out, struct ks_err *err);
/* [x, y, z] in m, as mm rounded to 1e-6 mm (decimal metres give clean mm);
 * cj_vec3_of for a value in hand, named kp */
enum ks_status cj_vec3(struct cj_doc *d, json_object *obj, const char *ctx, const char *key,
		const char *what, vec3 out, struct ks_err *err);
enum ks_status cj_vec3_of(struct cj_doc *d, json_object *v, const char *kp, const char *what, vec3 out,
		struct ks_err *err);
void cj_keypath(const char *ctx, const char *key, char *buf, size_t n);
double cj_mm(double m);

/* "PREFIXnot taken: masses (Spindle, Upright); dampers (Shock); ..." */
void cj_not_taken(const struct cj_doc *d, const char *prefix, char *out, size_t n);

#endif
