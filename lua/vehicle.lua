-- vehicle.lua - the vocabulary of kinestat vehicle files.
--
-- Loaded by kinestat (src/cmd/lua_vehicle.c) into a trusted environment; the
-- vehicle file itself runs in a sandbox that sees only these constructors
-- and a few safe libraries.  Each constructor checks its table and returns a
-- plain table for the C side; errors name the file and line of the call.
--
-- The hardpoint names and their aliases come from the C layout table
-- (`layouts`, passed in by the loader), and so do the corner keys and their
-- names (`corners`: front -> "front corner FL", ...), so there is one list;
-- so do the words of the load setup (`words`: the drives, the kinds of
-- brakes and the axles, each list led by its default; `words.all`, the
-- drive of every wheel).
local layouts, corners, where, suggest, words = ...

-- the file:line of the constructor call being checked (set on entry)
local loc = "?"
local function fail(msg) error(loc .. ": " .. msg, 0) end

local function is_finite(x)
  return type(x) == "number" and x == x and x ~= math.huge and x ~= -math.huge
end

local function point(ctx, name, p)
  if type(p) ~= "table" then
    fail(string.format("%s: %s: expected {x, y, z} in mm, got %s", ctx, name, type(p)))
  end
  local out = {}
  for i, axis in ipairs({ "x", "y", "z" }) do
    local v = p[i]
    if v == nil then v = p[axis] end
    if type(v) ~= "number" then
      fail(string.format("%s: %s: coordinate %s is %s, not a number", ctx, name, axis,
        v == nil and "missing" or type(v)))
    end
    out[i] = v -- (its value, finite and in range, is the core's to check)
  end
  if #p > 3 then fail(string.format("%s: %s: expected three coordinates, got %d", ctx, name, #p)) end
  return out
end

local function box(ctx, b)
  if type(b) ~= "table" then fail(ctx .. ": strut_box: expected { N1 = {...}, N3 = {...} }") end
  local out = {}
  for k in pairs(b) do
    if k ~= "N1" and k ~= "N3" then
      fail(string.format("%s: strut_box: unknown joint '%s' (the box holds N1 and N3)", ctx, tostring(k)))
    end
  end
  for _, j in ipairs({ "N1", "N3" }) do
    local r = b[j]
    if type(r) ~= "table" then fail(string.format("%s: strut_box.%s: missing (expected {{xmin, xmax}, {ymin, ymax}, {zmin, zmax}})", ctx, j)) end
    out[j] = {}
    for i, axis in ipairs({ "x", "y", "z" }) do
      local iv = r[i]
      if type(iv) ~= "table" then fail(string.format("%s: strut_box.%s: axis %s is missing (expected {min, max})", ctx, j, axis)) end
      local lo, hi = iv[1], iv[2]
      if type(lo) ~= "number" or type(hi) ~= "number" then
        fail(string.format("%s: strut_box.%s: axis %s: expected {min, max} in mm", ctx, j, axis))
      end
      out[j][i] = { lo, hi } -- (the core checks the values: veh_box_check)
    end
  end
  return out
end

-- a rate or size: the vocabulary checks that it is a number; its value is
-- the core's to check (susp_rate_check, one wording for every rate)
local function number(ctx, name, v, unit)
  if type(v) ~= "number" then
    fail(string.format("%s: %s: expected a number (%s), got %s", ctx, name, unit, type(v)))
  end
  return v
end

local function one_of(list, v)
  for _, w in ipairs(list) do
    if v == w then return true end
  end
  return false
end

-- the word v of a field, one of list (else "... is not WHAT (accepted: ...)")
local function accepted(ctx, field, v, list, what)
  if not one_of(list, v) then
    fail(string.format("%s: %s: %s is not %s (accepted: %s)", ctx, field,
      type(v) == "string" and ("'" .. v .. "'") or type(v), what, table.concat(list, ", ")))
  end
  return v
end

-- antiroll_bar = { pivot, arm, link, rate | diameter + active_length, link_on }
local bar_fields = { "pivot", "arm", "link", "rate", "diameter", "active_length", "link_on" }
local function antiroll_bar(ctx, L, b)
  if type(b) ~= "table" then
    fail(ctx .. ": antiroll_bar: expected { pivot = {...}, arm = {...}, link = {...}, rate = N m/deg }")
  end
  local out = {}
  for k, v in pairs(b) do
    if k == "pivot" or k == "arm" or k == "link" then
      out[k] = point(ctx, "antiroll_bar." .. k, v)
    elseif k == "rate" then
      out.rate = number(ctx, "antiroll_bar.rate", v, "N m per degree of twist")
    elseif k == "diameter" or k == "active_length" then
      out[k] = number(ctx, "antiroll_bar." .. k, v, "mm, a solid steel bar")
    elseif k == "link_on" then
      local on = { table.unpack(L.bar_mounts) }
      on[#on + 1] = "rocker"
      out.link_on = accepted(ctx, "antiroll_bar.link_on", v, on, "where a " .. L.kind .. "'s drop link can sit")
    else
      fail(string.format("%s: antiroll_bar: unknown field '%s' (%s)", ctx, tostring(k), table.concat(bar_fields, ", ")))
    end
  end
  for _, k in ipairs({ "pivot", "arm", "link" }) do
    if not out[k] then fail(string.format("%s: antiroll_bar: missing %s", ctx, k)) end
  end
  local steel = out.diameter or out.active_length
  if out.rate and steel then
    fail(ctx .. ": antiroll_bar: give either rate or diameter + active_length, not both")
  end
  if steel and not (out.diameter and out.active_length) then
    fail(ctx .. ": antiroll_bar: a steel bar needs both diameter and active_length (mm)")
  end
  if not out.rate and not steel then
    fail(ctx .. ": antiroll_bar: missing rate (N m per degree of twist, or diameter + active_length)")
  end
  return out
end

-- heave_spring = { rate = N/mm, left = rocker point, right = rocker point }
local heave_fields = { "rate", "left", "right" }
local function heave_spring(ctx, h)
  if type(h) ~= "table" then
    fail(ctx .. ": heave_spring: expected { rate = N/mm, left = {x, y, z}, right = {x, y, z} }")
  end
  local out = {}
  for k, v in pairs(h) do
    if k == "left" or k == "right" then
      out[k] = point(ctx, "heave_spring." .. k, v)
    elseif k == "rate" then
      out.rate = number(ctx, "heave_spring.rate", v, "N/mm")
    else
      fail(string.format("%s: heave_spring: unknown field '%s' (%s)", ctx, tostring(k), table.concat(heave_fields, ", ")))
    end
  end
  for _, k in ipairs(heave_fields) do
    if not out[k] then fail(string.format("%s: heave_spring: missing %s", ctx, k)) end
  end
  return out
end

-- rocker = { rod_on = "lower_arm" | "upper_arm" | "carrier", rod = { member point, rocker point },
--            axis = { body point A, body point B }, spring = { rocker point, body point } }
local rocker_fields = { "rod_on", "rod", "axis", "spring" }
local rocker_pairs = { rod = "{ member point, rocker point }", axis = "{ body point A, body point B }",
  spring = "{ rocker point, body point }" }
local function rocker(ctx, L, r)
  if type(r) ~= "table" then
    fail(ctx .. ": rocker: expected { rod_on = ..., rod = {...}, axis = {...}, spring = {...} }")
  end
  local out = {}
  for k, v in pairs(r) do
    if rocker_pairs[k] then
      if type(v) ~= "table" or #v ~= 2 then
        fail(string.format("%s: rocker.%s: expected two points %s in mm", ctx, k, rocker_pairs[k]))
      end
      out[k] = { point(ctx, "rocker." .. k, v[1]), point(ctx, "rocker." .. k, v[2]) }
    elseif k == "rod_on" then
      out.rod_on = accepted(ctx, "rocker.rod_on", v, L.rocker_on, "a member of a " .. L.kind .. " the rod can sit on")
    else
      fail(string.format("%s: rocker: unknown field '%s' (%s)", ctx, tostring(k), table.concat(rocker_fields, ", ")))
    end
  end
  for _, k in ipairs(rocker_fields) do
    if not out[k] then fail(string.format("%s: rocker: missing %s", ctx, k)) end
  end
  return out
end

-- bushings = { N51 = ..., ... }: keyed by each link's body joint
local function bushings(ctx, L, b)
  if type(b) ~= "table" then fail(ctx .. ": bushings: expected { " .. L.links[1] .. " = N/mm, ... }") end
  local canon, keys = {}, {}
  for i, n in ipairs(L.names) do canon[n] = n; canon[L.aliases[i]] = n end
  for _, k in ipairs(L.links) do keys[k] = true end
  local out = {}
  for k, v in pairs(b) do
    local n = type(k) == "string" and canon[k]
    if not (n and keys[n]) then
      local list = {}
      for i, key in ipairs(L.links) do list[#list + 1] = key .. " (" .. L.link_names[i] .. ")" end
      fail(string.format("%s: bushings: '%s' is not a link's body joint (a %s has %s)", ctx, tostring(k), L.kind,
        table.concat(list, ", ")))
    end
    if out[n] then fail(string.format("%s: bushings: %s is given twice (as %s and an alias)", ctx, n, k)) end
    out[n] = number(ctx, "bushings." .. k, v, "N/mm along the link")
  end
  return out
end

-- ujoint = { chassis = {x, y, z}, link = {x, y, z} }: the axes of the
-- universal joint that holds a spring's link to the body (their values are
-- the core's to check: not zero, normal)
local function ujoint(ctx, u)
  if type(u) ~= "table" then fail(ctx .. ": ujoint: expected { chassis = {x, y, z}, link = {x, y, z} }") end
  local out = {}
  for k, v in pairs(u) do
    if k == "chassis" or k == "link" then
      out[k] = point(ctx, "ujoint." .. k, v)
    else
      fail(string.format("%s: ujoint: unknown field '%s' (chassis, link)", ctx, tostring(k)))
    end
  end
  for _, k in ipairs({ "chassis", "link" }) do
    if not out[k] then fail(string.format("%s: ujoint: missing %s (an axis {x, y, z})", ctx, k)) end
  end
  return out
end

-- the checks of one corner, run by vehicle{} once it knows which corner it is
local function check_corner(ctx, c)
  local kind, t = c.kind, c.raw
  local L = layouts[kind]
  local canon = {}
  for i, n in ipairs(L.names) do canon[n] = n; canon[L.aliases[i]] = n end
  local optional = {}
  for _, n in ipairs(L.optional) do optional[n] = true end
  local out = { kind = kind, points = {}, where = c.where }
  for k, v in pairs(t) do
    if k == "spring" then
      if not is_finite(v) or v < 0 then fail(ctx .. ": spring: expected a rate >= 0 in N/mm") end
      out.spring = v
    elseif k == "spring_off" then
      if type(v) ~= "boolean" then fail(ctx .. ": spring_off: expected true or false") end
      out.spring_off = v
    elseif k == "strut_box" then
      out.strut_box = box(ctx, v)
    elseif k == "tyre_radius" then
      if not is_finite(v) or v <= 0 then fail(ctx .. ": tyre_radius: expected a radius > 0 in mm") end
      out.tyre_radius = v
    elseif k == "tyre_rate" then
      out.tyre_rate = number(ctx, "tyre_rate", v, "N/mm, vertical; leave it out for a rigid tyre")
    elseif k == "bushing" then
      out.bushing = number(ctx, "bushing", v, "N/mm along each of the five links")
    elseif k == "bushings" then
      out.bushings = bushings(ctx, L, v)
    elseif k == "antiroll_bar" then
      out.antiroll_bar = antiroll_bar(ctx, L, v)
    elseif k == "rocker" then
      out.rocker = rocker(ctx, L, v)
    elseif k == "heave_spring" then
      out.heave_spring = heave_spring(ctx, v)
    elseif k == "rack" then
      -- a position, not a hardpoint: the steering rack's travel (mm, + left)
      -- in the position the file describes; save writes it for steered wheels
      if not is_finite(v) then fail(ctx .. ": rack: expected the rack travel in mm (+ to the left)") end
      out.rack = v
    elseif k == "spring_on" then
      local ok = false
      for _, m in ipairs(L.mounts) do ok = ok or v == m end
      if not ok then
        fail(string.format("%s: spring_on: %s is not where a %s's strut can sit (accepted: %s)", ctx,
          type(v) == "string" and ("'" .. v .. "'") or type(v), kind, table.concat(L.mounts, ", ")))
      end
      out.spring_on = v
    elseif k == "spring_link" then
      -- the rod N1 sits on with spring_on = "link", by its carrier point
      if type(v) ~= "string" or not canon[v] then
        fail(string.format("%s: spring_link: %s is not a hardpoint of a %s (name the link by its carrier point: %s)",
          ctx, type(v) == "string" and ("'" .. v .. "'") or type(v), kind, table.concat(L.rods, ", ")))
      end
      out.spring_link = canon[v]
    elseif k == "ujoint" then
      out.ujoint = ujoint(ctx, v)
    elseif type(k) == "string" and canon[k] then
      local n = canon[k]
      if out.points[n] then fail(string.format("%s: %s is given twice (as %s and an alias)", ctx, n, k)) end
      out.points[n] = point(ctx, k, v)
    else
      local guess = type(k) == "string" and suggest(k, kind)
      fail(string.format("%s: unknown hardpoint '%s'%s (a %s has %s)", ctx, tostring(k),
        guess and ("; did you mean '" .. guess .. "'?") or "", kind, table.concat(L.names, ", ")))
    end
  end
  for _, n in ipairs(L.names) do
    if not out.points[n] and not optional[n] then
      fail(string.format("%s: missing hardpoint %s (a %s)", ctx, n, kind))
    end
  end
  if out.spring == nil then fail(ctx .. ": missing spring (the strut spring rate in N/mm)") end
  if out.spring_on == "link" and not (out.spring_link and out.ujoint) then
    fail(string.format("%s: spring_on = \"link\" needs %s (the link N1 sits on, by its carrier point: %s)", ctx,
      out.spring_link and "ujoint = { chassis = {x, y, z}, link = {x, y, z} } (its universal joint's axes)" or
      "spring_link", table.concat(L.rods, ", ")))
  end
  if (out.spring_link or out.ujoint) and out.spring_on ~= "link" then
    fail(string.format("%s: %s: the spring's link applies only with spring_on = \"link\"", ctx,
      out.spring_link and "spring_link" or "ujoint"))
  end
  if out.bushings and not out.bushing then
    for i, key in ipairs(L.links) do
      if not out.bushings[key] then
        fail(string.format("%s: bushings: no rate for link %s (give bushings.%s, or bushing = N/mm for every link)",
          ctx, L.link_names[i], key))
      end
    end
  end
  return out
end

-- a constructor hands the file a token too: the kind, the table and the
-- line stay here, so that vehicle{} takes only what a constructor made (a
-- hand-made {kind = ..., raw = ..., where = ...} is no suspension)
local made = setmetatable({}, { __mode = "k" })
local V = {}
-- the constructors' names, for messages: "double_wishbone{...} or multilink{...}"
local kinds = {}
for kind in pairs(layouts) do kinds[#kinds + 1] = kind .. "{...}" end
table.sort(kinds)
kinds = table.concat(kinds, ", "):gsub(", ([^,]*)$", " or %1")
for kind in pairs(layouts) do
  V[kind] = function(t)
    loc = where(2)
    if type(t) ~= "table" then fail(kind .. ": expected a table of hardpoints") end
    local token = {}
    made[token] = { kind = kind, raw = t, where = loc }
    return token
  end
end

-- what a value the file gives is, for a message: 1.5, 'both', table
local function given(v)
  if is_finite(v) then return tostring(v) end
  if type(v) == "number" then return "a number that is not finite" end
  if type(v) == "string" then return "'" .. v .. "'" end
  return type(v)
end

-- a front share of a force (the braking's, the traction's): 0 .. 1
local function share(name, v, force)
  if not is_finite(v) or v < 0 or v > 1 then
    fail(string.format("vehicle: %s: expected the front share of the %s force, a number 0 .. 1 (got %s)", name,
      force, given(v)))
  end
  return v
end

-- brakes = { front = "outboard" | "inboard", rear = ... }: either axle may be left out
local function brakes(b)
  local kinds = table.concat(words.brakes, '" | "')
  if type(b) ~= "table" then
    fail(string.format('vehicle: brakes: expected { %s = "%s", %s = ... } (got %s)', words.axles[1], kinds,
      words.axles[2], given(b)))
  end
  local out = {}
  for k, v in pairs(b) do
    if not one_of(words.axles, k) then
      fail(string.format("vehicle: brakes: unknown axle %s (%s)", type(k) == "string" and ("'" .. k .. "'") or
        given(k), table.concat(words.axles, ", ")))
    end
    if not one_of(words.brakes, v) then
      fail(string.format("vehicle: brakes.%s: %s is not where an axle's brakes can sit (accepted: %s)", k, given(v),
        table.concat(words.brakes, ", ")))
    end
    out[k] = v
  end
  return out
end

local fields = { "name", "mass", "cg", "tyre_radius", "brake_bias", "drive", "drive_front", "brakes", "gravity" }
for k in pairs(corners) do fields[#fields + 1] = k end
table.sort(fields)

-- vehicle{} hands the file a token; the checked vehicle stays here, out of
-- the file's reach, so that nothing the file does afterwards can change it
local checked = setmetatable({}, { __mode = "k" })
local function fetch(token) return checked[token] end

function V.vehicle(t)
  loc = where(2)
  if type(t) ~= "table" then fail("vehicle: expected a table") end
  local out = { where = loc }
  for k, v in pairs(t) do
    if k == "name" then
      if type(v) ~= "string" then fail("vehicle: name must be a string") end
      local nul = string.find(v, "\0", 1, true)
      if nul then fail(string.format("vehicle: name: byte %d is a NUL (a name is text)", nul)) end
      local ok, bad = utf8.len(v)
      if not ok then fail(string.format("vehicle: name: byte %d is not UTF-8 text (a name is text)", bad)) end
      out.name = v
    elseif k == "mass" then
      if not is_finite(v) or v <= 0 then fail("vehicle: mass must be a number > 0 (kg)") end
      out.mass = v
    elseif k == "cg" then
      out.cg = point("vehicle", "cg", v)
    elseif k == "tyre_radius" then
      if not is_finite(v) or v <= 0 then fail("vehicle: tyre_radius: expected a radius > 0 in mm") end
      out.tyre_radius = v
    elseif k == "brake_bias" then
      out.brake_bias = share(k, v, "braking")
    elseif k == "drive_front" then
      out.drive_front = share(k, v, "traction")
    elseif k == "drive" then
      if not one_of(words.drive, v) then
        fail(string.format("vehicle: drive: %s does not name the driven axle(s) (accepted: %s)", given(v),
          table.concat(words.drive, ", ")))
      end
      out.drive = v
    elseif k == "brakes" then
      out.brakes = brakes(v)
    elseif k == "gravity" then
      if type(v) ~= "boolean" then fail(string.format("vehicle: gravity: expected true or false (got %s)", given(v))) end
      out.gravity = v
    elseif corners[k] then
      local c = made[v]
      if not c then
        fail(string.format("vehicle: %s must be a suspension (%s)", k, kinds))
      end
      local here = loc
      loc = c.where -- the corner's own line
      out[k] = check_corner(corners[k], c)
      loc = here
    else
      fail(string.format("vehicle: unknown field '%s' (%s)", tostring(k), table.concat(fields, ", ")))
    end
  end
  for _, k in ipairs({ "mass", "cg" }) do
    if out[k] == nil then fail("vehicle: missing " .. k) end
  end
  if not (out.front or (out.FL and out.FR)) then fail("vehicle: missing front (the left front corner)") end
  if not (out.rear or (out.RL and out.RR)) then fail("vehicle: missing rear (the left rear corner)") end
  -- the traction splits front/rear only when every wheel is driven
  if out.drive_front ~= nil and out.drive ~= words.all then
    fail(string.format('vehicle: drive_front: only drive = "%s" splits the traction force between the axles; '
      .. "this vehicle's drive is %s%s", words.all, out.drive or words.drive[1], out.drive and "" or " (the default)"))
  end
  out.name = out.name or "unnamed vehicle"
  local token = {}
  checked[token] = out
  return token
end

return V, fetch
