#include "gltf_export.hpp"

#include "gltf_builder.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/mission_export.hpp"
#include "slalom/scene/safe_file.hpp"

#include "slalom/planning/angle_constants.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace slalom::scene {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using planning::kTwoPi;

// Triangles with a normal per vertex, in the frame of the node that shows them.
struct MeshData {
  std::vector<Vector3f> positions;
  std::vector<Vector3f> normals;
  std::vector<std::uint32_t> indices;

  std::uint32_t add(const Vector3d& p, const Vector3d& n) {
    positions.push_back(p.cast<float>());
    normals.push_back(n.cast<float>());
    return static_cast<std::uint32_t>(positions.size() - 1);
  }
  // Quad a-b-c-d, counter-clockwise seen from outside.
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    indices.insert(indices.end(), {a, b, c, a, c, d});
  }
};

// [0, 1]^3, four vertices per face so that each face has its own normal; a node scales it to a box.
MeshData unit_cube() {
  MeshData m;
  const Vector3d x = Vector3d::UnitX(), y = Vector3d::UnitY(), z = Vector3d::UnitZ();
  // (normal, u, v) with u x v = normal, so that the corners below run counter-clockwise.
  const std::array<std::array<Vector3d, 3>, 6> faces{{{x, y, z}, {-x, z, y}, {y, z, x}, {-y, x, z}, {z, x, y}, {-z, y, x}}};
  const Vector3d centre(0.5, 0.5, 0.5);
  for (const auto& [n, u, v] : faces) {
    const Vector3d c = centre + 0.5 * n;
    m.quad(m.add(c - 0.5 * u - 0.5 * v, n), m.add(c + 0.5 * u - 0.5 * v, n), m.add(c + 0.5 * u + 0.5 * v, n),
           m.add(c - 0.5 * u + 0.5 * v, n));
  }
  return m;
}

// Radius 1 around the origin: rings of latitude from the south pole, a fan at each pole.
MeshData unit_sphere() {
  constexpr int kRings = 12;
  constexpr int kSegments = 24;
  MeshData m;
  const std::uint32_t south = m.add(-Vector3d::UnitZ(), -Vector3d::UnitZ());
  for (int r = 1; r < kRings; ++r) {
    const double polar = std::numbers::pi * r / kRings;
    for (int k = 0; k < kSegments; ++k) {
      const double a = kTwoPi * k / kSegments;
      const Vector3d p(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar));
      m.add(p, p);
    }
  }
  const std::uint32_t north = m.add(Vector3d::UnitZ(), Vector3d::UnitZ());
  const auto at = [](int ring, int k) { return static_cast<std::uint32_t>(1 + (ring - 1) * kSegments + (k % kSegments)); };
  for (int k = 0; k < kSegments; ++k) {
    m.indices.insert(m.indices.end(), {south, at(1, k + 1), at(1, k), north, at(kRings - 1, k), at(kRings - 1, k + 1)});
    for (int r = 1; r + 1 < kRings; ++r) m.quad(at(r, k), at(r, k + 1), at(r + 1, k + 1), at(r + 1, k));
  }
  return m;
}

// A gate's hoop: a torus around the x axis (the gate's normal in its node), hoop radius `radius`,
// tube at least 0.3 m thick so that small gates stay visible.
MeshData gate_ring(double radius) {
  constexpr int kSegments = 32;
  constexpr int kSides = 8;
  const double tube = std::max(0.3, 0.06 * radius);
  MeshData m;
  for (int i = 0; i < kSegments; ++i) {
    const double a = kTwoPi * i / kSegments;
    const Vector3d out(0, std::cos(a), std::sin(a));
    for (int j = 0; j < kSides; ++j) {
      const double b = kTwoPi * j / kSides;
      const Vector3d n = std::cos(b) * out + std::sin(b) * Vector3d::UnitX();
      m.add(radius * out + tube * n, n);
    }
  }
  const auto at = [](int i, int j) { return static_cast<std::uint32_t>((i % kSegments) * kSides + (j % kSides)); };
  for (int i = 0; i < kSegments; ++i)
    for (int j = 0; j < kSides; ++j) m.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return m;
}

