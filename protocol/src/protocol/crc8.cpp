#include "protocol/crc8.h"

namespace proto {

// Bitwise rather than table-driven: a 256-byte table would cost an eighth of the AVR's RAM
// (or flash reads), and lines are short enough that eight shifts per byte are cheap.
uint8_t crc8_update(uint8_t crc, uint8_t byte) {
  crc ^= byte;
  for (uint8_t bit = 0; bit < 8; ++bit) {
    crc = (crc & 0x80) ? static_cast<uint8_t>((crc << 1) ^ 0x07) : static_cast<uint8_t>(crc << 1);
  }
  return crc;
}

uint8_t crc8(const char* data, size_t len) {
  uint8_t crc = 0;
  for (size_t i = 0; i < len; ++i) crc = crc8_update(crc, static_cast<uint8_t>(data[i]));
  return crc;
}

}  // namespace proto
