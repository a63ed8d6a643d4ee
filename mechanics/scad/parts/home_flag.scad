// The home flag: a cam screwed under the platter gear's web at angle 0 that presses the home
// switch's roller lever once per platter turn. Ramps both ways, so homing works in either
// direction. Printed with its mounting face on the bed (the ramps are 45 degree overhangs).
include <../params.scad>
use <../common.scad>

flag_top_l = 2 * flag_w + 10;        // spans the two screws, flag_w either side of the middle
flag_bottom_l = flag_top_l - 2 * flag_drop;

module home_flag() {
  difference() {
    // Trapezoid in the tangential-vertical plane (x along the rim, z down from the web), flag_t thick.
    rotate([90, 0, 0]) linear_extrude(height = flag_t, center = true)
      polygon([[-flag_top_l / 2, 0], [flag_top_l / 2, 0], [flag_bottom_l / 2, flag_drop],
               [-flag_bottom_l / 2, flag_drop]]);
    for (s = [-1, 1]) translate([s * flag_w, 0, 0]) hole(m3_hole, flag_drop);
  }
}

home_flag();
echo(str("machine: home_flag radius=", flag_radius, " drop=", flag_drop));
