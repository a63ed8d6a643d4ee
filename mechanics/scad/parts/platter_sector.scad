// One of the platter's sectors (print platter_sectors of them). Modelled where it sits, apex on the
// axis, printed top face down: the centring rings are engraved in that face, the skirt and rib
// stand up from it. The sectors butt together on the platter gear, two screws each.
include <../params.scad>
use <../common.scad>

sector_angle = 360 / platter_sectors;
platter_r = platter_d / 2;
pinion_outer_r = gear_centre_distance + pinion_pitch_r + gear_module;

// A 2D wedge of radius r, from angle 0 to `sector_angle`.
module wedge(r) {
  polygon(concat([[0, 0]], [for (i = [0:24]) r * [cos(i * sector_angle / 24), sin(i * sector_angle / 24)]]));
}

module platter_sector() {
  difference() {
    union() {
      linear_extrude(height = platter_t) wedge(platter_r);
      // The skirt at the edge stiffens the overhang beyond the gear; the rib too, outside the
      // annulus the pinion sweeps.
      linear_extrude(height = platter_t + platter_skirt_h) difference() {
        wedge(platter_r);
        circle(r = platter_r - platter_skirt_w);
      }
      rotate(sector_angle / 2) translate([pinion_outer_r + 2, -platter_rib_w / 2, 0])
        cube([platter_r - pinion_outer_r - 3, platter_rib_w, platter_t + platter_rib_h]);
    }
    // Centring rings for objects, in the top face (z = 0 while printing).
    for (r = [platter_ring_step:platter_ring_step:platter_r - platter_ring_step / 2])
      translate([0, 0, -1]) linear_extrude(height = platter_ring_depth + 1) difference() {
        circle(r = r + 0.4);
        circle(r = r - 0.4);
      }
    // Countersunk screws down into the platter gear (nuts under its web).
    for (r = sector_screw_radii) rotate(sector_angle / 2) translate([r, 0, 0]) {
      hole(m3_hole, platter_t);
      translate([0, 0, -0.01]) cylinder(d1 = m3_head_d + 0.4, d2 = m3_hole, h = (m3_head_d - m3_hole) / 2);
    }
  }
}

platter_sector();
echo(str("machine: platter_sector diameter=", platter_d, " sectors=", platter_sectors));
