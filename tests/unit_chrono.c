/* unit_chrono.c - Chrono::Vehicle files in (Chrono import): the three
 * templates of tests/data/chrono (our own numbers in Chrono's format: the
 * paper's corners and the MacPherson of vehicles/macpherson.lua) give back
 * the hardpoints in mm, placed, their springs and the paper's figures; a
 * WheeledVehicle file brings both axles; what is not taken is listed; bad
 * files are refused with the file and the key named, the vehicle untouched. */
#include "check.h"
#include "chrono.h"
#include "cornering.h"
#include "fixtures.h"

#include <unistd.h>

#define DATA "tests/data/chrono/"
#define DEG (180.0 / M_PI)

/* the paper's vehicle and vehicles/macpherson.lua; each again with its
 * rear spring on the trailing link N12-N13 held to the body by the
 * universal joint MultiLink.json gives (its axes unscaled, as Chrono's) */
static struct vehicle paper, mac, paper_link, mac_link;
#define ON_LINK "  rear = multilink { spring_on = \"link\", spring_link = \"N12\", " \
	"ujoint = { chassis = {-0.54, 0.84, 0}, link = {0, 0, 1} },"

static int same_points(const struct corner *a, const struct corner *b, double tol)
{
	const struct susp_layout *L = susp_layout(a->kind);
	if (a->kind != b->kind)
		return 0;
	for (int i = 0; i < L->npts; i++)
		for (int j = 0; j < 3; j++)
			if (!(fabs(a->pt[i][j] - b->pt[i][j]) <= tol)) {
				printf("     %s.%c: %.12g, want %.12g\n", L->pt[i], "xyz"[j], a->pt[i][j], b->pt[i][j]);
				return 0;
			}
	return 1;
}

/* the spring's mount and its link's joint, to the bit */
static int same_link(const struct corner *a, const struct corner *b)
{
	if (a->spring_on == b->spring_on && a->ulink.chain == b->ulink.chain &&
	    !memcmp(a->ulink.chassis, b->ulink.chassis, sizeof a->ulink.chassis) &&
	    !memcmp(a->ulink.link, b->ulink.link, sizeof a->ulink.link))
		return 1;
	printf("     spring_on %d chain %d chassis (%.17g, %.17g, %.17g) link (%.17g, %.17g, %.17g), want %d %d (%.17g, %.17g, "
		"%.17g) (%.17g, %.17g, %.17g)\n", a->spring_on, a->ulink.chain, a->ulink.chassis[0], a->ulink.chassis[1],
		a->ulink.chassis[2], a->ulink.link[0], a->ulink.link[1], a->ulink.link[2], b->spring_on, b->ulink.chain,
		b->ulink.chassis[0], b->ulink.chassis[1], b->ulink.chassis[2], b->ulink.link[0], b->ulink.link[1],
		b->ulink.link[2]);
	return 0;
}

/* replace every a in text (of size n) by b */
static void replace_all(char *text, size_t n, const char *a, const char *b)
{
	char *out = malloc(n), *at, *from = text;
	size_t len = 0;
	if (!out)
		return;
	while ((at = strstr(from, a)) && len + (size_t)(at - from) + strlen(b) < n) {
		len += (size_t)snprintf(out + len, n - len, "%.*s%s", (int)(at - from), from, b);
		from = at + strlen(a);
	}
	snprintf(out + len, n - len, "%s", from);
	snprintf(text, n, "%s", out);
	free(out);
}

/* a copy of DATA/from in build/tests/out with a replaced by b (and a2 by b2);
 * the data directory's file names made to resolve from there (their
 * parents' search reaches the tree's top, tests/data/chrono/...) */
static const char *variant(const char *from, const char *name, const char *a, const char *b, const char *a2,
		const char *b2)
{
	static char path[256];
	char src[256], text[16384];
	FILE *f;
	size_t n;
	snprintf(src, sizeof src, DATA "%s", from);
	snprintf(path, sizeof path, "build/tests/out/%s", name);
	if (!(f = fopen(src, "r")))
		return NULL;
	n = fread(text, 1, sizeof text - 1, f);
	fclose(f);
	text[n] = 0;
	if (!strstr(text, a))
		return NULL;
	replace_all(text, sizeof text, a, b);
	if (a2)
		replace_all(text, sizeof text, a2, b2);
	replace_all(text, sizeof text, "\"chrono/", "\"tests/data/chrono/");
	if (!(f = fopen(path, "w")))
		return NULL;
	fputs(text, f);
	fclose(f);
	return path;
}

