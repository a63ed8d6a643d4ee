// The pinion on the NEMA 17 stepper's 5 mm D shaft: the motor side of the gear pair. Printed
// teeth down; an M3 set screw through the hub onto the flat, its nut in a slot.
include <../params.scad>
use <../common.scad>
use <../lib/pinion.scad>

pinion_stepper();
echo(str("machine: pinion_stepper teeth=", gear_motor_teeth, " module=", gear_module));
