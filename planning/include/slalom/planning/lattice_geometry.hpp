#pragma once

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/direction26.hpp"
#include "slalom/planning/vertical_policy.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace slalom::planning {

// Cell sizes of the global lattice (planner-spec §Global, paper §IV-B). Sx = Sy = 2/3 Rh,min so that
// repeated 45-degree turns fly a circle of radius 1.5 Sx = Rh,min. Sz: successive Sx tan(mu_max) (one
// diagonal climb is the steepest allowed), alternating 2 Sx tan(mu_max) (a climb and the level move that
// must follow it average mu_max), looping 2/3 Rv,min (the same argument as Sx in the vertical plane:
// repeated 45-degree pitch changes fly a loop of radius Rv,min).
Eigen::Vector3d lattice_cell_size(const AircraftLimits& limits, VerticalPolicy policy);

// A lower bound on the cost of any chain of moves (26-connected, Sx = Sy) over an offset of `cells`, at
// least the Euclidean distance: each move costs the norm of its horizontal and vertical parts, so by
// Minkowski a chain costs at least the norm of (the octile distance of the horizontal offset, the
// vertical offset). It is a norm, so as an estimate it is consistent.
inline double lattice_metres(const Eigen::Vector3i& cells, const Eigen::Vector3d& cell_size) {
  const double a = std::abs(cells.x()), b = std::abs(cells.y());
  const double horizontal = (std::max(a, b) + (std::sqrt(2.0) - 1.0) * std::min(a, b)) * cell_size.x();
  const double vertical = cells.z() * cell_size.z();
  return std::sqrt(horizontal * horizontal + vertical * vertical);
}

// The global search's costs are kept on a grid of 2^-32 m (rounded down): sums of such values below
// 2^20 m are exact in a double, so paths of equal length get bitwise equal g + h and the search's
// tie-break (lowest h first) walks a plateau of equally good paths depth-first instead of ordering it
// by rounding noise. Rounding down keeps every estimate a lower bound.
inline double on_cost_grid(double metres) {
  constexpr double kUnit = 4294967296.0;  // 2^32
  return std::floor(metres * kUnit) / kUnit;
}

// Under successive and alternating no move is vertical: every move that changes the layer also crosses a
// cell horizontally, so a chain over `layers` layers costs at least |layers| sqrt(Sx^2 + Sz^2). When Sz is
// much smaller than Sx (a shallow mu_max) this bounds steep legs far above lattice_metres(). A seminorm
// that no single move exceeds, so as an estimate it is consistent. Zero under looping (vertical moves).
inline double climb_metres(int layers, const Eigen::Vector3d& cell_size, VerticalPolicy policy) {
  if (policy == VerticalPolicy::looping) return 0.0;
  return std::abs(layers) * on_cost_grid(std::hypot(cell_size.x(), cell_size.z()));  // exact: a multiple of the grid
}

// A regular grid of cells over an axis-aligned world box, centred in it. Cells are (i, j, k) with i
// fastest in the linear index.
struct LatticeGeometry {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // corner of cell (0, 0, 0)
  Eigen::Vector3d cell_size = Eigen::Vector3d::Ones();
  Eigen::Vector3i counts = Eigen::Vector3i::Ones();

  // As many whole cells as fit in [world_min, world_max] (at least one per axis), centred in the box.
  static LatticeGeometry fit(const Eigen::Vector3d& world_min, const Eigen::Vector3d& world_max,
                             const Eigen::Vector3d& cell_size);

  std::uint32_t cell_count() const { return static_cast<std::uint32_t>(counts.prod()); }
  bool contains(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && (c.array() < counts.array()).all();
  }
  std::uint32_t index(const Eigen::Vector3i& c) const {
    return static_cast<std::uint32_t>((c.z() * counts.y() + c.y()) * counts.x() + c.x());
  }
  Eigen::Vector3i cell(std::uint32_t index) const {
    const int i = static_cast<int>(index);
    return {i % counts.x(), (i / counts.x()) % counts.y(), i / (counts.x() * counts.y())};
  }
  Eigen::Vector3d centre(const Eigen::Vector3i& c) const {
    return origin + (c.cast<double>().array() + 0.5).matrix().cwiseProduct(cell_size);
  }
  // The cell whose box holds p; points outside the lattice snap to the nearest cell.
  Eigen::Vector3i cell_containing(const Eigen::Vector3d& p) const;
  // Length in metres of one move.
  double move_length(Direction26 d) const {
    return Eigen::Vector3d(d.dx() * cell_size.x(), d.dy() * cell_size.y(), d.dz() * cell_size.z()).norm();
  }
};

}  // namespace slalom::planning
