// Firmware identity reported in the boot banner and by INFO.
#pragma once

#define FIRMWARE_VERSION "0.2.0"
// What this firmware can drive, as listed in `@boot caps=` and INFO.
#define FIRMWARE_CAPS "stepper,dc,encoder,index,home,estop,pot,eeprom"
