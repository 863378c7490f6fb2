/* chrono.h - Project Chrono (Chrono::Vehicle) suspension files in, kinestat
 * corners out (man/guide/chrono.md).
 *
 * Chrono keeps a suspension as a JSON template in metres, in the ISO frame
 * of the suspension subsystem, the left side given (the right mirrored).
 * The import reads the templates kinestat has a model for:
 *
 *   DoubleWishbone  "Upper Control Arm" Location Upright N4, Chassis Back N51,
 *                   Chassis Front N52; "Lower Control Arm" Upright N8, Back
 *                   N91, Front N92; "Tierod" Upright N6, Chassis N7;
 *                   "Spring" Location Chassis N3 and Location Arm N1 on the
 *                   lower arm (spring_on = lower_arm) or Location Upright N1
 *                   on the carrier
 *   MacPhersonStrut "Control Arm" Upright N8, Back N91, Front N92; "Tierod"
 *                   N6, N7; "Spring" Location Chassis = the top mount N3,
 *                   Location Upright = the strut's lower point N1 (Chrono's
 *                   strut: a cylindrical joint on the upright along the
 *                   spring's points, a universal joint on the chassis: the
 *                   strut chain of man/guide/macpherson.md)
 *   MultiLink       "Upper Arm" Upright-Chassis Back N4-N5 and Upright-
 *                   Chassis Front N6-N7 (one ball joint N4 = N6); "Tierod"
 *                   N8-N9 (the layout's steering link); "Lateral" N10-N11;
 *                   "Trailing Link"
 *                   N12-N13 (their universal joints at the chassis make the
 *                   same constraint line as an SS link); "Spring" Location
 *                   Chassis N3, Location Link N1 (on the trailing link: taken
 *                   as a carrier point, said in a note)
 *   SemiTrailingArm "Trailing Arm" Location Chassis Outer NA and Inner NB
 *                   (the arm, the carrier, on a revolute about NA-NB);
 *                   "Spring" Location Chassis N3, Location Arm N1 (a point
 *                   of the arm: of the carrier)
 *   ThreeLinkIRS    "Trailing Arm" Location Chassis NA (the arm, the
 *                   carrier, on a ball joint); "Upper Link" Location Arm
 *                   N4, Chassis N5; "Lower Link" Arm N6, Chassis N7 (their
 *                   universal joints at the chassis make the same line as an
 *                   SS link); "Spring" Location Chassis N3, Location Arm N1
 *
 * and in all of them "Spindle" "COM" = the wheel centre W, the spin axis
 * along Y turned by "Toe Angle (deg)" and "Camber Angle (deg)" as Chrono
 * turns the spindle (Rz(-toe) Rx(-camber) on the left), the spindle point
 * 100 mm inboard of W on it.  Metres become mm (rounded to 1e-6 mm, so
 * that decimal metres give clean mm).  The spring rate is "Spring
 * Coefficient" (N/m), or the slope of "Spring Curve Data" ("Curve Data" in
 * older files: deformation from "Free Length" in m, force in N) at the
 * design length, the distance of the spring's two points: the segment that
 * holds it (at a knot, the mean of its two segments; beyond the ends, the
 * end segment, said in the note).  The tyre radius is not in the file: the
 * user gives it, and the contact point is the lowest point of the wheel
 * circle of that radius.  A template given none takes the radius of the
 * axle it replaces when that vehicle states one (the corner's tyre_radius
 * or wheel_center, or the vehicle's tyre_radius: a radius that is only
 * the default, 300 mm (man/guide/geometry.md), is not one); a vehicle
 * file, a vehicle of its own, always needs it given.
 *
 * Placement.  A template replaces one axle of a vehicle: its wheel centre
 * keeps the x of the wheel centre of the axle it replaces (that corner's
 * default wheel centre, above its contact point, when its file gives
 * none), y is Chrono's (the centreline at y = 0), and z puts the contact
 * points on the ground z = 0.  Without a vehicle to replace, chrono_import
 * refuses a template (one axle is not a vehicle) and chrono_read_suspension
 * gives the points in the template's own frame.  A vehicle file (Template
 * "WheeledVehicle") names its two axles' templates and their "Suspension
 * Location" in the chassis frame; both axles come in, each raised to put
 * its contact points on the ground, and the origin O is put below the CG
 * of the chassis file's components (whose mass becomes the vehicle's mass).
 * File names are looked up beside the vehicle file and in its parent
 * directories (Chrono names them from its data directory).
 *
 * What the import does not take (masses, centres of mass, inertias,
 * dampers, bushings, bump stops and preload, sizes for drawing, and any key
 * it does not know) is listed in one note, never silently dropped.  The
 * JSON is read by json-c, with comments allowed as Chrono allows them.
 *
 * Like the rest of the core: no printing; a failure returns a status and a
 * message that names the file and the key (or the corner and the point),
 * and leaves *out untouched. */
