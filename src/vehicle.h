/* vehicle.h - the full vehicle as a 6-DOF parallel mechanism held by four
 * virtual springs along r_H1..r_H4 (paper eqs. 16-35). */
#ifndef KS_VEHICLE_H
#define KS_VEHICLE_H

#include "suspension.h"

enum { KS_FL, KS_FR, KS_RL, KS_RR, KS_NCORNERS };
enum { KS_FRONT, KS_REAR, KS_NAXLES };
extern const char *const ks_corner_names[KS_NCORNERS];  /* "FL" ... */
extern const char *const ks_axle_names[KS_NAXLES];      /* "front", "rear" */
/* what set, spring and select name: the axles, then the corners (index
 * 0 front, 1 rear, 2 + corner) */
#define KS_NTARGETS (KS_NAXLES + KS_NCORNERS)
extern const char *const ks_target_names[KS_NTARGETS];

/* Feasible box of the strut joints N1 and N3 of an axle (left side). */
struct strut_box {
	int set;
	double lo[2][3], hi[2][3]; /* [0]: N1, [1]: N3 */
};

struct vehicle {
	const char *name;                  /* from veh_name: shared by every copy */
	double mass;                       /* kg */
	vec3 cg;                           /* mm, design position */
	struct corner corner[KS_NCORNERS]; /* FL FR RL RR */
	struct strut_box box[KS_NAXLES];
};

/* A configuration: the body's pose and each wheel carrier's pose. */
struct vehicle_config {
	struct pose body;
	struct pose carrier[KS_NCORNERS];
};
void veh_config_design(struct vehicle_config *cfg);

/* Jacobians of the full vehicle in one configuration. */
struct vehicle_kin {
	struct corner_kin c[KS_NCORNERS];
	double n[3];           /* r_H4 = n1 r_H1 + n2 r_H2 + n3 r_H3 (eq. 27) */
	screw6 Jp[3];          /* columns r_H1, r_H2, r_H3 (eq. 29) */
	screw6 Jrp[3];         /* columns R_H1..R_H3 in span{S3,S4,S5}, |w| = 1 */
	double rR[3];          /* r_Hi . R_Hi */
	double Kmat[3][3];     /* stiffness matrix (eq. 32) */
};

/* The linear kinestatic step for a wrench w on the body (eqs. 31-35). */
struct kinestatic {
	double lambda[3];      /* virtual-spring forces, N */
	double dl[4];          /* virtual-spring length changes, mm (dl[3] = r_H4.D_r) */
	screw6 Dr;             /* infinitesimal displacement [0 0 q3; q4 q5 0] */
	vec3 axis_dir, axis_point; /* instantaneous screw axis S_r */
	double axis_pitch;
	int axis_kind;         /* 0 rotation, 1 translation, -1 none */
};

/* The vehicle's name as kept for the process: each distinct text once, never
 * changed or freed before veh_names_free, so that struct vehicle copies by
 * value (the undo history, vehicle objects) and every copy shares it.  Any
 * length; aborts only if memory runs out. */
const char *veh_name(const char *text, size_t len);
/* Free every kept name (at the very end of the process). */
void veh_names_free(void);

enum ks_status veh_validate(const struct vehicle *v, struct ks_err *err);
enum ks_status veh_kinematics(const struct vehicle *v, const struct vehicle_config *cfg,
		struct vehicle_kin *out, struct ks_err *err);
enum ks_status veh_kinestatic(const struct vehicle_kin *k, const screw6 w, struct kinestatic *out,
		struct ks_err *err);
/* Eq. 12 at the design position: Fc [0 0 0 Zcg 0 0], Fc = m AY. */
void veh_cornering_wrench(const struct vehicle *v, double ay, screw6 w);
/* Body point of the CG in the configuration. */
void veh_cg(const struct vehicle *v, const struct vehicle_config *cfg, vec3 out);

#endif
