#include "slalom/ui/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slalom::ui {

namespace {
constexpr double kMaxElevation = std::numbers::pi / 2.0;
constexpr double kMinDistance = 0.5;
}  // namespace

Eigen::Vector3d Camera::forward() const {
  return -Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                          std::sin(elevation));
}

// Defined from the azimuth rather than by a cross product with +z so the straight-down top view works.
Eigen::Vector3d Camera::right() const { return {-std::sin(azimuth), std::cos(azimuth), 0.0}; }

Eigen::Vector3d Camera::up() const { return right().cross(forward()).normalized(); }

Eigen::Vector3d Camera::eye() const { return target - distance * forward(); }

// Depth precision follows the distance, so zooming in on a gate does not clip it nor lose the far world.
double Camera::near_plane() const { return std::max(0.05, distance * 0.01); }
double Camera::far_plane() const { return distance * 20.0 + 5000.0; }

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4d Camera::projection_matrix(double aspect) const {
  const double n = near_plane(), f = far_plane();
  const double t = 1.0 / std::tan(fov_y / 2.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2.0 * f * n / (n - f);
  p(3, 2) = -1.0;
  return p;
}

void Camera::orbit(double d_azimuth, double d_elevation) {
  azimuth = std::remainder(azimuth + d_azimuth, 2.0 * std::numbers::pi);
  elevation = std::clamp(elevation + d_elevation, -kMaxElevation, kMaxElevation);
}

void Camera::pan(double dx_px, double dy_px, const ViewSize& size) {
  // World size of one pixel at the target's depth.
  const double metres_per_px = 2.0 * distance * std::tan(fov_y / 2.0) / static_cast<double>(size.height_px);
  target += metres_per_px * (-dx_px * right() + dy_px * up());
}

void Camera::zoom(double factor) { distance = std::max(kMinDistance, distance * factor); }

Ray Camera::ray(double x_px, double y_px, const ViewSize& size) const {
  const double ndc_x = 2.0 * x_px / size.width_px - 1.0;
  const double ndc_y = 1.0 - 2.0 * y_px / size.height_px;
  const double half_h = std::tan(fov_y / 2.0);
  const Eigen::Vector3d d = forward() + ndc_x * half_h * size.aspect() * right() + ndc_y * half_h * up();
  return {eye(), d.normalized()};
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world, const ViewSize& size) const {
  const Eigen::Vector4d clip = projection_matrix(size.aspect()) * view_matrix() * world.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;
  const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  return Eigen::Vector2d((ndc_x + 1.0) / 2.0 * size.width_px, (1.0 - ndc_y) / 2.0 * size.height_px);
}

Camera fit_camera(const Eigen::AlignedBox3d& box, ViewPreset preset, double aspect) {
  Camera c;
  switch (preset) {
    case ViewPreset::iso:
      c.azimuth = -0.75 * std::numbers::pi;  // eye in the south-west
      c.elevation = std::atan(1.0 / std::sqrt(2.0));
      break;
    case ViewPreset::top:
      c.azimuth = -std::numbers::pi / 2.0;
      c.elevation = kMaxElevation;
      break;
    case ViewPreset::side:
      c.azimuth = -std::numbers::pi / 2.0;
      c.elevation = 0.0;
      break;
  }
  c.target = box.center();
  // The distance at which every corner lies inside the frustum, each side checked (a sphere would leave
  // the flat courses small in the top view).
  const double tan_y = std::tan(c.fov_y / 2.0), tan_x = tan_y * aspect;
  double needed = kMinDistance;
  const Eigen::Vector3d f = c.forward(), r = c.right(), u = c.up();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d q = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - c.target;
    const double depth = q.dot(f);  // along the view direction, relative to the target
    needed = std::max(needed, std::abs(q.dot(r)) / tan_x - depth);
    needed = std::max(needed, std::abs(q.dot(u)) / tan_y - depth);
  }
  c.distance = needed * 1.05;  // a small margin around the course
  return c;
}

}  // namespace slalom::ui
