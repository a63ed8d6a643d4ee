// The pinion on the DC gear motor's 6 mm D shaft (same teeth as the stepper's, shorter hub).
include <../params.scad>
use <../common.scad>
use <../lib/pinion.scad>

pinion_dc();
echo(str("machine: pinion_dc teeth=", gear_motor_teeth, " module=", gear_module));
