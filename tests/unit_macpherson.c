/* unit_macpherson.c - the MacPherson strut corner: its layout row, the strut
 * chain's wrenches and closure residuals, S_H and K of the example vehicle
 * with a MacPherson front (vehicles/macpherson.lua), its wheel geometry
 * (wheel geometry) at rest and at +40 mm of bump through the geometry core,
 * both cornering solvers, save, and the bad input it must refuse. */
#include "check.h"
#include "cornering.h"
#include "fixtures.h"
#include "model_edit.h"
#include "model_history.h"
#include "travel.h"

#define DEG (180.0 / M_PI)

static struct vehicle mac;

static int pt(const struct corner *c, const char *name)
{
	return susp_point_index(c->kind, name);
}

static void kin_at(const struct corner *c, const struct pose *body, const struct pose *carrier,
		struct corner_state *st, struct corner_kin *k)
{
	struct ks_err err;
	susp_place(c, body, carrier, st);
	if (susp_kinematics(c, st, k, &err)) {
		printf("kinematics failed: %s\n", err.msg);
		exit(1);
	}
}

/* a closed configuration of FL for a body pose */
static int close_at(const struct corner *c, double heave, double roll, double pitch, struct pose *body,
		struct pose *carrier)
{
	struct ks_err err;
	vec3 t = { 0, 0, heave };
	pose_from_euler(roll, pitch, 0, t, body);
	pose_identity(carrier);
	return susp_close(c, body, carrier, &err);
}

static void test_row(void)
{
	TEST("MacPherson: the macpherson row: N1 strut_lower, N3 top_mount, arm N8|N91-N92, rod N6-N7, strut N1->N3") {
		int k = susp_kind_named("macpherson");
		const struct susp_layout *L = susp_layout((enum susp_kind)k);
		CHECK(k == SUSP_MACPHERSON && L != NULL);
		CHECK(susp_point_index(SUSP_MACPHERSON, "top_mount") == susp_point_index(SUSP_MACPHERSON, "N3"));
		CHECK(susp_point_index(SUSP_MACPHERSON, "strut_lower") == susp_point_index(SUSP_MACPHERSON, "N1"));
		CHECK(L->nchains == 3 && L->chain[0].kind == CHAIN_ARM && L->chain[1].kind == CHAIN_ROD &&
		      L->chain[2].kind == CHAIN_SLIDER && L->strut_chain == 2);
		CHECK(!strcmp(L->pt[L->kingpin[0]], "N8") && !strcmp(L->pt[L->kingpin[1]], "N3"));
		CHECK(L->on_body[pt(&mac.corner[KS_FL], "N3")] && !L->on_body[pt(&mac.corner[KS_FL], "N1")]);
		CHECK(L->lower_arm == 0 && L->tie_rod == 1);
	}
	TEST("MacPherson: the vehicle file's macpherson{} gives both front corners, the right one mirrored") {
		CHECK(mac.corner[KS_FL].kind == SUSP_MACPHERSON && mac.corner[KS_FR].kind == SUSP_MACPHERSON);
		CHECK_NEAR(mac.corner[KS_FR].pt[pt(&mac.corner[KS_FR], "N3")][1], -600, 0);
	}
}

static void test_design(void)
{
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct ks_err err;
	veh_config_design(&cfg);
	CHECK(veh_kinematics(&mac, &cfg, &k, &err) == KS_OK);

	TEST("MacPherson front motion ratio 0.9565, K 27.448 N/mm (both sides)") {
		CHECK_NEAR(k.c[KS_FL].ratio, 0.9565, 5e-5);
		CHECK_NEAR(k.c[KS_FL].K, 27.448, 5e-4);
		CHECK_NEAR(k.c[KS_FR].K, 27.448, 5e-4);
		CHECK(k.c[KS_FL].rank == 5);
	}
	TEST("S_H reciprocal to its five constraint wrenches to 1e-9") {
		for (int i = KS_FL; i <= KS_FR; i++)
			for (int w = 0; w < SUSP_NWRENCH; w++)
				CHECK_NEAR(scr_reciprocal(k.c[i].wrench[w], k.c[i].S_H), 0, 1e-9);
	}
	TEST("the rear stays the paper's multi-link (paper example: K 21.210)") {
		CHECK_NEAR(k.c[KS_RL].K, 21.210, 5e-4);
	}
	TEST("MacPherson: the strut's two wrenches are forces through N3 normal to the strut axis N1->N3") {
		const struct corner *c = &mac.corner[KS_FL];
		const double *N1 = c->pt[pt(c, "N1")], *N3 = c->pt[pt(c, "N3")];
		vec3 u, m;
		v3_sub(N3, N1, u);
		v3_normalize(u, u);
		for (int w = 3; w < 5; w++) {
			const double *f = k.c[KS_FL].wrench[w];
			CHECK_NEAR(v3_norm(f), 1, 1e-12);
			CHECK_NEAR(v3_dot(f, u), 0, 1e-12);
			v3_cross(N3, f, m);           /* a pure force through N3: m = N3 x f */
			for (int j = 0; j < 3; j++)
				CHECK_NEAR(f[3 + j], m[j], 1e-9);
		}
		CHECK_NEAR(v3_dot(k.c[KS_FL].wrench[3], k.c[KS_FL].wrench[4]), 0, 1e-12);
	}
}

