// The platter cut's whole matrix from its issue, too long for CI (an hour on two cores): the
// bunny, the vase and the box at 16, 24, 36 and 80 shots, at 640x480 and 1280x960, uncalibrated
// as a quick scan is and calibrated as a machine is after `scanhost calibrate`; then a printed
// platter, a platter tilted 1 degree, and an object smaller than a tenth of the platter. `ninja
// check-platter-matrix` runs it (docs/testing.md has the last run);
// --gtest_filter picks cases by name, e.g. 'Matrix/PlatterCut.*/vase_16_640'.
#include <vector>

#include "platter_cut_case.h"

namespace platter_test {
namespace {

std::vector<PlatterCase> matrix() {
  const std::pair<const char*, sim::ObjectKind> objects[] = {{"bunny", sim::ObjectKind::kBunny},
                                                             {"vase", sim::ObjectKind::kVase},
                                                             {"box", sim::ObjectKind::kBox}};
  std::vector<PlatterCase> cases;
  for (const bool calibrated : {false, true}) {
    for (const int width : {640, 1280}) {
      for (const auto& [name, kind] : objects) {
        for (const int shots : {16, 24, 36, 80}) {
          PlatterCase c{std::string(name) + "-" + std::to_string(shots) + "-" +
                            std::to_string(width) + (calibrated ? "-calibrated" : ""),
                        kind, shots, width};
          c.calibrated = calibrated;
          cases.push_back(c);
        }
      }
    }
  }
  for (const auto& [name, kind] : objects) {
    PlatterCase printed{std::string(name) + "-24-printed", kind, 24};
    printed.printed = true;
    cases.push_back(printed);
    PlatterCase tilted{std::string(name) + "-24-tilted-1deg", kind, 24};
    tilted.tilt_deg = 1;
    cases.push_back(tilted);
  }
  // 24 mm wide on a 260 mm platter: 60 pixels across at 1280x960, matched at full size. On the
  // plain mat it gives the uncalibrated mapper too little to pose the shots (angles 5 degrees
  // off), so that scan is calibrated, as a machine is once; the printed platter poses itself.
  PlatterCase small{"box-24-small-calibrated", sim::ObjectKind::kBox, 24, 1280};
  small.dense_size = 0;
  small.object_scale = 0.3f;
  small.calibrated = true;
  cases.push_back(small);
  small.name = "box-24-small-printed";
  small.printed = true;
  small.calibrated = false;
  cases.push_back(small);
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Matrix, PlatterCut, testing::ValuesIn(matrix()), case_name);

}  // namespace
}  // namespace platter_test
