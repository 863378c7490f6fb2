/* cmd_teach.c - the teaching commands: `show screw CORNER` (one
 * corner's screw quantities, taken apart; plot_screw.c draws them), `help terms` (the glossary) and
 * `explain analyze|corner|opt` (the paper's equations 12-36 step by step,
 * each with what it means, its formula and the live vehicle's numbers).
 * Each builds one record; nothing is printed here. */
#include "anti.h"
#include "ay_sweep.h"
#include "optimize.h"
#include "sbuf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- numbers in sentences --------------------------------------------------- */

static void put(struct sbuf *b, double x, int dec)
{
	char t[64];
	sb_puts(b, num_fixed(t, sizeof t, x, dec));
}

static void putv(struct sbuf *b, const double *x, int n, int dec)
{
	sb_putc(b, '(');
	for (int i = 0; i < n; i++) {
		if (i)
			sb_puts(b, n == 6 && i == 3 ? "; " : ", ");
		put(b, x[i], dec);
	}
	sb_putc(b, ')');
}

/* a text of its own (the sbuf's) as a labelled string of o */
static void text(struct rec *o, const char *key, const char *label, struct sbuf *b)
{
	char *t = sb_take(b);
	rec_label(rec_str(o, key, t), label);
	free(t);
	memset(b, 0, sizeof *b);
}

/* ---- show screw -------------------------------------------------------------- */

static const char *const chain_words[CHAIN_NKINDS] = { "rod", "arm", "strut tube", "ball joint", "revolute" };

enum ks_status cmd_show_screw(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	int c = ks_target_corner(args_index(a, A_TARGET, 0));
	const struct corner *cn = &v->corner[c];
	const struct susp_layout *L = susp_layout(cn->kind);
	struct vehicle_config cfg;
	struct vehicle_kin k;
	const struct corner_kin *ck;
	vec3 dir, pt, foot;
	double pitch, rs, rh;
	struct rec *r, *o, *ws;
	struct sbuf b = { 0 };
	char lab[80];
	enum ks_status st;
	int kind;

	if ((st = veh_config_rest(v, &cfg, err)) || (st = veh_kinematics(v, &cfg, &k, err)))
		return st;
	ck = &k.c[c];
	r = rec_obj(NULL, NULL);
	snprintf(lab, sizeof lab, "%s, %s", ks_corner_label(c), L->title);
	rec_label(rec_str(r, "corner", ks_corner_names[c]), "corner");
	rec_label(rec_str(r, "suspension", lab), "of");

	o = rec_label(rec_obj(r, "SH"), "S_H  the wheel's instantaneous screw [v; w] (its twist, body vs carrier)");
	rec_label(rec_vec(o, "v", ck->S_H, 3, "mm/rad"), "v  velocity of the point at O");
	rec_label(rec_vec(o, "w", ck->S_H + 3, 3, "rad/rad"), "w  angular velocity, |w| = 1");
	kind = scr_twist_axis(ck->S_H, dir, pt, &pitch);
	if (kind == 0) {
		rec_label(rec_num(o, "pitch", pitch, "mm/rad"), "pitch h = w.v (advance per radian)");
		rec_label(rec_vec(o, "direction", dir, 3, NULL), "axis direction");
		/* the point of the axis nearest the contact point P */
		double dist = scr_line_nearest(pt, dir, cn->pt[SUSP_CONTACT], foot);
		rec_label(rec_vec(o, "nearest_P", foot, 3, "mm"), "the axis's point nearest P");
		rec_label(rec_vec(o, "P", cn->pt[SUSP_CONTACT], 3, "mm"), "P  contact point");
		rec_label(rec_num(o, "distance_P", dist, "mm"), "distance from P to the axis");
	} else {
		rec_label(rec_str(o, "axis", kind == 1 ? "none: a pure translation (infinite pitch)" : "none: no motion"),
			"screw axis");
	}

	rec_label(rec_str(r, "wrenches_are", "the links' lines as unit wrenches [s; r x s], each s_k . S_H = 0"),
		"constraint wrenches s_k");
	ws = rec_label(rec_obj(r, "wrenches"), "constraint wrenches");
	for (int w = 0; w < SUSP_NWRENCH; w++) {
		int sub;
		const struct susp_chain *ch = susp_wrench_chain(L, w, &sub);
		struct rec *e;
		char key[8], name[64];
		const double *through;
		vec3 m;
		snprintf(key, sizeof key, "%d", w + 1);
		e = rec_obj(ws, key);
		susp_wrench_name(L, w, name, sizeof name);
		if (ch && ch->kind == CHAIN_SLIDER)
			snprintf(name, sizeof name, "%s-%s", L->pt[ch->a], L->pt[ch->b]);
		rec_label(rec_str(e, "link", name), "link");
		rec_label(rec_str(e, "chain", ch ? chain_words[ch->kind] : "?"), "chain");
		/* a point of the line: the joint it passes through (the top mount
		 * for the strut tube's forces), else the line's point nearest O */
		through = ch ? cn->pt[ch->kind == CHAIN_SLIDER ? ch->b : ch->a] : NULL;
		if (!through) {
			v3_cross(ck->wrench[w], ck->wrench[w] + 3, m);
			through = m;
		}
		rec_label(rec_vec(e, "through", through, 3, "mm"), "through");
		rec_label(rec_vec(e, "direction", ck->wrench[w], 3, NULL), "direction s");
		rec_label(rec_num(e, "reciprocal", scr_reciprocal(ck->wrench[w], ck->S_H), "mm"), "s_k . S_H");
	}

	o = rec_table(rec_label(rec_obj(r, "ratio"), "the motion ratio, eq. 24, and the wheel rate, eq. 25"),
		REC_T_SECTION);
	rs = ck->strut_rate; /* (r_s.S_H on the carrier; the arm's where the spring sits on it) */
	rh = scr_dot(ck->r_H, ck->S_H);
	rec_label(rec_num(o, "rs_SH", rs, "mm/rad"), "r_s.S_H  strut travel rate");
	rec_label(rec_num(o, "rH_SH", rh, "mm/rad"), "r_H.S_H  wheel travel rate at P");
	rec_label(rec_num(o, "motion_ratio", ck->ratio, NULL), "motion ratio = r_s.S_H / r_H.S_H");
	rec_label(rec_num(o, "ks", susp_rate(cn), "N/mm"), "ks  strut spring");
	rec_label(rec_num(o, "K", ck->K, "N/mm"), "K  wheel rate = ks ratio^2");
	sb_printf(&b, "per radian of S_H the strut travels %.2f mm and the wheel at P %.2f mm: the spring works "
		"on the wheel through the ratio %.4f (force and travel), so K = %.4g x %.4f^2 = %.4f N/mm.", rs, rh,
		ck->ratio, susp_rate(cn), ck->ratio, ck->K);
	text(o, "meaning", "so", &b);
	/* (the commands' names as words: the table of commands.c lists this file's commands) */
	sb_printf(&b, "%s %s %s draws the five lines s1-s5 and S_H with its pitch in 3-D; %s %s %s FILE.csv "
		"writes its data", gram_command_name(a, KC_PLOT), ks_chart_names[CH_SCREW], ks_corner_names[c],
		gram_command_name(a, KC_EXPORT), ks_chart_names[CH_SCREW], ks_corner_names[c]);
	text(r, "picture", "the picture", &b);
	*out = r;
	return KS_OK;
}

