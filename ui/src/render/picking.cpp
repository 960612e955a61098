#include "slalom/ui/render/picking.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace slalom::ui {

namespace {

constexpr double kParallel = 1e-12;
constexpr double kGateRim = 1.1;  // the hoop's tube lies slightly outside the disc

std::optional<double> intersect_triangle(const Ray& ray, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                         const Eigen::Vector3d& c) {
  // Möller-Trumbore.
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = ray.direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < kParallel) return std::nullopt;
  const Eigen::Vector3d s = ray.origin - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = ray.direction.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = e2.dot(q) / det;
  return t >= 0.0 ? std::optional(t) : std::nullopt;
}

std::optional<double> intersect_mesh(const Ray& ray, const TriangleMesh& mesh, const Eigen::Affine3d& to_world) {
  std::optional<double> best;
  const auto world = [&](std::uint32_t i) { return Eigen::Vector3d(to_world * mesh.vertices[i]); };
  for (const auto& [a, b, c] : mesh.triangles) {
    const auto t = intersect_triangle(ray, world(a), world(b), world(c));
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

}  // namespace

std::optional<double> intersect_box(const Ray& ray, const Eigen::AlignedBox3d& box) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(ray.direction[a]) < kParallel) {
      if (ray.origin[a] < box.min()[a] || ray.origin[a] > box.max()[a]) return std::nullopt;
      continue;
    }
    double near = (box.min()[a] - ray.origin[a]) / ray.direction[a];
    double far = (box.max()[a] - ray.origin[a]) / ray.direction[a];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

std::optional<double> intersect_sphere(const Ray& ray, const Eigen::Vector3d& center, double radius) {
  const Eigen::Vector3d oc = ray.origin - center;
  const double b = oc.dot(ray.direction);
  const double disc = b * b - (oc.squaredNorm() - radius * radius);
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  if (-b - root >= 0.0) return -b - root;
  if (-b + root >= 0.0) return 0.0;  // the eye is inside
  return std::nullopt;
}

std::optional<double> intersect_disc(const Ray& ray, const Eigen::Vector3d& center, const Eigen::Vector3d& normal,
                                     double radius) {
  const double denom = ray.direction.dot(normal);
  if (std::abs(denom) < kParallel) return std::nullopt;
  const double t = (center - ray.origin).dot(normal) / denom;
  if (t < 0.0 || (ray.origin + t * ray.direction - center).norm() > radius) return std::nullopt;
  return t;
}

std::optional<double> intersect_plane_z(const Ray& ray, double height) {
  if (std::abs(ray.direction.z()) < kParallel) return std::nullopt;
  const double t = (height - ray.origin.z()) / ray.direction.z();
  return t >= 0.0 ? std::optional(t) : std::nullopt;
}

std::optional<PickHit> pick(const RenderScene& scene, const Ray& ray) {
  using Kind = scene::ItemRef::Kind;
  const scene::Course& c = scene.course;
  std::optional<PickHit> best;
  const auto consider = [&](std::optional<double> t, scene::ItemRef item) {
    if (t && (!best || *t < best->distance)) best = PickHit{item, *t};
  };
  for (std::size_t i = 0; i < c.gates.size(); ++i) {
    const scene::Gate& g = c.gates[i];
    consider(intersect_disc(ray, g.position, scene::direction_from_deg(g.yaw_deg, g.pitch_deg), kGateRim * g.radius),
             {Kind::gate, static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const scene::ItemRef item{Kind::obstacle, static_cast<int>(i)};
    const auto& shape = c.obstacles[i].shape;
    if (const auto* b = std::get_if<scene::BoxShape>(&shape)) {
      consider(intersect_box(ray, {b->min, b->max}), item);
    } else if (const auto* s = std::get_if<scene::SphereShape>(&shape)) {
      consider(intersect_sphere(ray, s->center, s->radius), item);
    } else if (const auto* m = std::get_if<scene::MeshShape>(&shape)) {
      const auto mesh = scene.meshes.find(m->file);
      if (mesh != scene.meshes.end()) {
        consider(intersect_mesh(ray, mesh->second, mesh_transform(*m)), item);
      } else {
        const Eigen::Vector3d half = Eigen::Vector3d::Constant(placeholder_mesh_size(*m) / 2);
        consider(intersect_box(ray, {m->translate - half, m->translate + half}), item);
      }
    }
  }
  consider(intersect_sphere(ray, c.start.position, marker_length(c) / 2), {Kind::start, 0});
  return best;
}

}  // namespace slalom::ui
