-- The vehicle of Zhou, Kim & Choi (2020) as a real car has it: the paper's
-- hardpoints (vehicles/zhou2020.lua, Tables 1-3 and 5) with what its model
-- leaves out (the paper's Appendix 1; man/guide/rollstiff.md):
--   * a front anti-roll bar: a torsion bar along Y whose arms turn about
--     the line through `pivot` parallel to Y; each arm's end `arm` is tied
--     by a drop link to `link`, a point of the wheel carrier;
--   * tyres of 150 N/mm vertical rate, in series with the suspension (the
--     paper's tyres are rigid);
--   * rubber bushings of 5000 N/mm along each of the five links, which let
--     a side force steer and camber the wheel (`compliance`).
-- Coordinates ISO 8855 in mm: X forward, Y left, Z up, origin on the ground
-- below the CG.  The left side is given; the right side is its mirror.
return vehicle {
  name = "Zhou, Kim & Choi 2020 with a front bar, tyres and bushings",
  mass = 1000,            -- kg
  cg   = {0, 0, 900},     -- mm

  front = double_wishbone {
    contact = {1360, 770, 0}, spring = 30,   -- mm, N/mm
    spring_on = "carrier",
    wheel_center = {1360, 770, 300}, spindle = {1360, 670, 300},
    N1 = {1340, 650, 205}, N3 = {1401.5, 420, 672},
    N4 = {1330, 664.5, 687}, N51 = {1294, 420, 666}, N52 = {1509, 420, 678},
    N6 = {1220, 702.5, 336.8}, N7 = {1185, 370, 332},
    N8 = {1359.5, 736.7, 202}, N91 = {1007, 367.5, 219}, N92 = {1334, 353.5, 212},
    -- the bar: pivot on its axis, a 180 mm arm forward, a 165 mm drop link
    -- up to the carrier; 20 N m per degree of twist, the rate of a solid
    -- steel bar of 22 mm with 1.59 m between its arms (diameter = 22,
    -- active_length = 1591 gives 20.01; over 1 m the same bar gives 31.83)
    antiroll_bar = {
      pivot = {1200, 560, 230}, arm = {1380, 560, 240}, link = {1380, 600, 400},
      rate = 20, link_on = "carrier",
    },
    tyre_rate = 150,      -- N/mm
    bushing = 5000,       -- N/mm along N4-N51, N4-N52, N8-N91, N8-N92 and N6-N7
    strut_box = {
      N1 = {{1190, 1490}, {500, 800}, {205, 355}},
      N3 = {{1251.5, 1551.5}, {270, 570}, {522, 822}},
    },
  },

  rear = multilink {
    contact = {-1340, 760, 0}, spring = 30,
    wheel_center = {-1340, 760, 300}, spindle = {-1340, 660, 300},
    N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9},
    N4 = {-1360, 680, 690.9}, N5 = {-1492, 465, 682.9},
    N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9},
    N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9},
    N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9},
    N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9},
    tyre_rate = 150,
    -- the five links by their body joints: the toe link N8-N9 (link 3, the
    -- one that sets the wheel's toe) stiffer
    bushings = { N5 = 5000, N7 = 5000, N9 = 8000, N11 = 5000, N13 = 5000 },
    strut_box = {
      N1 = {{-1406.2, -1106.2}, {646.6, 946.6}, {211, 361}},
      N3 = {{-1642, -1342}, {315, 615}, {633, 933}},
    },
  },
}
