// The bracket for the DC gear motor: its gearbox axis sits dc_boss_offset outwards of the shaft,
// which is on the pinion axis.
include <../params.scad>
use <../lib/bracket.scad>

plate_top = gear_z - dc_pinion_hub_h - 1;
holes = [for (i = [0:dc_hole_count - 1])
  [dc_boss_offset, 0] + dc_hole_circle / 2 * [cos(i * 360 / dc_hole_count), sin(i * 360 / dc_hole_count)]];
assert(plate_top - motor_plate_t - dc_length >= 0, "the DC motor must clear the table");
bracket_print()
  bracket(plate_top, holes, dc_boss_d + 1, [dc_boss_offset, 0, dc_gearbox_d / 2 + 1]);
echo(str("machine: bracket_dc plate_top=", plate_top));
