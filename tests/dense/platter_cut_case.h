// The platter cut's test (issue: "cut it by the turntable's own geometry"), one simulator scan per
// case: at most 0.1 % of the cleaned points beyond 5 tau of the true mesh, none below the true
// (possibly tilted) top, and the object's foot kept: recall within 0.01 of the same cleanup after
// a cut at the true plane. platter_cut_ci.cpp holds the cases CI runs; platter_matrix.cpp the
// issue's whole matrix (objects, shot counts, resolutions), run by `check-platter-matrix`.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "sim/scene.h"

namespace platter_test {

struct PlatterCase {
  std::string name;
  sim::ObjectKind object = sim::ObjectKind::kBunny;
  int shots = 24;
  int width = 640;       // the height is 3/4 of it
  int dense_size = 640;  // the dense images' longest side (0: as captured)
  float object_scale = 1;
  float tilt_deg = 0;
  bool printed = false;
  bool calibrated = false;  // posed from a calibration, as after `scanhost calibrate`
};

inline std::ostream& operator<<(std::ostream& out, const PlatterCase& c) {
  return out << c.name;
}

class PlatterCut : public testing::TestWithParam<PlatterCase> {};

// GoogleTest's name for a case: its name with '-' as '_'.
inline std::string case_name(const testing::TestParamInfo<PlatterCase>& info) {
  std::string name = info.param.name;
  for (char& ch : name) {
    if (ch == '-') ch = '_';
  }
  return name;
}

}  // namespace platter_test
