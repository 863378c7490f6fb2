/* dash_records.h - the records the dashboard shows, made by the record
 * builders the commands use: no command line is typed and parsed back.
 * The live model's (show vehicle, show hardpoints, show corners, geometry,
 * analyze at the last corner's AY, the last load case, compare while a
 * baseline is pinned), and the baseline's own geometry, analyze and its
 * solve of the last load case (the changes whose figures compare has not),
 * kept until the baseline (session's baseline_gen), the AY or the load case
 * changes. */
#ifndef KS_DASH_RECORDS_H
#define KS_DASH_RECORDS_H

#include "cornering.h"
#include "status.h"

struct session;
struct rec;

struct dash_records {
	struct rec *veh, *hp, *corners; /* show vehicle, hardpoints, corners */
	struct rec *corn;               /* the last cornering, or NULL */
	struct rec *geo;                /* geometry, or NULL */
	struct rec *ana;                /* analyze at the last corner's AY (else 0), NULL without axles */
	struct rec *cmp;                /* compare, while a baseline is pinned */
	struct rec *bgeo, *bana, *bcorn; /* the baseline's geometry, analyze and last load case (kept) */
	char err[sizeof ((struct ks_err *)0)->msg]; /* why a show record is missing ("" if none is) */
	/* what the baseline's records were made for */
	int bkept, bcornering;
	unsigned long bgen;
	double bay;
	struct load_case blc;
};

/* Make d's records of s anew (those of the baseline only when what they
 * were made for changed); none without a loaded model. */
void dash_records_update(struct session *s, struct dash_records *d);
/* Free every record of d, the kept ones too. */
void dash_records_free(struct dash_records *d);

#endif
