#include "gltf_export.hpp"

#include "slalom/scene/mission_export.hpp"
#include "slalom/scene/safe_file.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace slalom::scene {

namespace {

using Eigen::Vector3d;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct ExportMesh {
  std::string name;
  unsigned material = 0;
  std::vector<Vector3d> vertices;
  std::vector<std::array<unsigned, 3>> triangles;

  unsigned add(const Vector3d& v) {
    vertices.push_back(v);
    return static_cast<unsigned>(vertices.size() - 1);
  }
  // Quad a-b-c-d, counter-clockwise seen from outside.
  void quad(unsigned a, unsigned b, unsigned c, unsigned d) {
    triangles.push_back({a, b, c});
    triangles.push_back({a, c, d});
  }
};

// Materials, in this order.
enum Material : unsigned { ground, known_obstacle, unknown_obstacle, gate, start, path, material_count };

ExportMesh box_mesh(std::string name, const BoxShape& box, unsigned material) {
  ExportMesh m{std::move(name), material, {}, {}};
  for (int i = 0; i < 8; ++i)
    m.add({(i & 1) ? box.max.x() : box.min.x(), (i & 2) ? box.max.y() : box.min.y(), (i & 4) ? box.max.z() : box.min.z()});
  m.quad(0, 2, 3, 1);  // bottom
  m.quad(4, 5, 7, 6);  // top
  m.quad(0, 1, 5, 4);  // south
  m.quad(2, 6, 7, 3);  // north
  m.quad(0, 4, 6, 2);  // west
  m.quad(1, 3, 7, 5);  // east
  return m;
}

ExportMesh sphere_mesh(std::string name, const SphereShape& s, unsigned material) {
  constexpr int kRings = 12;
  constexpr int kSegments = 24;
  ExportMesh m{std::move(name), material, {}, {}};
  const unsigned south = m.add(s.center - Vector3d(0, 0, s.radius));
  for (int r = 1; r < kRings; ++r) {
    const double polar = std::numbers::pi * r / kRings;  // from the south pole
    for (int k = 0; k < kSegments; ++k) {
      const double a = kTwoPi * k / kSegments;
      m.add(s.center + s.radius * Vector3d(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar)));
    }
  }
  const unsigned north = m.add(s.center + Vector3d(0, 0, s.radius));
  const auto at = [](int ring, int k) { return static_cast<unsigned>(1 + (ring - 1) * kSegments + (k % kSegments)); };
  for (int k = 0; k < kSegments; ++k) {
    m.triangles.push_back({south, at(1, k + 1), at(1, k)});
    m.triangles.push_back({north, at(kRings - 1, k), at(kRings - 1, k + 1)});
    for (int r = 1; r + 1 < kRings; ++r) m.quad(at(r, k), at(r, k + 1), at(r + 1, k + 1), at(r + 1, k));
  }
  return m;
}

// Rings of `sides` vertices around each point of a polyline, joined into a tube. Frames are carried
// along by parallel transport so the tube does not twist.
void tube(ExportMesh& m, const std::vector<Vector3d>& points, double radius, int sides, bool closed) {
  const std::size_t n = points.size();
  const auto tangent = [&](std::size_t i) {
    const Vector3d prev = closed ? points[(i + n - 1) % n] : points[i == 0 ? 0 : i - 1];
    const Vector3d next = closed ? points[(i + 1) % n] : points[i + 1 < n ? i + 1 : i];
    return Vector3d((next - prev).normalized());
  };
  Vector3d t0 = tangent(0);
  Vector3d u = t0.cross(std::abs(t0.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX()).normalized();
  const unsigned base = static_cast<unsigned>(m.vertices.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d t = tangent(i);
    u = (u - u.dot(t) * t).normalized();
    const Vector3d v = t.cross(u);
    for (int k = 0; k < sides; ++k) {
      const double a = kTwoPi * k / sides;
      m.add(points[i] + radius * (std::cos(a) * u + std::sin(a) * v));
    }
  }
  const auto at = [&](std::size_t i, int k) { return base + static_cast<unsigned>((i % n) * sides + (k % sides)); };
  for (std::size_t i = 0; i + (closed ? 0 : 1) < n; ++i)
    for (int k = 0; k < sides; ++k) m.quad(at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1));
}

ExportMesh gate_mesh(const Gate& g) {
  ExportMesh m{"", gate, {}, {}};
  const Vector3d normal = direction_from_deg(g.yaw_deg, g.pitch_deg);
  const Vector3d u = normal.cross(std::abs(normal.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX()).normalized();
  const Vector3d v = normal.cross(u);
  std::vector<Vector3d> ring;
  constexpr int kSegments = 32;
  for (int k = 0; k < kSegments; ++k) {
    const double a = kTwoPi * k / kSegments;
    ring.push_back(g.position + g.radius * (std::cos(a) * u + std::sin(a) * v));
  }
  tube(m, ring, std::max(0.3, 0.06 * g.radius), 8, true);
  return m;
}

aiMesh* to_ai(const ExportMesh& m) {
  auto* mesh = new aiMesh;
  mesh->mName = aiString(m.name);
  mesh->mMaterialIndex = m.material;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = static_cast<unsigned>(m.vertices.size());
  mesh->mVertices = new aiVector3D[m.vertices.size()];
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Vector3d& v = m.vertices[i];
    mesh->mVertices[i] = aiVector3D(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
  }
  mesh->mNumFaces = static_cast<unsigned>(m.triangles.size());
  mesh->mFaces = new aiFace[m.triangles.size()];
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    aiFace& f = mesh->mFaces[i];
    f.mNumIndices = 3;
    f.mIndices = new unsigned[3]{m.triangles[i][0], m.triangles[i][1], m.triangles[i][2]};
  }
  return mesh;
}

