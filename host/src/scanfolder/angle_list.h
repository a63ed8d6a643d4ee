// Turntable angles for a plain folder of images, from a small text file, one image a line:
//   NAME ANGLE_DEG            (separated by spaces, tabs or a comma; '#' starts a comment)
//   LAT LON NAME              (Middlebury's *_ang.txt: the longitude is the ring angle)
// Middlebury's gantry takes a view at positive latitude as the view at (-lat, lon + 180) turned
// 180° in the image plane, so such a line gives the angle lon + 180 and marks the image upside
// down.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scanfolder/scan_input.h"

namespace scanfolder {

struct AngleEntry {
  std::string name;  // image file name
  double angle_deg = 0;
  bool upside_down = false;
};

// Parses the text of an angle list; `source` names it in errors. Throws std::runtime_error.
std::vector<AngleEntry> parse_angle_list(const std::string& text, const std::string& source);

// Reads and parses an angle list file.
std::vector<AngleEntry> read_angle_list(const std::filesystem::path& path);

// Sets each shot's commanded angle from the entry with its file name. Throws when a shot has no
// entry or an entry names no shot.
void apply_angles(ScanInput& input, const std::vector<AngleEntry>& angles);

}  // namespace scanfolder
