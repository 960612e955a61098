#pragma once

// The view's camera as a value: an orbit around a target point. Pure math, no GL and no Qt widgets, so the
// headless renderer, the Viewport and the picking tests share it.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>

namespace slalom::ui {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit
};

enum class ViewPreset { iso, top, side };

// Pixel coordinates of an image or widget: x right, y down, (0, 0) the top-left corner.
struct ViewSize {
  int width_px = 1;
  int height_px = 1;
  double aspect() const { return static_cast<double>(width_px) / static_cast<double>(height_px); }
};

struct Camera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double distance = 100.0;   // eye to target
  double azimuth = 0.0;      // direction from target to eye in the x-y plane, counter-clockwise from +x
  double elevation = 0.5;    // of the eye above the target's horizontal plane, in [-pi/2, pi/2]
  double fov_y = 0.6109;     // vertical field of view (35 degrees: little distortion in the presets)

  Eigen::Vector3d eye() const;
  Eigen::Vector3d forward() const;  // unit, eye towards target
  Eigen::Vector3d right() const;    // unit, screen x
  Eigen::Vector3d up() const;       // unit, screen y (upwards)
  double near_plane() const;
  double far_plane() const;

  Eigen::Matrix4d view_matrix() const;
  Eigen::Matrix4d projection_matrix(double aspect) const;

  // Drag the view: the eye circles the target; elevation is clamped so the view never flips.
  void orbit(double d_azimuth, double d_elevation);
  // Move the target (and eye) so the point under the cursor follows it by (dx, dy) pixels.
  void pan(double dx_px, double dy_px, const ViewSize& size);
  // Multiply the distance to the target: < 1 moves closer.
  void zoom(double factor);

  // The ray from the eye through a pixel position (continuous coordinates, see ViewSize).
  Ray ray(double x_px, double y_px, const ViewSize& size) const;
  // Where a world point appears; nullopt when it lies behind the eye.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world, const ViewSize& size) const;
};

// A camera that shows the whole box from the preset's direction: iso (from the south-west, above),
// top (x right, y up), side (from the south: x right, z up).
Camera fit_camera(const Eigen::AlignedBox3d& box, ViewPreset preset, double aspect);

}  // namespace slalom::ui
