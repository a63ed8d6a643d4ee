// CRC-8 (polynomial 0x07, initial value 0, no reflection) protecting every line on the wire.
#pragma once

#include "protocol/platform.h"

namespace proto {

// Folds one byte into a running CRC-8.
uint8_t crc8_update(uint8_t crc, uint8_t byte);

// CRC-8 of a byte range.
uint8_t crc8(const char* data, size_t len);

}  // namespace proto
