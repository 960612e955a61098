#pragma once

// Which course item a ray hits first: gates as their discs (the hoop and its inside), boxes, spheres,
// meshes (their triangles, or the placeholder box while none are loaded) and the start marker. Pure
// geometry, shared by the Viewport and tests.

#include "slalom/scene/item_ref.hpp"
#include "slalom/ui/render/camera.hpp"
#include "slalom/ui/render/render_scene.hpp"

#include <optional>

namespace slalom::ui {

struct PickHit {
  scene::ItemRef item;
  double distance = 0.0;  // along the ray
};

std::optional<PickHit> pick(const RenderScene& scene, const Ray& ray);

// Ray parameters of the first hit, or nullopt.
std::optional<double> intersect_box(const Ray& ray, const Eigen::AlignedBox3d& box);
std::optional<double> intersect_sphere(const Ray& ray, const Eigen::Vector3d& center, double radius);
std::optional<double> intersect_disc(const Ray& ray, const Eigen::Vector3d& center, const Eigen::Vector3d& normal,
                                     double radius);
std::optional<double> intersect_plane_z(const Ray& ray, double height);

}  // namespace slalom::ui
