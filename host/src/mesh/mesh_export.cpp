#include "mesh/mesh_export.h"

#include <Eigen/Geometry>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <opencv2/imgcodecs.hpp>

#include <cstring>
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

// glTF's up is +y; the platter frame's is +z. The root node turns one into the other (a quarter
// turn about x), so that Blender and model-viewer stand the object up, while the vertices stay
// in the platter frame for every reader that takes a mesh's vertices as they are.
void make_y_up(aiScene& scene) {
  scene.mRootNode->mTransformation = aiMatrix4x4(1, 0, 0, 0,   // x stays
                                                 0, 0, 1, 0,   // y is the frame's z
                                                 0, -1, 0, 0,  // z is the frame's -y
                                                 0, 0, 0, 1);
}

// `scene` written in `format`; throws naming `path` with assimp's reason.
void export_scene(const aiScene& scene, MeshFormat format, const fs::path& path) {
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, assimp_id(format), path.string()) != aiReturn_SUCCESS) {
    throw std::runtime_error(path.string() + ": cannot be written (" + exporter.GetErrorString() +
                             ")");
  }
}

}  // namespace

void write_mesh(const cloud::TriangleMesh& mesh, MeshFormat format, const fs::path& path,
                double metres_per_unit) {
  if (mesh.triangles.empty()) throw std::runtime_error(path.string() + ": the mesh is empty");
  const float scale = format == MeshFormat::kGlb ? float(metres_per_unit) : 1.0f;
  const std::unique_ptr<aiScene> scene = make_scene(mesh, scale);
  if (format == MeshFormat::kGlb) make_y_up(*scene);
  export_scene(*scene, format, path);
}

void write_textured_glb(const TexturedMesh& textured, const fs::path& path,
                        double metres_per_unit) {
  const cloud::TriangleMesh& welded = textured.mesh;
  if (welded.triangles.empty()) throw std::runtime_error(path.string() + ": the mesh is empty");
  // One vertex per corner, with the welded mesh's normal there: the faces stay smooth.
  cloud::TriangleMesh corners;
  corners.vertices.reserve(3 * welded.triangles.size());
  for (const Eigen::Vector3i& f : welded.triangles) {
    const int first = int(corners.vertices.size());
    for (int k = 0; k < 3; ++k) corners.vertices.push_back(welded.vertices[size_t(f[k])]);
    corners.triangles.emplace_back(first, first + 1, first + 2);
  }
  const std::unique_ptr<aiScene> scene = make_scene(corners, float(metres_per_unit));
  aiMesh& m = *scene->mMeshes[0];
  const std::vector<Eigen::Vector3f> normals = vertex_normals(welded);
  make_y_up(*scene);
  m.mTextureCoords[0] = new aiVector3D[m.mNumVertices];
  m.mNumUVComponents[0] = 2;
  for (size_t t = 0; t < welded.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const size_t v = 3 * t + size_t(k);
      const Eigen::Vector3f& n = normals[size_t(welded.triangles[t][k])];
      m.mNormals[v] = aiVector3D(n.x(), n.y(), n.z());
      // assimp counts v from the image's bottom, glTF from its top: its exporter flips it back.
      m.mTextureCoords[0][v] = aiVector3D(textured.uv[v].x(), 1 - textured.uv[v].y(), 0);
    }
  }
  std::vector<uchar> jpeg;
  if (!cv::imencode(".jpg", textured.atlas, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90})) {
    throw std::runtime_error(path.string() + ": the texture atlas cannot be encoded");
  }
  // An embedded, compressed texture: mHeight 0 and mWidth its size in bytes (assimp's rule);
  // the scene frees pcData with delete[].
  auto* texture = new aiTexture;
  texture->mWidth = unsigned(jpeg.size());
  texture->mHeight = 0;
  std::strncpy(texture->achFormatHint, "jpg", sizeof texture->achFormatHint - 1);
  texture->pcData = new aiTexel[(jpeg.size() + sizeof(aiTexel) - 1) / sizeof(aiTexel)];
  std::memcpy(texture->pcData, jpeg.data(), jpeg.size());
  scene->mNumTextures = 1;
  scene->mTextures = new aiTexture* [1] { texture };
  const aiString embedded("*0");
  scene->mMaterials[0]->AddProperty(&embedded, AI_MATKEY_TEXTURE(aiTextureType_DIFFUSE, 0));
  scene->mMaterials[0]->AddProperty(&embedded, AI_MATKEY_TEXTURE(aiTextureType_BASE_COLOR, 0));
  export_scene(*scene, MeshFormat::kGlb, path);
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
