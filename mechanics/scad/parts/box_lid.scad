// The lid of the electronics box: ventilation slots over the L298N's heat sink, the speed
// potentiometer and the status LED through it, four M3 screws into the box's corner posts.
// Printed top face down; the lip that locates it in the box stands up.
include <../params.scad>
use <../common.scad>
include <../lib/box_layout.scad>

module box_lid() {
  difference() {
    union() {
      cube([box_outer[0], box_outer[1], lid_t]);
      // The locating lip inside the walls, cut away around the corner posts.
      difference() {
        translate([box_wall + clearance, box_wall + clearance, 0])
          cube([box_inner[0] - 2 * clearance, box_inner[1] - 2 * clearance, lid_t + lid_lip]);
        translate([box_wall + clearance + 1.6, box_wall + clearance + 1.6, 0])
          cube([box_inner[0] - 2 * clearance - 3.2, box_inner[1] - 2 * clearance - 3.2, lid_t + lid_lip + 1]);
        for (p = lid_screw_xy) translate([p[0], p[1], 0]) cylinder(d = 8, h = 20);
      }
    }
    for (p = lid_screw_xy) translate([p[0], p[1], 0]) hole(m3_hole, lid_t);
    // Vent slots over the heat sink (the lid is modelled top face down: y runs the other way).
    for (x = [l298n_origin[0] + 4:box_vent_pitch:l298n_origin[0] + l298n_pcb[0] - 4])
      translate([x, l298n_origin[1] + 4, 0]) translate([0, 0, -1]) cube([box_vent_w, l298n_pcb[1] - 8, lid_t + 2]);
    // Potentiometer and LED over the UNO, clear of its headers.
    translate([uno_origin[0] + 22, box_outer[1] / 2, 0]) hole(pot_hole, lid_t);
    translate([uno_origin[0] + 44, box_outer[1] / 2, 0]) hole(led_hole, lid_t);
  }
}

box_lid();
echo(str("machine: box_lid outer=", box_outer));
