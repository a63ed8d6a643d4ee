// metrics.json, the reconstruction's figures in one file, written once per run by the
// orchestrator: the sparse model's figures at the top level, "dense" (engine, points before and
// after each cleanup step, time per stage), "mesh" (its files, size, topology, volume) and
// "ground_truth" (a simulated scan's accuracy against its true mesh) when those stages ran.
// docs/reconstruction.md gives every key.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

#include "evaluation/ground_truth_accuracy.h"
#include "evaluation/sparse_metrics.h"
#include "pipeline/dense_stage.h"
#include "pipeline/mesh_stage.h"

namespace pipeline {

struct ReconstructionMetrics {
  evaluation::Metrics sparse;
  std::optional<DenseResult> dense;
  std::optional<MeshResult> mesh;
  std::optional<evaluation::GroundTruthReport> ground_truth;
};

nlohmann::json to_json(const ReconstructionMetrics& metrics);

// Written atomically (a temporary file renamed over `path`). Throws std::runtime_error naming
// the file.
void write_metrics_json(const ReconstructionMetrics& metrics, const std::filesystem::path& path);

}  // namespace pipeline