/* ---- help terms ---------------------------------------------------------------- */

static const struct { const char *term, *what; } glossary[] = {
	{ "axes and units", "ISO 8855: X forward, Y left, Z up, origin on the ground below the CG; lengths in mm, "
	  "forces in N, rates in N/mm, angles in degrees (radians inside screws)." },
	{ "signs", "AY > 0 is a left turn; roll > 0 is the left side up (a right-hand turn about +X), pitch > 0 "
	  "the nose down (about +Y); heave > 0 up; strut forces and wheel loads are changes from the static "
	  "design load, compression > 0." },
	{ "twist", "a small rigid motion as six numbers [v; w]: w the angular velocity, v the velocity of the "
	  "body point at the origin O (axis coordinates). Every rigid motion is a turn about a line combined "
	  "with a slide along it: a screw motion." },
	{ "wrench", "a system of forces as six numbers [f; m]: the force f and its moment m about O (ray "
	  "coordinates). A single force along a line through r with direction s is the unit line [s; r x s]." },
	{ "reciprocal product", "W . T = f.v + m.w, the power of the wrench W in the motion T. Zero means the "
	  "force does no work: a link's force cannot resist the motion. With these orderings it is the plain "
	  "dot product of the six numbers." },
	{ "screw axis", "the line a twist turns about: direction w, through the point w x v / |w|^2 (kinestat "
	  "gives the point nearest O, or nearest the contact point)." },
	{ "pitch", "how far a screw advances along its axis per radian of turn, h = w.v / w.w (mm/rad); 0 for a "
	  "pure rotation, infinite for a pure translation." },
	{ "constraint wrench", "the line of a link's force (a rod, an arm's two lines to its pivots, a strut "
	  "tube's two side forces): five of them hold a wheel carrier to one degree of freedom (paper eqs. "
	  "13-15)." },
	{ "S_H", "the wheel's instantaneous screw: the one twist left to the body relative to the wheel "
	  "carrier, reciprocal to the five constraint wrenches (eqs. 16-20), |w| = 1, oriented so that the "
	  "wheel rises (r_H.S_H > 0). show screw CORNER takes it apart." },
	{ "r_s", "the strut line: the unit line through the strut's lower joint N1 along N1 -> N3 (eq. 21)." },
	{ "r_H", "the vertical unit line through the contact point P: the line of the virtual spring (eq. 22)." },
	{ "motion ratio", "r_s.S_H / r_H.S_H: how fast the strut shortens against how fast the wheel rises at "
	  "P, in the same motion S_H (eq. 24)." },
	{ "wheel rate K", "the virtual spring at the contact point, K = ks ratio^2 (eq. 25): the strut spring ks "
	  "as the wheel feels it; with tyres and bars in series, the rates the body feels." },
	{ "dl", "the wheel travel at the contact point: the length change of a virtual spring (eq. 33)." },
	{ "Jp, Jrp", "the Jacobians of the body on its springs: Jp the lines r_H1..r_H3 (eq. 29), Jrp their "
	  "reciprocal twists R_Hi, each stretching spring i alone (eq. 30)." },
	{ "lambda", "the virtual-spring forces that balance the load w (eq. 31)." },
	{ "D_r", "the body's small motion [v; w] under the load, from the springs' travel (eqs. 34-35): "
	  "heave v_z, roll w_x, pitch w_y." },
	{ "roll axis S_r", "the axis of D_r: the line the body turns about under a lateral load." },
	{ "roll centre", "where the roll axis crosses the axle's vertical plane: the body's instantaneous "
	  "centre of roll seen from the front (geometry gives each axle's)." },
	{ "roll gradient", "the roll per g of lateral acceleration (deg/g), the slope of roll against AY/g "
	  "(plot gradient)." },
	{ "cornering wrench", "the load of a steady turn: m AY at the CG, moved to the body (eq. 12); in the "
	  "paper's model a pure roll moment Fc Zcg about the ground line." },
	{ "load model", "paper: the tyre forces act on the body at the contact points (eq. 12); linkage: on the "
	  "wheel carriers, through the links, so that jacking forces appear." },
	{ "jacking force", "the vertical push a linkage gives the body when the tyre's side force acts through "
	  "it (model=linkage): it lifts (or pulls down) the body in a turn." },
	{ "heave", "the body's vertical motion (mm), up > 0." },
	{ "side-view slope", "tan(theta) = v_x / v_z of a point of the wheel carrier (the contact point P, the wheel "
	  "centre W) as the wheel rises with S_H, + forward: by virtual work the linkage turns a longitudinal force "
	  "F_x there into the vertical force F_x tan(theta) between the wheel and the body (explain anti)." },
	{ "anti-dive", "with anti-lift and anti-squat: the share (%) of the pitch's load transfer m a h / L that an axle's "
	  "linkage holds off in braking (anti-dive at the front, anti-lift at the rear) or traction (anti-lift at "
	  "the front, anti-squat at the rear): 100 tan(theta) (L/h) times the axle's share of the force; 100 keeps "
	  "the body level there (geometry)." },
	{ "roll steer", "with roll camber: a wheel's toe and camber change relative to the ground per degree of the "
	  "body's roll towards it (opposite wheel travel, both wheels on the ground)." },
	{ "ride rate", "the wheel rate in series with the tyre; with the corner's sprung mass (its static load over "
	  "g) it gives the ride frequency sqrt(k / m) / (2 pi)." },
	{ "baseline", "a pinned copy of the design: compare and the dashboard's changes are against it." },
};