static const struct chrono_options front300 = { KS_FRONT, 300, NULL, NULL }, rear300 = { KS_REAR, 300, NULL, NULL };

static void test_templates(void)
{
	static struct vehicle v;
	static struct chrono_import info;
	struct vehicle_kin k, kl;
	struct ks_err err;

	TEST("Chrono import MacPhersonStrut: hardpoints in mm, W keeping the axle's x, contact on the ground, as vehicles/macpherson.lua's front") {
		CHECK(chrono_import(DATA "MacPhersonStrut.json", &paper, &front300, &v, &info, &err) == KS_OK);
		CHECK(info.naxles == 1 && info.a[0].axle == KS_FRONT && info.a[0].kind == SUSP_MACPHERSON);
		CHECK(!strcmp(info.a[0].template_name, "MacPhersonStrut"));
		CHECK(same_points(&v.corner[KS_FL], &mac.corner[KS_FL], 1e-9));
		CHECK(same_points(&v.corner[KS_FR], &mac.corner[KS_FR], 1e-9));
		CHECK(same_points(&v.corner[KS_RL], &paper.corner[KS_RL], 0)); /* the other axle stays */
		CHECK_VEC_DIGITS(info.a[0].offset, ((double[]){ 1400, 0, 326 }), 3, 1e-9);
		CHECK(!v.box[KS_FRONT].set && v.box[KS_REAR].set);
		CHECK(strstr(info.a[0].placed, "strut_box is dropped") != NULL);
	}
	TEST("Chrono import MacPhersonStrut: what was read is said point by point (N3 the top mount from \"Spring\".\"Location Chassis\")") {
		const char *rd = info.a[0].read;
		CHECK(strstr(rd, "N8 \"Control Arm\".\"Location Upright\", N91 \"Control Arm\".\"Location Chassis Back\"") == rd);
		CHECK(strstr(rd, "N3 \"Spring\".\"Location Chassis\"") != NULL);
		CHECK(strstr(rd, "wheel_center \"Spindle\".\"COM\", N1 \"Spring\".\"Location Upright\"") != NULL);
	}
	TEST("Chrono import MacPhersonStrut: the rate is the slope of \"Spring Curve Data\" at the design length (30 N/mm)") {
		CHECK(info.a[0].rate_from == CHRONO_RATE_CURVE);
		CHECK_NEAR(info.a[0].rate, 30, 1e-9);
		CHECK_NEAR(info.a[0].design_length, 344.9638, 5e-5);
		CHECK_NEAR(info.a[0].free_length, 400, 0);
		CHECK(strstr(info.a[0].rate_note, "slope of \"Spring Curve Data\" at the design length 344.964 mm") != NULL);
	}
	TEST("via Chrono: the imported MacPherson gives ratio 0.9565, K 27.448 N/mm") {
		fixture_design_kin(&v, &k);
		CHECK_NEAR(k.c[KS_FL].ratio, 0.9565, 5e-5);
		CHECK_NEAR(k.c[KS_FL].K, 27.448, 5e-4);
	}
	TEST("Chrono import MacPhersonStrut: one note lists what was not taken (masses, centres, inertias, damper, stops, sizes)") {
		const char *nt = info.a[0].not_taken;
		CHECK(strstr(nt, "masses (Spindle, Upright, Control Arm, Strut)") != NULL);
		CHECK(strstr(nt, "centres of mass (Upright, Control Arm)") != NULL);
		CHECK(strstr(nt, "inertias (Spindle, Upright, Control Arm, Strut, Axle)") != NULL);
		CHECK(strstr(nt, "dampers (Shock)") != NULL);
		CHECK(strstr(nt, "spring preload, free length or stops (Spring") != NULL);
		CHECK(strstr(nt, "sizes for drawing (Spindle, Upright, Control Arm, Strut)") != NULL);
		CHECK(strstr(nt, "other") == NULL);
	}
	TEST("Chrono import DoubleWishbone: \"Location Arm\" means spring_on = lower_arm: spring on the arm's ratio 0.6775, K 13.771") {
		CHECK(chrono_import(DATA "DoubleWishbone.json", &mac, &front300, &v, &info, &err) == KS_OK);
		CHECK(v.corner[KS_FL].spring_on == SPRING_ON_LOWER_ARM && info.a[0].spring_on == SPRING_ON_LOWER_ARM);
		CHECK(same_points(&v.corner[KS_FL], &paper.corner[KS_FL], 1e-9));
		CHECK(info.a[0].rate_from == CHRONO_RATE_COEFFICIENT && info.a[0].rate == 30);
		CHECK(strstr(info.a[0].rate_note, "from \"Spring Coefficient\" (30000 N/m)") != NULL);
		fixture_design_kin(&v, &k);
		CHECK_NEAR(k.c[KS_FL].ratio, 0.6775, 5e-5);
		CHECK_NEAR(k.c[KS_FL].K, 13.771, 5e-4);
		CHECK(strstr(info.a[0].not_taken, "bushings (Lower Control Arm)") != NULL);
		CHECK(strstr(info.a[0].not_taken, "inertias (Vehicle-Frame Inertia, Spindle") != NULL);
	}
	TEST("Chrono import DoubleWishbone: the spring at \"Location Upright\" is on the carrier: paper example's K 22.187") {
		const char *p = variant("DoubleWishbone.json", "dw_upright.json", "\"Location Arm\"", "\"Location Upright\"", NULL, NULL);
		CHECK(p && chrono_import(p, &mac, &front300, &v, &info, &err) == KS_OK);
		CHECK(v.corner[KS_FL].spring_on == SPRING_ON_CARRIER);
		fixture_design_kin(&v, &k);
		CHECK_NEAR(k.c[KS_FL].K, 22.187, 5e-4);
	}
	TEST("Chrono import MultiLink: the paper's rear with its spring on the trailing link: the vehicle file's corner, K 4.5131, ratio 0.38786") {
		CHECK(chrono_import(DATA "MultiLink.json", &paper, &rear300, &v, &info, &err) == KS_OK);
		CHECK(v.corner[KS_RL].kind == SUSP_MULTILINK && info.a[0].axle == KS_REAR);
		CHECK(same_points(&v.corner[KS_FL], &paper.corner[KS_FL], 0));
		/* "Upper Arm" is the layout's links N4-N5, N6-N7 sharing N4 = N6,
		 * "Tierod" its steering link N8-N9, "Location Link" N1 a point of
		 * the trailing link N12-N13 on its universal joint: placed, the
		 * file is vehicles/zhou2020.lua's rear with spring_on = "link" */
		CHECK(v.corner[KS_RL].spring_on == SPRING_ON_LINK && info.a[0].spring_on == SPRING_ON_LINK);
		CHECK(same_points(&v.corner[KS_RL], &paper_link.corner[KS_RL], 1e-9));
		CHECK(same_points(&v.corner[KS_RR], &paper_link.corner[KS_RR], 1e-9));
		CHECK(same_link(&v.corner[KS_RL], &paper_link.corner[KS_RL]));
		CHECK(same_link(&v.corner[KS_RR], &paper_link.corner[KS_RR]));
		fixture_design_kin(&v, &k);
		fixture_design_kin(&paper_link, &kl);
		CHECK_NEAR(k.c[KS_RL].ratio, kl.c[KS_RL].ratio, 1e-12);
		CHECK_NEAR(k.c[KS_RL].K, kl.c[KS_RL].K, 1e-9);
		CHECK_NEAR(k.c[KS_RR].K, kl.c[KS_RR].K, 1e-9);
		/* the figures unit_ulink holds against its own closure of the
		 * same corner; a carrier point N1 would give 0.8408 and 21.210 */
		CHECK_NEAR(k.c[KS_RL].ratio, 0.38786, 5e-6);
		CHECK_NEAR(k.c[KS_RL].K, 4.5131, 5e-5);
		CHECK_NEAR(k.c[KS_RR].K, 4.5131, 5e-5);
	}
	TEST("Chrono import MultiLink: the trailing link's universal-joint axes are read; the lateral's are listed") {
		CHECK(strstr(info.a[0].read, "the spring's link N12-N13 on its universal joint \"Trailing Link\".\"Universal Joint Axis "
				"Chassis\" and \"Universal Joint Axis Link\"") != NULL);
		CHECK(strstr(info.a[0].not_taken, "universal-joint axes (Lateral: the same constraint line as an SS link)") != NULL);
	}
	TEST("Chrono import: camber and toe turn the spin axis as Chrono turns the spindle; P is the wheel circle's lowest point") {
		const char *p = variant("MacPhersonStrut.json", "mp_camber.json", "\"Camber Angle (deg)\":         0,\n"
			"  \"Toe Angle (deg)\":            0,", "\"Camber Angle (deg)\": -1.5, \"Toe Angle (deg)\": 0.2,", NULL, NULL);
		const struct corner *c = &v.corner[KS_FL];
		const struct susp_layout *L = susp_layout(SUSP_MACPHERSON);
		vec3 a;
		CHECK(p && chrono_import(p, &paper, &front300, &v, &info, &err) == KS_OK);
		v3_sub(c->pt[L->wheel_center], c->pt[L->spindle], a);
		CHECK_NEAR(v3_norm(a), 100, 1e-9);
		v3_normalize(a, a);
		CHECK_NEAR(asin(-a[2]) * DEG, -1.5, 1e-9);
		CHECK_NEAR(atan2(a[0], fabs(a[1])) * DEG, 0.2, 1e-9);
		CHECK_NEAR(c->pt[SUSP_CONTACT][2], 0, 1e-9);
		CHECK_NEAR(v3_dist(c->pt[SUSP_CONTACT], c->pt[L->wheel_center]), 300, 1e-9);
		CHECK_NEAR(c->pt[L->wheel_center][2], 300 * cos(1.5 / DEG), 1e-6);
		CHECK_NEAR(c->pt[L->wheel_center][0], 1360, 1e-9);
		CHECK_NEAR(info.a[0].camber, -1.5, 0);
	}
	TEST("Chrono import: beyond the curve's ends the rate is the end segment's slope, and the note says so") {
		const char *p = variant("MacPhersonStrut.json", "mp_short.json", "\"Free Length\":              0.4",
			"\"Free Length\": 0.2", NULL, NULL);
		CHECK(p && chrono_import(p, &paper, &front300, &v, &info, &err) == KS_OK);
		CHECK_NEAR(info.a[0].rate, 35, 1e-9);
		CHECK(strstr(info.a[0].rate_note, "beyond the curve's ends") != NULL);
	}
	TEST("Chrono import without a vehicle to replace: the template's own frame, contact 300 mm below W") {
		struct corner c[2];
		struct chrono_axle a;
		const struct susp_layout *L = susp_layout(SUSP_MACPHERSON);
		CHECK(chrono_read_suspension(DATA "MacPhersonStrut.json", 300, c, &a, &err) == KS_OK);
		CHECK_VEC_DIGITS(c[0].pt[L->wheel_center], ((double[]){ -40, 770, -26 }), 3, 1e-9);
		CHECK_VEC_DIGITS(c[0].pt[SUSP_CONTACT], ((double[]){ -40, 770, -326 }), 3, 1e-9);
		CHECK_NEAR(c[1].pt[L->wheel_center][1], -770, 0);
		CHECK(c[0].tyre_radius == 300 && strstr(a.placed, "template's own frame") != NULL);
	}
}

