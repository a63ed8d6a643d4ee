// The pinion shared by both motor options; used by parts/pinion_stepper.scad and parts/pinion_dc.scad.
include <../params.scad>
use <../common.scad>

// Teeth from z = 0 (on the bed), hub above them with a set screw onto the shaft's flat.
module pinion(hub_h, shaft_d, flat) {
  h = gear_face + hub_h;
  difference() {
    union() {
      spur_gear(gear_motor_teeth, gear_module, gear_face, gear_pressure_angle, gear_backlash,
                gear_root_clearance);
      cylinder(d = pinion_hub_d, h = h);
    }
    d_bore(shaft_d + pinion_bore_clearance, flat, h);
    if (hub_h >= m3_nut_af) {
      set_z = gear_face + hub_h / 2;
      // Set screw towards the flat (+y), nut slot open to the top.
      translate([0, 0, set_z]) rotate([-90, 0, 0]) cylinder(d = m3_hole, h = pinion_hub_d);
      translate([-m3_nut_af / 2, shaft_d / 2 + 1, set_z - m3_nut_af / 2])
        cube([m3_nut_af, m3_nut_t + 0.4, h]);
    } else {
      // Too short for a nut: the set screw cuts its thread in the plastic.
      translate([0, 0, gear_face + hub_h / 2]) rotate([-90, 0, 0]) cylinder(d = m3_tap, h = pinion_hub_d);
    }
  }
}

// The two motor options' pinions.
module pinion_stepper() { pinion(stepper_pinion_hub_h, nema17_shaft_d, nema17_shaft_flat); }
module pinion_dc() { pinion(dc_pinion_hub_h, dc_shaft_d, dc_shaft_flat); }
