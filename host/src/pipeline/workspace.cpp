#include "pipeline/workspace.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string>

namespace pipeline {
namespace fs = std::filesystem;

namespace {

bool is_inside(const fs::path& path, const fs::path& folder) {
  const fs::path p = fs::weakly_canonical(path), f = fs::weakly_canonical(folder);
  auto mismatch = std::mismatch(f.begin(), f.end(), p.begin(), p.end());
  return mismatch.first == f.end();
}

uintmax_t bytes_under(const fs::path& dir) {
  uintmax_t total = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec)) total += it->file_size(ec);
  }
  return total;
}

}  // namespace

fs::path workspace_for(const fs::path& input, bool is_scan_folder,
                       const std::optional<fs::path>& out) {
  if (!out) {
    if (is_scan_folder) return input / "reconstruction";
    throw std::runtime_error(input.string() + " is a plain folder of images: give --out DIR " +
                             "(the input folder is never written to)");
  }
  if (!is_scan_folder && is_inside(*out, input)) {
    throw std::runtime_error("--out " + out->string() + " is inside the image folder " +
                             input.string() + ": choose a folder outside it");
  }
  return *out;
}

void claim_workspace(const fs::path& workspace, bool scan_default) {
  const fs::path marker = workspace / kWorkspaceMarker;
  if (fs::exists(workspace)) {
    if (!fs::is_directory(workspace)) {
      throw std::runtime_error(workspace.string() + " exists and is not a folder");
    }
    if (!scan_default && !fs::is_empty(workspace) && !fs::exists(marker)) {
      throw std::runtime_error(workspace.string() +
                               " holds files that scanhost did not write (it has no " +
                               kWorkspaceMarker + "): give an empty or new folder");
    }
  }
  fs::create_directories(workspace);
  if (fs::exists(marker)) return;
  std::ofstream out(marker);
  out << "A scanhost reconstruction workspace: scanhost reconstruct may replace what is here.\n";
  if (!out.flush()) throw std::runtime_error("cannot write " + marker.string());
}

uintmax_t prune_workspace(const fs::path& workspace) {
  const fs::path dense = workspace / "dense";
  const uintmax_t freed = bytes_under(dense);
  fs::remove_all(dense);
  return freed;
}

}  // namespace pipeline
