#include "mesh/mesh_export.h"

#include <Eigen/Geometry>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <memory>
#include <stdexcept>

#include "mesh/topology.h"

namespace mesh {
namespace fs = std::filesystem;

namespace {

const char* assimp_id(MeshFormat format) {
  switch (format) {
    case MeshFormat::kStl:
      return "stlb";
    case MeshFormat::kGlb:
      return "glb2";
    case MeshFormat::kObj:
      return "obj";
    case MeshFormat::kPly:
      return "ply";  // ASCII: assimp 5.2 crashes reading its own binary PLY back
  }
  return "";
}

// Area-weighted vertex normals: viewers shade with them, STL's facets are computed from them.
std::vector<Eigen::Vector3f> vertex_normals(const cloud::TriangleMesh& mesh) {
  std::vector<Eigen::Vector3f> normals(mesh.vertices.size(), Eigen::Vector3f::Zero());
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.vertices[size_t(f[0])];
    const Eigen::Vector3f n =
        (mesh.vertices[size_t(f[1])] - a).cross(mesh.vertices[size_t(f[2])] - a);
    for (int k = 0; k < 3; ++k) normals[size_t(f[k])] += n;
  }
  for (Eigen::Vector3f& n : normals) n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ();
  return normals;
}

// One mesh, one material, one node: the scene owns what is allocated here (aiScene's destructor
// frees it with delete[]).
std::unique_ptr<aiScene> make_scene(const cloud::TriangleMesh& mesh, float scale) {
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("scan");
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial };
  aiString name("scan");
  scene->mMaterials[0]->AddProperty(&name, AI_MATKEY_NAME);
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh* [1] { new aiMesh };
  aiMesh& m = *scene->mMeshes[0];
  m.mName = "scan";
  m.mMaterialIndex = 0;
  m.mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m.mNumVertices = unsigned(mesh.vertices.size());
  m.mVertices = new aiVector3D[m.mNumVertices];
  m.mNormals = new aiVector3D[m.mNumVertices];
  const std::vector<Eigen::Vector3f> normals = vertex_normals(mesh);
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Eigen::Vector3f p = mesh.vertices[v] * scale;
    m.mVertices[v] = aiVector3D(p.x(), p.y(), p.z());
    m.mNormals[v] = aiVector3D(normals[v].x(), normals[v].y(), normals[v].z());
  }
  if (!mesh.colors.empty()) {
    m.mColors[0] = new aiColor4D[m.mNumVertices];
    for (size_t v = 0; v < mesh.colors.size(); ++v) {
      const cloud::Color& c = mesh.colors[v];
      m.mColors[0][v] = aiColor4D(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f);
    }
  }
  m.mNumFaces = unsigned(mesh.triangles.size());
  m.mFaces = new aiFace[m.mNumFaces];
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    m.mFaces[t].mNumIndices = 3;
    m.mFaces[t].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) m.mFaces[t].mIndices[k] = unsigned(mesh.triangles[t][k]);
  }
  return scene;
}

}  // namespace

void write_mesh(const cloud::TriangleMesh& mesh, MeshFormat format, const fs::path& path,
                double metres_per_unit) {
  if (mesh.triangles.empty()) throw std::runtime_error(path.string() + ": the mesh is empty");
  const float scale = format == MeshFormat::kGlb ? float(metres_per_unit) : 1.0f;
  const std::unique_ptr<aiScene> scene = make_scene(mesh, scale);
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), assimp_id(format), path.string()) != aiReturn_SUCCESS) {
    throw std::runtime_error(path.string() + ": cannot be written (" + exporter.GetErrorString() +
                             ")");
  }
}

cloud::TriangleMesh read_mesh(const fs::path& path, double metres_per_unit) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mNumMeshes) {
    throw std::runtime_error(path.string() + ": not a mesh (" + importer.GetErrorString() + ")");
  }
  const float scale = path.extension() == ".glb" ? float(1 / metres_per_unit) : 1.0f;
  cloud::TriangleMesh out;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh& m = *scene->mMeshes[i];
    const int base = int(out.vertices.size());
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      out.vertices.emplace_back(m.mVertices[v].x * scale, m.mVertices[v].y * scale,
                                m.mVertices[v].z * scale);
      if (m.mColors[0]) {
        const aiColor4D& c = m.mColors[0][v];
        out.colors.push_back(
            {uint8_t(c.r * 255 + 0.5f), uint8_t(c.g * 255 + 0.5f), uint8_t(c.b * 255 + 0.5f)});
      }
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      if (m.mFaces[f].mNumIndices != 3) continue;
      out.triangles.emplace_back(base + int(m.mFaces[f].mIndices[0]),
                                 base + int(m.mFaces[f].mIndices[1]),
                                 base + int(m.mFaces[f].mIndices[2]));
    }
  }
  if (!out.colors.empty() && out.colors.size() != out.vertices.size()) out.colors.clear();
  return welded(out);  // an STL repeats each vertex per facet, with the facet's normal
}

}  // namespace mesh
