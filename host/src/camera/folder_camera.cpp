#include "camera/folder_camera.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>

namespace camera {
namespace {

bool is_image_extension(std::string ext) {
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".tif" || ext == ".tiff";
}

}  // namespace

std::vector<std::filesystem::path> list_images(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> images;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (entry.is_regular_file() && is_image_extension(entry.path().extension().string())) {
      images.push_back(entry.path());
    }
  }
  if (ec) throw CameraError("cannot read folder " + folder.string() + ": " + ec.message());
  std::sort(images.begin(), images.end());
  return images;
}

std::vector<uint8_t> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CameraError("cannot open " + path.string());
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  if (in.bad()) throw CameraError("cannot read " + path.string());
  return bytes;
}

FolderCamera::FolderCamera(const std::filesystem::path& folder)
    : folder_(folder), images_(list_images(folder)) {
  if (images_.empty()) throw CameraError("no images (jpg, png, tif) in " + folder.string());
}

std::string FolderCamera::describe() const {
  return "folder " + folder_.string() + " (" + std::to_string(images_.size()) + " images)";
}

Frame FolderCamera::capture() {
  if (next_ >= images_.size())
    throw CameraError("all " + std::to_string(images_.size()) + " images of " + folder_.string() +
                      " have been taken");
  const std::filesystem::path& path = images_[next_++];
  Frame frame;
  frame.encoded = read_file(path);
  frame.extension = path.extension().string();
  frame.metadata["source_file"] = path.string();
  return frame;
}

}  // namespace camera
