// The dense stage of a reconstruction: dense stereo on the sparse model (mvs/dense_stereo.h),
// the platter cut along the camera ring's axis (optional), DBSCAN, SOR and radius cleanup
// (cloud::clean) into <workspace>/cloud.ply.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cloud/clean.h"
#include "cloud/platter_removal.h"
#include "colmap/model.h"
#include "mvs/dense_stereo.h"

namespace pipeline {

// Where the machine holds the camera and how large its platter is (the machine profile's
// [camera] and [platter]): with the ring of the sparse model they put the platter in the cloud.
struct TurntableGeometry {
  double camera_distance_mm = 0;  // from the rotation axis to the lens
  double camera_height_mm = 0;    // above the platter's top
  double platter_diameter_mm = 0;
};

struct DenseOptions {
  // Dense stereo: workspace (holds sparse/ and, when masks were made, masks/), the images, their
  // size, the MVS, fusion, COLMAP.
  mvs::StereoOptions stereo;
  // Cut the turntable's platter (cloud/platter_removal.h) before the cleanup; the axis and the
  // cameras' side come from the sparse model's camera ring. Off for data sets shot without one.
  bool remove_platter = false;
  // The platter cut by the machine's geometry when known; else by the densest plane (guessed).
  std::optional<TurntableGeometry> turntable;
  cloud::PlatterGeometryOptions platter_at;
  // With the turntable's geometry, the pixels that see only the platter are not matched
  // (mvs/platter_region.h).
  bool platter_region = true;
  mvs::PlatterRegionOptions platter_region_options;
  cloud::PlatterOptions platter;
  cloud::CleanOptions clean;
};

// The platter's frame, in millimetres: origin on the axis at the platter's top, z along the top's
// normal (towards the cameras), x towards the first shot's camera. The mesh is made and written
// in it.
struct PlatterFrame {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();        // in the cloud's frame
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // rows: x, y, z of the frame
  float unit_mm = 1;                                       // cloud units per millimetre
  Eigen::Vector3f to_frame(const Eigen::Vector3f& p) const {
    return rotation * (p - origin) / unit_mm;
  }
};

struct DenseResult {
  std::string engine;   // "cpu-patchmatch" or "colmap-patch_match_stereo"
  mvs::MvsSummary mvs;  // CPU engine only
  size_t fused_points = 0;
  cloud::CleanReport clean;
  std::optional<cloud::PlatterCut> platter;  // the cut by the turntable's geometry
  std::vector<colmap::StageTiming> stages;   // every stage, COLMAP's and the project's
  std::optional<PlatterFrame> frame;         // when the cut found the platter's top
  std::filesystem::path cloud;               // <workspace>/cloud.ply
  double seconds = 0;
};

// Runs the dense stage. Throws colmap::ColmapError (a COLMAP stage failed or colmap is missing)
// or std::runtime_error (no sparse model, empty cloud, ...) with a message for the user.
DenseResult run_dense(const DenseOptions& options, const mvs::Progress& progress);

}  // namespace pipeline