static void test_closure(void)
{
	const struct corner *c = &mac.corner[KS_FL];
	const struct susp_layout *L = susp_layout(c->kind);
	static const double poses[][3] = { { -40, 0, 0 }, { 40, 0, 0 }, { -20, 0.03, 0.01 }, { 15, -0.04, -0.02 } };

	TEST("MacPherson exact closure: arm and rod lengths kept, N3 on the carrier's strut line, P on the ground") {
		for (size_t p = 0; p < sizeof poses / sizeof poses[0]; p++) {
			struct pose body, carrier;
			struct corner_state st;
			vec3 u0, u, d, x;
			CHECK(close_at(c, poses[p][0], poses[p][1], poses[p][2], &body, &carrier) == KS_OK);
			susp_place(c, &body, &carrier, &st);
			CHECK_NEAR(st.pt[SUSP_CONTACT][2], 0, 1e-9);
			for (const char *const *l = (const char *const[]){ "N8", "N91", "N8", "N92", "N6", "N7", NULL }; *l; l += 2)
				CHECK_NEAR(v3_dist(st.pt[pt(c, l[0])], st.pt[pt(c, l[1])]),
					v3_dist(c->pt[pt(c, l[0])], c->pt[pt(c, l[1])]), 1e-9);
			/* the strut's line: through N1 along the design axis, both carried by the carrier */
			v3_sub(c->pt[pt(c, "N3")], c->pt[pt(c, "N1")], u0);
			v3_normalize(u0, u0);
			pose_rotate(&carrier, u0, u);
			v3_sub(st.pt[pt(c, "N3")], st.pt[pt(c, "N1")], d);
			v3_cross(d, u, x);
			CHECK_NEAR(v3_norm(x), 0, 1e-9);
			CHECK(fabs(v3_dot(d, u) - v3_dist(c->pt[1], c->pt[2])) > 1e-3); /* it slid */
		}
	}
	TEST("MacPherson: S_H is the tangent of the exact closure (the strut's residuals agree with its wrenches)") {
		/* body points seen from the carrier at heave -h and +h: their
		 * velocities are those of the twist S_H, up to one factor */
		const double h = 1e-3;
		struct pose b[2], cr[2], id;
		struct corner_state st;
		struct corner_kin k;
		double scale = 0;
		pose_identity(&id);
		kin_at(c, &id, &id, &st, &k);
		for (int s = 0; s < 2; s++)
			CHECK(close_at(c, s ? h : -h, 0, 0, &b[s], &cr[s]) == KS_OK);
		for (int q = 0; q < L->npts; q++) {
			vec3 y[2], fd, pred;
			if (!L->on_body[q])
				continue;
			for (int s = 0; s < 2; s++) {
				vec3 w;
				pose_apply(&b[s], c->pt[q], w);
				pose_invert_apply(&cr[s], w, y[s]);
			}
			v3_sub(y[1], y[0], fd);
			v3_scale(fd, 1 / (2 * h), fd);
			v3_cross(k.S_H + 3, c->pt[q], pred);
			v3_add(pred, k.S_H, pred);
			if (scale == 0)
				scale = v3_dot(fd, pred) / v3_dot(pred, pred);
			for (int j = 0; j < 3; j++)
				CHECK_NEAR(fd[j], scale * pred[j], 1e-6 * (1 + fabs(fd[j])));
		}
		CHECK(scale != 0);
	}
	TEST("cornering table on a MacPherson: the paper's procedure and the exact check agree to 0.01 deg and 0.1 mm, AY 0..6") {
		static struct cornering a, b;
		struct ks_err err;
		for (int m = 0; m < LOAD_NMODELS; m++)
			for (double ay = 0; ay <= 6.0001; ay += 1.5) {
				CHECK(corn_solve(&mac, ay, (enum load_model)m, &a, &err) == KS_OK);
				CHECK(corn_check(&mac, ay, (enum load_model)m, &b, &err) == KS_OK);
				CHECK_NEAR(a.final.roll * DEG, b.final.roll * DEG, 0.01);
				CHECK_NEAR(a.final.pitch * DEG, b.final.pitch * DEG, 0.01);
				CHECK_NEAR(a.final.heave, b.final.heave, 0.1);
				for (int j = 0; j < 3; j++)
					CHECK_NEAR(a.final.cg[j], b.final.cg[j], 0.1);
				if (ay > 0)
					CHECK(a.final.roll > 0);
			}
	}
	TEST("bad input: a pose the MacPherson cannot reach (the arm, or the strut's axis) is named, the guess kept") {
		struct pose body, carrier;
		struct ks_err err;
		vec3 t = { 0, 0, 700 };
		pose_from_euler(0, 0, 0, t, &body);
		pose_identity(&carrier);
		CHECK(susp_close(c, &body, &carrier, &err) == KS_ECLOSE);
		CHECK(strstr(err.msg, "cannot reach") != NULL);
		CHECK_NEAR(carrier.t[2], 0, 0);
		/* the body pitched by 0.6 rad: the strut's axis is what fails */
		t[2] = 0;
		pose_from_euler(0, 0.6, 0, t, &body);
		CHECK(susp_close(c, &body, &carrier, &err) == KS_ECLOSE);
		CHECK(strstr(err.msg, "cannot close: the strut's axis N1 -> N3 cannot reach the top mount N3") != NULL);
		CHECK_NEAR(carrier.t[2], 0, 0);
	}
}

