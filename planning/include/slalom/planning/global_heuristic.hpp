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
// - per_leg: chosen per leg of the course: obstacle_aware on a long leg (where the
//   free-lattice estimates drown in the detours they cannot see), precomputed_admissible on a shorter
//   one (where the cell search costs more than it saves); the threshold is measured (global_search.cpp,
//   docs/benchmarks.md). Admissible: the default.
enum class GlobalHeuristicKind { euclidean, precomputed, precomputed_admissible, obstacle_aware, per_leg };


constexpr std::string_view to_string(GlobalHeuristicKind k) {
  switch (k) {
    case GlobalHeuristicKind::euclidean: return "euclidean";
    case GlobalHeuristicKind::precomputed: return "precomputed";
    case GlobalHeuristicKind::precomputed_admissible: return "precomputed-admissible";
    case GlobalHeuristicKind::obstacle_aware: return "obstacle-aware";
    case GlobalHeuristicKind::per_leg: return "per-leg";
  }
  return "?";
}

constexpr std::optional<GlobalHeuristicKind> parse_global_heuristic(std::string_view s) {
  if (s == "euclidean") return GlobalHeuristicKind::euclidean;
  if (s == "precomputed") return GlobalHeuristicKind::precomputed;
  if (s == "precomputed-admissible") return GlobalHeuristicKind::precomputed_admissible;
  if (s == "obstacle-aware") return GlobalHeuristicKind::obstacle_aware;
  if (s == "per-leg") return GlobalHeuristicKind::per_leg;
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
    return leg_as(kind_, from, parent, to, arrival);
  }
  // The same under another kind sharing this table (per_leg picks one per leg; it is never passed).
  double leg_as(GlobalHeuristicKind kind, const Eigen::Vector3i& from, Direction26 parent, const Eigen::Vector3i& to,
                Direction26 arrival) const {
    assert(kind != GlobalHeuristicKind::per_leg && (kind == GlobalHeuristicKind::euclidean || table_));
    const Eigen::Vector3i offset = to - from;
    if (kind == GlobalHeuristicKind::euclidean) return offset.cast<double>().cwiseProduct(cell_size_).norm();
    if (table_->in_region(offset)) return table_->cost(parent, offset, arrival);
    // Outside the region every table kind is raised to the climb bound, which only binds on legs steeper
    // than the lattice's diagonal climb (with a shallow mu_max the region is a few metres high). The last
    // move is the arrival; when it does not climb towards the gate it is one move more than the climb.
    const double climb = climb_metres(offset.z(), cell_size_, table_->policy());
    const double arrival_extra = climb > 0.0 && arrival.dz() * offset.z() <= 0 ? arrival_length(arrival) : 0.0;
    return std::max(beyond_region(kind, parent, offset, arrival), climb + arrival_extra);
  }

 private:
  double beyond_region(GlobalHeuristicKind kind, Direction26 parent, const Eigen::Vector3i& offset,
                       Direction26 arrival) const {
    switch (kind) {
      case GlobalHeuristicKind::precomputed: return table_->paper_estimate(parent, offset, arrival);
      case GlobalHeuristicKind::obstacle_aware:
        // The shell bound's turning terms matter only near the region; farther out the lattice-metric
        // bound is as good and costs nothing.
        if (offset.cwiseAbs().maxCoeff() > 4 * table_->radius()) return table_->lattice_metres(offset);
        [[fallthrough]];
      case GlobalHeuristicKind::precomputed_admissible: return table_->admissible_estimate(parent, offset, arrival);
      case GlobalHeuristicKind::euclidean:
      case GlobalHeuristicKind::per_leg: break;
    }
    assert(false);
    return 0.0;
  }

  double arrival_length(Direction26 d) const {  // on the cost grid, like the climb bound
    return on_cost_grid(Eigen::Vector3d(d.dx() * cell_size_.x(), d.dy() * cell_size_.y(), d.dz() * cell_size_.z()).norm());
  }

  GlobalHeuristicKind kind_;
  Eigen::Vector3d cell_size_;
  std::shared_ptr<const CostToGoTable> table_;
};

}  // namespace slalom::planning
