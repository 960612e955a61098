#include "slalom/ui/render/render_scene.hpp"

#include "slalom/scene/environment.hpp"
#include "slalom/scene/octomap_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace slalom::ui {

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
    // The map's voxels alone: an environment of the course without its obstacles, at the map's resolution.
    try {
      scene::Course map_only = course;
      map_only.obstacles.clear();
      const double resolution = scene::load_octomap_summary(dir / course.octomap->file).resolution;
      const scene::Environment environment(map_only, dir, {resolution, 2.0 * resolution});
      for (const scene::Voxel& v : environment.voxels()) {
        out.voxels.push_back({v.centre.cast<float>(), static_cast<float>(v.size)});
      }
    } catch (const std::exception& e) {  // OctomapLoadError, or a map the environment cannot hold
      out.problems.emplace_back(e.what());
    }
  }
  return out;
}

}  // namespace slalom::ui
