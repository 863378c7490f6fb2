-- A compact rear-drive saloon of the 1980s: double wishbones at the front,
-- semi-trailing arms at the rear (man/guide/trailing-arms.md).
-- Coordinates ISO 8855 in mm: X forward, Y left, Z up, origin on the
-- ground below the CG.  The left side is given; the right side is its
-- mirror.  Wheelbase 2570 mm, track 1410 mm front and rear, tyres
-- 195/65 R14 (rolling radius 290 mm).
return vehicle {
  name = "saloon, semi-trailing-arm rear",
  mass = 1180,            -- kg, with driver
  cg   = {0, 0, 520},     -- mm: 0 ahead of the axle midpoint (1285 mm to each)
  tyre_radius = 290,
  drive = "rear",

  -- front: double wishbones, coil-over on the lower arm's outer end
  front = double_wishbone {
    contact = {1285, 705, 0}, spring = 28,      -- mm, N/mm
    wheel_center = {1285, 705, 290}, spindle = {1285, 605, 290},
    N1 = {1275, 590, 195},                      -- strut_lower: the coil-over's lower eye (carrier)
    N3 = {1300, 520, 640},                      -- strut_upper: its top mount (body)
    N4 = {1275, 615, 545},                      -- upper_ball_joint (carrier)
    N51 = {1180, 380, 540}, N52 = {1400, 380, 552},  -- upper arm pivots, rear and front (body)
    N6 = {1150, 650, 300},                      -- tie_rod_outer: steering arm's end (carrier)
    N7 = {1140, 340, 305},                      -- tie_rod_inner: rack end (body)
    N8 = {1290, 675, 140},                      -- lower_ball_joint (carrier)
    N91 = {1100, 330, 160}, N92 = {1440, 330, 158},  -- lower arm pivots, rear and front (body)
  },

  -- rear: semi-trailing arms.  Each arm is the wheel carrier itself: it
  -- turns about the body axis through its two rubber-bushed pivots on the
  -- subframe, NA outboard and ahead, NB inboard and behind it: the axis is
  -- swept 20 deg from the Y axis in the plan view (NB 109.2 mm behind NA
  -- over 300 mm of Y) and rises 8 mm from NA to NB (1.5 deg in the rear
  -- view, 4.2 deg in the side view), so the wheel toes in as it rises.
  -- The axis meets the wheel's plane 640 mm ahead of the wheel centre and
  -- 30 mm above it (the side-view instant centre, which sets the anti-squat
  -- and the anti-lift), and the transverse plane through the axle 1757 mm
  -- inboard (the front-view instant centre, which sets the camber gain and
  -- the roll centre).  The coil spring sits on the arm between the pivots
  -- and the hub.
  rear = semi_trailing_arm {
    contact = {-1285, 705, 0}, spring = 50,
    wheel_center = {-1285, 705, 290}, spindle = {-1285, 605, 290},
    NA = {-720, 500, 325},                      -- pivot_outer: the arm's outboard front bushing (body)
    NB = {-829.2, 200, 333},                    -- pivot_inner: its inboard rear bushing (body)
    N1 = {-1190, 560, 180},                     -- strut_lower: the spring's seat on the arm (carrier)
    N3 = {-1205, 545, 470},                     -- strut_upper: its seat in the body (body)
    strut_box = {
      N1 = {{-1230, -1150}, {520, 600}, {160, 200}},
      N3 = {{-1260, -1150}, {480, 600}, {440, 500}},
    },
  },
}
