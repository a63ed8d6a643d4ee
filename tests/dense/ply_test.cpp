// PLY round trip of the cleaned cloud, and readers' errors on bad files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cloud/ply.h"

namespace cloud {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
}

TEST(Ply, BinaryRoundTripWithNormalsAndColours) {
  PointCloud cloud;
  for (int i = 0; i < 100; ++i) {
    cloud.points.emplace_back(i * 0.5f, -i * 0.25f, 1e-3f * i);
    cloud.normals.push_back(Eigen::Vector3f(i, 1, 2).normalized());
    cloud.colors.push_back({uint8_t(i), uint8_t(255 - i), uint8_t(i * 2)});
  }
  const fs::path path = temp_file("cloud.ply");
  write_ply(cloud, path);
  std::ifstream in(path, std::ios::binary);
  std::string header((std::istreambuf_iterator<char>(in)), {});
  // The standard names MeshLab, CloudCompare and Open3D read.
  for (const char* line : {"format binary_little_endian 1.0", "property float nx",
                           "property uchar red", "element vertex 100"}) {
    EXPECT_NE(header.find(line), std::string::npos) << line;
  }
  const PointCloud back = read_ply_cloud(path);
  ASSERT_EQ(back.size(), cloud.size());
  ASSERT_TRUE(back.has_normals() && back.has_colors());
  for (size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(back.points[i], cloud.points[i]);
    EXPECT_EQ(back.normals[i], cloud.normals[i]);
    EXPECT_EQ(back.colors[i], cloud.colors[i]);
  }
  fs::remove(path);
}

TEST(Ply, AsciiMeshAndErrors) {
  const fs::path path = temp_file("mesh.ply");
  {
    std::ofstream out(path);
    out << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
           "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  }
  const TriangleMesh mesh = read_ply_mesh(path);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 2u);
  {
    std::ofstream out(path, std::ios::trunc);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
           "property float y\nproperty float z\nend_header\n1234";
  }
  EXPECT_THROW(read_ply_cloud(path), std::runtime_error);
  EXPECT_THROW(read_ply_cloud(temp_file("missing.ply")), std::runtime_error);
  fs::remove(path);
}

}  // namespace
}  // namespace cloud