// Rings of six vertices around each point of an open polyline, joined into a tube; the frames are
// carried along by parallel transport so that the tube does not twist. A point's direction is the mean
// of its two segments' (the incoming one where the path turns straight back).
MeshData path_tube(const std::vector<Vector3d>& points, double radius) {
  constexpr int kSides = 6;
  const std::size_t n = points.size();
  const auto perpendicular = [](const Vector3d& t) { return t.cross(std::abs(t.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX()).normalized(); };
  const auto tangent = [&](std::size_t i) {
    const Vector3d in = i > 0 ? Vector3d((points[i] - points[i - 1]).normalized()) : Vector3d::Zero();
    const Vector3d out = i + 1 < n ? Vector3d((points[i + 1] - points[i]).normalized()) : Vector3d::Zero();
    const Vector3d mean = in + out;
    return Vector3d(mean.norm() > 1e-6 ? mean.normalized() : in);
  };
  MeshData m;
  Vector3d u = perpendicular(tangent(0));
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d t = tangent(i);
    u -= u.dot(t) * t;
    u = u.norm() > 1e-6 ? u.normalized() : perpendicular(t);  // the path turned onto the old frame axis
    const Vector3d v = t.cross(u);
    for (int k = 0; k < kSides; ++k) {
      const double a = kTwoPi * k / kSides;
      const Vector3d radial = std::cos(a) * u + std::sin(a) * v;
      m.add(points[i] + radius * radial, radial);
    }
  }
  const auto at = [](std::size_t i, int k) { return static_cast<std::uint32_t>(i * kSides + static_cast<std::size_t>(k % kSides)); };
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (int k = 0; k < kSides; ++k) m.quad(at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k));
  return m;
}

// The flown path without repeated points (the tube needs a direction at each), then without the points
// within 5 cm of the line through their neighbours (a tenth of its radius): a long flight keeps its
// shape in a fraction of the vertices. Douglas-Peucker runs on pieces of 1,024 samples: on a whole
// flight through thousands of gates its splits are lopsided and it scans the path hundreds of times
// (10,000 gates: 1 s of a 2 s budget); the pieces cost a kept point each.
std::vector<Vector3d> path_points(std::span<const planning::AircraftState> flown) {
  constexpr std::size_t kPiece = 1024;
  std::vector<Vector3d> dense;
  for (const auto& s : flown)
    if (dense.empty() || (s.position - dense.back()).norm() > 1e-6) dense.push_back(s.position);
  std::vector<Vector3d> points;
  for (std::size_t first = 0; first + 1 < dense.size(); first += kPiece) {
    const std::span piece(dense.data() + first, std::min(kPiece + 1, dense.size() - first));
    const std::vector<std::size_t> kept = douglas_peucker(piece, 0.05);
    for (std::size_t k = first == 0 ? 0 : 1; k < kept.size(); ++k) points.push_back(piece[kept[k]]);  // shared ends once
  }
  return points;
}

// Geometry shared by the meshes that show it: its accessors.
struct Geometry {
  int positions, normals, indices;
};

Geometry add_geometry(gltf::Builder& b, const MeshData& m) {
  return {b.add_vec3s(m.positions), b.add_vec3s(m.normals), b.add_indices(m.indices)};
}

// The rotation taking the x axis to the gate's normal (yaw about z, then pitch up).
Eigen::Quaterniond gate_rotation(const Gate& g) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(g.yaw_deg * planning::kDegToRad, Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-g.pitch_deg * planning::kDegToRad, Vector3d::UnitY()));
}

// The times at which a moving obstacle's node is keyed over the flight, [0, end_s]: 0, each time it
// reaches a waypoint (looping: its start too, lap after lap) before end_s, and end_s. Between two of
// them it moves straight at constant speed, which is what LINEAR interpolation draws, so the keys are
// exact. A motion with more corners than kMaxKeys over the flight (a small fast loop) is keyed at that
// many evenly spaced times instead.
std::vector<double> motion_key_times(const ObstacleMotion& motion, const Vector3d& start, double end_s) {
  constexpr std::size_t kMaxKeys = 20'000;
  std::vector<double> corners{0.0};  // the time of each waypoint (and the start again) on one lap
  Vector3d from = start;
  for (const Vector3d& w : motion.waypoints) corners.push_back(corners.back() + (w - from).norm() / motion.speed), from = w;
  if (motion.loop) corners.push_back(corners.back() + (start - from).norm() / motion.speed);
  const double lap = corners.back();
  std::vector<double> keys;
  if (motion.loop && lap > 0.0 && end_s / lap * static_cast<double>(corners.size() - 1) > kMaxKeys) {
    for (std::size_t k = 0; k < kMaxKeys; ++k) keys.push_back(end_s * static_cast<double>(k) / (kMaxKeys - 1));
    return keys;
  }
  const double laps = motion.loop && lap > 0.0 ? std::ceil(end_s / lap) : 1.0;
  for (double n = 0; n < laps; ++n)
    for (std::size_t i = n == 0 ? 0 : 1; i < corners.size(); ++i)
      if (const double t = n * lap + corners[i]; t < end_s) keys.push_back(t);
  keys.push_back(end_s);
  return keys;
}

