// metrics.json, the reconstruction's figures in one file, written once per run by the
// orchestrator: the sparse model's figures at the top level, "dense" (engine, points before and
// after each cleanup step, time per stage), "mesh" (its files, size, topology, volume) and
// "ground_truth" (a simulated scan's accuracy against its true mesh) when those stages ran, and
// "failure" when the reconstruction stopped.
// docs/reconstruction.md gives every key.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

#include "evaluation/ground_truth_accuracy.h"
#include "evaluation/sparse_metrics.h"
#include "pipeline/dense_stage.h"
#include "pipeline/mesh_stage.h"

namespace pipeline {

// Where and why a reconstruction stopped: a stage ("sparse", "dense", "mesh") and the message the
// user was given.
struct Failure {
  std::string stage;
  std::string message;
};

struct ReconstructionMetrics {
  std::optional<evaluation::Metrics> sparse;  // absent when the sparse stage did not finish
  std::optional<DenseResult> dense;
  std::optional<MeshResult> mesh;
  std::optional<evaluation::GroundTruthReport> ground_truth;
  std::optional<Failure> failure;
};

nlohmann::json to_json(const ReconstructionMetrics& metrics);

// Written atomically (a temporary file renamed over `path`). Throws std::runtime_error naming
// the file.
void write_metrics_json(const ReconstructionMetrics& metrics, const std::filesystem::path& path);

}  // namespace pipeline
