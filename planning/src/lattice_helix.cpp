#include "slalom/planning/lattice_helix.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

namespace slalom::planning {

LatticeHelix lattice_helix(VerticalPolicy policy, const Eigen::Vector3d& cell_size) {
  // A move of one layer over one cell climbs at tan(mu) = Sz / Sx (successive) or Sz / 2 Sx (alternating).
  double horizontal_per_layer = 0.0;
  switch (policy) {
    case VerticalPolicy::looping: return {};
    case VerticalPolicy::successive: horizontal_per_layer = cell_size.x(); break;
    case VerticalPolicy::alternating: horizontal_per_layer = 2.0 * cell_size.x(); break;
  }
  const double min_radius = 1.5 * cell_size.x();  // Sx = 2/3 Rh,min
  LatticeHelix h;
  h.min_layers = static_cast<int>(std::ceil(2.0 * std::numbers::pi * min_radius / horizontal_per_layer - 1e-9));
  h.layer_circumference = horizontal_per_layer;
  h.layer_length = std::hypot(horizontal_per_layer, cell_size.z());
  return h;
}

double LatticeHelix::radius(int layers) const { return layers * layer_circumference / (2.0 * std::numbers::pi); }

bool helix_allowed(Direction26 parent, int sign, VerticalPolicy policy) {
  assert(sign == 1 || sign == -1);
  if (parent.is_vertical()) return false;
  switch (policy) {
    case VerticalPolicy::looping: return false;
    case VerticalPolicy::successive: return parent.dz() * sign >= 0;
    case VerticalPolicy::alternating: return parent.is_level();
  }
  return false;
}

std::vector<Eigen::Vector3d> helix_points(const LatticeHelix& helix, int layers, const Eigen::Vector3d& start,
                                          Direction26 parent, int sign, HelixSide side, double layer_height,
                                          int segments) {
  assert(helix.enabled() && layers >= helix.min_layers && !parent.is_vertical() && segments > 0);
  const double radius = helix.radius(layers);
  const Eigen::Vector2d forward = Eigen::Vector2d(parent.dx(), parent.dy()).normalized();
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const double turn = side == HelixSide::left ? 1.0 : -1.0;
  const Eigen::Vector2d centre = start.head<2>() + turn * radius * left;
  const double climb = sign * layers * layer_height;
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(segments));
  for (int k = 1; k <= segments; ++k) {
    const double t = static_cast<double>(k) / segments;
    const double a = 2.0 * std::numbers::pi * t;
    // Starts at `start` heading `forward`, turning towards `side`.
    const Eigen::Vector2d p = centre - turn * radius * std::cos(a) * left + radius * std::sin(a) * forward;
    out.emplace_back(p.x(), p.y(), start.z() + climb * t);
  }
  out.back() = start + Eigen::Vector3d(0, 0, climb);  // exactly over the start: no rounding drift
  return out;
}

}  // namespace slalom::planning
