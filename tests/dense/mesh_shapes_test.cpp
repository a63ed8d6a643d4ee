// The shapes from the simulator: a box and a ball (cut flat to stand on), 24 still shots
// at 640x480 calibrated from the true ring, through `scanhost reconstruct`: each mesh closed, one
// part, the ball's volume within 2 % of the true solid's, the box's within 5 % (its top is seen at
// 7°, below), and the box's faces flat where the cameras see them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "evaluation/ground_truth_accuracy.h"
#include "mesh/topology.h"
#include "mesh_truth.h"
#include "sim_scan_writer.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

// A calibrated reconstruction of `kind` in the temporary folder `name` (left for inspection).
fs::path reconstruct_shape(const std::string& name, sim::ObjectKind kind) {
  const fs::path scan = fs::temp_directory_path() / name;
  fs::remove_all(scan);
  sfm_test::SimScanOptions options;
  options.shots = 24;
  options.object = kind;
  options.ground_truth = true;
  sfm_test::write_sim_scan(scan, options);
  std::ostringstream out, err;
  EXPECT_EQ(dense_test::reconstruct_calibrated(scan, out, err), 0) << out.str() << err.str();
  return scan;
}

TEST(MeshShapes, TheBoxIsClosedItsVolumeWithinFivePercentAndItsSeenFacesFlat) {
  SFM_REQUIRE_COLMAP();
  const fs::path scan = reconstruct_shape("mesh-shapes-box", sim::ObjectKind::kBox);
  const cloud::TriangleMesh mesh = dense_test::mesh_in_truth_frame(scan);
  const mesh::Topology t = mesh::topology(mesh);
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.components, 1u);
  const auto truth = evaluation::read_scan_ground_truth(scan);
  ASSERT_TRUE(truth);
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& v : truth->mesh.vertices) box.extend(v);
  const Eigen::Vector3f size = box.sizes();
  // The profile's camera is 50 mm above the box's top and 410 mm from it: it sees the top at 7°,
  // where the PatchMatch finds almost nothing, and no view's silhouette bounds it (a bulge of a
  // few millimetres at its centre hides behind its far edge). Poisson closes it with a dome: the
  // volume is judged at 5 %, not the 2 %, and the top's flatness not at all.
  EXPECT_NEAR(t.volume, size.prod(), 0.05 * size.prod()) << "the box is " << size.transpose();
  // Each face the cameras see, and the bottom laid flat at the platter's top: in its inner 80 %,
  // every vertex within 3 mm of its plane lies within 1.5 mm of it.
  for (int axis = 0; axis < 3; ++axis) {
    for (const bool high : {false, true}) {
      if (axis == 2 && high) continue;  // the top
      const float plane = high ? box.max()[axis] : box.min()[axis];
      float worst = 0;
      size_t on_face = 0;
      for (const Eigen::Vector3f& v : mesh.vertices) {
        if (std::abs(v[axis] - plane) > 3) continue;
        bool inner = true;
        for (int other = 0; other < 3; ++other) {
          if (other == axis) continue;
          const float margin = 0.1f * size[other];
          inner =
              inner && v[other] > box.min()[other] + margin && v[other] < box.max()[other] - margin;
        }
        if (!inner) continue;
        ++on_face;
        worst = std::max(worst, std::abs(v[axis] - plane));
      }
      EXPECT_GT(on_face, axis == 2 ? 20u : 500u) << "axis " << axis << (high ? " max" : " min");
      EXPECT_LE(worst, 1.5f) << "axis " << axis << (high ? " max" : " min");
    }
  }
}

TEST(MeshShapes, TheBallIsClosedWithinTwoPercentOfItsVolume) {
  SFM_REQUIRE_COLMAP();
  const fs::path scan = reconstruct_shape("mesh-shapes-ball", sim::ObjectKind::kBall);
  const mesh::Topology t = mesh::topology(dense_test::mesh_in_truth_frame(scan));
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.components, 1u);
  // A ball of 40 mm radius less its cap 8 mm high.
  const double r = 40, h = 8;
  const double volume = 4 * M_PI * r * r * r / 3 - M_PI * h * h * (3 * r - h) / 3;
  EXPECT_NEAR(t.volume, volume, 0.02 * volume);
}

}  // namespace