/* ---- wheel geometry (wheel geometry) through the geometry core ------------------------ */

static void test_geometry(void)
{
	static struct geo_vehicle g;
	static struct travel_row r;
	const struct geo_corner *fl = &g.c[KS_FL];
	struct ks_err err;
	int ok = geo_vehicle_rest(&mac, &g, &err) == KS_OK;

	if (!ok)
		printf("geometry at rest: %s\n", err.msg);
	TEST("MacPherson front-left caster 4.0491 deg")
		CHECK(ok && fabs(fl->caster * DEG - 4.0491) <= 5e-5);
	TEST("MacPherson front-left kingpin inclination 13.7653 deg")
		CHECK(ok && fabs(fl->kpi * DEG - 13.7653) <= 5e-5);
	TEST("MacPherson front-left scrub radius -16.186 mm")
		CHECK(ok && fabs(fl->scrub - -16.186) <= 5e-4);
	TEST("MacPherson front-left mechanical trail 13.799 mm")
		CHECK(ok && fabs(fl->trail - 13.799) <= 5e-4);
	TEST("MacPherson front-left kingpin offset at the wheel centre 57.308 mm")
		CHECK(ok && fabs(fl->kingpin_offset - 57.308) <= 5e-4);
	TEST("MacPherson front kinematic roll-centre height 64.32 mm")
		CHECK(ok && fabs(g.axle[KS_FRONT].rc_height - 64.32) <= 5e-3);
	TEST("MacPherson: the MacPherson kingpin runs through the ball joint N8 and the top mount N3") {
		const struct corner *c = &mac.corner[KS_FL];
		vec3 d, x;
		v3_sub(c->pt[pt(c, "N3")], c->pt[pt(c, "N8")], d);
		v3_normalize(d, d);
		v3_cross(d, fl->k, x);
		CHECK(ok && fl->kingpin == GEO_KINGPIN_JOINTS && v3_norm(x) < 1e-12 && v3_dot(d, fl->k) > 0);
	}
	TEST("wheel geometry sign on a MacPherson: the right corner's caster, KPI, scrub and trail equal the left's") {
		const struct geo_corner *fr = &g.c[KS_FR];
		CHECK(ok);
		CHECK_NEAR(fr->caster, fl->caster, 1e-12);
		CHECK_NEAR(fr->kpi, fl->kpi, 1e-12);
		CHECK_NEAR(fr->scrub, fl->scrub, 1e-9);
		CHECK_NEAR(fr->trail, fl->trail, 1e-9);
		CHECK_NEAR(g.axle[KS_FRONT].rc[1], 0, 1e-9);
	}

	ok = travel_at(&mac, KS_FL, TRAVEL_BUMP, 40, &r, &err) == KS_OK;
	if (!ok)
		printf("travel FL +40: %s\n", err.msg);
	TEST("MacPherson front-left camber at +40 mm bump -0.4856 deg")
		CHECK(ok && fabs(r.c[0].camber * DEG - -0.4856) <= 5e-5);
	TEST("MacPherson front-left toe at +40 mm bump -0.2099 deg")
		CHECK(ok && fabs(r.c[0].toe * DEG - -0.2099) <= 5e-5);
	TEST("MacPherson front roll-centre height at +40 mm bump -1.34 mm "
	     "(the body held: from the design ground)") {
		vec3 rc;
		CHECK(ok);
		/* the row stands on the ground (the body lowered by its heave):
		 * the roll centre in the body's frame is its height above the
		 * design ground with the body held */
		pose_invert_apply(&r.body, r.axle.rc, rc);
		CHECK_NEAR(rc[2], -1.34, 5e-3);
		CHECK_NEAR(r.side_travel[0], 40, 0);
		CHECK_NEAR(r.side_travel[1], 40, 0);
	}
}