enum ks_status cmd_help_terms(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	struct rec *r = rec_obj(NULL, NULL), *g;
	(void)s;
	(void)a;
	(void)err;
	g = rec_table(rec_label(rec_obj(r, "terms"), "terms (paper symbols and engineering names)"), REC_T_SECTION);
	for (size_t i = 0; i < sizeof glossary / sizeof glossary[0]; i++)
		rec_label(rec_str(g, glossary[i].term, glossary[i].what), glossary[i].term);
	*out = r;
	return KS_OK;
}

/* ---- explain ------------------------------------------------------------------ */

struct steps {
	struct rec *arr;
	struct sbuf b;
};

/* a step: title (a static string: the section's label), the equations, and
 * what it means, its formula and the numbers (st->b, taken) */
static void step(struct steps *st, const char *eqs, const char *title, const char *means, const char *formula)
{
	struct rec *o = rec_table(rec_obj(st->arr, NULL), REC_T_SECTION);
	/* (the label is the record's own copy of the title: a title may be
	 * built in the caller's buffer) */
	rec_label(o, rec_table(rec_str(o, "title", title), REC_T_HIDE)->str);
	if (eqs) /* (in the table the title says them) */
		rec_table(rec_str(o, "equations", eqs), REC_T_HIDE);
	rec_label(rec_str(o, "means", means), "means");
	rec_label(rec_str(o, "formula", formula), "formula");
	text(o, "numbers", "numbers", &st->b);
}

