// The whole machine in place, for a look before printing and for the assembly instructions:
//   OPENSCADPATH=build/mechanics/generated openscad mechanics/scad/assembly.scad
// `-D 'motor="dc"'` shows the DC gear motor option. Not a printed part (it is not in parts/).
include <params.scad>
use <parts/base.scad>
use <parts/platter_gear.scad>
use <parts/platter_sector.scad>
use <parts/home_flag.scad>
use <parts/switch_mount.scad>
use <parts/box.scad>
use <parts/box_lid.scad>
use <parts/arm_mast_foot.scad>
use <parts/arm_height_clamp.scad>
use <parts/arm_tilt_head.scad>
use <lib/bracket.scad>
use <lib/pinion.scad>

motor = "stepper";                  // or "dc"
show_platter = true;                // false: see the gear, motor and home switch underneath
show_arm = true;
lens_above_plate = 30;              // a phone's lens above the tilt head's plate, roughly
mast_r = camera_distance + tilt_head_arm;   // mast axis from the platter axis
clamp_sq = profile_size + clearance;
clamp_outer = clamp_sq + 2 * joint_wall;
clamp_pivot = [clamp_outer / 2 + tilt_ear_l - tilt_pivot_r, socket_l - 8];  // as in arm_height_clamp
lens_z = gear_top_z + platter_t + camera_height;
clamp_z = lens_z - lens_above_plate - tilt_plate_z - tilt_plate[2] - clamp_pivot[1];

// Parts modelled in their print orientation are turned back over here.
module flipped(z) { translate([0, 0, z]) mirror([0, 0, 1]) children(); }

color("silver") base();
color("orange") flipped(gear_top_z) platter_gear();
color("gold") if (show_platter) for (i = [0:platter_sectors - 1])
  rotate(i * 360 / platter_sectors) flipped(gear_top_z + platter_t) platter_sector();
color("red") translate([flag_radius, 0, gear_top_z - platter_gear_web]) rotate([180, 0, 90]) home_flag();
color("red") rotate(switch_angle) switch_mount();
rotate(motor_angle) translate([gear_centre_distance, 0, 0]) {
  color("steelblue") if (motor == "dc") bracket_dc(); else bracket_stepper();
  color("orange") flipped(gear_top_z) if (motor == "dc") pinion_dc(); else pinion_stepper();
}
if (show_arm) color("gray") rotate(boom_angle) {
  translate([boom_socket_r, -profile_size / 2, base_plate_t]) cube([boom_length, profile_size, profile_size]);
  translate([mast_r - profile_size / 2, -profile_size / 2, mast_foot_t]) cube([profile_size, profile_size, mast_length]);
}
if (show_arm) color("green") rotate(boom_angle) translate([mast_r, 0, 0]) rotate(180) {
  mast_foot();
  translate([0, 0, clamp_z]) {
    height_clamp();
    translate([clamp_pivot[0], -tilt_plate[1] / 2, clamp_pivot[1]]) tilt_head();
  }
}
if (show_platter) color("white", 0.3) translate([0, 0, gear_top_z + platter_t])
  cylinder(d = machine_max_object_diameter, h = machine_max_object_height);
if (show_arm) color("dimgray") translate([base_d / 2 + 60, 40, 0]) box();
