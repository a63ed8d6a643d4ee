// The electronics box: an Arduino UNO and an L298N module side by side on standoffs, the UNO's USB
// and power sockets through the left wall, ventilation slots beside the L298N's heat sink, cable
// notches in the back wall's top edge (the lid closes them). Printed open side up.
include <../params.scad>
use <../common.scad>
include <../lib/box_layout.scad>

module standoff(h) {
  difference() { cylinder(d = 6.5, h = h); hole(m3_tap, h); }
}

module box() {
  difference() {
    cube([box_outer[0], box_outer[1], box_outer[2]]);
    translate([box_wall, box_wall, box_floor]) cube([box_inner[0], box_inner[1], box_outer[2]]);
    // UNO sockets, through the left wall.
    socket_z = box_floor + box_standoff_h + 1.6;
    for (s = [[uno_usb, uno_usb_y], [uno_jack, uno_jack_y]])
      translate([-1, uno_origin[1] + s[1] - s[0][0] / 2 - 1, socket_z + s[0][2] - 1])
        cube([box_wall + 2, s[0][0] + 2, s[0][1] + 2]);
    // Ventilation beside the heat sink: vertical slots in the right wall.
    for (y = vent_ys)
      translate([box_outer[0] - box_wall - 1, y, box_floor + box_standoff_h + 4])
        cube([box_wall + 2, box_vent_w, box_inner_h - box_standoff_h - 8]);
    // Cable notches: motor and 12 V behind the L298N, sensors behind the UNO.
    for (x = [l298n_origin[0] + l298n_pcb[0] / 2, uno_origin[0] + uno_pcb[0] / 2])
      translate([x - box_cable_slot[0] / 2, box_outer[1] - box_wall - 1, box_outer[2] - box_cable_slot[1]])
        cube([box_cable_slot[0], box_wall + 2, box_cable_slot[1] + 1]);
  }
  for (p = uno_holes) translate([uno_origin[0] + p[0], uno_origin[1] + p[1], box_floor - 0.01]) standoff(box_standoff_h);
  for (p = l298n_hole_xy) translate([p[0], p[1], box_floor - 0.01]) standoff(box_standoff_h);
  // Corner posts for the lid's screws.
  for (p = lid_screw_xy) translate([p[0], p[1], box_floor - 0.01])
    difference() { cylinder(d = 7, h = box_inner_h); hole(m3_tap, box_inner_h); }
}

box();
echo(str("machine: box outer=", box_outer));
