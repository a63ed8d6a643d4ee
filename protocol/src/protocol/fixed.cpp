#include "protocol/fixed.h"

namespace proto {
namespace {

constexpr int64_t kInt32Max = 2147483647LL;
constexpr int64_t kInt32Min = -2147483647LL - 1;

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Parses sign and integer digits; advances *i. Digits are capped so the value cannot overflow.
bool parse_sign_and_digits(const char* s, uint8_t len, uint8_t* i, bool* negative, int64_t* value) {
  *negative = false;
  if (*i < len && (s[*i] == '-' || s[*i] == '+')) {
    *negative = s[*i] == '-';
    ++*i;
  }
  uint8_t digits = 0;
  *value = 0;
  while (*i < len && is_digit(s[*i])) {
    if (++digits > 10) return false;
    *value = *value * 10 + (s[*i] - '0');
    ++*i;
  }
  return digits > 0;
}

}  // namespace

bool parse_int32(const char* s, uint8_t len, int32_t* out) {
  uint8_t i = 0;
  bool negative;
  int64_t value;
  if (!parse_sign_and_digits(s, len, &i, &negative, &value) || i != len) return false;
  if (negative) value = -value;
  if (value > kInt32Max || value < kInt32Min) return false;
  *out = static_cast<int32_t>(value);
  return true;
}

bool parse_milli(const char* s, uint8_t len, int32_t* out) {
  uint8_t i = 0;
  bool negative;
  int64_t value;
  if (!parse_sign_and_digits(s, len, &i, &negative, &value)) return false;
  int64_t fraction = 0;
  uint8_t decimals = 0;
  if (i < len && s[i] == '.') {
    ++i;
    while (i < len && is_digit(s[i])) {
      if (++decimals > 3) return false;
      fraction = fraction * 10 + (s[i] - '0');
      ++i;
    }
    if (decimals == 0) return false;
  }
  if (i != len) return false;
  for (; decimals < 3; ++decimals) fraction *= 10;
  value = value * 1000 + fraction;
  if (negative) value = -value;
  if (value > kInt32Max || value < kInt32Min) return false;
  *out = static_cast<int32_t>(value);
  return true;
}

uint8_t format_int32(char* out, int32_t v) {
  char digits[10];
  uint8_t n = 0;
  uint8_t len = 0;
  // Work with the negative magnitude so that INT32_MIN needs no special case.
  int32_t rest = v < 0 ? v : -v;
  do {
    digits[n++] = static_cast<char>('0' - rest % 10);
    rest /= 10;
  } while (rest != 0);
  if (v < 0) out[len++] = '-';
  while (n > 0) out[len++] = digits[--n];
  return len;
}

uint8_t format_milli(char* out, int32_t milli) {
  uint8_t len = 0;
  int64_t magnitude = milli;
  if (magnitude < 0) {
    out[len++] = '-';
    magnitude = -magnitude;
  }
  len += format_int32(out + len, static_cast<int32_t>(magnitude / 1000));
  out[len++] = '.';
  const int32_t fraction = static_cast<int32_t>(magnitude % 1000);
  out[len++] = static_cast<char>('0' + fraction / 100);
  out[len++] = static_cast<char>('0' + fraction / 10 % 10);
  out[len++] = static_cast<char>('0' + fraction % 10);
  return len;
}

}  // namespace proto
