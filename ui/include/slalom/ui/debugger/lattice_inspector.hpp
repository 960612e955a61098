#pragma once

// The lattice inspector's model: a cell and the direction of the move that reached it, under a vertical
// policy; the moves allowed next (planning/lattice_successors.hpp), the 26 directions, the cell size and
// the 1.5 Sx turning circle, the lattice connections around the cell, and a slice of the precomputed
// cost-to-go table (planning/cost_to_go_table.hpp) as a heat map. No Qt, no GL.

#include "slalom/ui/render/render_scene.hpp"

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/cost_to_go_table.hpp"
#include "slalom/planning/direction26.hpp"
#include "slalom/planning/lattice_geometry.hpp"
#include "slalom/planning/vertical_policy.hpp"

#include <Eigen/Core>

#include <map>
#include <memory>
#include <vector>

namespace slalom::ui {

// A square slice of the cost-to-go cube through the start: offsets (a, b) in [-r, r]^2 of the plane's two
// axes at `level` along its normal; each cost is the cheapest arrival (+inf where none arrives).
struct CostSlice {
  int radius = 0;
  int normal_axis = 2;  // 0 x, 1 y, 2 z: the plane's normal in lattice index space
  int level = 0;
  std::vector<double> costs;  // (2r+1)^2, row b, column a
  double max_finite = 0.0;
  double at(int a, int b) const { return costs[static_cast<std::size_t>((b + radius) * (2 * radius + 1) + (a + radius))]; }
  // The offset of (a, b) in lattice index space.
  Eigen::Vector3i offset(int a, int b) const;
};

class LatticeInspector {
 public:
  // The lattice the global planner would fit to this world for these limits.
  LatticeInspector(const Eigen::Vector3d& world_min, const Eigen::Vector3d& world_max,
                   const planning::AircraftLimits& limits, int region = 9);

  void set_policy(planning::VerticalPolicy policy);  // refits the lattice (Sz depends on it)
  void set_cell(const Eigen::Vector3i& cell);        // clamped into the lattice
  void set_cell_at(const Eigen::Vector3d& point);    // the cell holding the point
  void set_parent(planning::Direction26 parent);

  planning::VerticalPolicy policy() const { return policy_; }
  const Eigen::Vector3i& cell() const { return cell_; }
  planning::Direction26 parent() const { return parent_; }
  const planning::LatticeGeometry& geometry() const { return geometry_; }
  double turning_radius() const { return 1.5 * geometry_.cell_size.x(); }
  std::vector<planning::Direction26> allowed() const;

  // Built on first use for each policy (a Dijkstra per first-octant direction: tens of milliseconds).
  const planning::CostToGoTable& table();
  CostSlice slice(int normal_axis, int level);

  // Cell box, the parent move (orange), the 26 directions (faint) and the allowed ones (green), the two
  // turning circles tangent to the parent's heading, the lattice connections within `neighbourhood`
  // cells, and when given the slice as points at the cells it covers.
  Overlays overlays(const CostSlice* slice = nullptr, int neighbourhood = 2) const;

 private:
  Eigen::Vector3d world_min_, world_max_;
  planning::AircraftLimits limits_;
  int region_;
  planning::VerticalPolicy policy_ = planning::VerticalPolicy::successive;
  planning::LatticeGeometry geometry_;
  Eigen::Vector3i cell_ = Eigen::Vector3i::Zero();
  planning::Direction26 parent_{1, 0, 0};
  std::map<planning::VerticalPolicy, std::unique_ptr<planning::CostToGoTable>> tables_;
};

inline const Eigen::Vector4f kParentMoveRgba{1.0f, 0.6f, 0.1f, 1.0f};
inline const Eigen::Vector4f kAllowedMoveRgba{0.2f, 1.0f, 0.3f, 1.0f};
inline const Eigen::Vector4f kTurningCircleRgba{0.3f, 0.7f, 1.0f, 0.9f};
inline const Eigen::Vector4f kCellBoxRgba{1.0f, 1.0f, 1.0f, 0.9f};

}  // namespace slalom::ui