#ifndef KS_CHRONO_H
#define KS_CHRONO_H

#include "vehicle.h"

#define CHRONO_NOTE 2048
#define CHRONO_MAX_TYRE_RADIUS 5000.0 /* mm */

enum chrono_rate_from { CHRONO_RATE_COEFFICIENT, CHRONO_RATE_CURVE };

/* What the import of one axle took, for the command's record. */
struct chrono_axle {
	int axle;                   /* KS_FRONT or KS_REAR */
	char file[1024];            /* the template read */
	char name[128];             /* its "Name" */
	char template_name[32];     /* "DoubleWishbone", "MacPhersonStrut", "MultiLink" */
	enum susp_kind kind;
	enum spring_mount spring_on;
	double rate;                /* N/mm */
	enum chrono_rate_from rate_from;
	double design_length;       /* mm: the spring's points apart */
	double free_length;         /* mm ("Free Length"; 0 if not given) */
	double camber, toe;         /* deg, as the template gives them */
	vec3 offset;                /* mm: template frame + offset = vehicle frame */
	double tyre_radius;         /* mm, the contact points' */
	char radius_from[160];      /* "given", or which axle lent it */
	char read[1024];            /* the points read: "N8 \"Control Arm\".\"Location Upright\", ..." */
	char rate_note[256];        /* where the rate came from */
	char placed[512];           /* how the axle was placed */
	char not_taken[CHRONO_NOTE]; /* "not taken: masses (Spindle, ...); ..." */
	char warning[512];          /* what was repaired (a "Name" that is not UTF-8 text), or "" */
};

/* What a whole import did. */
struct chrono_import {
	int naxles;                 /* 1 (a template) or 2 (a vehicle file) */
	struct chrono_axle a[KS_NAXLES]; /* a[i].axle tells which */
	char vehicle_name[128];     /* a vehicle file's "Name", or "" */
	char vehicle_note[CHRONO_NOTE]; /* a vehicle file's: mass and CG, what it did not take */
	char warning[2048];         /* what was repaired, the axles' too, or "" */
};

struct chrono_options {
	int axle;                   /* a template's: KS_FRONT or KS_REAR (-1: not given; a vehicle file wants -1) */
	double tyre_radius;         /* mm, > 0; 0: not given (a template then takes the replaced axle's) */
	/* the words that give them (import's axle= and tyre_radius=, from the
	 * command table), for the messages that ask for one; NULL: none */
	const char *axle_key, *tyre_radius_key;
};

/* Import the Chrono JSON file at path: a suspension template replaces the
 * axle opt->axle of base (which it needs); a vehicle file brings both
 * axles (base, which may be NULL, then only lends mass and CG when the
 * vehicle file names no chassis).  The result is validated like a vehicle
 * file; on failure *out and *info are untouched. */
enum ks_status chrono_import(const char *path, const struct vehicle *base, const struct chrono_options *opt,
		struct vehicle *out, struct chrono_import *info, struct ks_err *err);

/* One template into the two corners of an axle (left, right mirrored), in
 * the template's own frame (mm), the contact points on the wheel circles
 * of tyre_radius.  info->axle and info->placed are left to the caller. */
enum ks_status chrono_read_suspension(const char *path, double tyre_radius, struct corner out[2],
		struct chrono_axle *info, struct ks_err *err);

#endif