static void explain_analyze(struct steps *st, const struct vehicle *v, const struct vehicle_kin *k,
		const struct kinestatic *ks, double ay, const screw6 w)
{
	struct sbuf *b = &st->b;
	const struct corner_kin *fl = &k->c[KS_FL];
	const struct susp_layout *L = susp_layout(v->corner[KS_FL].kind);
	vec3 dir, pt;
	double pitch, most = 0;

	sb_printf(b, "m = %g kg, AY = %g m/s^2: Fc = %g N at Zcg = %g mm, w = ", v->mass, ay, v->mass * ay, v->cg[2]);
	putv(b, w, 6, 0);
	sb_puts(b, " (N; N mm)");
	step(st, "eq. 12", "The load: the cornering wrench w (eq. 12)",
		"In a steady turn the tyres push the car towards the centre of the turn with Fc = m AY, and its mass "
		"pulls back at the CG. Moved to the body at the ground, the side force and its opposite at the CG "
		"leave a pure roll moment Fc Zcg about the X axis: the wrench w = [f; m].",
		"w = [0 0 0; Fc Zcg 0 0], Fc = m AY");

	sb_printf(b, "%s (%s): ", ks_corner_label(KS_FL), L->title);
	for (int i = 0; i < SUSP_NWRENCH; i++) {
		char name[64];
		susp_wrench_name(L, i, name, sizeof name);
		sb_printf(b, "%ss%d %s along ", i ? "; " : "", i + 1, name);
		putv(b, fl->wrench[i], 3, 4);
	}
	sb_printf(b, ". Rank %d: the five are independent.", fl->rank);
	step(st, "eqs. 13-15", "Each corner's five constraint wrenches (eqs. 13-15)",
		"A wheel carrier held to the body by five links can move in one way only. Each link pushes or pulls "
		"along its own line, and that line, a unit force [s; r x s], is a constraint wrench: a rod gives "
		"one, an arm two (its ball joint to each pivot).",
		"s_k = [s; r x s], s = (b - a) / |b - a| for the link from a to b");

	scr_twist_axis(fl->S_H, dir, pt, &pitch);
	for (int i = 0; i < SUSP_NWRENCH; i++)
		most = fmax(most, fabs(scr_reciprocal(fl->wrench[i], fl->S_H)));
	sb_puts(b, "FL: S_H = ");
	putv(b, fl->S_H, 6, 4);
	sb_printf(b, "; its pitch h = %.2f mm/rad; every s_k . S_H is %s.", pitch,
		most < 1e-9 ? "below 1e-9 (zero)" : "NOT zero");
	step(st, "eqs. 16-20", "S_H, the wheel's instantaneous screw (eqs. 16-20)",
		"The one motion left is the twist that no link resists: it does no work against any of the five "
		"wrenches, so it is reciprocal to all of them. Scaled to |w| = 1 and signed so that the wheel "
		"rises, it is S_H, a screw: a turn about an axis with a slide along it (its pitch).",
		"s_k . S_H = f.v + m.w = 0 for k = 1..5; S_H = [v; w], |w| = 1, r_H . S_H > 0; h = w.v");

	sb_puts(b, "FL: r_s = ");
	putv(b, fl->r_s, 6, 4);
	sb_printf(b, " (N1 -> N3, %.2f mm long); r_H = ", fl->strut_length);
	putv(b, fl->r_H, 6, 4);
	step(st, "eqs. 21-23", "The strut line r_s and the vertical line r_H (eqs. 21-23)",
		"The strut spring acts along the line from its lower joint N1 to its top mount N3; the road holds "
		"the wheel up along the vertical line through the contact point P. Both are unit lines.",
		"r_s = [s; N1 x s], s = (N3 - N1) / |N3 - N1|; r_H = [0 0 1; Py -Px 0]");

	sb_printf(b, "FL: r_s . S_H = %.4f mm/rad, r_H . S_H = %.4f mm/rad, ratio = %.4f",
		fl->strut_rate, scr_dot(fl->r_H, fl->S_H), fl->ratio);
	step(st, "eq. 24", "The motion ratio (eq. 24)",
		"In the motion S_H the strut changes length at r_s . S_H and the wheel rises at P at r_H . S_H (each "
		"the reciprocal product of a line with the twist: the speed along the line). Their ratio is the "
		"motion ratio: how much strut travel one millimetre of wheel travel gives.",
		"ratio = (r_s . S_H) / (r_H . S_H)");

	for (int i = 0; i < KS_NCORNERS; i++) {
		sb_printf(b, "%s%s: %.4g x %.4f^2 = %.4f N/mm", i ? "; " : "", ks_corner_names[i],
			susp_rate(&v->corner[i]), k->c[i].ratio, k->c[i].K);
	}
	step(st, "eq. 25", "K, the wheel rate or virtual spring (eq. 25)",
		"The strut spring ks works on the wheel through the motion ratio twice (force and travel), so the "
		"wheel feels a spring K along r_H: the virtual spring that holds the body at that corner.",
		"K = ks ((r_s . S_H) / (r_H . S_H))^2 = ks ratio^2");

	sb_puts(b, "Jp columns: r_H1 ");
	putv(b, k->Jp[0], 6, 1);
	sb_puts(b, ", r_H2 ");
	putv(b, k->Jp[1], 6, 1);
	sb_puts(b, ", r_H3 ");
	putv(b, k->Jp[2], 6, 1);
	sb_puts(b, "; n = ");
	putv(b, k->n, 3, 4);
	step(st, "eqs. 26-29", "The body on four virtual springs (eqs. 26-29)",
		"The body is a parallel mechanism on four vertical springs K_i along r_Hi; x, y and yaw are held, so "
		"only heave, roll and pitch move it. Three of the four lines are independent in that space: the "
		"fourth is a combination of them.",
		"Jp = [r_H1 r_H2 r_H3]; r_H4 = n1 r_H1 + n2 r_H2 + n3 r_H3");

	for (int i = 0; i < 3; i++) {
		sb_printf(b, "%sR_H%d = ", i ? "; " : "", i + 1);
		putv(b, k->Jrp[i], 6, 4);
		sb_printf(b, ", r_H%d . R_H%d = ", i + 1, i + 1);
		put(b, k->rR[i], 4);
		sb_puts(b, " mm");
	}
	step(st, "eq. 30", "The reciprocal Jacobian Jrp (eq. 30)",
		"For each spring i, R_Hi is the body's twist (heave, roll, pitch) that stretches spring i alone: it "
		"is reciprocal to the other two lines r_Hj. Together they undo Jp.",
		"r_Hj . R_Hi = 0 for j != i; Jrp = [R_H1 R_H2 R_H3]");

	sb_puts(b, "lambda = ");
	putv(b, ks->lambda, 3, 4);
	sb_puts(b, " N");
	step(st, "eq. 31", "The virtual-spring forces lambda (eq. 31)",
		"The springs' forces balance the load: the power of w in the motion R_Hi is carried by spring i "
		"alone.",
		"lambda_i = (R_Hi . w) / (r_Hi . R_Hi)");

	sb_puts(b, "K = ");
	for (int i = 0; i < 3; i++) {
		if (i)
			sb_puts(b, "; ");
		putv(b, k->Kmat[i], 3, 4);
	}
	sb_puts(b, " N/mm");
	step(st, "eq. 32", "The stiffness matrix (eq. 32)",
		"The fourth spring moves with the other three (r_H4 = sum n_i r_Hi), so it adds n n^T K4 to their "
		"own springs on the diagonal.",
		"K = diag(K1, K2, K3) + n n^T K4");

	sb_puts(b, "dl = ");
	putv(b, ks->dl, 3, 4);
	sb_puts(b, " mm; dl4 = ");
	put(b, ks->dl[3], 4);
	sb_puts(b, " mm");
	step(st, "eq. 33", "dl, the wheel travel at the contact points (eq. 33)",
		"Each spring's length change under its force: the stiffness matrix solved for the forces. The "
		"fourth follows from the body's motion.",
		"K dl = lambda; dl4 = r_H4 . D_r");

	sb_puts(b, "D_r = ");
	putv(b, ks->Dr, 6, 4);
	sb_puts(b, ": roll q4 = ");
	put(b, ks->Dr[3], 4);
	sb_puts(b, " rad = ");
	put(b, ks->Dr[3] * DEG, 4);
	sb_puts(b, " deg, pitch q5 = ");
	put(b, ks->Dr[4] * DEG, 4);
	sb_puts(b, " deg");
	step(st, "eqs. 34-35", "D_r, the body's motion: roll and pitch (eqs. 34-35)",
		"The body moves by each spring's travel along the twist that stretches it alone.",
		"D_r = sum R_Hi dl_i / (r_Hi . R_Hi) = [0 0 q3; q4 q5 0]");

	if (ks->axis_kind == 0) {
		sb_puts(b, "direction ");
		putv(b, ks->axis_dir, 3, 4);
		sb_puts(b, ", through ");
		putv(b, ks->axis_point, 3, 2);
		sb_puts(b, " mm, pitch ");
		put(b, ks->axis_pitch, 4);
		sb_puts(b, " mm/rad");
	} else {
		sb_puts(b, "no axis: the body does not turn");
	}
	step(st, NULL, "S_r, the roll axis",
		"The axis of the screw D_r: the line the body turns about under the lateral load.",
		"S_r = the axis of D_r");
}

