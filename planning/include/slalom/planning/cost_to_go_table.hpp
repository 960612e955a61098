#pragma once

#include "slalom/planning/direction26.hpp"
#include "slalom/planning/lattice_geometry.hpp"
#include "slalom/planning/vertical_policy.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace slalom::planning {

// The lattice symmetries that keep every vertical policy's successor sets and the move costs (Sx = Sy):
// sign flips of x, y, z and the x/y swap. They map each of the 26 directions onto one of the paper's five
// first-octant directions (1,0,0), (1,1,0), (1,0,1), (1,1,1), (0,0,1).
struct LatticeSymmetry {
  std::array<int, 3> sign{1, 1, 1};
  bool swap_xy = false;

  // The symmetry taking d to its first-octant representative.
  static LatticeSymmetry canonicalising(Direction26 d);
  Eigen::Vector3i apply(const Eigen::Vector3i& v) const {
    const Eigen::Vector3i s(sign[0] * v.x(), sign[1] * v.y(), sign[2] * v.z());
    return swap_xy ? Eigen::Vector3i(s.y(), s.x(), s.z()) : s;
  }
  Direction26 apply(Direction26 d) const {
    const Eigen::Vector3i v = apply(d.offset());
    return {v.x(), v.y(), v.z()};
  }
};

// The optimal cost-to-go of the obstacle-free, unbounded lattice (paper §IV-C), helix moves
// (lattice_helix.hpp) included: for each first-octant
// start direction, Dijkstra from the origin gives the cost to every (offset, arrival direction) with
// offset in [-r, r]^3, r = (region - 1) / 2. Other start directions use the symmetry. Costs are metres;
// +infinity where the policy can never arrive (vertical arrivals under successive and alternating).
class CostToGoTable {
 public:
  CostToGoTable(int region, VerticalPolicy policy, const Eigen::Vector3d& cell_size);

  int region() const { return region_; }
  int radius() const { return radius_; }
  VerticalPolicy policy() const { return policy_; }
  const Eigen::Vector3d& cell_size() const { return cell_size_; }
  bool in_region(const Eigen::Vector3i& offset) const { return offset.cwiseAbs().maxCoeff() <= radius_; }

  // Exact free-lattice cost from (origin, parent) to (offset, arrival); offset must be in the region.
  double cost(Direction26 parent, const Eigen::Vector3i& offset, Direction26 arrival) const;

  // The paper's estimate: exact inside the region; outside, the region node nearest the goal with the
  // same arrival direction plus the Euclidean distance from it to the goal. Not admissible (see
  // docs/global-planner.md).
  double paper_estimate(Direction26 parent, const Eigen::Vector3i& offset, Direction26 arrival) const;

  // An admissible estimate: exact inside the region. Outside, every path leaves the node's region through
  // a cell s of its boundary shell, so min over s of (cost to s, any arrival) + L(goal - s) is a lower
  // bound, L a lower bound on lattice paths (lattice_metres()); and it enters the goal's region through a
  // shell cell s', so min over s' of L(s' - node) + (cost from s', any parent, to the goal with its
  // arrival) is one too. The larger of the two.
  double admissible_estimate(Direction26 parent, const Eigen::Vector3i& offset, Direction26 arrival) const;

  double lattice_metres(const Eigen::Vector3i& cells) const { return planning::lattice_metres(cells, cell_size_); }

  // The half-widths of the box the Dijkstra ran in (grown until it provably does not bind).
  const Eigen::Vector3i& search_half_widths() const { return half_width_; }

 private:
  struct Canonical {
    LatticeSymmetry symmetry;
    int slot;  // 0..4: which first-octant start direction
  };
  struct ShellCell {
    Eigen::Vector3i offset;
    double cost;  // minimum over arrival directions
  };

  std::size_t entry(int slot, const Eigen::Vector3i& offset, Direction26 arrival) const;
  double shell_bound(const std::vector<ShellCell>& shell, const Eigen::Vector3i& offset) const;
  bool compute(const Eigen::Vector3i& half_width);
  double metres(const Eigen::Vector3i& cells) const {
    return cells.cast<double>().cwiseProduct(cell_size_).norm();
  }
  int region_;
  int radius_;
  VerticalPolicy policy_;
  Eigen::Vector3d cell_size_;
  Eigen::Vector3i half_width_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i shell_reach_ = Eigen::Vector3i::Zero();  // half-widths of the box holding every shell entry
  std::array<Canonical, Direction26::kCount> canonical_{};
  std::vector<double> costs_;                       // [slot][offset][arrival]
  std::array<std::vector<ShellCell>, 5> leave_shell_{};   // per start slot: cost to s; sorted by cost
  std::array<std::vector<ShellCell>, 5> enter_shell_{};   // per arrival slot: offset goal - s', cost from s'
};

}  // namespace slalom::planning