/* vehicles/macpherson.lua with one line replaced */
static const char *variant(const char *from, const char *to)
{
	static char path[] = "build/tests/out/macpherson_bad.lua";
	char text[8192], out[8192];
	FILE *f = fopen("vehicles/macpherson.lua", "r");
	size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
	char *at;
	if (f)
		fclose(f);
	text[n] = 0;
	at = strstr(text, from);
	if (!at)
		return NULL;
	snprintf(out, sizeof out, "%.*s%s%s", (int)(at - text), text, to, at + strlen(from));
	return fixture_write(path, out) ? NULL : path;
}

static void test_bad_input(void)
{
	TEST("bad input: a top mount on the strut's lower point: file, line, corner and both points named; nothing loaded") {
		struct vehicle v = mac;
		struct ks_err err;
		const char *p = variant("N3 = {1320, 600, 760}", "N3 = {1350, 650, 420}");
		CHECK(p && vfile_load(p, &v, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "macpherson_bad.lua:") != NULL);
		CHECK(strstr(err.msg, "front corner FL") != NULL);
		CHECK(strstr(err.msg, "top mount (N3) sits on the strut's lower point (N1), so the strut's axis N1 -> N3 is undefined") != NULL);
		CHECK(!memcmp(&v, &mac, sizeof v));
	}
	TEST("bad input: a rank below five names the dependent lines (the tie rod through the top mount)") {
		struct corner c = mac.corner[KS_FL];
		struct ks_err err;
		vec3 u, p1, ref = { 0, 0, 1 };
		/* a tie rod along a line through N3 normal to the strut axis */
		v3_sub(c.pt[2], c.pt[1], u);
		v3_cross(u, ref, p1);
		v3_normalize(p1, p1);
		for (int j = 0; j < 3; j++) {
			c.pt[pt(&c, "N6")][j] = c.pt[2][j] + 100 * p1[j];
			c.pt[pt(&c, "N7")][j] = c.pt[2][j] - 150 * p1[j];
		}
		CHECK(susp_validate(&c, &err) == KS_ESINGULAR);
		CHECK(strstr(err.msg, "rank 4") != NULL);
		CHECK(strstr(err.msg, "N6-N7") != NULL && strstr(err.msg, "strut N1-N3 at N3") != NULL);
	}
	TEST("bad input: spring_on = lower_arm is refused for a MacPherson (its spring acts along the strut)") {
		struct vehicle v = mac;
		struct corner c = mac.corner[KS_FL];
		struct ks_err err;
		const char *p = variant("spring = 30,   -- mm, N/mm", "spring = 30, spring_on = 'lower_arm',");
		CHECK(p && vfile_load(p, &v, &err) == KS_EINPUT);
		CHECK(strstr(err.msg, "spring_on") != NULL && strstr(err.msg, "accepted: carrier") != NULL);
		c.spring_on = SPRING_ON_LOWER_ARM;
		CHECK(susp_validate(&c, &err) == KS_EINPUT && strstr(err.msg, "acts along the strut") != NULL);
	}
	TEST("bad input: a change that breaks the MacPherson leaves the live model as it was") {
		struct model m;
		struct vehicle next;
		struct ks_err err;
		vec3 onto;
		model_init(&m);
		CHECK(model_commit(&m, &mac, "load", &err) == KS_OK);
		v3_copy(mac.corner[KS_FL].pt[1], onto);
		CHECK(model_set_point(&m.veh, ks_target_of_axle(KS_FRONT), "top_mount", onto, &next, &err) != KS_OK);
		CHECK(strstr(err.msg, "N3") != NULL);
		CHECK(!memcmp(&m.veh, &mac, sizeof mac));
		model_free(&m);
	}
}

static void test_save(void)
{
	TEST("save: a MacPherson vehicle is written with macpherson{} and loads back identically") {
		struct vehicle back;
		CHECK(fixture_round_trip(&mac, "build/tests/out/macpherson_saved.lua", &back) == KS_OK);
		CHECK(!memcmp(back.corner, mac.corner, sizeof mac.corner));
		CHECK(!memcmp(back.box, mac.box, sizeof mac.box));
	}
}

int main(void)
{
	fixture_load("vehicles/macpherson.lua", &mac);
	test_row();
	test_design();
	test_closure();
	test_geometry();
	test_bad_input();
	test_save();
	return check_report();
}