/* (analyze: the name of the command whose step the first iteration is) */
static void explain_corner(struct steps *st, const struct vehicle *v, const struct cornering *c,
		const char *analyze)
{
	char title[96], means[160];
	struct sbuf *b = &st->b;
	sb_printf(b, "AY = %g m/s^2, load model %s", c->ay, corn_model_names[c->model]);
	step(st, "Fig. 11", "The procedure (Fig. 11)",
		"Cornering is solved by repeating the linear step of analyze in the moving configuration: apply "
		"the load the springs do not yet carry, take the step, move the body, close each corner exactly, "
		"update the Jacobians, until no virtual spring moves.",
		"repeat: w_k = w(q_k) - Jp lambda(q_k); dq = D_r(w_k); q_k+1 = q_k + dq; until max |dl| < 1e-6 mm");
	for (int i = 1; i < c->nhist; i++) {
		const struct corn_state *h = &c->hist[i], *p = &c->hist[i - 1];
		double most = 0;
		for (int j = 0; j < KS_NCORNERS; j++)
			most = fmax(most, fabs(h->dl[j] - p->dl[j]));
		sb_printf(b, "iteration %d: roll ", i);
		put(b, h->roll * DEG, 4);
		sb_puts(b, " deg, pitch ");
		put(b, h->pitch * DEG, 4);
		sb_puts(b, " deg, heave ");
		put(b, h->heave, 4);
		sb_printf(b, " mm; the springs moved by up to %.6f mm; dl = ", most);
		putv(b, h->dl, 4, 4);
		sb_puts(b, " mm");
		snprintf(title, sizeof title, "The first iteration: the linear step (as %s)", analyze);
		snprintf(means, sizeof means, "From the design position the whole load is unbalanced: the step is %s's.",
			analyze);
		step(st, NULL, i == 1 ? title : "The next iteration",
			i == 1 ? means :
			"The load the springs' forces do not yet balance in the moved body, and the step it gives.",
			i == 1 ? "dl = K^-1 lambda (eqs. 31-33), D_r (eq. 35)" :
			"w_k = w(q_k) - sum F_i r_Hi(q_k); K(q_k) ddl = lambda(w_k)");
	}
	sb_printf(b, "%s after %d iterations: roll ", c->converged ? "converged" : "NOT converged", c->iterations);
	put(b, c->final.roll * DEG, 4);
	sb_puts(b, " deg, pitch ");
	put(b, c->final.pitch * DEG, 4);
	sb_puts(b, " deg, heave ");
	put(b, c->final.heave, 4);
	sb_puts(b, " mm, CG ");
	putv(b, c->final.cg, 3, 2);
	sb_puts(b, " mm; strut forces ");
	putv(b, c->final.force, 4, 2);
	sb_puts(b, " N (compression > 0)");
	step(st, NULL, "The equilibrium",
		"When no spring moves any more, the springs' forces balance the cornering load in the rolled "
		"body: the steady-state roll and pitch.",
		"max |ddl| < 1e-6 mm");
	(void)v;
}