aiMaterial* material(const char* name, float r, float g, float b) {
  auto* mat = new aiMaterial;
  const aiString ai_name(name);
  mat->AddProperty(&ai_name, AI_MATKEY_NAME);
  const aiColor4D colour(r, g, b, 1.0f);
  mat->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  mat->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  return mat;
}

// `m` added to `into`, its indices shifted past `into`'s vertices.
void append(ExportMesh& into, const ExportMesh& m) {
  const auto base = static_cast<unsigned>(into.vertices.size());
  into.vertices.insert(into.vertices.end(), m.vertices.begin(), m.vertices.end());
  for (const auto& t : m.triangles) into.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

// One mesh per material, not per item: assimp's glTF exporter grows its buffer by exact size and copies
// it for every accessor, so thousands of meshes cost quadratic time (10,000 gates: minutes).
std::vector<ExportMesh> course_meshes(const Course& course, std::span<const planning::AircraftState> flown) {
  std::vector<ExportMesh> meshes;
  const WorldBounds& w = course.world;
  meshes.push_back(box_mesh("ground", BoxShape{w.min - Vector3d(0, 0, 0.5), Vector3d(w.max.x(), w.max.y(), w.min.z())}, ground));
  ExportMesh known{"known obstacles", known_obstacle, {}, {}}, unknown{"unknown obstacles", unknown_obstacle, {}, {}};
  for (const Obstacle& o : course.obstacles) {
    ExportMesh& into = o.known ? known : unknown;
    if (const auto* box = std::get_if<BoxShape>(&o.shape)) append(into, box_mesh("", *box, into.material));
    else if (const auto* sphere = std::get_if<SphereShape>(&o.shape)) append(into, sphere_mesh("", *sphere, into.material));
  }
  ExportMesh gates{"gates", gate, {}, {}};
  for (const Gate& g : course.gates) append(gates, gate_mesh(g));
  for (ExportMesh* m : {&known, &unknown, &gates})
    if (!m->triangles.empty()) meshes.push_back(std::move(*m));
  meshes.push_back(sphere_mesh("start", SphereShape{course.start.position, 2.0}, start));

  // Drop repeated points (the tube needs a direction at every point), then the points the tube does not
  // need: within 5 cm of the line through their neighbours (a tenth of its radius). A long flight keeps
  // its shape in a fraction of the vertices.
  std::vector<Vector3d> dense;
  for (const auto& s : flown)
    if (dense.empty() || (s.position - dense.back()).norm() > 1e-6) dense.push_back(s.position);
  std::vector<Vector3d> points;
  for (const std::size_t i : douglas_peucker(dense, 0.05)) points.push_back(dense[i]);
  if (points.size() >= 2) {
    ExportMesh m{"flown path", path, {}, {}};
    tube(m, points, 0.5, 6, false);
    meshes.push_back(std::move(m));
  }
  return meshes;
}

}  // namespace

void write_gltf(const Course& course, std::span<const planning::AircraftState> flown, const std::filesystem::path& out) {
  const std::vector<ExportMesh> meshes = course_meshes(course, flown);

  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = material_count;
  scene->mMaterials = new aiMaterial*[material_count]{
      material("ground", 0.45f, 0.55f, 0.40f),      material("known obstacle", 0.55f, 0.55f, 0.58f),
      material("unknown obstacle", 0.85f, 0.25f, 0.2f), material("gate", 1.0f, 0.6f, 0.0f),
      material("start", 0.2f, 0.8f, 0.2f),           material("flown path", 0.15f, 0.35f, 0.95f)};
  scene->mNumMeshes = static_cast<unsigned>(meshes.size());
  scene->mMeshes = new aiMesh*[meshes.size()];
  auto** children = new aiNode*[meshes.size()];
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    scene->mMeshes[i] = to_ai(meshes[i]);
    children[i] = new aiNode(meshes[i].name);
    children[i]->mNumMeshes = 1;
    children[i]->mMeshes = new unsigned[1]{static_cast<unsigned>(i)};
  }
  // ENU (x east, y north, z up) to glTF (x, y up, z towards the viewer): (x, y, z) -> (x, z, -y).
  scene->mRootNode = new aiNode(course.name.empty() ? "course" : course.name);
  scene->mRootNode->mTransformation = aiMatrix4x4(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1);
  scene->mRootNode->addChildren(static_cast<unsigned>(meshes.size()), children);
  delete[] children;

  // assimp writes the files itself: into a temporary folder beside `out`, then renamed into place, the
  // buffer before the .gltf that names it.
  const bool binary = out.extension() == ".glb";
  const std::filesystem::path folder = make_temporary_folder_beside(out);
  struct RemoveFolder {
    std::filesystem::path path;
    ~RemoveFolder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } remove_folder{folder};
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), binary ? "glb2" : "gltf2", (folder / out.filename()).string()) != aiReturn_SUCCESS)
    throw MissionExportError(out.string() + ": cannot write glTF: " + exporter.GetErrorString());
  StagedOutputs staged;
  if (!binary) {
    const std::filesystem::path buffer = std::filesystem::path(out).replace_extension(".bin").filename();
    staged.adopt(folder / buffer, out.parent_path() / buffer);
  }
  staged.adopt(folder / out.filename(), out);
  staged.commit();
}

}  // namespace slalom::scene
