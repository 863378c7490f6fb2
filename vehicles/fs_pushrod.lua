-- A Formula Student car: double wishbones all round, the front springs on
-- rockers worked by pushrods, the rear springs on rockers worked by pullrods.
-- Plausible figures of a small car (not a real car's): wheelbase 1530 mm,
-- track 1200 mm front and 1180 mm rear, 10 inch wheels (228 mm loaded
-- radius), 280 kg with the driver.  Coordinates ISO 8855 in mm: X forward,
-- Y left, Z up, origin on the ground below the CG.  The left side is given;
-- the right side is its mirror.
--
-- With a rocker the spring is not the strut N1-N3: N1 and N3 stay in the
-- file (every double wishbone has them) and mark where a damper would sit,
-- but the spring's length, motion ratio and wheel rate K are the rocker's.
return vehicle {
  name = "Formula Student, pushrod front, pullrod rear",
  mass = 280,             -- kg, with the driver
  cg   = {0, 0, 280},     -- mm

  -- front: 48/52 weight split, the axle 800 mm ahead of the CG
  front = double_wishbone {
    contact = {800, 600, 0}, spring = 35,      -- N/mm at the spring (about 200 lb/in)
    wheel_center = {800, 600, 228}, spindle = {800, 500, 228},
    N4 = {790, 540, 330},                      -- upper ball joint (3.5 deg of KPI, a little caster)
    N51 = {620, 250, 300}, N52 = {960, 250, 300},    -- upper arm's chassis pivots
    N8 = {800, 555, 120},                      -- lower ball joint
    N91 = {600, 200, 105}, N92 = {1000, 200, 105},   -- lower arm's chassis pivots
    N6 = {730, 545, 150}, N7 = {730, 200, 133},      -- tie rod behind the axle (its inner joint set for little bump steer)
    N1 = {800, 520, 200}, N3 = {800, 250, 450},      -- a damper's line; not the spring (the rocker's)
    -- the pushrod: from the lower arm near its ball joint up and inboard to
    -- the rocker, which turns about an axis along X on the front bulkhead;
    -- the spring-damper lies across the car above the driver's feet
    rocker = {
      rod_on = "lower_arm",
      rod = { {800, 520, 135}, {800, 250, 420} },      -- lower arm point, rocker point
      axis = { {770, 230, 380}, {830, 230, 380} },     -- the rocker's pivot axis (two chassis points)
      spring = { {800, 220, 440}, {800, 40, 450} },    -- rocker point, chassis point
    },
  },

  -- rear: the axle 730 mm behind the CG; pullrods from the upper arms down
  -- to rockers low on the gearbox side, the springs lying across the floor
  rear = double_wishbone {
    contact = {-730, 590, 0}, spring = 60,
    wheel_center = {-730, 590, 228}, spindle = {-730, 490, 228},
    N4 = {-730, 530, 320},
    N51 = {-910, 260, 290}, N52 = {-560, 260, 290},
    N8 = {-730, 545, 110},
    N91 = {-930, 230, 100}, N92 = {-530, 230, 100},
    N6 = {-830, 540, 140}, N7 = {-830, 230, 130},    -- toe link
    N1 = {-730, 500, 200}, N3 = {-730, 250, 420},    -- a damper's line; not the spring
    rocker = {
      rod_on = "upper_arm",                          -- a pullrod: it pulls the rocker up in bump
      rod = { {-730, 500, 305}, {-730, 230, 90} },
      axis = { {-760, 210, 130}, {-700, 210, 130} },
      spring = { {-730, 196, 193}, {-730, 20, 213} },
    },
  },
}
