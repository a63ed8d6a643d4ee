// Decimal numbers on the wire: integers and fixed-point values with three decimals
// (milli-units), so that degrees and speeds cross the line without floating point.
#pragma once

#include "protocol/platform.h"

namespace proto {

// Parses an optionally signed decimal integer that fits int32; false on anything else.
bool parse_int32(const char* s, uint8_t len, int32_t* out);

// Parses "[-+]digits[.d[d[d]]]" into thousandths; more than three decimals is an error,
// never a silent rounding.
bool parse_milli(const char* s, uint8_t len, int32_t* out);

// Writes v in decimal; returns the number of characters (at most 11). No terminator.
uint8_t format_int32(char* out, int32_t v);

// Writes a milli value as "[-]int.ddd"; returns the number of characters (at most 12).
uint8_t format_milli(char* out, int32_t milli);

}  // namespace proto
