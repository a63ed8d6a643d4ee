// The platter gear: a disc with the ring of teeth that the motor's pinion drives, turning on two
// 608 bearings in its hub. Printed with its flat top on the bed; the platter sectors screw on top.
include <../params.scad>
use <../common.scad>

root_r = gear_root_r(gear_platter_teeth, gear_module, gear_root_clearance);

module platter_gear() {
  difference() {
    union() {
      // The toothed rim, full face width.
      difference() {
        spur_gear(gear_platter_teeth, gear_module, gear_face, gear_pressure_angle, gear_backlash,
                  gear_root_clearance);
        translate([0, 0, platter_gear_web]) cylinder(r = root_r - platter_gear_rim, h = gear_face);
      }
      cylinder(d = platter_hub_d, h = platter_hub_h);
    }
    // Bearing seats from each end, with a 45 degree cone between them (prints without support).
    hole(bearing_od + press_fit, bearing_w);
    translate([0, 0, bearing_w - 0.01])
      cylinder(d1 = bearing_od + press_fit, d2 = bearing_id + 4, h = (bearing_od - bearing_id - 4) / 2);
    translate([0, 0, platter_hub_h - bearing_w]) cylinder(d = bearing_od + press_fit, h = bearing_w + 1);
    hole(bearing_id + 4, platter_hub_h);
    // Screws for the platter sectors, one pair per sector, in each sector's middle.
    for (i = [0:platter_sectors - 1], r = sector_screw_radii)
      rotate((i + 0.5) * 360 / platter_sectors) translate([r, 0, 0]) hole(m3_hole, gear_face);
    // Tapped holes for the home flag, at angle 0.
    for (s = [-1, 1]) translate([flag_radius, s * flag_w, 0]) hole(m3_tap, gear_face);
  }
}

platter_gear();
echo(str("machine: platter_gear teeth=", gear_platter_teeth, " module=", gear_module,
         " ratio=", gear_ratio, " centre_distance=", gear_centre_distance));
