// Firmware identity reported in the boot banner and by INFO.
#pragma once

#define FIRMWARE_VERSION "0.1.0"
