// EEPROM configuration: record with version and CRC-16, defaults when invalid, unit conversions.
#include <gtest/gtest.h>

#include <cstring>

#include "fake_hal.h"
#include "machine_defaults.h"
#include "protocol/codes.h"
#include "settings.h"
#include "test_board.h"

namespace {

using test::Board;

TEST(Settings, Crc16MatchesTheStandardCheckValue) {
  const char* text = "123456789";
  EXPECT_EQ(settings::crc16(reinterpret_cast<const uint8_t*>(text), 9), 0x29B1);  // CCITT-FALSE
}

TEST(Settings, ErasedEepromGivesTheProfileDefaultsAndAWarning) {
  Board b;
  EXPECT_EQ(b.take("@warn").size(), 1u);
  EXPECT_EQ(settings::config.steps_rev, MACHINE_STEPS_PER_REV);
  EXPECT_EQ(settings::config.max_speed, static_cast<int32_t>(MACHINE_MAX_SPEED));
  EXPECT_EQ(settings::config.settle_ms, MACHINE_SETTLE_MS);
}

TEST(Settings, SavedConfigurationSurvivesAReset) {
  {
    Board b;
    ASSERT_EQ(b.command("SET accel=2500 hold_duty=40").word, "ok");
    ASSERT_EQ(b.command("SAVE").word, "ok");
  }
  Board again(/*keep_eeprom=*/true);
  EXPECT_TRUE(again.take("@warn").empty());
  EXPECT_EQ(again.command("GET accel hold_duty").num("accel"), 2500);
  EXPECT_EQ(settings::config.hold_duty, 40);
}

TEST(Settings, CorruptedRecordFallsBackToDefaults) {
  {
    Board b;
    ASSERT_EQ(b.command("SET accel=2500").word, "ok");
    ASSERT_EQ(b.command("SAVE").word, "ok");
  }
  fake_hal::eeprom()[5] ^= 0x10;  // one bit inside the record
  Board again(true);
  EXPECT_EQ(again.take("@warn").size(), 1u);
  EXPECT_EQ(settings::config.accel, static_cast<int32_t>(MACHINE_ACCELERATION));
}

TEST(Settings, RecordOfAnotherVersionIsNotUsed) {
  {
    Board b;
    ASSERT_EQ(b.command("SET accel=2500").word, "ok");
    ASSERT_EQ(b.command("SAVE").word, "ok");
  }
  uint8_t* e = fake_hal::eeprom();
  // The record is Config, version, size, CRC: change the version and fix the CRC.
  e[sizeof(settings::Config)] = 99;
  const uint16_t size = 2 + sizeof(settings::Config);
  const uint16_t crc = settings::crc16(e, size);
  e[size] = static_cast<uint8_t>(crc);
  e[size + 1] = static_cast<uint8_t>(crc >> 8);
  Board again(true);
  EXPECT_EQ(settings::config.accel, static_cast<int32_t>(MACHINE_ACCELERATION));
}

TEST(Settings, DefaultsRestoresTheProfileUntilSaved) {
  Board b;
  ASSERT_EQ(b.command("SET accel=2500").word, "ok");
  ASSERT_EQ(b.command("SAVE").word, "ok");
  ASSERT_EQ(b.command("DEFAULTS").word, "ok");
  EXPECT_EQ(b.command("GET accel").num("accel"), static_cast<long>(MACHINE_ACCELERATION));
  Board again(true);  // not saved: the EEPROM still has 2500
  EXPECT_EQ(settings::config.accel, 2500);
}

// SET refuses a well-formed number beyond a key's range with out_of_range (9), however large it
// is; bad_value (8) is for a value that is not an integer. Nothing of a refused SET is applied.
TEST(Settings, ValuesBeyondAKeysRangeAreOutOfRangeAndChangeNothing) {
  Board b;
  const settings::Config before = settings::config;
  const char* const out_of_range[] = {
      "SET accel=2147483648",     // INT32_MAX + 1
      "SET idle_ms=99999999999",  // more digits than any 32-bit value
      "SET settle_ms=-99999999999",
      "SET max_speed=1000001",  // above the key's range
      "SET max_speed=30001",    // above the stepper's limit
      "SET steps_rev=3",
      "SET hold_duty=256",
      "SET pos_ms=19",
      "SET home_speed=0",
      "SET kp=+12345678901234567890",
      "SET settle_ms=5 run_duty=-1",  // the valid first key is not applied either
  };
  for (const char* command : out_of_range) {
    const test::Msg m = b.command(command);
    EXPECT_EQ(m.word, "err") << command;
    EXPECT_EQ(m.num("code"), static_cast<long>(proto::Error::kOutOfRange)) << m.raw;
    EXPECT_EQ(m.get("msg"), "out_of_range") << m.raw;
  }
  const char* const not_numbers[] = {
      "SET accel=1.5",  "SET accel=12abc", "SET accel=-",   "SET accel=+",
      "SET accel=0x10", "SET accel=1e3",   "SET accel=--5", "SET idle_ms=99999999999.5",
  };
  for (const char* command : not_numbers) {
    const test::Msg m = b.command(command);
    EXPECT_EQ(m.word, "err") << command;
    EXPECT_EQ(m.num("code"), static_cast<long>(proto::Error::kBadValue)) << m.raw;
  }
  EXPECT_EQ(0, std::memcmp(&before, &settings::config, sizeof before));
  EXPECT_EQ(b.command("GET accel").num("accel"), static_cast<long>(before.accel));
  // A leading zero or sign is still the number it says.
  EXPECT_EQ(b.command("SET settle_ms=+000000000000120").num("settle_ms"), 120);
}

TEST(Settings, DegreesRoundToTheNearestStepAndBack) {
  Board b;  // 2400 steps per platter turn
  int32_t units = 0;
  ASSERT_TRUE(settings::mdeg_to_units(4500, &units));
  EXPECT_EQ(units, 30);
  ASSERT_TRUE(settings::mdeg_to_units(-4500, &units));
  EXPECT_EQ(units, -30);
  ASSERT_TRUE(settings::mdeg_to_units(74, &units));  // 0.4933 steps
  EXPECT_EQ(units, 0);
  ASSERT_TRUE(settings::mdeg_to_units(76, &units));  // 0.5067 steps
  EXPECT_EQ(units, 1);
  EXPECT_EQ(settings::units_to_mdeg(30), 4500);
  EXPECT_EQ(settings::units_to_mdeg(1), 150);
}

TEST(Settings, GeometryChangeForgetsThePosition) {
  Board b;
  ASSERT_EQ(b.command("MOVR steps=50").word, "ok");
  b.wait_event("@done");
  ASSERT_EQ(b.command("SET step_mode=1").word, "ok");
  EXPECT_EQ(b.status().num("pos"), 0);
  ASSERT_EQ(b.command("SET settle_ms=10").word, "ok");  // not geometry: nothing forgotten
  ASSERT_EQ(b.command("MOVR steps=5").word, "ok");
  b.wait_event("@done");
  ASSERT_EQ(b.command("SET settle_ms=20").word, "ok");
  EXPECT_EQ(b.status().num("pos"), 5);
}

}  // namespace
