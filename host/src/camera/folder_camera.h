// The folder importer: image sets taken elsewhere, returned one per capture in name order.
#pragma once

#include <filesystem>
#include <vector>

#include "camera/camera.h"

namespace camera {

// The image files (jpg, jpeg, png, tif, tiff; any case) directly in `folder`, sorted by name.
std::vector<std::filesystem::path> list_images(const std::filesystem::path& folder);

// Reads a whole file; throws CameraError naming it.
std::vector<uint8_t> read_file(const std::filesystem::path& path);

class FolderCamera : public Camera {
 public:
  // Throws CameraError when the folder holds no images.
  explicit FolderCamera(const std::filesystem::path& folder);

  std::string describe() const override;
  // The next image unchanged; throws CameraError when every image has been taken.
  Frame capture() override;
  size_t remaining() const { return images_.size() - next_; }

 private:
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> images_;
  size_t next_ = 0;
};

}  // namespace camera
