// The reconstruction's workspace: where it is, that it is scanhost's to write, and what of it is
// kept once the cloud is made.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

namespace pipeline {

// The file that marks a folder as a scanhost workspace: only such a folder (or an empty or new
// one, which then gets it) is written to and cleaned.
constexpr const char* kWorkspaceMarker = ".scanhost-workspace";

// The workspace of an input: --out when given, else <scan>/reconstruction for a scan folder.
// Throws for a plain folder without --out, or an --out inside a plain folder of images (the
// input folder is never written to).
std::filesystem::path workspace_for(const std::filesystem::path& input, bool is_scan_folder,
                                    const std::optional<std::filesystem::path>& out);

// Creates `workspace` when missing and marks it. Throws std::runtime_error, before anything is
// written, when it is a folder that holds files and no marker (a COLMAP project, say), unless it
// is a scan folder's own reconstruction/ (`scan_default`): nothing scanhost did not make is ever
// removed.
void claim_workspace(const std::filesystem::path& workspace, bool scan_default);

// Removes what only the dense stage needed (the undistorted images, depth and normal maps,
// fused.ply: the dense/ folder) and returns the bytes freed. The sparse model, masks, logs,
// cloud.ply, the mesh files and metrics.json stay.
uintmax_t prune_workspace(const std::filesystem::path& workspace);

}  // namespace pipeline
