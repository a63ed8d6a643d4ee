// The bracket for the DC gear motor: its gearbox axis sits dc_boss_offset outwards of the shaft,
// which is on the pinion axis.
include <../params.scad>
use <../lib/bracket.scad>

assert(dc_plate_top - motor_plate_t - dc_length >= 0, "the DC motor must clear the table");
bracket_print() bracket_dc();
echo(str("machine: bracket_dc plate_top=", dc_plate_top));
