// Where each part sits in the assembled machine; used by assembly.scad (to look at) and by
// checks/interference.scad (to test that nothing that turns touches what stands still).
include <../params.scad>
use <../parts/base.scad>
use <../parts/platter_gear.scad>
use <../parts/platter_sector.scad>
use <../parts/home_flag.scad>
use <../parts/switch_mount.scad>
use <../parts/arm_mast_foot.scad>
use <../parts/arm_height_clamp.scad>
use <../parts/arm_tilt_head.scad>
use <bracket.scad>
use <pinion.scad>

// Parts modelled in their print orientation are turned back over here.
module flipped(z) { translate([0, 0, z]) mirror([0, 0, 1]) children(); }

// What turns: the platter gear, the sectors on it and the home flag under its web (angle 0).
module turning_parts() {
  flipped(gear_top_z) platter_gear();
  for (i = [0:platter_sectors - 1]) rotate(i * 360 / platter_sectors) flipped(gear_top_z + platter_t) platter_sector();
  translate([flag_radius, 0, gear_top_z - platter_gear_web]) rotate([180, 0, 90]) home_flag();
}

// What stands: the base and the home switch mount.
module frame() {
  base();
  rotate(switch_angle) switch_mount();
}

// The motor bracket of `motor` ("stepper" or "dc") at motor_angle.
module drive_bracket(motor) {
  rotate(motor_angle) translate([gear_centre_distance, 0, 0])
    if (motor == "dc") bracket_dc(); else bracket_stepper();
}

// The pinion, in mesh with the platter gear turned by `turn` degrees: half a tooth puts a
// pinion tooth in a gap of the ring at the line of centres; it turns the other way, gear_ratio
// times as far. `phase_error` (degrees) turns it out of mesh, for the test that shows it.
module drive_pinion(motor, turn, phase_error = 0) {
  rotate(motor_angle) translate([gear_centre_distance, 0, 0])
    rotate(180 / gear_motor_teeth - turn * gear_ratio + phase_error) flipped(pinion_top_z)
      if (motor == "dc") pinion_dc(); else pinion_stepper();
}

// The aluminium boom and mast, and the arm's printed joints.
module camera_arm(lens_z, lens_above_plate) {
  mast_r = camera_distance + tilt_head_arm;   // mast axis from the platter axis
  outer = profile_size + clearance + 2 * joint_wall;
  pivot = [outer / 2 + tilt_ear_l - tilt_pivot_r, socket_l - 8];  // as in arm_height_clamp
  clamp_z = lens_z - lens_above_plate - tilt_plate_z - tilt_plate[2] - pivot[1];
  rotate(boom_angle) {
    translate([boom_socket_r, -profile_size / 2, base_plate_t]) cube([boom_length, profile_size, profile_size]);
    translate([mast_r - profile_size / 2, -profile_size / 2, mast_foot_t]) cube([profile_size, profile_size, mast_length]);
    translate([mast_r, 0, 0]) rotate(180) {
      mast_foot();
      translate([0, 0, clamp_z]) {
        height_clamp();
        translate([pivot[0], -tilt_plate[1] / 2, pivot[1]]) tilt_head();
      }
    }
  }
}
