// EEPROM configuration: record with version and CRC-16, defaults when invalid, unit conversions.
#include <gtest/gtest.h>

#include "fake_hal.h"
#include "machine_defaults.h"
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
