#include "pipeline/metrics_json.h"

#include "scanfolder/scan_writer.h"

namespace pipeline {
using nlohmann::json;

namespace {

json dense_json(const DenseResult& r) {
  json dense = {{"engine", r.engine},
                {"fused_points", r.fused_points},
                {"cloud", r.cloud.string()},
                {"total_seconds", r.seconds},
                {"eps", r.clean.eps}};
  if (r.mvs.views) {
    dense["mvs"] = {{"views", r.mvs.views},
                    {"seconds", r.mvs.seconds},
                    {"seconds_per_view", r.mvs.seconds_per_view},
                    {"depth_pixels", r.mvs.depth_pixels},
                    {"platter_pixels", r.mvs.platter_pixels}};
  }
  for (const auto& step : r.clean.steps) {
    dense["cleanup"].push_back({{"step", step.name},
                                {"points_before", step.before},
                                {"points_after", step.after},
                                {"seconds", step.seconds},
                                {"detail", step.detail}});
  }
  for (const auto& stage : r.stages) {
    dense["stages"].push_back({{"name", stage.name}, {"seconds", stage.seconds}});
  }
  if (r.platter) {
    const cloud::PlatterCut& p = *r.platter;
    dense["platter"] = {{"source", "turntable geometry"},
                        {"normal", {p.normal.x(), p.normal.y(), p.normal.z()}},
                        {"expected_height", p.expected_height},
                        {"height", p.height},
                        {"refined", p.refined},
                        {"cut_height", p.cut},
                        {"removed_below", p.below},
                        {"removed_outside", p.outside}};
  }
  if (r.frame) {
    const PlatterFrame& f = *r.frame;
    json rows = json::array();
    for (int i = 0; i < 3; ++i) {
      rows.push_back({f.rotation(i, 0), f.rotation(i, 1), f.rotation(i, 2)});
    }
    dense["frame"] = {{"origin", {f.origin.x(), f.origin.y(), f.origin.z()}},
                      {"rotation", rows},
                      {"unit_mm", f.unit_mm}};
  }
  return dense;
}

json mesh_json(const MeshResult& m) {
  const mesh::Topology& t = m.topology;
  json texture = nullptr;
  if (m.atlas_size.first > 0) {
    texture = {{"faces_from_views", m.textured_faces},
               {"atlas_width", m.atlas_size.first},
               {"atlas_height", m.atlas_size.second}};
  }
  return {{"units", m.units},
          {"texture", texture},
          {"poisson_depth", m.depth},
          {"point_spacing", m.spacing},
          {"bottom_points", m.bottom_points},
          {"unsupported_vertices", m.unsupported_vertices},
          {"hull_views", m.hull_views},
          {"outside_hull_vertices", m.outside_hull_vertices},
          {"trim_undone", m.trim_undone},
          {"colored_from_views", m.colored_from_views},
          {"holes_closed", m.holes_closed},
          {"vertices", t.vertices},
          {"triangles", t.triangles},
          {"open_edges", t.open_edges},
          {"non_manifold_edges", t.non_manifold_edges},
          {"components", t.components},
          {"watertight", t.watertight()},
          {"volume", t.volume},
          {"area", t.area},
          {"web_triangles", m.web_triangles},
          {"files",
           {{"stl", m.stl.string()},
            {"glb", m.glb.string()},
            {"obj", m.obj.string()},
            {"ply", m.ply.string()}}},
          {"seconds", m.seconds}};
}

json ground_truth_json(const evaluation::GroundTruthReport& report) {
  json block = evaluation::to_json(report.accuracy);
  block["aligned_cameras"] = report.fit.cameras;
  block["camera_rms"] = report.fit.camera_rms;
  block["scale"] = report.fit.alignment.scale;
  return block;
}

}  // namespace

json to_json(const ReconstructionMetrics& m) {
  json doc = m.sparse ? evaluation::to_json(*m.sparse) : json::object();
  if (m.dense) doc["dense"] = dense_json(*m.dense);
  if (m.mesh) doc["mesh"] = mesh_json(*m.mesh);
  if (m.ground_truth) doc["ground_truth"] = ground_truth_json(*m.ground_truth);
  if (m.failure) doc["failure"] = {{"stage", m.failure->stage}, {"message", m.failure->message}};
  return doc;
}

void write_metrics_json(const ReconstructionMetrics& metrics, const std::filesystem::path& path) {
  scanfolder::write_file_atomically(path, to_json(metrics).dump(2) + "\n");
}

}  // namespace pipeline