static void test_vehicle(void)
{
	static struct vehicle v, back;
	static struct chrono_import info;
	static struct cornering a, b;
	struct ks_err err;
	struct chrono_options o = { -1, 300, NULL, NULL };

	TEST("Chrono import WheeledVehicle: both axles at their locations, O below the chassis CG: vehicles/macpherson.lua again") {
		CHECK(chrono_import(DATA "vehicle/Vehicle_MacPherson.json", NULL, &o, &v, &info, &err) == KS_OK);
		CHECK(info.naxles == 2 && info.a[0].axle == KS_FRONT && info.a[1].axle == KS_REAR);
		CHECK_NEAR(v.mass, 1000, 1e-9);
		CHECK_VEC_DIGITS(v.cg, ((double[]){ 0, 0, 900 }), 3, 1e-9);
		CHECK(same_points(&v.corner[KS_FL], &mac.corner[KS_FL], 1e-9));
		CHECK(same_points(&v.corner[KS_FR], &mac.corner[KS_FR], 1e-9));
		{
			/* the rear: the MultiLink template as a template import gives it */
			static struct vehicle r;
			static struct chrono_import ri;
			CHECK(chrono_import(DATA "MultiLink.json", &mac, &rear300, &r, &ri, &err) == KS_OK);
			CHECK(same_points(&v.corner[KS_RL], &r.corner[KS_RL], 1e-9));
			CHECK(same_points(&v.corner[KS_RR], &r.corner[KS_RR], 1e-9));
		}
		CHECK(!strcmp(v.name, "kinestat test vehicle: MacPherson front, multi-link rear"));
		CHECK(strstr(info.vehicle_note, "mass 1000 kg and CG (100, 0, 700) mm of the chassis frame") != NULL);
	}
	TEST("Chrono import WheeledVehicle: its cornering is that of vehicles/macpherson.lua with the rear spring on the link (AY 3, both models)") {
		for (int m = 0; m < LOAD_NMODELS; m++) {
			CHECK(corn_solve(&v, 3, (enum load_model)m, &a, &err) == KS_OK);
			CHECK(corn_solve(&mac_link, 3, (enum load_model)m, &b, &err) == KS_OK);
			CHECK_NEAR(a.final.roll, b.final.roll, 1e-9);
			CHECK_NEAR(a.final.pitch, b.final.pitch, 1e-9);
		}
	}
	TEST("Chrono import WheeledVehicle: the vehicle file's and the chassis file's keys not taken are listed") {
		CHECK(strstr(info.vehicle_note, "wheels and brakes (Axles[0], Axles[1]") != NULL);
		CHECK(strstr(info.vehicle_note, "steering (Axles[0], Steering Subsystems") != NULL);
		CHECK(strstr(info.vehicle_note, "driveline and powertrain (Driveline)") != NULL);
		CHECK(strstr(info.vehicle_note, "other keys (Wheelbase)") != NULL);
		CHECK(strstr(info.vehicle_note, "chassis not taken: inertias (Components[0], Components[1])") != NULL);
	}
	TEST("save: an imported vehicle is written and loads back identically") {
		CHECK(fixture_round_trip(&v, "build/tests/out/chrono_saved.lua", &back) == KS_OK);
		CHECK(!memcmp(back.corner, v.corner, sizeof v.corner));
		CHECK(back.mass == v.mass && !memcmp(back.cg, v.cg, sizeof v.cg));
	}
}