/* (apply: the words that write the optimum into the model, "opt strut AXLE apply") */
static void explain_opt(struct steps *st, const struct vehicle *v, const struct vehicle_kin *k,
		const struct opt_k_result *res, int axle, const char *apply)
{
	char means[160];
	struct sbuf *b = &st->b;
	const struct opt_axle *o = &res->a;
	int c = ks_corner_at(axle, 0);
	const struct corner_kin *ck = &k->c[c];
	const double *N1 = v->corner[c].pt[susp_layout(v->corner[c].kind)->strut[0]];
	const double *N3 = v->corner[c].pt[susp_layout(v->corner[c].kind)->strut[1]];
	struct opt_kfun f;
	double grad[6] = { 0 }, L = ck->strut_length;
	vec3 u, sdir;
	/* the optimiser's own K and gradient (optimize.h): T is S_H, or the
	 * body's twist relative to the lower arm where the spring sits on it */
	if (opt_kfun_init(&v->corner[c], &f, NULL) == KS_OK)
		opt_kfun_eval(&f, N1, N3, grad, NULL);
	else
		memcpy(f.T, ck->S_H, sizeof f.T);
	v3_cross(f.T + 3, N1, u);
	v3_add(u, f.T, u);
	v3_sub(N3, N1, sdir);
	v3_scale(sdir, 1 / L, sdir);
	sb_printf(b, "%s: K = %.4g x (%.4f / %.4f)^2 = %.4f N/mm", ks_corner_label(c), susp_rate(&v->corner[c]),
		ck->strut_rate, scr_dot(ck->r_H, ck->S_H), ck->K);
	step(st, "eq. 36", "What is maximised: the wheel rate K (eq. 36)",
		"The stiffer the virtual springs, the less the body rolls. The strut adds no constraint, so moving "
		"its joints N1 and N3 leaves S_H and r_H alone and changes only r_s.",
		"K = ks ((r_s . S_H) / (r_H . S_H))^2, N1 and N3 inside their boxes");
	sb_puts(b, "u = ");
	putv(b, u, 3, 4);
	sb_puts(b, " mm/rad, s = ");
	putv(b, sdir, 3, 4);
	sb_printf(b, ", s . u = %.4f mm/rad = r_s . S_H", v3_dot(sdir, u));
	step(st, NULL, "r_s . S_H as the speed of N1 along the strut",
		"With S_H = [v; w] the velocity of N1 in the motion is u = v + w x N1; the strut's rate of change is "
		"its component along the strut.",
		"r_s . S_H = s . u, u = v + w x N1, s = (N3 - N1) / |N3 - N1|");
	sb_puts(b, "at the current mounts dK/dN1 = ");
	putv(b, grad, 3, 4);
	sb_puts(b, ", dK/dN3 = ");
	putv(b, grad + 3, 3, 4);
	sb_puts(b, " N/mm per mm");
	step(st, NULL, "The gradient",
		"Moving N3 turns s only; moving N1 turns s and changes u. The exact gradient lets the optimiser "
		"(NLopt LD_SLSQP, multi-start) walk uphill inside the boxes.",
		"d(s.u)/dN3 = (I - s s^T) u / L; d(s.u)/dN1 = -(I - s s^T) u / L + s x w; dK = 2 ks (s.u) / (r_H.S_H)^2 d(s.u)");
	sb_printf(b, "K %.4f -> %.4f N/mm (%+.2f %%) after %d evaluations from %d starts; N1 ", o->K_before,
		o->K_after, o->gain_pct, res->evaluations, res->starts);
	putv(b, o->N1, 3, 2);
	sb_puts(b, ", N3 ");
	putv(b, o->N3, 3, 2);
	sb_puts(b, " mm");
	snprintf(means, sizeof means, "The best mounts found; the right side mirrors the left. %s writes them into "
		"the model.", apply);
	step(st, NULL, "The optimum", means, "max K over the box");
}

