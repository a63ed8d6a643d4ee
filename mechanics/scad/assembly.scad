// The whole machine in place, for a look before printing and for the assembly instructions:
//   OPENSCADPATH=build/mechanics/generated openscad mechanics/scad/assembly.scad
// `-D 'motor="dc"'` shows the DC gear motor option, `-D turn=30` turns the platter. Not a
// printed part (it is not in parts/).
include <params.scad>
use <lib/placement.scad>
use <parts/box.scad>

motor = "stepper";                  // or "dc"
turn = 0;                           // platter angle, degrees
show_platter = true;                // false: see the gear, motor and home switch underneath
show_arm = true;
lens_above_plate = 30;              // a phone's lens above the tilt head's plate, roughly

color("silver") frame();
color("steelblue") drive_bracket(motor);
color("orange") drive_pinion(motor, turn);
color("gold") rotate(turn) if (show_platter) turning_parts(); else intersection() {
  turning_parts();
  cylinder(r = platter_d, h = gear_top_z);     // the gear and flag without the sectors
}
if (show_arm) {
  color("green") camera_arm(gear_top_z + platter_t + camera_height, lens_above_plate);
  color("dimgray") translate([base_d / 2 + 60, 40, 0]) box();
}
if (show_platter) color("white", 0.3) translate([0, 0, gear_top_z + platter_t])
  cylinder(d = machine_max_object_diameter, h = machine_max_object_height);