/* a refused import: status, message parts, the vehicle untouched */
static void refused(const char *path, const struct vehicle *base, const struct chrono_options *o, enum ks_status want,
		const char *part1, const char *part2)
{
	static struct vehicle v;
	static struct chrono_import info;
	struct ks_err err;
	enum ks_status st;
	memset(&v, 0x5a, sizeof v);
	memset(&info, 0x5a, sizeof info);
	st = chrono_import(path, base, o, &v, &info, &err);
	CHECK(st == want);
	if (st != want)
		printf("     got %d: %s\n", st, st ? err.msg : "ok");
	CHECK(strstr(err.msg, path) != NULL);
	CHECK(strstr(err.msg, part1) != NULL);
	CHECK(!part2 || strstr(err.msg, part2) != NULL);
	if (st && (!strstr(err.msg, path) || !strstr(err.msg, part1) || (part2 && !strstr(err.msg, part2))))
		printf("     message: %s\n", err.msg);
	for (size_t i = 0; i < sizeof v; i++)
		if (((unsigned char *)&v)[i] != 0x5a) {
			CHECK(!"the vehicle was written");
			break;
		}
}

static void test_bad(void)
{
	TEST("bad file: a missing location names the file and the key (\"Control Arm\".\"Location Upright\")") {
		refused(DATA "bad_missing_location.json", &paper, &front300, KS_EINPUT,
			"\"Control Arm\".\"Location Upright\": missing", "lower ball joint N8");
	}
	TEST("bad file: a template kinestat has no model for names \"Template\" and the accepted ones") {
		refused(DATA "bad_template.json", &paper, &front300, KS_EINPUT, "\"Template\": 'SolidAxle'",
			"accepted: DoubleWishbone, MacPhersonStrut, MultiLink");
	}
	TEST("bad file: text that is not JSON names the file, line and column") {
		refused(DATA "bad_not_json.json", &paper, &front300, KS_EINPUT, "bad_not_json.json:4:3: not JSON", NULL);
	}
	TEST("bad file: a key of the wrong type names the key and what it got (\"Spring\".\"Spring Coefficient\")") {
		refused(DATA "bad_type.json", &paper, &front300, KS_EINPUT,
			"\"Spring\".\"Spring Coefficient\": expected a number (the spring rate in N/m), got a string", NULL);
	}
	TEST("bad geometry: a top mount on the strut's lower point names the file, corner and points") {
		const char *p = variant("MacPhersonStrut.json", "mp_mount.json", "[-0.08, 0.6, 0.434]", "[-0.05, 0.65, 0.094]", NULL,
			NULL);
		CHECK(p != NULL);
		refused(p, &paper, &front300, KS_EINPUT, "front corner FL", "top mount (N3) sits on the strut's lower point (N1)");
	}
	TEST("bad use: no tyre radius, no axle (or one for a vehicle file), no vehicle to replace, a missing file: each "
	     "said, nothing written") {
		/* (the words that ask for them are the command's: none here but in "none") */
		struct chrono_options none = { KS_FRONT, 0, "axle", "tyre_radius" }, noaxle = { -1, 300, NULL, NULL };
		refused(DATA "MacPhersonStrut.json", &paper, &noaxle, KS_EINPUT, "axle: say which axle", NULL);
		refused(DATA "MacPhersonStrut.json", NULL, &front300, KS_EINPUT, "load a vehicle first", NULL);
		refused(DATA "no_such_file.json", &paper, &front300, KS_EIO, "cannot open", NULL);
		{
			/* a front axle that states no tyre radius (no wheel_center, no tyre_radius) */
			static struct vehicle bare;
			struct chrono_options neg = { KS_FRONT, -300, NULL, NULL }, noaxle0 = { -1, 0, NULL, NULL };
			bare = paper;
			bare.corner[KS_FL].given &= ~(1u << susp_layout(bare.corner[KS_FL].kind)->wheel_center);
			refused(DATA "MacPhersonStrut.json", &bare, &none, KS_EINPUT, "tyre_radius: a Chrono suspension file "
				"gives no tyre radius and the front axle it replaces states none", "give it as tyre_radius=MM");
			refused(DATA "vehicle/Vehicle_MacPherson.json", &paper, &noaxle0, KS_EINPUT, "tyre_radius: a Chrono "
				"vehicle file gives no tyre radius", "give it (mm)");
			refused(DATA "MacPhersonStrut.json", &paper, &neg, KS_EINPUT, "tyre_radius: give the tyre radius in mm",
				NULL);
			refused(DATA "vehicle/Vehicle_MacPherson.json", &paper, &front300, KS_EINPUT, "axle: a vehicle file "
				"brings both axles", NULL);
		}
	}
	TEST("Chrono import default: a template given no tyre radius takes the replaced axle's (FL's wheel_center: 300 mm)") {
		static struct vehicle v, w;
		static struct chrono_import info, given;
		struct chrono_options none = { KS_FRONT, 0, NULL, NULL };
		struct ks_err err;
		CHECK(chrono_import(DATA "MacPhersonStrut.json", &paper, &none, &v, &info, &err) == KS_OK);
		CHECK(chrono_import(DATA "MacPhersonStrut.json", &paper, &front300, &w, &given, &err) == KS_OK);
		CHECK(info.a[0].tyre_radius == 300 && !memcmp(v.corner, w.corner, sizeof v.corner));
		CHECK(strstr(info.a[0].radius_from, "of the front axle replaced: FL's wheel_center above its contact point"));
		CHECK(strstr(info.a[0].placed, "tyre radius 300 mm, of the front axle replaced") != NULL);
		CHECK(!strcmp(given.a[0].radius_from, "given"));
		{
			/* a corner's own tyre_radius, else the vehicle's */
			static struct vehicle base;
			base = paper;
			base.corner[KS_FL].given &= ~(1u << susp_layout(SUSP_DOUBLE_WISHBONE)->wheel_center);
			base.tyre_radius = 470;
			CHECK(chrono_import(DATA "MacPhersonStrut.json", &base, &none, &v, &info, &err) == KS_OK);
			CHECK(info.a[0].tyre_radius == 470 && strstr(info.a[0].radius_from, "of the vehicle replaced"));
			CHECK_NEAR(v.corner[KS_FL].pt[SUSP_CONTACT][2], 0, 1e-9);
			CHECK_NEAR(v.corner[KS_FL].pt[susp_layout(SUSP_MACPHERSON)->wheel_center][2], 470, 1e-9);
			base.corner[KS_FL].tyre_radius = 320;
			CHECK(chrono_import(DATA "MacPhersonStrut.json", &base, &none, &v, &info, &err) == KS_OK);
			CHECK(info.a[0].tyre_radius == 320 && strstr(info.a[0].radius_from, "FL's tyre_radius"));
		}
	}
	TEST("bad vehicle file: a suspension file not found, or an error in one, names the files and the key") {
		static const struct { const char *to; enum ks_status st; const char *msg; } cases[] = {
			{ "chrono/NoSuchLink.json", KS_EIO,
			  "\"Axles\"[1].\"Suspension Input File\": 'tests/data/chrono/NoSuchLink.json' not found" },
			{ "chrono/bad_type.json", KS_EINPUT,
			  "\"Axles\"[1]: ./tests/data/chrono/bad_type.json: \"Spring\".\"Spring Coefficient\"" },
		};
		struct chrono_options o = { -1, 300, NULL, NULL };
		for (int i = 0; i < 2; i++) {
			const char *p = variant("vehicle/Vehicle_MacPherson.json", "veh_bad.json", "chrono/MultiLink.json",
				cases[i].to, NULL, NULL);
			CHECK(p != NULL);
			refused(p, NULL, &o, cases[i].st, cases[i].msg, NULL);
		}
	}
}