// The moving obstacles' nodes (their index in `nodes`, by obstacle) animated over the flight: each
// node's translation follows its motion, as the planner's ObstacleMotion places it at each key time.
void add_motion_animation(gltf::Builder& b, const Course& course, const std::map<std::size_t, int>& nodes, double end_s) {
  if (!(end_s > 0.0)) return;
  std::vector<gltf::Builder::TranslationTrack> tracks;
  for (const planning::MovingObstacle& m : moving_obstacles(course)) {
    const Obstacle& o = course.obstacles[m.id];
    const Vector3d reference = std::holds_alternative<BoxShape>(o.shape) ? std::get<BoxShape>(o.shape).min
                                                                         : std::get<SphereShape>(o.shape).center;
    gltf::Builder::TranslationTrack track;
    track.node = nodes.at(m.id);
    for (const double t : motion_key_times(*o.motion, m.motion.start(), end_s)) {
      const auto key = static_cast<float>(t);
      if (!track.times.empty() && key <= track.times.back()) continue;  // corners closer than a float tells apart
      track.times.push_back(key);
      track.translations.push_back((reference + m.motion.position_at(t) - m.motion.start()).cast<float>());
    }
    tracks.push_back(std::move(track));
  }
  b.add_animation("moving obstacles", tracks);
}

