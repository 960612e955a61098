#pragma once

#include "slalom/planning/cost_to_go_table.hpp"
#include "slalom/planning/direction26.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cassert>
#include <memory>
#include <optional>
#include <string_view>

namespace slalom::planning {

// Which cost-to-go estimate the global A* uses (paper §IV-C, Table I).
// - euclidean: the straight-line distance between cell centres. Admissible and consistent.
// - precomputed: the paper's h*: the free-lattice Dijkstra table moved to the node; outside the region
//   the region node nearest the goal plus the Euclidean rest. Not admissible outside the region.
// - precomputed_admissible: the table inside the region, the shell lower bound outside. Admissible.
// - obstacle_aware: the larger of the admissible table estimate (near the region; the lattice-metric
//   bound farther out) and the
//   cost of the cheapest 26-connected chain of free moves to the gate (CellCostToGo), which sees the
//   known obstacles. Admissible; the fast choice for large cluttered worlds.
enum class GlobalHeuristicKind { euclidean, precomputed, precomputed_admissible, obstacle_aware };

constexpr std::string_view to_string(GlobalHeuristicKind k) {
  switch (k) {
    case GlobalHeuristicKind::euclidean: return "euclidean";
    case GlobalHeuristicKind::precomputed: return "precomputed";
    case GlobalHeuristicKind::precomputed_admissible: return "precomputed-admissible";
    case GlobalHeuristicKind::obstacle_aware: return "obstacle-aware";
  }
  return "?";
}

constexpr std::optional<GlobalHeuristicKind> parse_global_heuristic(std::string_view s) {
  if (s == "euclidean") return GlobalHeuristicKind::euclidean;
  if (s == "precomputed") return GlobalHeuristicKind::precomputed;
  if (s == "precomputed-admissible") return GlobalHeuristicKind::precomputed_admissible;
  if (s == "obstacle-aware") return GlobalHeuristicKind::obstacle_aware;
  return std::nullopt;
}

// An estimate of the cost of one leg: from a node (cell, parent connection) to arriving at a cell with
// a given direction, in the free lattice (the obstacle-aware term lives with the query: GlobalProblem).
class GlobalHeuristic {
 public:
  // `table` is required by the precomputed kinds and ignored by euclidean.
  GlobalHeuristic(GlobalHeuristicKind kind, const Eigen::Vector3d& cell_size,
                  std::shared_ptr<const CostToGoTable> table);

  GlobalHeuristicKind kind() const { return kind_; }
  const CostToGoTable* table() const { return table_.get(); }

  double leg(const Eigen::Vector3i& from, Direction26 parent, const Eigen::Vector3i& to, Direction26 arrival) const {
    const Eigen::Vector3i offset = to - from;
    if (kind_ == GlobalHeuristicKind::euclidean) return offset.cast<double>().cwiseProduct(cell_size_).norm();
    if (table_->in_region(offset)) return table_->cost(parent, offset, arrival);
    // Outside the region every table kind is raised to the climb bound, which only binds on legs steeper
    // than the lattice's diagonal climb (with a shallow mu_max the region is a few metres high).
    return std::max(beyond_region(parent, offset, arrival),
                    climb_metres(offset.z(), cell_size_, table_->policy()));
  }

 private:
  double beyond_region(Direction26 parent, const Eigen::Vector3i& offset, Direction26 arrival) const {
    switch (kind_) {
      case GlobalHeuristicKind::precomputed: return table_->paper_estimate(parent, offset, arrival);
      case GlobalHeuristicKind::obstacle_aware:
        // The shell bound's turning terms matter only near the region; farther out the lattice-metric
        // bound is as good and costs nothing.
        if (offset.cwiseAbs().maxCoeff() > 4 * table_->radius()) return table_->lattice_metres(offset);
        [[fallthrough]];
      case GlobalHeuristicKind::precomputed_admissible: return table_->admissible_estimate(parent, offset, arrival);
      case GlobalHeuristicKind::euclidean: break;
    }
    assert(false);
    return 0.0;
  }

  GlobalHeuristicKind kind_;
  Eigen::Vector3d cell_size_;
  std::shared_ptr<const CostToGoTable> table_;
};

}  // namespace slalom::planning
