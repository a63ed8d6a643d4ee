#include "sfm/turntable_poses.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <map>
#include <stdexcept>

#include "colmap/database.h"
#include "sfm/sparse_reconstruction.h"
#include "sfm/tracks.h"

namespace sfm {
namespace fs = std::filesystem;

TurntableCalibration nominal_turntable(const NominalTurntable& nominal,
                                       const scanfolder::CameraIntrinsics& camera, int angle_sign) {
  TurntableCalibration cal;
  cal.camera = camera;
  cal.radius = nominal.camera_distance_mm;
  cal.height = nominal.camera_height_mm - nominal.aim_height_mm;
  cal.angle_sign = angle_sign;
  cal.source = "the machine profile's camera placement";
  const Eigen::Vector3d center(cal.radius, 0, cal.height);
  const Eigen::Vector3d forward = -center.normalized();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d down = (forward * up.dot(forward) - up).normalized();  // image y
  cal.rotation_at_zero.row(0) = down.cross(forward);
  cal.rotation_at_zero.row(1) = down;
  cal.rotation_at_zero.row(2) = forward;
  return cal;
}

namespace {

// The image's colour at a keypoint (COLMAP's pixel centres at .5), black outside it.
void colour_at(const cv::Mat& image, const Eigen::Vector2d& xy, uint8_t rgb[3]) {
  const int x = static_cast<int>(std::floor(xy.x())), y = static_cast<int>(std::floor(xy.y()));
  if (image.empty() || x < 0 || y < 0 || x >= image.cols || y >= image.rows) return;
  const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
  rgb[0] = bgr[2];
  rgb[1] = bgr[1];
  rgb[2] = bgr[0];
}

}  // namespace

TurntablePoses pose_on_turntable(const fs::path& database, const scanfolder::ScanInput& input,
                                 const TurntableCalibration& start,
                                 const AdjustmentOptions& options) {
  const colmap::ColmapDatabase db(database);
  std::map<std::string, colmap::DatabaseImage> by_name;
  for (const colmap::DatabaseImage& image : db.images()) by_name[image.name] = image;
  std::vector<colmap::DatabaseImage> image_of_shot;
  std::map<uint32_t, size_t> shot_of_image;
  std::vector<AdjustmentShot> shots;
  std::vector<std::vector<Eigen::Vector2d>> keypoints;
  for (const scanfolder::Shot& shot : input.shots) {
    const auto found = by_name.find(shot.name);
    if (found == by_name.end() || !shot.commanded_deg) {
      throw std::runtime_error("the turntable adjustment needs every shot's features and angle; " +
                               shot.name + " lacks one");
    }
    shot_of_image[found->second.id] = image_of_shot.size();
    image_of_shot.push_back(found->second);
    shots.push_back({*shot.commanded_deg, shot.upside_down});
    keypoints.push_back(db.keypoints(found->second.id));
  }
  PairMatches matches;
  for (const auto& [pair, inliers] : db.inlier_matches()) {
    const auto a = shot_of_image.find(pair.first), b = shot_of_image.find(pair.second);
    if (a == shot_of_image.end() || b == shot_of_image.end()) continue;
    auto& into = matches[{std::min(a->second, b->second), std::max(a->second, b->second)}];
    for (const auto& [ka, kb] : inliers) {
      if (ka >= keypoints[a->second].size() || kb >= keypoints[b->second].size()) {
        throw std::runtime_error(database.string() + ": a match names a keypoint it lacks");
      }
      into.push_back(a->second < b->second ? std::pair(ka, kb) : std::pair(kb, ka));
    }
  }
  const std::vector<Track> tracks = build_tracks(matches);

  TurntablePoses out;
  out.adjustment = adjust_turntable(start, shots, tracks, keypoints, options);
  const AdjustmentResult& adjusted = out.adjustment;

  colmap::Model& model = out.model;
  colmap::Camera camera;
  camera.id = image_of_shot.front().camera_id;
  camera.model = colmap::camera_model_from_name(adjusted.calibration.camera.model);
  camera.width = static_cast<uint64_t>(adjusted.calibration.camera.width);
  camera.height = static_cast<uint64_t>(adjusted.calibration.camera.height);
  const scanfolder::CameraIntrinsics& k = adjusted.calibration.camera;
  camera.params = colmap_params(k);
  model.cameras[camera.id] = camera;
  for (size_t i = 0; i < shots.size(); ++i) {
    const geometry::Pose pose = adjusted.pose(i, shots[i].upside_down);
    colmap::Image image;
    image.id = image_of_shot[i].id;
    image.camera_id = camera.id;
    image.name = image_of_shot[i].name;
    image.rotation = Eigen::Quaterniond(pose.rotation);
    image.translation = pose.translation;
    for (const Eigen::Vector2d& xy : keypoints[i]) image.observations.push_back({xy});
    model.images[image.id] = std::move(image);
  }
  // Each point's colour from its first view: one image read at a time.
  std::map<size_t, std::vector<std::pair<size_t, uint64_t>>> first_views;  // shot: (point, kp)
  uint64_t next_id = 1;
  for (const AdjustedPoint& point : adjusted.points) {
    colmap::Point3D p;
    p.id = next_id++;
    p.xyz = point.xyz;
    p.error = point.rms_error_px;
    for (size_t v : point.views) {
      const TrackView& view = tracks[point.track][v];
      colmap::Image& image = model.images.at(image_of_shot[view.shot].id);
      image.observations[view.keypoint].point3d_id = p.id;
      p.track.push_back({image.id, view.keypoint});
    }
    const TrackView& first = tracks[point.track][point.views.front()];
    first_views[first.shot].emplace_back(p.id, first.keypoint);
    model.points[p.id] = std::move(p);
  }
  for (const auto& [shot, points] : first_views) {
    const cv::Mat image = cv::imread((input.image_dir / input.shots[shot].name).string());
    for (const auto& [id, keypoint] : points) {
      colour_at(image, keypoints[shot][keypoint], model.points.at(id).rgb);
    }
  }
  return out;
}

}  // namespace sfm
