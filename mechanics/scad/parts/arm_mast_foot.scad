// The mast foot: stands on the table at the boom's outer end, holds the boom (horizontal, from the
// platter side) and the mast (vertical) at right angles, each with an M5 clamp screw. Modelled and
// printed as it stands, the mast's axis at the origin, x towards the platter.
include <../params.scad>
use <../common.scad>

sq = profile_size + clearance;
outer = sq + 2 * joint_wall;
boom_top = mast_foot_t + sq + joint_wall;
mast_top = mast_foot_t + socket_l;

module mast_foot() {
  difference() {
    union() {
      translate([-mast_foot_back, -mast_foot_w / 2, 0])
        cube([mast_foot_back + outer / 2 + socket_l, mast_foot_w, mast_foot_t]);
      translate([-outer / 2, -outer / 2, 0]) cube([outer, outer, mast_top]);
      translate([0, -outer / 2, 0]) cube([outer / 2 + socket_l, outer, boom_top]);
      // Gussets at 45 degrees from the mast socket's sides to the plate's edges.
      for (s = [-1, 1]) translate([-joint_wall / 2, 0, 0]) rotate([90, 0, 90])
        linear_extrude(height = joint_wall) polygon([[s * outer / 2, 0], [s * mast_foot_w / 2, 0],
          [s * mast_foot_w / 2, mast_foot_t], [s * outer / 2, mast_foot_t + (mast_foot_w - outer) / 2]]);
      translate([-outer / 2, 0, 0]) clamp_boss(clamp_boss_t, outer, mast_top);
    }
    translate([-sq / 2, -sq / 2, mast_foot_t]) cube([sq, sq, socket_l + 1]);
    translate([outer / 2, -sq / 2, mast_foot_t]) cube([socket_l + 1, sq, sq]);
    translate([-outer / 2, 0, 0]) clamp_screw_cut(clamp_boss_t, joint_wall, mast_foot_t + socket_l / 2,
                                                  m5_hole, m5_nut_af + clearance, m5_nut_t);
    // The boom's clamp screw from the top, its nut in a pocket on the top face.
    translate([outer / 2 + socket_l / 2, 0, boom_top - joint_wall - 1]) {
      hole(m5_hole, joint_wall);
      translate([0, 0, joint_wall + 1 - m5_nut_t]) nut_pocket(m5_nut_af + clearance, m5_nut_t + 1);
    }
  }
}

mast_foot();
echo(str("machine: arm_mast_foot boom_length=", boom_length, " mast_length=", mast_length));
