// Shapes shared by the parts: holes that print without supports, slots, gears.
use <MCAD/involute_gears.scad>

// A vertical hole through `h`, from z = 0.
module hole(d, h) { translate([0, 0, -1]) cylinder(d = d, h = h + 2); }

// A circle of diameter d with a 45 degree point towards +y: a hole that prints without support
// when +y is up.
module teardrop_2d(d) { union() { circle(d = d); rotate(45) square(d / 2); } }

// A horizontal hole along y, centred on the origin, pointed on top.
module teardrop_hole(d, l) { rotate([90, 0, 0]) linear_extrude(height = l, center = true) teardrop_2d(d); }

// A slot along x of length `l` between the centres of its round ends, through `h`.
module slot(d, l, h) {
  translate([0, 0, -1]) hull() for (x = [-l / 2, l / 2]) translate([x, 0, 0]) cylinder(d = d, h = h + 2);
}

// A hexagonal nut pocket, `af` across flats, `t` deep from z = 0 upwards.
module nut_pocket(af, t) { cylinder(d = af / cos(30), h = t, $fn = 6); }

// A D-shaft bore of diameter `d` with a flat `flat` deep, through `h`.
module d_bore(d, flat, h) {
  translate([0, 0, -1]) linear_extrude(height = h + 2)
    intersection() { circle(d = d); translate([-d / 2, -d / 2]) square([d, d - flat]); }
}

// An involute spur gear (MCAD) of `teeth` in the module `m`, `face` thick from z = 0, no bore.
module spur_gear(teeth, m, face, pressure_angle, backlash, root_clearance) {
  gear(number_of_teeth = teeth, circular_pitch = m * 180, pressure_angle = pressure_angle,
       clearance = root_clearance, backlash = backlash, gear_thickness = face,
       rim_thickness = face, hub_thickness = 0, bore_diameter = 0, circles = 0);
}

// Root radius of that gear, for rims and hubs that must stay clear of the teeth.
function gear_root_r(teeth, m, root_clearance) = m * teeth / 2 - m - root_clearance;

// A boss `t` thick on a wall's outer face (the wall in the plane x = 0, outside towards -x), `w`
// wide (y) and `h` high, for a clamp screw along x at height z (see clamp_screw_cut).
module clamp_boss(t, w, h) { translate([-t, -w / 2, 0]) cube([t + 0.01, w, h]); }

// The clamp screw's hole through a boss `t` and the wall `wall` behind it, at height z, its nut
// in a hex pocket open to the outside with a corner at the top (prints standing, no support).
module clamp_screw_cut(t, wall, z, hole_d, nut_af, nut_t) {
  translate([-t - 1, 0, z]) rotate([0, 90, 0]) {
    cylinder(d = hole_d, h = t + wall + 2);
    cylinder(d = nut_af / cos(30), h = nut_t + 1, $fn = 6);
  }
}
