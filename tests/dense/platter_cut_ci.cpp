// The platter cut cases CI runs (the whole matrix is platter_matrix.cpp): the bunny at 24 shots,
// 640x480, on a platter tilted 1 degree on its axis (it wobbles as it turns), reconstructed
// uncalibrated as a user's quick scan is.
#include "platter_cut_case.h"

namespace platter_test {

namespace {

PlatterCase tilted_bunny() {
  PlatterCase c{"bunny-24-tilted-1deg", sim::ObjectKind::kBunny, 24};
  c.tilt_deg = 1;
  return c;
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Objects, PlatterCut, testing::Values(tilted_bunny()), case_name);

}  // namespace platter_test
