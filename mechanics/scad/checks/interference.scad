// What turns against what stands still, with the platter turned by `turn` degrees: renders their
// intersection, which must be empty (openscad then says "Current top level object is empty").
// The gear pair is in it too, so a pinion out of mesh shows. tests/mechanics runs it with the
// flag over the home switch and with a sector's rib over the pinion, for each motor option.
include <../params.scad>
use <../lib/placement.scad>

motor = "stepper";
turn = switch_angle;

intersection() {
  rotate(turn) turning_parts();
  union() {
    frame();
    drive_bracket(motor);
    drive_pinion(motor, turn);
    // The boom runs under the platter's edge.
    rotate(boom_angle) translate([boom_socket_r, -profile_size / 2, base_plate_t])
      cube([boom_length, profile_size, profile_size]);
  }
}
