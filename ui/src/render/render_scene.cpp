#include "slalom/ui/render/render_scene.hpp"

#include "slalom/scene/octomap_leaves.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

namespace slalom::ui {

namespace {
// Instanced cubes: a million draw at the render bench's rate; a finer map is drawn at a coarser tree depth.
constexpr std::size_t kMaxDrawnVoxels = 1'000'000;
}  // namespace

Eigen::AlignedBox3d world_box(const scene::Course& course) {
  return {course.world.min, course.world.max};
}

Eigen::AlignedBox3d course_extent(const scene::Course& course) {
  Eigen::AlignedBox3d box = world_box(course);
  box.extend(course.world.min - Eigen::Vector3d(0, 1.2 * grid_spacing(course.world), 0));  // the scale bar
  box.extend(course.start.position);
  for (const auto& g : course.gates) {
    box.extend(g.position - Eigen::Vector3d::Constant(g.radius));
    box.extend(g.position + Eigen::Vector3d::Constant(g.radius));
  }
  for (const auto& o : course.obstacles) {
    if (const auto* b = std::get_if<scene::BoxShape>(&o.shape)) {
      box.extend(b->min);
      box.extend(b->max);
    } else if (const auto* s = std::get_if<scene::SphereShape>(&o.shape)) {
      box.extend(s->center - Eigen::Vector3d::Constant(s->radius));
      box.extend(s->center + Eigen::Vector3d::Constant(s->radius));
    } else if (const auto* m = std::get_if<scene::MeshShape>(&o.shape)) {
      box.extend(m->translate);
    }
  }
  return box;
}

double marker_length(const scene::Course& course) {
  const double diagonal = (course.world.max - course.world.min).norm();
  return std::clamp(diagonal * 0.025, 2.0, 40.0);
}

double placeholder_mesh_size(const scene::MeshShape& mesh) { return 10.0 * mesh.scale; }

Eigen::Affine3d mesh_transform(const scene::MeshShape& mesh) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = scene::mesh_rotation(mesh.rotate_deg) * mesh.scale;  // scene::placed() in matrix form
  t.translation() = mesh.translate;
  return t;
}

double grid_spacing(const scene::WorldBounds& world) {
  const Eigen::Vector3d size = world.max - world.min;
  const double span = std::max({size.x(), size.y(), 1.0});
  const double raw = span / 15.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * decade * 1.5) return m * decade;
  }
  return 10.0 * decade;
}

RenderScene make_render_scene(const scene::Course& course, const std::string& course_dir) {
  RenderScene out{course, {}, {}, {}};
  const std::filesystem::path dir(course_dir);
  for (const auto& o : course.obstacles) {
    const auto* m = std::get_if<scene::MeshShape>(&o.shape);
    if (m == nullptr || out.meshes.contains(m->file)) continue;
    try {
      out.meshes.emplace(m->file, scene::load_mesh(dir / m->file));
    } catch (const scene::MeshImportError& e) {
      out.problems.emplace_back(e.what());
    }
  }
  if (course.octomap) {
    // Placed as the planner's map places it (environment.hpp): turned by yaw_deg, moved by translate,
    // and only what lies inside the world. The renderer turns each cube by yaw_deg too.
    const scene::OctomapRef& ref = *course.octomap;
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(ref.yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    try {
      for (const scene::OctomapLeaf& leaf : scene::load_occupied_leaves(dir / ref.file, kMaxDrawnVoxels).occupied) {
        const Eigen::Vector3d placed = rotation * leaf.centre + ref.translate;
        if (course.world.contains(placed)) out.voxels.push_back({placed.cast<float>(), static_cast<float>(leaf.size)});
      }
    } catch (const std::exception& e) {  // OctomapLoadError names the file
      out.problems.emplace_back(e.what());
    }
  }
  return out;
}

Eigen::AlignedBox3d item_extent(const RenderScene& scene, scene::ItemRef item) {
  const scene::Course& c = scene.course;
  const auto around = [](const Eigen::Vector3d& centre, double half) {
    return Eigen::AlignedBox3d(centre - Eigen::Vector3d::Constant(half), centre + Eigen::Vector3d::Constant(half));
  };
  switch (item.kind) {
    case scene::ItemRef::Kind::start: return around(c.start.position, marker_length(c));
    case scene::ItemRef::Kind::gate: {
      const scene::Gate& g = c.gates.at(static_cast<std::size_t>(item.index));
      return around(g.position, g.radius);
    }
    case scene::ItemRef::Kind::obstacle: break;
  }
  const scene::ObstacleShape& shape = c.obstacles.at(static_cast<std::size_t>(item.index)).shape;
  if (const auto* box = std::get_if<scene::BoxShape>(&shape)) return {box->min, box->max};
  if (const auto* sphere = std::get_if<scene::SphereShape>(&shape)) return around(sphere->center, sphere->radius);
  const auto& mesh = std::get<scene::MeshShape>(shape);
  const auto loaded = scene.meshes.find(mesh.file);
  if (loaded == scene.meshes.end()) return around(mesh.translate, placeholder_mesh_size(mesh) / 2.0);
  const Eigen::Affine3d to_world = mesh_transform(mesh);
  Eigen::AlignedBox3d box;
  for (const auto& v : loaded->second.vertices) box.extend(to_world * v);
  return box;
}

}  // namespace slalom::ui
