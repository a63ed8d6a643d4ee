// The motor bracket shared by both motor options: a top plate that the motor hangs under, a foot
// screwed to the base plate through slots (to set the gear mesh), a back wall and two side walls.
// Modelled around the pinion axis; printed lying on its back wall, so every face rises from the bed
// and the holes through the plates are teardrops.
include <../params.scad>
use <../common.scad>

bracket_wall = 4;
foot_t = 6;
foot_w = bracket_plate_w + 20;
bracket_x0 = -bracket_plate_l / 2;     // inner end (towards the platter axis)
bracket_x1 = bracket_plate_l / 2;      // the back wall

// A vertical hole through a plate `h` thick from z = 0, pointed towards -x, which is up in print.
module plate_hole(d, h) { translate([0, 0, -1]) rotate(90) linear_extrude(height = h + 2) teardrop_2d(d); }

// A slot along x through a horizontal plate, teardrop-shaped too.
module plate_slot(d, l, h) { hull() for (x = [-l / 2, l / 2]) translate([x, 0, 0]) plate_hole(d, h); }

// `plate_top`: height of the plate's top face; `motor_holes`: [x, y] of the motor's face screws;
// `boss_d`: the hole for its shaft boss; `body_cut`: [x, y, r] of the motor body through the foot.
module bracket(plate_top, motor_holes, boss_d, body_cut) {
  plate_z = plate_top - motor_plate_t;
  foot_x = [bracket_screw_r[0], bracket_screw_r[1]] - [gear_centre_distance, gear_centre_distance];
  difference() {
    union() {
      translate([bracket_x0, -bracket_plate_w / 2, plate_z]) cube([bracket_plate_l, bracket_plate_w, motor_plate_t]);
      translate([bracket_x0, -foot_w / 2, base_plate_t]) cube([bracket_plate_l, foot_w, foot_t]);
      translate([bracket_x1 - bracket_wall, -foot_w / 2, base_plate_t])
        cube([bracket_wall, foot_w, plate_top - base_plate_t]);
      for (s = [-1, 1]) translate([bracket_x0, s * (bracket_plate_w / 2 - bracket_wall / 2) - bracket_wall / 2, base_plate_t])
        cube([bracket_plate_l, bracket_wall, plate_top - base_plate_t]);
    }
    plate_hole(boss_d, plate_top + 1);
    for (p = motor_holes) translate([p[0], p[1], plate_z]) plate_hole(m3_hole, motor_plate_t);
    // Cable windows in the side walls, above the foot (bridged at the top when printed).
    for (s = [-1, 1])
      translate([-bracket_window_l / 2, s * (bracket_plate_w / 2 - bracket_wall / 2) - bracket_wall, base_plate_t + foot_t])
        cube([bracket_window_l, 2 * bracket_wall, plate_z - bracket_window_top - base_plate_t - foot_t]);
    // The motor body reaches into the foot.
    translate([body_cut[0], body_cut[1], base_plate_t + 1]) cylinder(r = body_cut[2], h = foot_t);
    for (x = foot_x, s = [-1, 1])
      translate([x, s * (bracket_plate_w / 2 + 5), base_plate_t])
        plate_slot(m3_hole, 2 * bracket_slot_travel, foot_t);
  }
}

// Turns a bracket from its assembly position onto its back wall for printing.
module bracket_print() { translate([0, 0, bracket_x1]) rotate([0, 90, 0]) children(); }

bracket_screw_r = [base_d / 2 - bracket_tab_l + 6, base_d / 2 - 6];

// The NEMA 17 bracket, in its assembly position (the pinion axis at the origin).
module bracket_stepper() {
  h = nema17_hole_spacing / 2;
  bracket(stepper_plate_top, [[h, h], [h, -h], [-h, h], [-h, -h]], nema17_boss_d + 1, [0, 0, 0]);
}

// The DC gear motor bracket: the gearbox axis sits dc_boss_offset outwards of the shaft.
module bracket_dc() {
  holes = [for (i = [0:dc_hole_count - 1])
    [dc_boss_offset, 0] + dc_hole_circle / 2 * [cos(i * 360 / dc_hole_count), sin(i * 360 / dc_hole_count)]];
  bracket(dc_plate_top, holes, dc_boss_d + 1, [dc_boss_offset, 0, dc_gearbox_d / 2 + 1]);
}