/* the second campaign of hostile Chrono files: each refused or repaired
 * with the file and the key named, the vehicle untouched */
static void test_hostile(void)
{
	static struct vehicle v, back;
	static struct chrono_import info;
	struct chrono_options o = { -1, 300, NULL, NULL };
	struct ks_err err;

	TEST("hostile: \"Spring Curve Data\" whose deformations do not increase: refused, the message reads the "
	     "points before they are freed (0.05 after 0.1)") {
		const char *p = variant("MacPhersonStrut.json", "mp_decreasing.json",
			"[ [-0.15, -5000], [-0.10, -3250], [-0.05, -1750], [0, 0] ]", "[[0.1,0],[0.05,100]]", NULL, NULL);
		CHECK(p != NULL);
		refused(p, &paper, &front300, KS_EINPUT,
			"\"Spring\".\"Spring Curve Data\"[1]: the deformations must increase (0.05 after 0.1)", NULL);
	}
	TEST("hostile: a vehicle \"Name\" that is not UTF-8 (li\\xb2k) is repaired to li\\178k, said in the warning, "
	     "and saves to a file that loads back") {
		const char *p = variant("vehicle/Vehicle_MacPherson.json", "veh_latin1.json",
			"\"kinestat test vehicle: MacPherson front, multi-link rear\"", "\"li\xb2k\"", NULL, NULL);
		CHECK(p && chrono_import(p, NULL, &o, &v, &info, &err) == KS_OK);
		CHECK(v.name && !strcmp(v.name, "li\\178k"));
		CHECK(!strcmp(info.vehicle_name, "li\\178k"));
		CHECK(strstr(info.warning, "veh_latin1.json: \"Name\": byte 3 is not UTF-8 text: taken as 'li\\178k'") != NULL);
		CHECK(fixture_round_trip(&v, "build/tests/out/chrono_latin1.lua", &back) == KS_OK);
		CHECK(back.name && !strcmp(back.name, "li\\178k"));
		CHECK(!memcmp(back.corner, v.corner, sizeof v.corner));
	}
	TEST("hostile: a template's \"Name\" with a stray byte and a NUL is repaired in its record, the warning says so") {
		const char *p = variant("MacPhersonStrut.json", "mp_latin1.json", "\"kinestat test MacPherson strut\"",
			"\"strut \xe9t\\u0000e\"", NULL, NULL);
		CHECK(p && chrono_import(p, &paper, &front300, &v, &info, &err) == KS_OK);
		CHECK(!strcmp(info.a[0].name, "strut \\233t\\000e"));
		CHECK(strstr(info.warning, "mp_latin1.json: \"Name\": byte 7 is not UTF-8 text") != NULL);
		CHECK(!strcmp(v.name, paper.name)); /* (a template keeps the vehicle's name) */
	}
	TEST("hostile: a valid UTF-8 \"Name\" is taken as it is, with no warning") {
		CHECK(chrono_import(DATA "vehicle/Vehicle_MacPherson.json", NULL, &o, &v, &info, &err) == KS_OK);
		CHECK(info.warning[0] == 0);
	}
	TEST("hostile: a key given twice is refused with the file, line, key path and the first's line (Chrono reads "
	     "the first, json-c the last)") {
		const char *p = variant("MacPhersonStrut.json", "mp_dup.json", "\"Free Length\":              0.4,",
			"\"Free Length\": 0.4,\n    \"Free Length\": 0.2,", NULL, NULL);
		CHECK(p != NULL);
		refused(p, &paper, &front300, KS_EINPUT, "mp_dup.json:61:5: \"Spring\".\"Free Length\": the key is given "
			"twice in its object (first at line 60)", "Chrono reads the first");
		/* written with an escape, the same key */
		p = variant("MacPhersonStrut.json", "mp_dup_escape.json", "\"Free Length\":              0.4,",
			"\"Free Length\": 0.4, \"Free\\u0020Length\": 0.2,", NULL, NULL);
		refused(p, &paper, &front300, KS_EINPUT, "\"Spring\".\"Free Length\": the key is given twice", NULL);
		/* at the top, and in an object in an array */
		p = variant("vehicle/Vehicle_MacPherson.json", "veh_dup_top.json", "\"Wheelbase\": 2.7,",
			"\"Wheelbase\": 2.7, \"Template\": \"WheeledVehicle\",", NULL, NULL);
		refused(p, NULL, &o, KS_EINPUT, ": \"Template\": the key is given twice in its object (first at line 8)",
			NULL);
		p = variant("vehicle/Vehicle_MacPherson.json", "veh_dup_axle.json",
			"\"Suspension Location\":    [ -1.24, 0, 0.1 ],", "\"Suspension Location\": [ -1.24, 0, 0.1 ], "
			"\"Suspension Location\": [ -1.5, 0, 0.1 ],", NULL, NULL);
		refused(p, NULL, &o, KS_EINPUT, ": \"Axles\"[1].\"Suspension Location\": the key is given twice", NULL);
	}
	TEST("hostile: the same key in two objects, or a key's name as a value, is no duplicate") {
		const char *p = variant("MacPhersonStrut.json", "mp_not_dup.json", "\"Free Length\":              0.4,",
			"\"Free Length\": 0.4, \"Note\": \"Free Length\", \"Extra\": { \"Free Length\": 1, \"x\": [ { \"Free Length\": 2 }, "
			"{ \"Free Length\": 3 } ] },", NULL, NULL);
		CHECK(p && chrono_import(p, &paper, &front300, &v, &info, &err) == KS_OK);
		if (p && chrono_import(p, &paper, &front300, &v, &info, &err))
			printf("     %s\n", err.msg);
	}
	TEST("hostile: a vehicle file by a relative name from its own directory finds its templates in the parents") {
		char cwd[4096];
		static struct vehicle w;
		static struct chrono_import wi;
		CHECK(getcwd(cwd, sizeof cwd) != NULL);
		CHECK(chrono_import(DATA "vehicle/Vehicle_MacPherson.json", NULL, &o, &w, &wi, &err) == KS_OK);
		CHECK(chdir(DATA "vehicle") == 0);
		CHECK(chrono_import("Vehicle_MacPherson.json", NULL, &o, &v, &info, &err) == KS_OK);
		if (err.msg[0] && info.naxles != 2)
			printf("     %s\n", err.msg);
		CHECK(!strcmp(info.a[0].file, "../../chrono/MacPhersonStrut.json"));
		CHECK(!strcmp(info.a[1].file, "../../chrono/MultiLink.json"));
		CHECK(chdir(cwd) == 0);
		CHECK(!memcmp(v.corner, w.corner, sizeof v.corner) && v.mass == w.mass && !memcmp(v.cg, w.cg, sizeof v.cg));
	}
}

int main(void)
{
	fixture_load("vehicles/zhou2020.lua", &paper);
	fixture_load("vehicles/macpherson.lua", &mac);
	fixture_load(variant("../../../vehicles/zhou2020.lua", "zhou_link.lua", "  rear = multilink {", ON_LINK, NULL, NULL),
		&paper_link);
	fixture_load(variant("../../../vehicles/macpherson.lua", "mac_link.lua", "  rear = multilink {", ON_LINK, NULL, NULL),
		&mac_link);
	test_templates();
	test_vehicle();
	test_bad();
	test_hostile();
	return check_report();
}