/* the anti-features from S_H: the front-left and rear-left corners' twists,
 * their points' velocities and slopes, the load transfer and the four
 * percentages (g: the geometry at rest, an: its anti-features) */
static void explain_anti(struct steps *st, const struct vehicle *v, const struct geo_vehicle *g, const struct anti *an)
{
	static const int cs[2] = { KS_FL, KS_RL };
	struct sbuf *b = &st->b;
	const struct anti_axle *f = &an->axle[KS_FRONT], *r = &an->axle[KS_REAR];

	for (int k = 0; k < 2; k++) {
		sb_printf(b, "%s%s: S_H per mm of travel T = ", k ? "; " : "", ks_corner_names[cs[k]]);
		putv(b, g->c[cs[k]].T, 6, 5);
	}
	sb_puts(b, " (mm/mm; rad/mm)");
	step(st, NULL, "S_H as the wheel's motion, body held",
		"S_H is the body's twist relative to the wheel carrier; read the other way round it is the carrier's "
		"twist relative to the body, signed so that the wheel rises. Scaled to 1 mm of the wheel centre's rise, "
		"it moves every point of the carrier as the wheel travels in bump.",
		"T = S_H / (the wheel centre's vertical speed under S_H)");

	for (int k = 0; k < 2; k++) {
		const struct geo_corner *c = &g->c[cs[k]];
		sb_printf(b, "%s%s: P ", k ? "; " : "", ks_corner_names[cs[k]]);
		putv(b, c->P, 3, 1);
		sb_puts(b, " moves at ");
		putv(b, c->P_rate, 3, 5);
		sb_puts(b, ", W ");
		putv(b, c->W, 3, 1);
		sb_puts(b, " at ");
		putv(b, c->W_rate, 3, 5);
	}
	sb_puts(b, " mm per mm");
	step(st, NULL, "The velocities of the contact point P and the wheel centre W",
		"A point r of the carrier moves with the twist [v; w] at v + w x r. P is where an outboard brake's "
		"force reaches the carrier (the caliper is on it); W is where an inboard brake's and the drive's do "
		"(through the shafts).",
		"v_P = v + w x P, v_W = v + w x W");

	for (int k = 0; k < 2; k++) {
		const struct geo_corner *c = &g->c[cs[k]];
		sb_printf(b, "%s%s: tan(theta_P) = %.5f, tan(theta_W) = %.5f", k ? "; " : "", ks_corner_names[cs[k]],
			c->sv_slope_P, c->sv_slope_W);
	}
	sb_printf(b, ". Check: 1 kN of braking at FL's P changes its spring's force by 1000 x %.5f / %.4f = %.2f N "
		"(the spring extends)", g->c[KS_FL].sv_slope_P, g->c[KS_FL].motion_ratio,
		1000 * g->c[KS_FL].sv_slope_P / g->c[KS_FL].motion_ratio);
	step(st, NULL, "The side-view slope tan(theta)",
		"By virtual work a longitudinal force F_x at the point does F_x v_x as the wheel rises, a vertical force "
		"F_z does F_z v_z: the linkage turns F_x into the vertical force F_x tan(theta) between the wheel and "
		"the body, the slope of the point's path in the side view (through the side-view instant centre). "
		"Braking pulls P rearward: with tan(theta) > 0 at the front it lifts the body (anti-dive), with "
		"tan(theta) < 0 at the rear it pulls the body down (anti-lift).",
		"tan(theta) = v_x / v_z; the spring's force changes by F_x tan(theta) / ratio");

	sb_printf(b, "L = %.1f mm, h = %.1f mm, L/h = %.4f; brake bias p = %.3g (front %s, rear %s brakes); traction "
		"front share %.3g (drive %s)", an->wheelbase, an->cg_height, an->wheelbase / an->cg_height, an->brake_bias,
		ks_brakes_names[v->drive.brakes[KS_FRONT]], ks_brakes_names[v->drive.brakes[KS_REAR]], an->drive_front,
		ks_drive_names[v->drive.drive]);
	step(st, NULL, "The pitch's load transfer and each axle's share of the force",
		"Braking or accelerating at a, the d'Alembert force m a at the CG, h above the ground, moves m a h / L "
		"of load between the axles, L apart: the body pitches on its springs unless the linkage carries it. "
		"Each axle gets its share of the longitudinal force: the bias p of the braking at the front, 1 - p at "
		"the rear; the traction on the driven axle(s).",
		"transfer = m a h / L; front braking p m a, rear (1 - p) m a");

	sb_printf(b, "anti-dive %.3f %% (at %s), rear anti-lift %.3f %% (at %s); ", f->braking_pct,
		f->brakes_at_W ? "W" : "P", r->braking_pct, r->brakes_at_W ? "W" : "P");
	if (f->drive_share > 0)
		sb_printf(b, "front anti-lift %.3f %%", f->traction_pct);
	else
		sb_puts(b, "front anti-lift: not driven");
	if (r->drive_share > 0)
		sb_printf(b, ", rear anti-squat %.3f %%", r->traction_pct);
	else
		sb_puts(b, ", rear anti-squat: not driven");
	sb_printf(b, " (tan(theta) the mean of left and right: front %.5f braking, %.5f traction; rear %.5f, %.5f)",
		f->slope_brake, f->slope_drive, r->slope_brake, r->slope_drive);
	step(st, NULL, "Anti-dive, anti-lift and anti-squat",
		"The vertical force the linkage makes of an axle's longitudinal force, as a share of the load "
		"transfer: 100 % keeps the body level at that axle, 0 leaves all of the pitch to the springs, more "
		"than 100 pitches it the other way, below 0 adds to the pitch.",
		"anti-dive 100 tan(theta_f) (L/h) p; anti-lift (rear) 100 (-tan(theta_r)) (L/h) (1 - p); anti-squat "
		"100 (-tan(theta_r)) (L/h) share_r; anti-lift (front drive) 100 tan(theta_f) (L/h) share_f");
}

