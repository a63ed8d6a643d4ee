#include "scanfolder/angle_list.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace scanfolder {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::string cleaned = line.substr(0, line.find('#'));
  for (char& c : cleaned) {
    if (c == ',' || c == '\t' || c == '\r') c = ' ';
  }
  std::istringstream in(cleaned);
  std::vector<std::string> fields;
  for (std::string field; in >> field;) fields.push_back(field);
  return fields;
}

std::optional<double> parse_number(const std::string& text) {
  size_t used = 0;
  try {
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value)) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

std::vector<AngleEntry> parse_angle_list(const std::string& text, const std::string& source) {
  std::vector<AngleEntry> entries;
  std::set<std::string> seen;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::vector<std::string> fields = split_fields(line);
    if (fields.empty()) continue;
    const std::string where = source + " line " + std::to_string(number) + ": ";
    AngleEntry entry;
    if (fields.size() == 2 && parse_number(fields[1])) {
      entry.name = fields[0];
      entry.angle_deg = *parse_number(fields[1]);
    } else if (fields.size() == 3 && parse_number(fields[0]) && parse_number(fields[1])) {
      const double latitude = *parse_number(fields[0]);
      entry.name = fields[2];
      entry.upside_down = latitude > 0;
      entry.angle_deg = *parse_number(fields[1]) + (entry.upside_down ? 180.0 : 0.0);
    } else {
      throw std::runtime_error(where + "expected \"NAME ANGLE_DEG\" or \"LAT LON NAME\", got \"" +
                               line + "\"");
    }
    if (!seen.insert(entry.name).second) {
      throw std::runtime_error(where + entry.name + " is listed twice");
    }
    entries.push_back(entry);
  }
  if (entries.empty()) throw std::runtime_error(source + ": no angles");
  return entries;
}

std::vector<AngleEntry> read_angle_list(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_angle_list(text.str(), path.string());
}

void apply_angles(ScanInput& input, const std::vector<AngleEntry>& angles) {
  std::map<std::string, const AngleEntry*> by_name;
  for (const AngleEntry& entry : angles) by_name[entry.name] = &entry;
  for (Shot& shot : input.shots) {
    const std::string file_name = std::filesystem::path(shot.name).filename().string();
    const auto found = by_name.find(file_name);
    if (found == by_name.end()) throw std::runtime_error("no angle given for image " + file_name);
    shot.commanded_deg = found->second->angle_deg;
    shot.upside_down = found->second->upside_down;
    by_name.erase(found);
  }
  if (!by_name.empty()) {
    throw std::runtime_error("angle given for " + by_name.begin()->first +
                             ", which is not among the images");
  }
}

}  // namespace scanfolder
