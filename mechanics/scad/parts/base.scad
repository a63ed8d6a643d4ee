// The base: a plate with the axle tower (an M8 bolt, head captive underneath, carries the platter
// gear's bearings), three posts with 608 rollers under the gear's rim, the socket of the camera
// boom, and the holes for the motor bracket and the home switch mount. Printed as it stands.
include <../params.scad>
use <../common.scad>

roller_z = gear_z - bearing_od / 2;           // roller axle height: the roller touches the rim
roller_angles = [for (i = [0:roller_count - 1]) motor_angle + 60 + i * 360 / roller_count];
bracket_screw_r = [base_d / 2 - bracket_tab_l + 6, base_d / 2 - 6];
switch_screw_r = [flag_radius - 14, flag_radius - 6];
boom_hole = profile_size + clearance;

module roller_post() {
  // Two cheeks across the radius, the roller's axle radial between them.
  for (s = [-1, 1])
    translate([roller_radius + s * (roller_cheek_gap + roller_cheek_t) / 2 - roller_cheek_t / 2,
               -roller_post_w / 2, 0])
      difference() {
        cube([roller_cheek_t, roller_post_w, roller_z + 8]);
        translate([roller_cheek_t / 2, roller_post_w / 2, roller_z]) rotate(90)
          teardrop_hole(m8_hole, roller_cheek_t + 2);
      }
}

module boom_socket() {
  translate([boom_socket_r, -(boom_hole / 2 + joint_wall), 0]) difference() {
    cube([socket_l, boom_hole + 2 * joint_wall, base_plate_t + boom_hole + joint_wall]);
    translate([-1, joint_wall, base_plate_t]) cube([socket_l + 2, boom_hole, boom_hole]);
    // Clamp screw from the top, its nut in a pocket on the top face.
    translate([socket_l / 2, boom_hole / 2 + joint_wall, base_plate_t + boom_hole - 1]) {
      hole(m5_hole, joint_wall + 2);
      translate([0, 0, joint_wall + 1 - m5_nut_t]) nut_pocket(m5_nut_af + clearance, m5_nut_t + 1);
    }
  }
}

module base() {
  difference() {
    union() {
      cylinder(d = base_d, h = base_plate_t);
      cylinder(d = tower_d, h = tower_top_z);
      for (a = roller_angles) rotate(a) {
        roller_post();
        translate([tower_d / 2 - 1, -base_rib_w / 2, 0])
          cube([roller_radius - tower_d / 2, base_rib_w, base_rib_h]);
      }
      rotate(boom_angle) boom_socket();
    }
    // Axle: M8 bolt up through the tower, its head in a hex pocket from below.
    hole(m8_hole, tower_top_z);
    translate([0, 0, -0.01]) nut_pocket(m8_head_af + clearance, m8_head_t + 0.5);
    // Motor bracket: two M3 screws into nuts pocketed from below.
    for (r = bracket_screw_r, s = [-1, 1])
      rotate(motor_angle) translate([r, s * (bracket_plate_w / 2 - bracket_leg_w / 2), 0]) {
        hole(m3_hole, base_plate_t);
        translate([0, 0, -0.01]) nut_pocket(m3_nut_af + clearance, m3_nut_t + 0.3);
      }
    // Home switch mount: the same.
    for (r = switch_screw_r)
      rotate(switch_angle) translate([r, 0, 0]) {
        hole(m3_hole, base_plate_t);
        translate([0, 0, -0.01]) nut_pocket(m3_nut_af + clearance, m3_nut_t + 0.3);
      }
  }
}

base();
echo(str("machine: base tower_top_z=", tower_top_z, " roller_z=", roller_z));
