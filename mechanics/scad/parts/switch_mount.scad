// The home switch mount: a foot screwed to the base plate at switch_angle (slotted, to set the
// home angle finely) and an upright that holds the roller-lever microswitch under the flag's path.
// Printed as it stands; the switch's M2 screws cut their thread in the upright.
include <../params.scad>
use <../common.scad>

web_underside_z = gear_top_z - platter_gear_web;
flag_bottom_z = web_underside_z - flag_drop;
switch_top_z = flag_bottom_z - switch_lever_h + switch_travel;  // the flag presses the lever
switch_bottom_z = switch_top_z - switch_body[2];
upright_t = 5;
foot_l = 26;
foot_t = 5;
screw_r = [flag_radius - 14, flag_radius - 6];   // matches the base's switch holes

// Modelled with x radial (the switch's screws, and the base's, at x = flag_radius - ...), y tangential.
module switch_mount() {
  upright_x = flag_radius - switch_body[1] / 2 - upright_t;   // the switch lies against its outer face
  difference() {
    union() {
      translate([flag_radius - foot_l - 2, -switch_post_w / 2, base_plate_t]) cube([foot_l, switch_post_w, foot_t]);
      translate([upright_x, -switch_body[0] / 2, base_plate_t])
        cube([upright_t, switch_body[0], switch_top_z - base_plate_t]);
    }
    // Slots along the rim: 5 degrees of home adjustment either way.
    for (r = screw_r) translate([r, 0, base_plate_t]) rotate(90) slot(m3_hole, 2 * r * tan(5), foot_t);
    for (s = [-1, 1])
      translate([upright_x + upright_t / 2, s * switch_hole_spacing / 2, switch_bottom_z + switch_body[2] / 2])
        rotate([0, 90, 0]) cylinder(d = switch_hole_d - 0.4, h = upright_t + 2, center = true);
  }
}

switch_mount();
echo(str("machine: switch_mount switch_top_z=", switch_top_z));