// The asset: a root node that turns ENU (x east, y north, z up) into glTF's y up, (x, y, z) ->
// (x, z, -y); under it the ground, a node per obstacle and per gate (named by its id), the start and
// the flown path. Boxes and spheres are one unit cube and one unit sphere that the nodes scale; gates of
// one radius share their hoop. Moving obstacles are animated over the flight.
gltf::Builder course_asset(const Course& course, std::span<const planning::AircraftState> flown) {
  gltf::Builder b;
  // Materials and meshes are made the first time a node needs them: the validator reports unused ones.
  std::map<std::string_view, int> materials;
  const auto material = [&](std::string_view name, const std::array<float, 4>& rgba) {
    const auto [it, added] = materials.try_emplace(name, -1);
    if (added) it->second = b.add_material(name, rgba);
    return it->second;
  };
  const auto ground = [&] { return material("ground", {0.45f, 0.55f, 0.40f, 1.0f}); };
  const auto known = [&] { return material("known obstacle", {0.55f, 0.55f, 0.58f, 1.0f}); };
  const auto unknown = [&] { return material("unknown obstacle", {0.85f, 0.25f, 0.2f, 1.0f}); };
  const auto gate = [&] { return material("gate", {1.0f, 0.6f, 0.0f, 1.0f}); };
  const auto start = [&] { return material("start", {0.2f, 0.8f, 0.2f, 1.0f}); };
  const auto path = [&] { return material("flown path", {0.15f, 0.35f, 0.95f, 1.0f}); };

  std::optional<Geometry> cube, sphere;
  std::map<std::pair<int, int>, int> shape_meshes;  // (0 cube | 1 sphere, material) -> mesh
  const auto shape_mesh = [&](bool is_sphere, int material, const char* name) {
    const auto key = std::pair(is_sphere ? 1 : 0, material);
    if (const auto it = shape_meshes.find(key); it != shape_meshes.end()) return it->second;
    std::optional<Geometry>& g = is_sphere ? sphere : cube;
    if (!g) g = add_geometry(b, is_sphere ? unit_sphere() : unit_cube());
    return shape_meshes[key] = b.add_mesh(name, {g->positions, g->normals, g->indices, material});
  };

  const Eigen::Quaterniond z_up_to_y_up(Eigen::AngleAxisd(-std::numbers::pi / 2, Vector3d::UnitX()));
  const int root = b.add_node(
      {.name = course.name.empty() ? "course" : course.name, .mesh = std::nullopt, .translation = Vector3d::Zero(), .rotation = z_up_to_y_up});

  const WorldBounds& w = course.world;
  const Vector3d ground_min = w.min - Vector3d(0, 0, 0.5);
  b.add_node({.name = "ground", .mesh = shape_mesh(false, ground(), "ground"), .translation = ground_min,
              .scale = Vector3d(w.max.x(), w.max.y(), w.min.z()) - ground_min},
             root);

  const auto group = [&](const char* name) { return b.add_node({.name = name, .mesh = std::nullopt}, root); };
  std::map<std::size_t, int> obstacle_nodes;
  if (!course.obstacles.empty()) {
    const int obstacles = group("obstacles");
    for (std::size_t i = 0; i < course.obstacles.size(); ++i) {
      const Obstacle& o = course.obstacles[i];
      const int material = o.known ? known() : unknown();
      const std::string name = "obstacles[" + std::to_string(i) + "]";
      if (const auto* box = std::get_if<BoxShape>(&o.shape)) {
        obstacle_nodes[i] = b.add_node({.name = name, .mesh = shape_mesh(false, material, o.known ? "known box" : "unknown box"),
                                        .translation = box->min, .scale = box->max - box->min},
                                       obstacles);
      } else if (const auto* s = std::get_if<SphereShape>(&o.shape)) {
        obstacle_nodes[i] = b.add_node({.name = name, .mesh = shape_mesh(true, material, o.known ? "known sphere" : "unknown sphere"),
                                        .translation = s->center, .scale = Vector3d::Constant(s->radius)},
                                       obstacles);
      }  // meshes and maps are the user's own files: not copied into the export
    }
  }

  if (!course.gates.empty()) {
    const int gates = group("gates");
    std::map<double, int> hoops;  // radius -> mesh
    for (const Gate& g : course.gates) {
      auto [it, added] = hoops.try_emplace(g.radius, -1);
      if (added) {
        const Geometry geometry = add_geometry(b, gate_ring(g.radius));
        char name[48];
        std::snprintf(name, sizeof name, "gate hoop, radius %g", g.radius);
        it->second = b.add_mesh(name, {geometry.positions, geometry.normals, geometry.indices, gate()});
      }
      b.add_node({.name = g.id, .mesh = it->second, .translation = g.position, .rotation = gate_rotation(g)}, gates);
    }
  }

  b.add_node({.name = "start", .mesh = shape_mesh(true, start(), "start"), .translation = course.start.position,
              .scale = Vector3d::Constant(2.0)},
             root);

  if (const std::vector<Vector3d> points = path_points(flown); points.size() >= 2) {
    const Geometry g = add_geometry(b, path_tube(points, 0.5));
    b.add_node({.name = "flown path", .mesh = b.add_mesh("flown path", {g.positions, g.normals, g.indices, path()})}, root);
  }
  add_motion_animation(b, course, obstacle_nodes, flown.empty() ? 0.0 : flown.back().time);
  return b;
}

}  // namespace

void write_gltf(const Course& course, std::span<const planning::AircraftState> flown, const std::filesystem::path& out) {
  const gltf::Builder asset = course_asset(course, flown);
  if (out.extension() == ".glb") {
    write_file_atomically(out, asset.glb());
    return;
  }
  // The buffer before the .gltf that names it, both renamed into place together.
  const std::filesystem::path buffer = std::filesystem::path(out).replace_extension(".bin");
  if (buffer == out) throw MissionExportError(out.string() + ": a glTF's buffer is written beside it as .bin: name it .gltf or .glb");
  try {
    StagedOutputs staged;
    staged.stage(buffer, asset.buffer());
    staged.stage(out, asset.gltf_json(gltf::uri_encode(buffer.filename().string())));
    staged.commit();
  } catch (const FileWriteError& e) {
    throw MissionExportError(out.string() + ": " + e.what());  // the file asked for, whichever failed
  }
}

}  // namespace slalom::scene
