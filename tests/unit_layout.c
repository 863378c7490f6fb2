/* unit_layout.c - a corner type is one row of the layout table: built with
 * tests/layout_row.h added to the table (KS_TEST_LAYOUT), the vehicle-file
 * vocabulary, the analysis and save know the new type "five_rods" with no
 * other change.  Its row repeats the multi-link, so the paper's rear
 * figures (K 21.210 N/mm, ratio 0.8408) must come back for it. */
#include "check.h"
#include "fixtures.h"

static const char file_text[] =
	"return vehicle {\n"
	"  name = 'five rods at the rear', mass = 1000, cg = {0, 0, 900},\n"
	"  front = double_wishbone {\n"
	"    contact = {1360, 770, 0}, spring = 30,\n"
	"    N1 = {1340, 650, 205}, N3 = {1401.5, 420, 672}, N4 = {1330, 664.5, 687},\n"
	"    N51 = {1294, 420, 666}, N52 = {1509, 420, 678}, N6 = {1220, 702.5, 336.8},\n"
	"    N7 = {1185, 370, 332}, N8 = {1359.5, 736.7, 202}, N91 = {1007, 367.5, 219},\n"
	"    N92 = {1334, 353.5, 212},\n"
	"  },\n"
	"  rear = five_rods {\n"
	"    contact = {-1340, 760, 0}, spring = 30,\n"
	"    N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9},\n"
	"    rod1_outer = {-1360, 680, 690.9}, rod1_inner = {-1492, 465, 682.9},\n"
	"    N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9},\n"
	"    N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9},\n"
	"    N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9},\n"
	"    N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9},\n"
	"  },\n"
	"}\n";

int main(void)
{
	struct vehicle v, back;
	struct vehicle_config cfg;
	struct vehicle_kin k;
	struct ks_err err;
	int kind = susp_kind_named("five_rods");

	TEST("layout: the test row is a corner type of its own") {
		CHECK(kind >= 0 && kind == susp_nkinds() - 1);
		CHECK(susp_point_index((enum susp_kind)kind, "rod3_inner") == 8);
	}
	TEST("layout: a vehicle file uses the new type by its constructor and aliases") {
		CHECK(fixture_write("build/tests/out/five_rods.lua", file_text) == 0);
		CHECK(vfile_load("build/tests/out/five_rods.lua", &v, &err) == KS_OK);
		CHECK((int)v.corner[KS_RL].kind == kind && (int)v.corner[KS_RR].kind == kind);
	}
	TEST("layout: the new type's S_H, ratio and K are the multi-link's (paper example, rear)") {
		veh_config_design(&cfg);
		CHECK(veh_kinematics(&v, &cfg, &k, &err) == KS_OK);
		CHECK_NEAR(k.c[KS_RL].ratio, 0.8408, 5e-5);
		CHECK_NEAR(k.c[KS_RL].K, 21.210, 5e-4);
		CHECK_NEAR(k.c[KS_RR].K, 21.210, 5e-4);
		for (int w = 0; w < SUSP_NWRENCH; w++)
			CHECK_NEAR(scr_reciprocal(k.c[KS_RL].wrench[w], k.c[KS_RL].S_H), 0, 1e-9);
	}
	TEST("layout: save writes the new type and it loads back identically") {
		CHECK(fixture_round_trip(&v, "build/tests/out/five_rods_saved.lua", &back) == KS_OK);
		CHECK(!memcmp(back.corner, v.corner, sizeof v.corner));
	}
	return check_report();
}
