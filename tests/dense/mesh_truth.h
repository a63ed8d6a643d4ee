// A simulated scan's reconstructed mesh against its truth: the mesh mapped into the truth's
// frame, and the true visual hull (the true mesh drawn in each true camera of groundtruth/cameras/,
// silhouettes the pipeline never saw: its own masks come from the images).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <vector>

#include "cloud/point_cloud.h"

namespace dense_test {

// Calibrates the scan's turntable from its true ring (truth_par.txt, as `scanhost calibrate`
// once per machine), then runs `scanhost reconstruct` with that calibration at its defaults. The
// exit status of the first step that failed, or 0.
int reconstruct_calibrated(const std::filesystem::path& scan, std::ostream& out, std::ostream& err);

// The reconstruction's mesh.stl (platter frame, mm, as metrics.json's dense.frame says) in the
// truth's platter frame: through the model's frame and the similarity that fits the model's
// cameras to the true ones. Throws std::runtime_error without a mesh, a frame or the truth.
cloud::TriangleMesh mesh_in_truth_frame(const std::filesystem::path& scan);

// For each of `points` (platter frame, mm), whether at least `min_views` true views see it outside
// the true silhouette grown by `margin_px` pixels. Throws std::runtime_error when the scan has no
// true cameras.
std::vector<bool> outside_true_hull(const std::vector<Eigen::Vector3f>& points,
                                    const std::filesystem::path& scan, int margin_px,
                                    int min_views);

}  // namespace dense_test
