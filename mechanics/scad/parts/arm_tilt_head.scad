// The tilt head: a tongue that pivots between the height clamp's ears (an M5 bolt with a wing nut
// locks the tilt by friction) and a plate on top with a 1/4" hole for a camera or a phone tripod
// clamp. Modelled with the pivot at the origin, its axis along y, x towards the platter; printed
// on its side (the tongue's flat face and the plate's edge on the bed).
include <../params.scad>
use <../common.scad>

rib_t = 6;

module tilt_head() {
  difference() {
    union() {
      // Tongue, plate and the rib under the plate's front edge: all extrusions along y from y = 0.
      rotate([-90, 0, 0]) mirror([0, 1, 0]) {
        linear_extrude(height = tilt_tongue_t) hull() {
          circle(r = tilt_pivot_r);
          translate([tilt_plate_x, tilt_plate_z - 1]) square([tilt_plate[0] * 0.6, 1]);
        }
        linear_extrude(height = tilt_plate[1]) {
          translate([tilt_plate_x, tilt_plate_z]) square([tilt_plate[0], tilt_plate[2]]);
          translate([tilt_plate_x + tilt_plate[0] - rib_t, tilt_plate_z - 10]) square([rib_t, 10]);
        }
      }
    }
    rotate([90, 0, 0]) cylinder(d = m5_hole, h = 3 * tilt_tongue_t, center = true);
    translate([tilt_screw_x, tilt_plate[1] / 2, tilt_plate_z - 1])
      linear_extrude(height = tilt_plate[2] + 2) teardrop_2d(tripod_screw_hole);
  }
}

// On its side for printing: y (the pivot axis) becomes z.
rotate([90, 0, 0]) tilt_head();
echo(str("machine: arm_tilt_head screw_x=", tilt_screw_x));
