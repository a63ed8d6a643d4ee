// What turns against what stands still, with the platter turned by `turn` degrees: renders their
// intersection, which must be empty (openscad then says "Current top level object is empty").
// The gear pair is in it too, so a pinion out of mesh shows. tests/mechanics runs it with the
// flag over the home switch and with a sector's rib over the pinion, and, to show that a
// collision does show, with the pinion half a tooth out of phase against the gear alone.
include <../params.scad>
use <../lib/placement.scad>
use <../parts/platter_gear.scad>

motor = "stepper";
turn = switch_angle;
phase_error = 0;                    // degrees
gears_only = false;

if (gears_only) {
  intersection() {
    rotate(turn) flipped(gear_top_z) platter_gear();
    drive_pinion(motor, turn, phase_error);
  }
} else {
  intersection() {
    rotate(turn) turning_parts();
    union() {
      frame();
      drive_bracket(motor);
      drive_pinion(motor, turn, phase_error);
      // The boom runs under the platter's edge.
      rotate(boom_angle) translate([boom_socket_r, -profile_size / 2, base_plate_t])
        cube([boom_length, profile_size, profile_size]);
    }
  }
}
