/* tests/layout_row.h - one corner type more, for a test build of the core
 * (tests/unit_layout.c): adding a type that fits the constraint kinds is
 * this one table row.  Five rods, as the multi-link, under another name. */
{
	.name = "five_rods", .title = "five rods (test type)", .npts = 15,
	.pt = { "contact", "N1", "N3", "N4", "N5", "N6", "N7", "N8", "N9", "N10", "N11", "N12", "N13",
		"wheel_center", "spindle" },
	.alias = { "contact_point", "strut_lower", "strut_upper", "rod1_outer", "rod1_inner", "rod2_outer",
		   "rod2_inner", "rod3_outer", "rod3_inner", "rod4_outer", "rod4_inner", "rod5_outer", "rod5_inner",
		   "wheel_centre", "spin_axis" },
	.on_body = { 0, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 0 },
	.optional = { [13] = 1, [14] = 1 }, .wheel_center = 13, .spindle = 14,
	.nchains = 5,
	.chain = { { CHAIN_ROD, 3, 4, 0 }, { CHAIN_ROD, 5, 6, 0 }, { CHAIN_ROD, 7, 8, 0 },
		   { CHAIN_ROD, 9, 10, 0 }, { CHAIN_ROD, 11, 12, 0 } },
	.strut = { 1, 2 }, .strut_chain = -1,
	.kingpin = { SUSP_NOPOINT, SUSP_NOPOINT }, .tie_rod = 2, .lower_arm = -1,
}
