#include "cloud/ply.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

// Binary data is decoded and written as little-endian, the byte order of x86 and ARM hosts.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "a little-endian host is assumed");

namespace cloud {
namespace {

enum class Format { kAscii, kLittle, kBig };

struct Property {
  std::string name;
  std::string type;        // scalar type, or the item type of a list
  std::string count_type;  // empty for a scalar property
};

struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
};

size_t type_size(const std::string& type) {
  static const std::map<std::string, size_t> sizes = {
      {"char", 1},   {"int8", 1},    {"uchar", 1},  {"uint8", 1},  {"short", 2}, {"int16", 2},
      {"ushort", 2}, {"uint16", 2},  {"int", 4},    {"int32", 4},  {"uint", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

class PlyReader {
 public:
  explicit PlyReader(const std::filesystem::path& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) fail("cannot be opened");
    read_header();
  }

  const Header& header() const { return header_; }

  // Reads one element row: each scalar property into `scalars`, each list into `lists`.
  void read_row(const Element& element, std::vector<double>& scalars,
                std::vector<std::vector<double>>& lists) {
    scalars.assign(element.properties.size(), 0.0);
    lists.resize(element.properties.size());
    for (size_t p = 0; p < element.properties.size(); ++p) {
      const Property& prop = element.properties[p];
      if (prop.count_type.empty()) {
        scalars[p] = read_value(prop.type);
      } else {
        const double count = read_value(prop.count_type);
        if (count < 0 || count > 1e6) fail("has a list of " + std::to_string(count) + " items");
        lists[p].resize(static_cast<size_t>(count));
        for (double& item : lists[p]) item = read_value(prop.type);
      }
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("PLY file " + path_.string() + " " + what);
  }

 private:
  void read_header() {
    std::string line;
    if (!std::getline(in_, line) || line.substr(0, 3) != "ply") fail("does not start with 'ply'");
    bool has_format = false;
    while (std::getline(in_, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::istringstream words(line);
      std::string keyword;
      words >> keyword;
      if (keyword == "end_header") {
        if (!has_format) fail("has no format line");
        return;
      }
      if (keyword == "format") {
        std::string format;
        words >> format;
        if (format == "ascii") {
          header_.format = Format::kAscii;
        } else if (format == "binary_little_endian") {
          header_.format = Format::kLittle;
        } else if (format == "binary_big_endian") {
          header_.format = Format::kBig;
        } else {
          fail("has an unknown format '" + format + "'");
        }
        has_format = true;
      } else if (keyword == "element") {
        Element element;
        words >> element.name >> element.count;
        if (!words) fail("has a bad element line: " + line);
        header_.elements.push_back(element);
      } else if (keyword == "property") {
        if (header_.elements.empty()) fail("has a property before any element");
        Property prop;
        std::string type;
        words >> type;
        if (type == "list") {
          words >> prop.count_type >> prop.type >> prop.name;
          if (type_size(prop.count_type) == 0) fail("has a bad list count type: " + line);
        } else {
          prop.type = type;
          words >> prop.name;
        }
        if (!words || type_size(prop.type) == 0) fail("has a bad property line: " + line);
        header_.elements.back().properties.push_back(prop);
      } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
        fail("has an unknown header line: " + line);
      }
    }
    fail("ends inside its header");
  }

  double read_value(const std::string& type) {
    if (header_.format == Format::kAscii) {
      double value = 0;
      if (!(in_ >> value)) fail("ends early or holds a non-number");
      return value;
    }
    const size_t size = type_size(type);
    unsigned char bytes[8];
    if (!in_.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(size))) {
      fail("ends early (truncated binary data)");
    }
    if (header_.format == Format::kBig) std::reverse(bytes, bytes + size);
    return decode(type, bytes);
  }

  static double decode(const std::string& type, const unsigned char* bytes) {
    auto as = [bytes](auto value) {
      std::memcpy(&value, bytes, sizeof(value));
      return static_cast<double>(value);
    };
    if (type == "char" || type == "int8") return as(int8_t{});
    if (type == "uchar" || type == "uint8") return as(uint8_t{});
    if (type == "short" || type == "int16") return as(int16_t{});
    if (type == "ushort" || type == "uint16") return as(uint16_t{});
    if (type == "int" || type == "int32") return as(int32_t{});
    if (type == "uint" || type == "uint32") return as(uint32_t{});
    if (type == "float" || type == "float32") return as(float{});
    return as(double{});
  }

  std::filesystem::path path_;
  std::ifstream in_;
  Header header_;
};

int property_index(const Element& element, const std::string& name) {
  for (size_t i = 0; i < element.properties.size(); ++i) {
    if (element.properties[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// Reads the whole file; fills `cloud` from the vertex element and `mesh` (when given) from faces.
void read_ply(const std::filesystem::path& path, PointCloud& cloud, TriangleMesh* mesh) {
  PlyReader reader(path);
  std::vector<double> scalars;
  std::vector<std::vector<double>> lists;
  bool has_vertices = false;
  for (const Element& element : reader.header().elements) {
    if (element.name == "vertex") {
      has_vertices = true;
      const int x = property_index(element, "x"), y = property_index(element, "y"),
                z = property_index(element, "z");
      if (x < 0 || y < 0 || z < 0) reader.fail("has vertices without x, y and z");
      const int nx = property_index(element, "nx"), ny = property_index(element, "ny"),
                nz = property_index(element, "nz");
      const int r = property_index(element, "red"), g = property_index(element, "green"),
                b = property_index(element, "blue");
      const bool normals = nx >= 0 && ny >= 0 && nz >= 0;
      const bool colors = r >= 0 && g >= 0 && b >= 0;
      cloud.points.reserve(std::min<size_t>(element.count, size_t(1) << 24));  // trust no header
      for (size_t i = 0; i < element.count; ++i) {
        reader.read_row(element, scalars, lists);
        cloud.points.emplace_back(scalars[x], scalars[y], scalars[z]);
        if (normals) cloud.normals.emplace_back(scalars[nx], scalars[ny], scalars[nz]);
        if (colors) {
          cloud.colors.push_back({static_cast<uint8_t>(scalars[r]),
                                  static_cast<uint8_t>(scalars[g]),
                                  static_cast<uint8_t>(scalars[b])});
        }
      }
    } else if (element.name == "face" && mesh) {
      int list = property_index(element, "vertex_indices");
      if (list < 0) list = property_index(element, "vertex_index");
      if (list < 0) reader.fail("has faces without vertex_indices");
      for (size_t i = 0; i < element.count; ++i) {
        reader.read_row(element, scalars, lists);
        const std::vector<double>& corners = lists[list];
        for (size_t c = 2; c < corners.size(); ++c) {
          mesh->triangles.emplace_back(static_cast<int>(corners[0]),
                                       static_cast<int>(corners[c - 1]),
                                       static_cast<int>(corners[c]));
        }
      }
    } else {
      for (size_t i = 0; i < element.count; ++i) reader.read_row(element, scalars, lists);
    }
  }
  if (!has_vertices) reader.fail("has no vertex element");
  if (mesh) {
    const int count = static_cast<int>(cloud.points.size());
    for (const Eigen::Vector3i& t : mesh->triangles) {
      if (t.minCoeff() < 0 || t.maxCoeff() >= count) reader.fail("has a face index out of range");
    }
  }
}

}  // namespace

PointCloud read_ply_cloud(const std::filesystem::path& path) {
  PointCloud cloud;
  read_ply(path, cloud, nullptr);
  return cloud;
}

TriangleMesh read_ply_mesh(const std::filesystem::path& path) {
  PointCloud cloud;
  TriangleMesh mesh;
  read_ply(path, cloud, &mesh);
  mesh.vertices = std::move(cloud.points);
  return mesh;
}

void write_ply(const PointCloud& cloud, const std::filesystem::path& path) {
  if (cloud.has_normals() && cloud.normals.size() != cloud.size()) {
    throw std::invalid_argument("write_ply: normals do not match the points");
  }
  if (cloud.has_colors() && cloud.colors.size() != cloud.size()) {
    throw std::invalid_argument("write_ply: colours do not match the points");
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "ply\nformat binary_little_endian 1.0\ncomment written by scanhost\n"
      << "element vertex " << cloud.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\n";
  if (cloud.has_normals()) out << "property float nx\nproperty float ny\nproperty float nz\n";
  if (cloud.has_colors()) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "end_header\n";
  std::vector<char> row;
  for (size_t i = 0; i < cloud.size(); ++i) {
    row.clear();
    auto put = [&row](const void* data, size_t bytes) {
      const char* p = static_cast<const char*>(data);
      row.insert(row.end(), p, p + bytes);
    };
    put(cloud.points[i].data(), 12);
    if (cloud.has_normals()) put(cloud.normals[i].data(), 12);
    if (cloud.has_colors()) put(cloud.colors[i].data(), 3);
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  out.close();  // the last buffer reaches the disk here, and may not fit
  if (!out) throw std::runtime_error("writing " + path.string() + " failed (disk full?)");
}

}  // namespace cloud
