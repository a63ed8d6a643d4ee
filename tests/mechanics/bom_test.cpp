// The bill of materials (mechanics/bom/bom.csv): well-formed, totalled per motor option, and its
// printed parts are exactly the files in mechanics/scad/parts/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>

#include "csv_table.h"

namespace {

const std::vector<std::string> kColumns = {"option",        "category",       "part", "quantity",
                                           "specification", "unit_price_eur", "scad"};

mechanics::CsvTable bom() {
  return mechanics::read_csv(BOM_CSV, kColumns);
}

// Rows that a builder of `option` ("stepper" or "dc") buys or prints.
std::vector<std::map<std::string, std::string>> rows_for(const std::string& option) {
  std::vector<std::map<std::string, std::string>> out;
  for (const auto& row : bom().rows) {
    if (row.at("option") == "both" || row.at("option") == option) out.push_back(row);
  }
  return out;
}

TEST(Bom, EveryRowIsWellFormed) {
  const auto table = bom();
  ASSERT_GE(table.rows.size(), 20u);
  const std::set<std::string> options = {"both", "stepper", "dc"};
  const std::set<std::string> categories = {"printed", "hardware", "electronics", "motor"};
  for (const auto& row : table.rows) {
    const std::string& part = row.at("part");
    EXPECT_FALSE(part.empty());
    EXPECT_TRUE(options.count(row.at("option"))) << part << ": option " << row.at("option");
    EXPECT_TRUE(categories.count(row.at("category")))
        << part << ": category " << row.at("category");
    EXPECT_TRUE(std::regex_match(row.at("quantity"), std::regex("[1-9][0-9]*"))) << part;
    EXPECT_TRUE(std::regex_match(row.at("unit_price_eur"), std::regex("[0-9]+\\.[0-9]{2}")))
        << part;
    EXPECT_FALSE(row.at("specification").empty()) << part;
    EXPECT_EQ(row.at("category") == "printed", !row.at("scad").empty())
        << part << ": printed parts, and only they, name their SCAD file";
  }
}

TEST(Bom, EachOptionHasOneMotorAndATotal) {
  for (const std::string option : {"stepper", "dc"}) {
    double total = 0;
    int motors = 0;
    for (const auto& row : rows_for(option)) {
      total += std::stoi(row.at("quantity")) * std::stod(row.at("unit_price_eur"));
      motors += row.at("category") == "motor" ? std::stoi(row.at("quantity")) : 0;
    }
    std::cout << "bom_total_" << option << "_eur=" << total << '\n';
    ::testing::Test::RecordProperty("bom_total_" + option + "_eur", std::to_string(total));
    EXPECT_EQ(motors, 1) << option;
    EXPECT_GT(total, 30.0) << option << ": the UNO, the L298N and a motor alone cost more";
  }
}

TEST(Bom, PrintedPartsAreExactlyTheScadParts) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(SCAD_PARTS_DIR)) {
    if (entry.path().extension() == ".scad") files.insert(entry.path().stem().string());
  }
  ASSERT_FALSE(files.empty()) << SCAD_PARTS_DIR;
  std::set<std::string> listed;
  for (const auto& row : bom().rows) {
    const std::string& scad = row.at("scad");
    if (scad.empty()) continue;
    EXPECT_TRUE(listed.insert(scad).second) << scad << " is listed twice";
    EXPECT_TRUE(files.count(scad))
        << "the BOM's " << scad << " has no scad/parts/" << scad << ".scad";
    // A motor-specific part belongs to that motor's option only.
    for (const std::string option : {"stepper", "dc"}) {
      if (scad.size() > option.size() &&
          scad.compare(scad.size() - option.size(), option.size(), option) == 0) {
        EXPECT_EQ(row.at("option"), option) << scad;
      }
    }
  }
  for (const std::string& f : files)
    EXPECT_TRUE(listed.count(f)) << "scad/parts/" << f << ".scad is not in the BOM";
}

TEST(Bom, PlatterSectorCountMatchesTheParameters) {
  std::ifstream in(PARAMS_SCAD);
  std::stringstream s;
  s << in.rdbuf();
  const std::string params = s.str();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(params, m, std::regex(R"(\nplatter_sectors\s*=\s*([0-9]+)\s*;)")))
      << "no platter_sectors in " << PARAMS_SCAD;
  for (const auto& row : bom().rows) {
    if (row.at("scad") == "platter_sector") {
      EXPECT_EQ(row.at("quantity"), m[1].str());
    }
  }
}

}  // namespace