enum ks_status cmd_explain(struct session *s, const struct cmd_args *a, struct rec **out, struct ks_err *err)
{
	const struct vehicle *v = &s->model.veh;
	int topic = a->form->id;
	double ay = args_num(a, A_AY, AY_DEFAULT);
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct kinestatic ks;
	struct steps st = { 0 };
	screw6 w;
	struct rec *r;
	enum ks_status stt;

	if ((stt = veh_config_rest(v, &cfg, err)) || (stt = veh_kinematics(v, &cfg, &k, err)))
		return stt;
	r = rec_obj(NULL, NULL);
	rec_label(rec_str(r, a->cmd->name, gram_lead(a->form)), "explained");
	rec_label(rec_str(r, "vehicle", v->name), "vehicle");
	if (topic == EXPLAIN_ANALYZE) {
		veh_cornering_wrench(v, ay, w);
		if ((stt = veh_kinestatic(&k, w, &ks, err))) {
			rec_free(r);
			return stt;
		}
		rec_label(rec_num(r, "ay", ay, "m/s^2"), "lateral acceleration AY");
		st.arr = rec_table(rec_label(rec_arr(r, "steps"), "steps"), REC_T_SECTION);
		explain_analyze(&st, v, &k, &ks, ay, w);
	} else if (topic == EXPLAIN_ANTI) {
		struct geo_vehicle *g = malloc(sizeof *g);
		struct anti an;
		if (!g || (stt = geo_vehicle_rest(v, g, err)) || (stt = anti_vehicle(v, g, &an, err))) {
			free(g);
			rec_free(r);
			return g ? stt : ks_fail(err, KS_ENOMEM, "out of memory");
		}
		st.arr = rec_table(rec_label(rec_arr(r, "steps"), "steps"), REC_T_SECTION);
		explain_anti(&st, v, g, &an);
		free(g);
	} else if (topic == EXPLAIN_CORNER) {
		struct cornering *c = malloc(sizeof *c);
		if (!c || (stt = corn_solve(v, ay, LOAD_PAPER, c, err))) {
			free(c);
			rec_free(r);
			return c ? stt : ks_fail(err, KS_ENOMEM, "out of memory");
		}
		rec_label(rec_num(r, "ay", ay, "m/s^2"), "lateral acceleration AY");
		st.arr = rec_table(rec_label(rec_arr(r, "steps"), "steps"), REC_T_SECTION);
		explain_corner(&st, v, c, gram_command_name(a, KC_ANALYZE));
		free(c);
	} else {
		const struct command *opt = gram_command(a, KC_OPT);
		const struct gform *f = opt ? &opt->forms[0] : NULL;
		int axle = KS_FRONT;
		struct opt_k_result o;
		char apply[96] = "";
		if (f) /* "opt strut AXLE apply" */
			snprintf(apply, sizeof apply, "%s %s %s %s", opt->name, gram_lead(f), f->pos[0].name,
				gram_opt_key(f, A_APPLY));
		if (!v->box[axle].set)
			axle = KS_REAR;
		if (!v->box[axle].set) {
			rec_free(r);
			return gram_named(a, ks_fail(err, KS_EINPUT, "the vehicle file gives no strut_box for either axle"), err);
		}
		if ((stt = opt_strut_K(v, axle, NULL, &o, err))) {
			rec_free(r);
			return stt;
		}
		rec_label(rec_str(r, "axle", ks_axle_names[axle]), "axle");
		st.arr = rec_table(rec_label(rec_arr(r, "steps"), "steps"), REC_T_SECTION);
		explain_opt(&st, v, &k, &o, axle, apply);
	}
	*out = r;
	return KS_OK;
}
