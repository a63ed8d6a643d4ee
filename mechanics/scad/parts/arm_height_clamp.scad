// The height clamp: a sleeve that slides on the mast (an M5 clamp screw sets the camera height)
// with two ears towards the platter that hold the tilt head's tongue on a horizontal M5 pivot.
// Modelled and printed as it stands: the mast's axis at the origin, x towards the platter.
include <../params.scad>
use <../common.scad>

sq = profile_size + clearance;
outer = sq + 2 * joint_wall;
pivot_x = outer / 2 + tilt_ear_l - tilt_pivot_r;
pivot_z = socket_l - 8;
// The head's plate is centred on the mast's line; its tongue lies along the plate's -y edge.
tongue_y0 = -tilt_plate[1] / 2;
ear_ys = [tongue_y0 - clearance - tilt_ear_t, tongue_y0 + tilt_tongue_t + clearance];
web_y0 = ear_ys[0];

assert(pivot_x - tilt_pivot_r >= outer / 2 + 1, "the tongue must swing clear of the sleeve");

module height_clamp() {
  difference() {
    union() {
      translate([-outer / 2, -outer / 2, 0]) cube([outer, outer, socket_l]);
      // A web on the sleeve's front face carries the ears beside it.
      translate([outer / 2 - joint_wall, web_y0, 0]) cube([joint_wall, -outer / 2 - web_y0 + 1, socket_l]);
      for (y = ear_ys) translate([outer / 2 - 0.01, y, 0]) cube([tilt_ear_l, tilt_ear_t, socket_l]);
      translate([-outer / 2, 0, 0]) clamp_boss(clamp_boss_t, outer, socket_l);
    }
    translate([-sq / 2, -sq / 2, -1]) cube([sq, sq, socket_l + 2]);
    translate([-outer / 2, 0, 0]) clamp_screw_cut(clamp_boss_t, joint_wall, socket_l / 2, m5_hole,
                                                  m5_nut_af + clearance, m5_nut_t);
    translate([pivot_x, 0, pivot_z]) teardrop_hole(m5_hole, 2 * outer + 40);
  }
}

height_clamp();
echo(str("machine: arm_height_clamp pivot_x=", pivot_x, " pivot_z=", pivot_z));
