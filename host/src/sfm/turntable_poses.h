// A scan posed by the turntable adjustment: tracks from the verified matches in COLMAP's
// database, the adjustment (sfm/turntable_adjustment.h) from a starting turntable, and the result
// as a COLMAP model (every keypoint of every image, the fitted points with their colours) that
// stereo_fusion and the dense stage read as any other.
#pragma once

#include <filesystem>

#include "colmap/model.h"
#include "scanfolder/scan_input.h"
#include "sfm/turntable_adjustment.h"
#include "sfm/turntable_calibration.h"

namespace sfm {

// The machine profile's camera placement: where the adjustment starts when neither the mapper
// nor a calibration gives a ring.
struct NominalTurntable {
  double camera_distance_mm = 0;  // from the axis to the lens
  double camera_height_mm = 0;    // above the platter
  double aim_height_mm = 0;       // the point on the axis it looks at, above the platter
  double focal_px = 0;            // at image_width: for a scan that does not state its camera
  int image_width = 0;
};

// The turntable of the nominal placement, looking at the aim point with its image up along the
// axis: the origin is the aim point, the lengths millimetres.
TurntableCalibration nominal_turntable(const NominalTurntable& nominal,
                                       const scanfolder::CameraIntrinsics& camera, int angle_sign);

struct TurntablePoses {
  colmap::Model model;
  AdjustmentResult adjustment;
};

// Adjusts every shot of `input` (commanded angles needed) from `start` with the matches in
// `database`. Throws std::runtime_error with a message for the user.
TurntablePoses pose_on_turntable(const std::filesystem::path& database,
                                 const scanfolder::ScanInput& input,
                                 const TurntableCalibration& start,
                                 const AdjustmentOptions& options);

}  // namespace sfm
