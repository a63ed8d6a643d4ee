// The bracket for the NEMA 17 stepper, its shaft on the pinion axis.
include <../params.scad>
use <../lib/bracket.scad>

assert(stepper_plate_top - motor_plate_t - nema17_length >= base_plate_t, "the stepper must clear the base");
bracket_print() bracket_stepper();
echo(str("machine: bracket_stepper plate_top=", stepper_plate_top));
