// The wiring table (mechanics/wiring/pins.csv) against the firmware's pin map
// (firmware/src/avr/cpu_map.h, parsed here at test time) and the wiring diagram's labels.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "csv_table.h"

namespace {

struct Pin {
  char port = 0;  // 'B', 'C' or 'D'
  int bit = -1;
  bool operator==(const Pin& o) const { return port == o.port && bit == o.bit; }
};

std::string read_file(const char* path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every `#define NAME VALUE` of the header, comments stripped.
std::map<std::string, std::string> defines(const std::string& text) {
  std::map<std::string, std::string> out;
  const std::regex line(R"(^[ \t]*#define[ \t]+(\w+)[ \t]+([^\n]*?)[ \t]*(//[^\n]*)?$)",
                        std::regex::multiline);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator();
       ++it) {
    out[(*it)[1]] = (*it)[2];
  }
  return out;
}

// "PC1" -> {C, 1}; anything else -> no port.
Pin parse_avr_pin(const std::string& s) {
  std::smatch m;
  if (!std::regex_match(s, m, std::regex("P([BCD])([0-7])"))) return {};
  return {m[1].str()[0], std::stoi(m[2])};
}

// The Arduino UNO's name for an ATmega328P pin (the board's fixed layout).
std::string uno_name(const Pin& p) {
  if (p.port == 'D') return "D" + std::to_string(p.bit);
  if (p.port == 'B' && p.bit <= 5) return "D" + std::to_string(8 + p.bit);
  if (p.port == 'C' && p.bit <= 5) return "A" + std::to_string(p.bit);
  return "?";
}

class PinsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string header = read_file(CPU_MAP_H);
    ASSERT_FALSE(header.empty()) << "cannot read " << CPU_MAP_H;
    map_ = defines(header);
    table_ = mechanics::read_csv(
        PINS_CSV, {"signal", "uno_pin", "avr_pin", "firmware_macro", "to", "option"});
  }

  // The pin that a firmware_macro cell names: NAME_BIT (Pxn), POT_ADC_CHANNEL (ADCn = PCn) or
  // COIL_SHIFT+k (bit k of the coil group on COIL_PORT).
  Pin resolve(const std::string& ref) const {
    std::smatch m;
    if (std::regex_match(ref, m, std::regex(R"((\w+)_SHIFT\+([0-9]))"))) {
      const Pin port =
          parse_avr_pin("P" + std::string(value(m[1].str() + "_PORT")).substr(4) + "0");
      return {port.port, std::stoi(value(m[1].str() + "_SHIFT")) + std::stoi(m[2])};
    }
    if (ref == "POT_ADC_CHANNEL") return {'C', std::stoi(value(ref))};
    return parse_avr_pin(value(ref));
  }

  std::string value(const std::string& name) const {
    const auto it = map_.find(name);
    return it == map_.end() ? std::string("(undefined)") : it->second;
  }

  std::map<std::string, std::string> map_;
  mechanics::CsvTable table_;
};

TEST_F(PinsTest, EveryFirmwareMacroInTheTableNamesTheTablesPin) {
  int checked = 0;
  for (const auto& row : table_.rows) {
    const std::string& ref = row.at("firmware_macro");
    if (ref.empty()) continue;
    const Pin want = parse_avr_pin(row.at("avr_pin"));
    ASSERT_NE(want.port, 0) << row.at("signal") << ": avr_pin '" << row.at("avr_pin")
                            << "' is not Pxn";
    const Pin got = resolve(ref);
    EXPECT_TRUE(got == want) << row.at("signal") << ": pins.csv says " << row.at("avr_pin")
                             << ", cpu_map.h's " << ref << " is P" << (got.port ? got.port : '?')
                             << got.bit;
    ++checked;
  }
  EXPECT_GE(checked, 11);
}

TEST_F(PinsTest, EveryPinOfThePinMapIsInTheTable) {
  std::set<std::string> refs;
  for (const auto& row : table_.rows) refs.insert(row.at("firmware_macro"));
  std::set<std::string> wanted;
  for (const auto& [name, val] : map_) {
    if (name.size() > 4 && name.compare(name.size() - 4, 4, "_BIT") == 0) wanted.insert(name);
    if (name == "POT_ADC_CHANNEL") wanted.insert(name);
    if (name.size() > 6 && name.compare(name.size() - 6, 6, "_SHIFT") == 0) {
      // COIL_MASK (0x0F << COIL_SHIFT): one table row per bit of the group.
      const std::string group = name.substr(0, name.size() - 6);
      const unsigned long mask = std::stoul(value(group + "_MASK").substr(1), nullptr, 16);
      for (int k = 0; (mask >> k) & 1; ++k) wanted.insert(name + "+" + std::to_string(k));
    }
  }
  ASSERT_GE(wanted.size(), 11u) << "cpu_map.h no longer looks like a pin map";
  for (const std::string& name : wanted)
    EXPECT_TRUE(refs.count(name)) << name << " is missing from pins.csv";
}

TEST_F(PinsTest, DirectionAndPortRegistersMatchTheirPins) {
  for (const auto& [name, val] : map_) {
    std::smatch m;
    if (!std::regex_match(name, m, std::regex("(\\w+)_(DDR|PORT)")) ||
        !std::regex_match(val, std::regex("(DDR|PORT)[BCD]")))
      continue;
    const std::string bit = m[1].str() + "_BIT";
    const std::string shift = m[1].str() + "_SHIFT";
    const char port = val.back();
    if (map_.count(bit)) {
      EXPECT_EQ(port, parse_avr_pin(value(bit)).port) << name << " vs " << bit;
    }
    if (map_.count(shift)) {
      EXPECT_EQ(port, value(m[1].str() + "_PORT").back()) << name;
    }
  }
}

TEST_F(PinsTest, UnoPinNamesMatchTheChipPinsAndNoPinIsWiredTwice) {
  std::set<std::string> used;
  for (const auto& row : table_.rows) {
    const std::string& option = row.at("option");
    EXPECT_TRUE(option == "both" || option == "stepper" || option == "dc")
        << row.at("signal") << ": option " << option;
    if (row.at("avr_pin").empty()) continue;
    EXPECT_EQ(row.at("uno_pin"), uno_name(parse_avr_pin(row.at("avr_pin")))) << row.at("signal");
    EXPECT_TRUE(used.insert(row.at("uno_pin")).second) << row.at("uno_pin") << " is wired twice";
  }
}

TEST_F(PinsTest, TheDiagramLabelsEveryUnoPinOfTheTable) {
  const std::string svg = read_file(WIRING_SVG);
  ASSERT_NE(svg.find("<svg"), std::string::npos) << WIRING_SVG << " is not an SVG";
  for (const auto& row : table_.rows) {
    if (row.at("avr_pin").empty()) continue;
    const std::string label = ">" + row.at("uno_pin") + " " + row.at("signal") + "<";
    EXPECT_NE(svg.find(label), std::string::npos) << "wiring.svg has no text " << label;
  }
}

}  // namespace
