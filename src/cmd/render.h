/* render.h - result records as text: readable tables and one line of JSON
 * (render_table.c, render_json.c).  Every front end renders through these. */
#ifndef KS_RENDER_H
#define KS_RENDER_H

#include "record.h"

/* Renderers into a heap string (caller frees).  JSON is one line. */
char *rec_to_json(const struct rec *r);
char *rec_to_table(const struct rec *r);

#endif
