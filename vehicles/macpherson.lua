-- A MacPherson strut front on the vehicle of Zhou, Kim & Choi (2020): the
-- paper's lower arm and tie rod (its Table 2) now hold the wheel carrier
-- together with a strut instead of the upper arm; the rear is the paper's
-- multi-link (Table 3).  Coordinates ISO 8855 in mm: X forward, Y left,
-- Z up, origin on the ground below the CG.  The left side is given; the
-- right side is its mirror.  (man/guide/macpherson.md; its figures:
-- motion ratio 0.9565, K 27.448 N/mm at the front.)
return vehicle {
  name = "MacPherson front, Zhou, Kim & Choi 2020 rear",
  mass = 1000,            -- kg (the paper's 3000 N at 3 m/s^2)
  cg   = {0, 0, 900},     -- mm

  -- front: MacPherson strut.  The damper tube is fixed to the wheel
  -- carrier along N1 -> N3; its rod slides and turns in it and ends in the
  -- top mount N3, a spherical joint on the body.  The strut holds the
  -- carrier (two constraint wrenches: forces through N3 normal to the
  -- strut's axis); the spring acts along N1-N3; the kingpin (steering)
  -- axis runs from the lower ball joint N8 to the top mount N3.
  front = macpherson {
    contact = {1360, 770, 0}, spring = 30,   -- mm, N/mm
    wheel_center = {1360, 770, 300}, spindle = {1360, 670, 300},
    N1 = {1350, 650, 420},                   -- strut_lower: the strut's lower point (carrier)
    N3 = {1320, 600, 760},                   -- top_mount (body)
    N6 = {1220, 702.5, 336.8},               -- tie_rod_outer (carrier), Table 2
    N7 = {1185, 370, 332},                   -- tie_rod_inner (body), Table 2
    N8 = {1359.5, 736.7, 202},               -- lower_ball_joint, Table 2
    N91 = {1007, 367.5, 219}, N92 = {1334, 353.5, 212},  -- lower arm pivot axis, Table 2
    -- where the optimiser (opt strut) may move the strut: N1 anywhere in
    -- its box as a point of the carrier (the tube follows the new line
    -- N1 -> N3), N3 in its box on the body
    strut_box = {
      N1 = {{1330, 1370}, {600, 700}, {400, 440}},
      N3 = {{1220, 1420}, {500, 700}, {740, 780}},
    },
  },

  -- rear: the paper's multi-link (Table 3); links N4-N5 ... N12-N13,
  -- carrier side first
  rear = multilink {
    contact = {-1340, 760, 0}, spring = 30,
    wheel_center = {-1340, 760, 300}, spindle = {-1340, 660, 300},  -- not in the paper
    N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9},
    N4 = {-1360, 680, 690.9}, N5 = {-1492, 465, 682.9},
    N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9},
    N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9},
    N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9},
    N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9},
    strut_box = {                            -- Table 5, left side
      N1 = {{-1406.2, -1106.2}, {646.6, 946.6}, {211, 361}},
      N3 = {{-1642, -1342}, {315, 615}, {633, 933}},
    },
  },
}
