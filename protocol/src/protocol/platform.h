// Portability layer for code shared by the AVR firmware (avr-g++ 5.4, C++14, no libstdc++)
// and the host (g++ 12): constant strings live in flash on the AVR and in RAM elsewhere.
#pragma once

#include <stddef.h>
#include <stdint.h>

#if defined(__AVR__)
#include <avr/pgmspace.h>
#define PROTO_FLASH_ATTR PROGMEM
#define PROTO_PSTR(s) PSTR(s)
#else
#define PROTO_FLASH_ATTR
#define PROTO_PSTR(s) (s)
#endif

namespace proto {

// A constant string that may live in program memory; the type keeps it apart from RAM text.
struct FlashStr {
  const char* p;
  // Built through a call, not braces: avr-g++ 5.4 drops PSTR's static inside a brace-init.
  static FlashStr of(const char* p) {
    FlashStr s;
    s.p = p;
    return s;
  }
};

// Reads character i of a flash string.
inline char flash_char(FlashStr s, size_t i) {
#if defined(__AVR__)
  return static_cast<char>(pgm_read_byte(s.p + i));
#else
  return s.p[i];
#endif
}

// Copies n bytes of a constant object that may live in program memory (tables) into RAM.
inline void flash_read(void* dst, const void* src, size_t n) {
  unsigned char* d = static_cast<unsigned char*>(dst);
  const unsigned char* s = static_cast<const unsigned char*>(src);
  for (size_t i = 0; i < n; ++i) {
#if defined(__AVR__)
    d[i] = pgm_read_byte(s + i);
#else
    d[i] = s[i];
#endif
  }
}

}  // namespace proto

// A string literal as a FlashStr: PROTO_STR("pos").
#define PROTO_STR(s) (::proto::FlashStr::of(PROTO_PSTR(s)))
