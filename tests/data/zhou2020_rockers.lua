-- The paper's vehicle (vehicles/zhou2020.lua) with the front's spring on a
-- pushrod rocker, an anti-roll bar whose drop links stand on the rockers and
-- a heave spring across them: the worked example of man/guide/rockers.md.
-- The vehicle of the numerical example of Zhou, Kim & Choi (2020),
-- Tables 1-3 (hardpoints) and Table 5 (feasible strut-mount boxes).
-- Coordinates ISO 8855 in mm: X forward, Y left, Z up, origin on the ground
-- below the CG.  The left side is given; the right side is its mirror.
return vehicle {
  name = "Zhou, Kim & Choi 2020, front rockers, bar and heave spring",
  mass = 1000,            -- kg (the paper's 3000 N at 3 m/s^2)
  cg   = {0, 0, 900},     -- mm

  -- front: double wishbone (Table 2).  The paper's text and Table 2 put the
  -- strut on the lower arm, but its model (and so its figures) takes N1 as a
  -- point of the wheel carrier: spring_on = "carrier" keeps the paper's
  -- figures (K 22.19 N/mm); spring_on = "lower_arm" gives the arm-mounted
  -- strut (motion ratio 0.6775, K 13.77 N/mm).
  front = double_wishbone {
    contact = {1360, 770, 0}, spring = 30,   -- mm, N/mm
    spring_on = "carrier",
    -- the wheel: the paper gives none; a 300 mm wheel centre above the
    -- contact point, the spin axis along Y
    wheel_center = {1360, 770, 300}, spindle = {1360, 670, 300},
    N1 = {1340, 650, 205},                   -- strut, lower joint (carrier side)
    N3 = {1401.5, 420, 672},                 -- strut, upper joint (body)
    N4 = {1330, 664.5, 687},                 -- upper ball joint
    N51 = {1294, 420, 666}, N52 = {1509, 420, 678},   -- upper arm pivot axis
    N6 = {1220, 702.5, 336.8},               -- tie rod, outer
    N7 = {1185, 370, 332},                   -- tie rod, inner
    N8 = {1359.5, 736.7, 202},               -- lower ball joint
    N91 = {1007, 367.5, 219}, N92 = {1334, 353.5, 212},  -- lower arm pivot axis
    rocker = { rod_on = "lower_arm", rod = { {1350, 700, 215}, {1350, 440, 640} },
               axis = { {1300, 380, 600}, {1400, 380, 600} },
               spring = { {1350, 400, 680}, {1350, 150, 700} } },
    antiroll_bar = { pivot = {1250, 430, 500}, arm = {1350, 430, 500}, link = {1350, 430, 600}, rate = 10,
                     link_on = "rocker" },
    heave_spring = { rate = 50, left = {1350, 380, 650}, right = {1350, -380, 650} },
    strut_box = {                            -- Table 5, left side
      N1 = {{1190, 1490}, {500, 800}, {205, 355}},
      N3 = {{1251.5, 1551.5}, {270, 570}, {522, 822}},
    },
  },

  -- rear: multi-link (Table 3); links N4-N5 ... N12-N13, carrier side first
  rear = multilink {
    contact = {-1340, 760, 0}, spring = 30,
    wheel_center = {-1340, 760, 300}, spindle = {-1340, 660, 300},  -- not in the paper
    N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9},
    N4 = {-1360, 680, 690.9}, N5 = {-1492, 465, 682.9},
    N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9},
    N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9},
    N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9},
    N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9},
    strut_box = {
      N1 = {{-1406.2, -1106.2}, {646.6, 946.6}, {211, 361}},
      N3 = {{-1642, -1342}, {315, 615}, {633, 933}},
    },
  },
}
