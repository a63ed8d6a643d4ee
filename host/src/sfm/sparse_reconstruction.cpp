#include "sfm/sparse_reconstruction.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "colmap/database.h"
#include "sfm/pairs.h"
#include "util/disk_space.h"
#include "util/stop_signal.h"

namespace sfm {
using colmap::Camera;
using colmap::camera_model_from_name;
using colmap::ColmapDatabase;
using colmap::ColmapError;
using colmap::ColmapRunner;
using colmap::DatabaseImage;
using colmap::has_binary_model;
using colmap::Image;
using colmap::Model;
using colmap::read_binary_model;
using colmap::VerifiedPair;
using colmap::write_text_model;
using geometry::Pose;
namespace fs = std::filesystem;

namespace {

void say(const ReconstructOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

void write_lines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const std::string& line : lines) out << line << '\n';
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot be written");
}

// Removes what an earlier run left in the workspace (only the names this pipeline writes).
void clear_workspace(const fs::path& workspace) {
  for (const char* name :
       {"database.db", "image-list.txt", "pairs.txt", "masks", "mvs-masks", "logs", "mapper",
        "incremental", "adjusted", "posed", "triangulated", "sparse"}) {
    fs::remove_all(workspace / name);
  }
}

void check_image_size(const scanfolder::ScanInput& input,
                      const scanfolder::CameraIntrinsics& camera) {
  const fs::path first = input.image_dir / input.shots.front().name;
  const cv::Mat image = cv::imread(first.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error(first.string() + ": cannot be decoded as an image");
  if (image.cols != camera.width || image.rows != camera.height) {
    throw std::runtime_error("the camera intrinsics are for " + std::to_string(camera.width) + "x" +
                             std::to_string(camera.height) + " images, but " + first.string() +
                             " is " + std::to_string(image.cols) + "x" +
                             std::to_string(image.rows));
  }
}

std::string join_params(const std::vector<double>& params) {
  std::string text;
  for (double p : params) {
    if (!text.empty()) text += ',';
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.12g", p);
    text += buffer;
  }
  return text;
}

// COLMAP's refinement flags for the camera: fixed when its intrinsics are known.
std::vector<std::string> fixed_intrinsics_flags(const std::string& prefix) {
  return {"--" + prefix + "refine_focal_length", "0", "--" + prefix + "refine_principal_point", "0",
          "--" + prefix + "refine_extra_params", "0"};
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Image id in the database for each shot (by index), and the shared camera id.
struct DatabaseIds {
  std::vector<uint32_t> image_of_shot;
  uint32_t camera_id = 0;
};

DatabaseIds database_ids(const fs::path& database, const scanfolder::ScanInput& input) {
  std::map<std::string, DatabaseImage> by_name;
  for (const DatabaseImage& image : ColmapDatabase(database).images()) by_name[image.name] = image;
  DatabaseIds ids;
  std::string unread;
  for (const scanfolder::Shot& shot : input.shots) {
    const auto found = by_name.find(shot.name);
    if (found == by_name.end()) {
      unread += (unread.empty() ? "" : ", ") + shot.name;
      continue;
    }
    ids.image_of_shot.push_back(found->second.id);
    ids.camera_id = found->second.camera_id;
  }
  if (!unread.empty()) {
    // The images were checked before COLMAP ran: a full disk is the likelier cause then.
    if (const std::optional<std::string> full = util::disk_full_note(database.parent_path())) {
      throw std::runtime_error("COLMAP stored no features for " + unread + ": " + *full);
    }
    throw std::runtime_error("COLMAP could not read these images (corrupt or unsupported?): " +
                             unread);
  }
  return ids;
}

// The folder of the mapper's model with the most registered images.
fs::path pick_mapper_model(const fs::path& mapper_dir) {
  size_t best_images = 0;
  fs::path best_dir;
  for (const fs::directory_entry& entry : fs::directory_iterator(mapper_dir)) {
    if (!entry.is_directory() || !has_binary_model(entry.path())) continue;
    const size_t images = read_binary_model(entry.path()).images.size();
    if (images > best_images) {
      best_images = images;
      best_dir = entry.path();
    }
  }
  if (best_images == 0) {
    throw std::runtime_error(
        "the mapper built no model (no good initial image pair: too little texture?). Calibrate "
        "the turntable (scanhost calibrate) so that poses come from the commanded angles");
  }
  return best_dir;
}

void copy_model(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const char* file : {"cameras.bin", "images.bin", "points3D.bin"}) {
    fs::copy_file(from / file, to / file, fs::copy_options::overwrite_existing);
  }
}

// Poses every shot at its commanded angle on the ring of `cal`, triangulates the matches at those
// poses and adjusts the points: <ws>/posed, <ws>/triangulated, then <ws>/sparse, returned.
Model triangulate_on_ring(const TurntableCalibration& cal, const scanfolder::ScanInput& input,
                          const std::vector<std::string>& names, const DatabaseIds& ids,
                          ColmapRunner& colmap, const ReconstructOptions& options) {
  const fs::path& ws = options.workspace;
  Model posed;
  Camera camera;
  camera.id = ids.camera_id;
  camera.model = camera_model_from_name(cal.camera.model);
  camera.width = static_cast<uint64_t>(cal.camera.width);
  camera.height = static_cast<uint64_t>(cal.camera.height);
  camera.params = colmap_params(cal.camera);
  posed.cameras[camera.id] = camera;
  for (size_t i = 0; i < input.shots.size(); ++i) {
    const Pose pose = cal.pose_at(*input.shots[i].commanded_deg, input.shots[i].upside_down);
    Image image;
    image.id = ids.image_of_shot[i];
    image.camera_id = camera.id;
    image.name = names[i];
    image.rotation = Eigen::Quaterniond(pose.rotation);
    image.translation = pose.translation;
    posed.images[image.id] = image;
  }
  write_text_model(posed, ws / "posed");
  fs::create_directories(ws / "triangulated");
  fs::create_directories(ws / "sparse");
  const std::string threads = std::to_string(options.threads);
  colmap.run(
      "triangulation", "point_triangulator",
      concat({"--database_path", (ws / "database.db").string(), "--image_path",
              input.image_dir.string(), "--input_path", (ws / "posed").string(), "--output_path",
              (ws / "triangulated").string(), "--Mapper.num_threads", threads},
             fixed_intrinsics_flags("Mapper.ba_")));
  // The turntable gives the poses: the adjustment moves the points only. Freeing the poses
  // too let the sparse rings drift (temple: rotation errors from 0.25° to 1.9°), because a
  // single bundle_adjuster pass does not filter outliers and retriangulate as the mapper does.
  colmap.run("bundle-adjustment", "bundle_adjuster",
             concat({"--input_path", (ws / "triangulated").string(), "--output_path",
                     (ws / "sparse").string(), "--BundleAdjustment.refine_extrinsics", "0"},
                    fixed_intrinsics_flags("BundleAdjustment.")));
  return read_binary_model(ws / "sparse");
}

// The incremental mapper's model, principal point refined when the camera is not known:
// <ws>/mapper, then <ws>/incremental. Throws ColmapError or std::runtime_error when it builds none.
Model run_mapper(const scanfolder::ScanInput& input, const std::vector<std::string>& names,
                 const DatabaseIds& ids, const std::vector<double>& angles, bool known_camera,
                 ColmapRunner& colmap, const ReconstructOptions& options,
                 ReconstructResult& result) {
  const fs::path& ws = options.workspace;
  const fs::path database = ws / "database.db";
  const std::string threads = std::to_string(options.threads);
  std::map<IndexPair, VerifiedPair> verified;
  std::map<uint32_t, size_t> shot_of_image;
  for (size_t i = 0; i < ids.image_of_shot.size(); ++i) shot_of_image[ids.image_of_shot[i]] = i;
  for (const auto& [pair, geometry] : ColmapDatabase(database).verified_pairs()) {
    const size_t a = shot_of_image.at(pair.first), b = shot_of_image.at(pair.second);
    verified[{std::min(a, b), std::max(a, b)}] = geometry;
  }
  std::vector<std::string> map_args = {
      "--database_path", database.string(), "--image_path", input.image_dir.string(),
      "--output_path", (ws / "mapper").string(), "--Mapper.num_threads", threads,
      // Few neighbours see each point on a sparse ring: accept a pose from fewer inliers.
      "--Mapper.abs_pose_min_num_inliers", "15"};
  if (known_camera) map_args = concat(map_args, fixed_intrinsics_flags("Mapper.ba_"));
  const auto initial = choose_initial_pair(angles, verified, options.initial_pair_min_deg,
                                           options.initial_pair_max_deg);
  fs::create_directories(ws / "mapper");
  try {
    if (initial) {
      result.initial_pair = {names[initial->first], names[initial->second]};
      say(options,
          "mapper: starting from " + names[initial->first] + " and " + names[initial->second]);
      try {
        colmap.run("mapping", "mapper",
                   concat(map_args, {"--Mapper.init_image_id1",
                                     std::to_string(ids.image_of_shot[initial->first]),
                                     "--Mapper.init_image_id2",
                                     std::to_string(ids.image_of_shot[initial->second])}));
      } catch (const ColmapError&) {
        // A forced first pair is the only one COLMAP tries, and its own two-view check can
        // still reject it (seen on simulator scans): let COLMAP choose among all pairs.
        say(options, "mapper: no model from that pair; letting COLMAP choose the first pair");
        result.initial_pair.reset();
        fs::remove_all(ws / "mapper");
        fs::create_directories(ws / "mapper");
        colmap.run("mapping-any-pair", "mapper", map_args);
      }
    } else {
      colmap.run("mapping", "mapper", map_args);
    }
  } catch (const ColmapError& e) {
    throw ColmapError(std::string(e.what()) +
                      "\nThe mapper found no starting pair (too little texture?). Calibrate the "
                      "turntable (scanhost calibrate) so that poses come from the commanded "
                      "angles.");
  }
  const fs::path best = pick_mapper_model(ws / "mapper");
  const fs::path mapped = ws / "incremental";
  if (known_camera) {
    copy_model(best, mapped);
  } else {
    // COLMAP's mapper keeps the principal point at the image centre; a real one is often
    // pixels away, which tilts every camera by as much (0.7° on Middlebury's temple). A last
    // bundle adjustment that frees it removes that error.
    fs::create_directories(mapped);
    colmap.run("refinement", "bundle_adjuster",
               {"--input_path", best.string(), "--output_path", mapped.string(),
                "--BundleAdjustment.refine_principal_point", "1"});
  }
  return read_binary_model(mapped);
}

// The scan's camera as the profile states it, scaled to the images' size: where the adjustment
// starts for a scan folder that does not state its own.
scanfolder::CameraIntrinsics nominal_camera(const NominalTurntable& nominal,
                                            const scanfolder::ScanInput& input) {
  const fs::path first = input.image_dir / input.shots.front().name;
  const cv::Mat image = cv::imread(first.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error(first.string() + ": cannot be decoded as an image");
  scanfolder::CameraIntrinsics camera;
  camera.model = "SIMPLE_RADIAL";
  camera.width = image.cols;
  camera.height = image.rows;
  const double scale = nominal.image_width > 0 ? double(image.cols) / nominal.image_width : 1.0;
  camera.fx = camera.fy = nominal.focal_px * scale;
  camera.cx = image.cols / 2.0;
  camera.cy = image.rows / 2.0;
  return camera;
}

// Poses every shot with the turntable adjustment from the best of `starts` (the one whose points
// fit best; from the profile's placement, the wrong turning sense is refused when its focal
// length runs off): <ws>/adjusted, then <ws>/sparse, returned.
Model adjust_on_turntable(const std::vector<TurntableCalibration>& starts,
                          const std::string& started_from, const scanfolder::ScanInput& input,
                          ColmapRunner& colmap, const ReconstructOptions& options,
                          ReconstructResult& result, bool rough_start = false) {
  const fs::path& ws = options.workspace;
  AdjustmentOptions adjustment = options.adjustment;
  adjustment.rough_start = rough_start;
  adjustment.refine_intrinsics = !input.camera;
  adjustment.threads = std::max(1, options.threads);
  std::optional<TurntablePoses> best;
  std::string failures;
  for (const TurntableCalibration& start : starts) {
    try {
      TurntablePoses poses = pose_on_turntable(ws / "database.db", input, start, adjustment);
      if (!best || poses.adjustment.rms_error_px < best->adjustment.rms_error_px) {
        best = std::move(poses);
      }
    } catch (const std::runtime_error& e) {
      failures += std::string(failures.empty() ? "" : "; ") + e.what();
    }
  }
  if (!best) throw std::runtime_error("the turntable adjustment posed nothing: " + failures);
  AdjustmentResult& adjusted = best->adjustment;
  say(options, fmt::format("turntable adjustment: from {}, {} points, {:.2f} px RMS, angles "
                           "within {:.3f}° of the commanded ones ({:.3f}° RMS), {:.1f} s",
                           started_from, adjusted.points.size(), adjusted.rms_error_px,
                           adjusted.calibration.max_abs_angle_error_deg,
                           adjusted.calibration.rms_angle_error_deg, adjusted.seconds));
  for (const AdjustmentResult::Slip& slip : adjusted.slipped) {
    say(options, fmt::format("turntable adjustment: {} is {:+.2f}° off its commanded angle (more "
                             "than {:.2f}°): posed where its images put it, without the prior",
                             input.shots[slip.shot].name, slip.offset_deg, adjustment.slip_deg));
  }
  std::ofstream log(ws / "logs" / "turntable-adjustment.log");
  log << fmt::format("started from {}: {} points, {} observations, {:.3f} px RMS, {:.2f} s\n",
                     started_from, adjusted.points.size(), adjusted.observations,
                     adjusted.rms_error_px, adjusted.seconds);
  log << "round threshold_px points iterations seconds\n";
  for (size_t r = 0; r < adjusted.rounds.size(); ++r) {
    const AdjustmentResult::Round& round = adjusted.rounds[r];
    log << fmt::format("{} {:.1f} {} {} {:.2f}\n", r, round.threshold_px, round.points,
                       round.iterations, round.seconds);
  }
  log << "shot commanded_deg turn_deg angle_error_deg slipped\n";
  for (size_t i = 0; i < input.shots.size(); ++i) {
    log << fmt::format(
        "{} {:.4f} {:.4f} {:.4f} {}\n", input.shots[i].name, *input.shots[i].commanded_deg,
        adjusted.turn_deg[i], adjusted.angle_error_deg[i],
        std::any_of(adjusted.slipped.begin(), adjusted.slipped.end(),
                    [i](const AdjustmentResult::Slip& slip) { return slip.shot == i; })
            ? 1
            : 0);
  }
  write_text_model(best->model, ws / "adjusted");
  fs::create_directories(result.model_dir);
  colmap.run("model-conversion", "model_converter",
             {"--input_path", (ws / "adjusted").string(), "--output_path",
              result.model_dir.string(), "--output_type", "BIN"});
  adjusted.points.clear();
  adjusted.points.shrink_to_fit();
  result.adjustment = std::move(adjusted);
  result.adjustment_start = started_from;
  result.mode = "turntable";
  return read_binary_model(result.model_dir);
}
}  // namespace

std::optional<TurntableCalibration> ring_for_poses(const scanfolder::ScanInput& input,
                                                   const Model& mapped,
                                                   const ReconstructOptions& options) {
  if (!options.ring_poses || !input.has_angles()) return std::nullopt;
  std::set<std::string> registered;
  for (const auto& [id, image] : mapped.images) registered.insert(image.name);
  std::vector<double> registered_deg;
  for (const scanfolder::Shot& shot : input.shots) {
    if (registered.count(shot.name)) registered_deg.push_back(*shot.commanded_deg);
  }
  const double gap = widest_gap_deg(registered_deg);
  if (registered_deg.size() >= 3 && gap > kMaxRingGapDeg) {
    say(options,
        fmt::format("ring: the registered shots leave {:.0f}° of the turn without one: the "
                    "mapper's poses are kept",
                    gap));
    return std::nullopt;
  }
  try {
    const TurntableCalibration ring = calibrate_from_model(input, mapped, "the mapper's model");
    const std::string figures = fmt::format(
        "{} of {} shots registered, {:.2f} % of the radius off the ring, angles within {:.2f}° "
        "of the commanded ones",
        ring.images, input.shots.size(), 100 * ring.ring_rms_residual / ring.radius,
        ring.max_abs_angle_error_deg);
    if (ring.ring_rms_residual > kMaxRingResidualRatio * ring.radius ||
        ring.max_abs_angle_error_deg > kMaxRingAngleErrorDeg) {
      say(options, "ring: " + figures + ": not a turntable ring, the mapper's poses are kept");
      return std::nullopt;
    }
    say(options, "ring: " + figures + ": every shot posed on the ring");
    return ring;
  } catch (const std::exception& e) {
    say(options, std::string("ring: none (") + e.what() + "), the mapper's poses are kept");
    return std::nullopt;
  }
}

std::vector<double> colmap_params(const scanfolder::CameraIntrinsics& camera) {
  if (camera.model == "SIMPLE_RADIAL") return {camera.fx, camera.cx, camera.cy, camera.k1};
  return {camera.fx, camera.fy, camera.cx, camera.cy};
}

ReconstructResult reconstruct(const scanfolder::ScanInput& input,
                              const ReconstructOptions& options) {
  if (input.shots.size() < 3) throw std::runtime_error("a reconstruction needs at least 3 images");
  if (options.calibration && !input.has_angles()) {
    throw std::runtime_error(
        "a calibrated reconstruction needs each image's turntable angle (give --angles, or "
        "reconstruct without the calibration)");
  }
  const fs::path& ws = options.workspace;
  ColmapRunner colmap(ws / "logs", options.progress, options.colmap);
  fs::create_directories(ws);
  clear_workspace(ws);
  fs::create_directories(ws / "logs");

  ReconstructResult result;
  const fs::path database = ws / "database.db";
  const std::string threads = std::to_string(options.threads);
  std::vector<std::string> names;
  for (const scanfolder::Shot& shot : input.shots) names.push_back(shot.name);
  write_lines(ws / "image-list.txt", names);

  const std::optional<scanfolder::CameraIntrinsics> known_camera =
      options.calibration ? std::optional(options.calibration->camera) : input.camera;
  if (known_camera) check_image_size(input, *known_camera);

  std::vector<std::string> extract = {"--database_path",
                                      database.string(),
                                      "--image_path",
                                      input.image_dir.string(),
                                      "--image_list_path",
                                      (ws / "image-list.txt").string(),
                                      "--ImageReader.single_camera",
                                      "1",
                                      "--SiftExtraction.use_gpu",
                                      "0",
                                      "--SiftExtraction.num_threads",
                                      threads};
  if (known_camera) {
    extract =
        concat(extract, {"--ImageReader.camera_model", known_camera->model,
                         "--ImageReader.camera_params", join_params(colmap_params(*known_camera))});
  }
  if (options.masks) {
    say(options, "masks: " + std::to_string(names.size()) + " images");
    result.masks = write_masks(input.image_dir, names, input.background, ws / "masks",
                               options.mask_options, ws / "mvs-masks");
    extract = concat(extract, {"--ImageReader.mask_path", (ws / "masks").string()});
  }
  colmap.run("features", "feature_extractor", extract);
  const DatabaseIds ids = database_ids(database, input);

  const std::vector<double> angles = [&] {
    if (!input.has_angles()) return evenly_spaced_angles(input.shots.size());
    std::vector<double> a;
    for (const scanfolder::Shot& shot : input.shots) a.push_back(*shot.commanded_deg);
    return a;
  }();
  std::vector<std::string> pair_lines;
  for (const IndexPair& pair : turntable_pairs(angles, options.neighbours)) {
    pair_lines.push_back(names[pair.first] + " " + names[pair.second]);
  }
  result.pairs = pair_lines.size();
  write_lines(ws / "pairs.txt", pair_lines);
  colmap.run("matching", "matches_importer",
             {"--database_path", database.string(), "--match_list_path",
              (ws / "pairs.txt").string(), "--match_type", "pairs", "--SiftMatching.use_gpu", "0",
              "--SiftMatching.num_threads", threads});

  result.model_dir = ws / "sparse";
  const bool adjust = options.turntable_adjustment && input.has_angles();
  if (options.calibration && adjust) {
    result.model = adjust_on_turntable({*options.calibration}, "the turntable calibration", input,
                                       colmap, options, result);
  } else if (options.calibration) {
    result.mode = "calibrated";
    result.model = triangulate_on_ring(*options.calibration, input, names, ids, colmap, options);
  } else {
    result.mode = "incremental";
    std::optional<Model> mapper_model;
    try {
      mapper_model =
          run_mapper(input, names, ids, angles, known_camera.has_value(), colmap, options, result);
    } catch (const util::Interrupted&) {
      throw;
    } catch (const std::runtime_error& e) {
      if (!adjust || !options.nominal) throw;
      say(options, std::string(e.what()).substr(0, std::string(e.what()).find('\n')));
      say(options,
          "mapper: no model; the turntable adjustment starts from the profile's camera "
          "placement");
      result.initial_pair.reset();
    }
    const std::optional<TurntableCalibration> ring =
        mapper_model ? ring_for_poses(input, *mapper_model, options) : std::nullopt;
    if (mapper_model) result.mapper_registered = static_cast<int>(mapper_model->images.size());
    bool adjusted = false;
    if (adjust && ring) {
      try {
        result.model =
            adjust_on_turntable({*ring}, "the mapper's ring", input, colmap, options, result);
        adjusted = true;
      } catch (const util::Interrupted&) {
        throw;
      } catch (const std::runtime_error& e) {
        say(options, std::string(e.what()) + "; the shots are posed on the mapper's ring");
      }
    }
    if (adjusted) {
      // posed
    } else if (adjust && !ring && options.nominal) {
      const scanfolder::CameraIntrinsics camera =
          input.camera ? *input.camera : nominal_camera(*options.nominal, input);
      // The profile cannot say which way the motor is wired: both senses are tried.
      result.model = adjust_on_turntable({nominal_turntable(*options.nominal, camera, -1),
                                          nominal_turntable(*options.nominal, camera, 1)},
                                         "the profile's camera placement", input, colmap, options,
                                         result, true);
    } else if (ring) {
      result.mode = "incremental+ring";
      result.model = triangulate_on_ring(*ring, input, names, ids, colmap, options);
      result.mapper_model = std::move(mapper_model);
    } else {
      copy_model(ws / "incremental", result.model_dir);
      result.model = std::move(*mapper_model);
    }
  }
  result.stages = colmap.timings();
  if (result.adjustment) {
    // The adjustment runs in this process: its time goes before the model's conversion.
    const auto conversion = std::find_if(
        result.stages.begin(), result.stages.end(),
        [](const colmap::StageTiming& stage) { return stage.name == "model-conversion"; });
    result.stages.insert(conversion, {"turntable-adjustment", result.adjustment->seconds,
                                      ws / "logs" / "turntable-adjustment.log"});
  }
  return result;
}

}  // namespace sfm
