#include "slalom/scene/mesh_import.hpp"

#include "slalom/scene/course_validation.hpp"
#include "slalom/scene/safe_file.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <fstream>
#include <string_view>

#include <numbers>

namespace slalom::scene {

namespace {

constexpr std::size_t kHeadBytes = 64 * 1024;  // where a PLY header must end
constexpr unsigned kFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                            aiProcess_SortByPType;

// The post-processing of kFlags on a scene read without it, once no face is empty: Debian's assimp 5.2
// aborts the whole process (an ai_assert in Triangulate) on a face with no vertices, which a PLY face
// whose count is not a number gives (found by fuzz_mesh). nullptr (with the importer's error) as
// ReadFile gives.
const aiScene* post_processed(Assimp::Importer& importer, const aiScene* raw, const std::string& name) {
  if (raw == nullptr) return nullptr;
  for (unsigned m = 0; m < raw->mNumMeshes; ++m)
    for (unsigned f = 0; f < raw->mMeshes[m]->mNumFaces; ++f)
      if (raw->mMeshes[m]->mFaces[f].mNumIndices == 0)
        throw MeshImportError("mesh '" + name + "': malformed: face " + std::to_string(f) + " has no vertices");
  return importer.ApplyPostProcessing(kFlags);
}

TriangleMesh collect(const aiScene* scene, const Assimp::Importer& importer, const std::string& name) {
  if (scene == nullptr) throw MeshImportError("mesh '" + name + "': malformed: " + importer.GetErrorString());
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const Eigen::Vector3d p(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
      if (!p.allFinite()) throw MeshImportError("mesh '" + name + "': vertex " + std::to_string(v) + " is not finite");
      mesh.vertices.push_back(p);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines bound no volume
      std::array<std::uint32_t, 3> t{};
      bool valid = true;
      for (int i = 0; i < 3; ++i) {
        valid = valid && face.mIndices[i] < in->mNumVertices;
        t[i] = base + face.mIndices[i];
      }
      if (valid) mesh.triangles.push_back(t);
    }
  }
  if (mesh.triangles.empty()) throw MeshImportError("mesh '" + name + "': malformed: contains no triangles");
  return mesh;
}

// assimp 5.2's PLY parser loops forever on some malformed headers (a NUL byte, an unknown keyword: found
// by tests/fuzz/fuzz_mesh), so the header is checked against the PLY grammar before assimp sees it: text
// lines, each starting with a PLY keyword, up to an "end_header" line.
void check_ply_header(std::string_view head, const std::string& name) {
  if (!head.starts_with("ply")) return;
  static constexpr std::array<std::string_view, 6> kKeywords = {"ply", "format", "comment", "obj_info", "element",
                                                                "property"};
  for (std::size_t pos = 0; pos < head.size();) {
    std::size_t eol = head.find('\n', pos);
    if (eol == std::string_view::npos) break;
    std::string_view line = head.substr(pos, eol - pos);
    if (line.ends_with('\r')) line.remove_suffix(1);
    if (line == "end_header") return;
    const bool text = std::all_of(line.begin(), line.end(), [](char c) { return c == '\t' || (c >= 0x20 && c < 0x7f); });
    const std::string_view keyword = line.substr(0, line.find_first_of(" \t"));
    if (!text || std::find(kKeywords.begin(), kKeywords.end(), keyword) == kKeywords.end())
      throw MeshImportError("mesh '" + name + "': malformed PLY header line '" + std::string(text ? line : "<binary>") + "'");
    pos = eol + 1;
  }
  throw MeshImportError("mesh '" + name + "': PLY header without end_header");
}

Assimp::Importer& configured(Assimp::Importer& importer) {
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  return importer;
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& file, std::uint64_t max_bytes) {
  const std::string name = file.string();
  try {
    check_input_file(file, max_bytes, "mesh");
  } catch (const FileReadError& e) {
    throw MeshImportError(e.what());
  }
  std::string head(kHeadBytes, '\0');
  std::ifstream in(file, std::ios::binary);
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  check_ply_header(head, name);
  Assimp::Importer importer;
  const aiScene* scene = post_processed(importer, configured(importer).ReadFile(name, 0), name);
  return collect(scene, importer, name);
}

TriangleMesh load_mesh_from_memory(std::span<const std::byte> data, const std::string& extension_hint,
                                   const std::string& name) {
  if (data.empty()) throw MeshImportError("mesh '" + name + "': empty data");
  check_ply_header(std::string_view(reinterpret_cast<const char*>(data.data()), std::min(data.size(), kHeadBytes)), name);
  Assimp::Importer importer;
  const aiScene* scene =
      post_processed(importer, configured(importer).ReadFileFromMemory(data.data(), data.size(), 0, extension_hint.c_str()), name);
  return collect(scene, importer, name);
}

Eigen::Matrix3d mesh_rotation(const Eigen::Vector3d& rotate_deg) {
  const Eigen::Vector3d a = rotate_deg * (std::numbers::pi / 180.0);
  return (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TriangleMesh placed(const TriangleMesh& mesh, const MeshShape& shape) {
  const Eigen::Matrix3d r = mesh_rotation(shape.rotate_deg) * shape.scale;
  TriangleMesh out{{}, mesh.triangles};
  out.vertices.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) out.vertices.push_back(r * v + shape.translate);
  return out;
}

std::optional<std::string> placement_problem(const TriangleMesh& placed_mesh, const WorldBounds& world) {
  if (placed_mesh.vertices.empty()) return std::nullopt;
  Eigen::Vector3d lo = placed_mesh.vertices.front(), hi = lo;
  for (const Eigen::Vector3d& v : placed_mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3d size = hi - lo, room = world.max - world.min;
  for (int i = 0; i < 3; ++i)
    if (!(size[i] <= room[i]))
      return "the placed mesh is " + format_number(size[i]) + " m along " + "xyz"[i] + ", more than the world's " +
             format_number(room[i]) + " m: check scale";
  return std::nullopt;
}

}  // namespace slalom::scene
