/* datadir.h - the vehicles and scripts kinestat ships, found by
 * name from any directory (`kinestat zhou2020`, `kinestat -s table4.lua`,
 * `load elastic_zhou2020`, `run lesson1`).
 *
 * A name with a slash, or one that names a readable file as it is, is
 * taken as it is.  Otherwise NAME and NAME.lua are looked for in
 *   $KINESTAT_DATA/vehicles (scripts: $KINESTAT_DATA/scripts and
 *     $KINESTAT_DATA/scripts/lessons),
 *   PREFIX/share/kinestat/... where the program is PREFIX/bin/kinestat (as
 *     make install puts them; DESTDIR or a moved tree alike),
 *   beside the program itself (its vehicles/ and scripts/, in the build tree),
 * in that order.  What is not found anywhere is handed back as it was, so
 * that opening it gives the usual message. */
#ifndef KS_DATADIR_H
#define KS_DATADIR_H

#include <stddef.h>

enum { KS_FIND_VEHICLE, KS_FIND_SCRIPT };

/* The file name to open for name (kind KS_FIND_*): name itself or buf. */
const char *ks_find_file(const char *name, int kind, char *buf, size_t n);

#endif
