// The bracket for the NEMA 17 stepper, its shaft on the pinion axis.
include <../params.scad>
use <../lib/bracket.scad>

h = nema17_hole_spacing / 2;
plate_top = gear_z - stepper_pinion_hub_h - 1;
assert(plate_top - motor_plate_t - nema17_length >= base_plate_t, "the stepper must clear the base");
bracket_print()
  bracket(plate_top, [[h, h], [h, -h], [-h, h], [-h, -h]], nema17_boss_d + 1, [0, 0, 0]);
echo(str("machine: bracket_stepper plate_top=", plate_top));
