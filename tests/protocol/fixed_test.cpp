#include "protocol/fixed.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace {

bool milli(const char* s, int32_t* out) {
  return proto::parse_milli(s, static_cast<uint8_t>(std::strlen(s)), out);
}
bool integer(const char* s, int32_t* out) {
  return proto::parse_int32(s, static_cast<uint8_t>(std::strlen(s)), out);
}

TEST(Fixed, ParsesMilliValues) {
  int32_t v = 0;
  ASSERT_TRUE(milli("4.5", &v));
  EXPECT_EQ(v, 4500);
  ASSERT_TRUE(milli("-0.001", &v));
  EXPECT_EQ(v, -1);
  ASSERT_TRUE(milli("+360", &v));
  EXPECT_EQ(v, 360000);
  ASSERT_TRUE(milli("2147483.647", &v));
  EXPECT_EQ(v, 2147483647);
}

TEST(Fixed, RejectsMalformedOrTooPreciseMilliValues) {
  int32_t v = 7;
  for (const char* bad :
       {"", "-", ".5", "4.", "4.5000", "1e3", "4,5", "2147483.648", "12a", " 1"}) {
    EXPECT_FALSE(milli(bad, &v)) << bad;
  }
  EXPECT_EQ(v, 7) << "a rejected value must leave the output untouched";
}

TEST(Fixed, ParsesIntegersWithinInt32Only) {
  int32_t v = 0;
  ASSERT_TRUE(integer("-2147483648", &v));
  EXPECT_EQ(v, INT32_MIN);
  EXPECT_FALSE(integer("2147483648", &v));
  EXPECT_FALSE(integer("99999999999", &v));
  EXPECT_FALSE(integer("1.0", &v));
}

TEST(Fixed, FormatsAndRoundTrips) {
  char buf[16];
  for (int32_t value : {0, 1, -1, 4500, -359999, INT32_MAX, INT32_MIN}) {
    const uint8_t n = proto::format_milli(buf, value);
    int32_t back = 0;
    ASSERT_TRUE(proto::parse_milli(buf, n, &back)) << std::string(buf, n);
    EXPECT_EQ(back, value);
    const uint8_t m = proto::format_int32(buf, value);
    ASSERT_TRUE(proto::parse_int32(buf, m, &back));
    EXPECT_EQ(back, value);
  }
  EXPECT_EQ(std::string(buf, proto::format_milli(buf, -4500)), "-4.500");
}

}  // namespace
