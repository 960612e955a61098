#pragma once

#include "slalom/planning/cell_cost_to_go.hpp"
#include "slalom/planning/global_heuristic.hpp"
#include "slalom/planning/lattice_node.hpp"
#include "slalom/planning/lattice_occupancy.hpp"
#include "slalom/planning/lattice_successors.hpp"
#include "slalom/planning/search/best_first_search.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace slalom::planning {

// A global query in lattice terms. A gate is passed by arriving at its cell with its direction and then
// making one more move in that direction (planner-spec §Global); gates are passed in order.
struct GlobalQuery {
  LatticeNode start;
  std::vector<LatticeNode> gates;
};

// The whole ordered gate sequence as one graph for BestFirstSearch: state = (node, next gate). The gate
// index advances only on the move that passes the next gate, so the search finds the path best for the
// course, not for each leg. The heuristic is the estimate to the next gate plus lower bounds of the
// remaining gate-to-gate legs, so it stays admissible when the leg estimate is. Under the obstacle-aware
// heuristic it owns one CellCostToGo per gate, so it is stateful like the occupancy: one per search.
//
// Borrows the occupancy, successor table and heuristic; they must outlive it.
class GlobalProblem {
 public:
  using State = GlobalState;

  GlobalProblem(const LatticeOccupancy& occupancy, const SuccessorTable& successors,
                const GlobalHeuristic& heuristic, GlobalQuery query);

  State start() const { return start_; }
  bool start_valid() const;
  bool is_goal(const State& s) const { return s.next_gate == gate_count(); }
  double heuristic(const State& s) const {
    if (is_goal(s)) return 0.0;
    return leg_estimate(s.next_gate, s.cell(), s.dir()) + tail_[s.next_gate];
  }
  std::uint64_t key(const State& s) const {
    // All goal states are one state: the exit cell of the last gate.
    const std::uint64_t cells = occupancy_->geometry().cell_count();
    if (is_goal(s)) return std::uint64_t{gate_count()} * cells * Direction26::kCount;
    const std::uint64_t cell = occupancy_->geometry().index(s.cell());
    return (s.next_gate * cells + cell) * Direction26::kCount + s.direction;
  }
  // Dense index when it fits a budget, else hashed (0).
  std::uint64_t dense_key_count() const;

  template <class Sink>
  void for_each_successor(const State& s, Sink&& sink) const {
    if (!gates_passable_) return;
    const Eigen::Vector3i cell = s.cell();
    const Direction26 parent = s.dir();
    const bool at_gate = !is_goal(s) && query_.gates[s.next_gate] == LatticeNode{cell, parent};
    for (const Direction26 d : successors_->of(parent)) {
      if (!occupancy_->move_free(cell, d)) continue;
      const Eigen::Vector3i c = cell + d.offset();
      State next;
      next.i = static_cast<std::uint16_t>(c.x());
      next.j = static_cast<std::uint16_t>(c.y());
      next.k = static_cast<std::uint16_t>(c.z());
      next.direction = static_cast<std::uint8_t>(d.index());
      next.next_gate = static_cast<std::uint16_t>(s.next_gate + (at_gate && d == parent ? 1 : 0));
      sink(next, move_length_[static_cast<std::size_t>(d.index())]);
    }
  }

  const GlobalQuery& query() const { return query_; }
  std::uint16_t gate_count() const { return static_cast<std::uint16_t>(query_.gates.size()); }
  const LatticeGeometry& geometry() const { return occupancy_->geometry(); }
  const LatticeOccupancy& occupancy() const { return *occupancy_; }
  const SuccessorTable& successors() const { return *successors_; }
  // False when some gate cannot be entered or left along its direction (blocked or at the lattice's
  // edge): the search then ends at once as unreachable instead of exhausting the lattice.
  bool gates_passable() const { return gates_passable_; }

 private:
  // From (cell, parent) to arriving at gate `gate` with its direction.
  double leg_estimate(std::size_t gate, const Eigen::Vector3i& cell, Direction26 parent) const {
    const LatticeNode& g = query_.gates[gate];
    const double free_lattice = heuristic_->leg(cell, parent, g.cell, g.direction);
    if (cell_costs_.empty()) return free_lattice;
    return std::max(free_lattice, cell_costs_[gate].cost_from(cell));
  }

  const LatticeOccupancy* occupancy_;
  const SuccessorTable* successors_;
  const GlobalHeuristic* heuristic_;
  GlobalQuery query_;
  State start_;
  std::vector<CellCostToGo> cell_costs_;  // per gate, obstacle-aware only
  std::vector<double> tail_;  // per gate: its exit move plus the lower bounds of every later leg
  std::array<double, Direction26::kCount> move_length_{};
  bool gates_passable_ = true;
};

static_assert(SearchProblem<GlobalProblem>);
static_assert(DenselyKeyed<GlobalProblem>);

using GlobalSearch = BestFirstSearch<GlobalProblem>;

}  // namespace slalom::planning
