#pragma once

#include "slalom/planning/cell_cost_to_go.hpp"
#include "slalom/planning/global_heuristic.hpp"
#include "slalom/planning/lattice_helix.hpp"
#include "slalom/planning/lattice_node.hpp"
#include "slalom/planning/lattice_occupancy.hpp"
#include "slalom/planning/lattice_successors.hpp"
#include "slalom/planning/search/best_first_search.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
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
                const GlobalHeuristic& heuristic, GlobalQuery query, bool helix_moves = true);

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
    if (is_goal(s)) return;
    const HelixReach reach = helix_reach(s.next_gate, cell);
    if (reach.sign == 0 || !helix_allowed(parent, reach.sign, successors_->policy())) return;
    State next = s;
    next.direction = static_cast<std::uint8_t>(helix_arrival(parent, reach.sign).index());
    for (int n = helix_.min_layers; n <= reach.layers; ++n) {
      const Eigen::Vector3i c = cell + Eigen::Vector3i(0, 0, reach.sign * n);
      if (!occupancy_->geometry().contains(c)) break;
      if (!occupancy_->helix_side(cell, parent, reach.sign, n, helix_)) continue;
      next.k = static_cast<std::uint16_t>(c.z());
      sink(next, n * helix_layer_cost_);
    }
  }

  // The helix moves (lattice_helix.hpp) are offered only where they can pay: towards the next gate's
  // layer, on a leg steeper than the lattice can climb in a straight line, and no more layers than that
  // line leaves over (the layers to go less those the fewest moves across the horizontal offset climb,
  // the arrival move not counted when it does not climb towards the gate).
  // A fixed rule of the state, so the search graph is still a graph and A* stays optimal on it.
  struct HelixReach {
    int sign = 0;    // +1 up, -1 down, 0 no helix
    int layers = 0;  // the largest helix offered
  };
  HelixReach helix_reach(std::size_t gate, const Eigen::Vector3i& cell) const {
    if (!helix_.enabled()) return {};
    const LatticeNode& g = query_.gates[gate];
    const Eigen::Vector3i o = g.cell - cell;
    // The straight line climbs one layer per move (alternating: per two), but not on the arrival move
    // when that does not climb towards the gate.
    const int moves = std::max(std::abs(o.x()), std::abs(o.y())) - (g.direction.dz() * o.z() <= 0 ? 1 : 0);
    const int spare = std::abs(o.z()) - std::max(moves, 0) / helix_cells_per_layer_;
    if (spare < helix_.min_layers) return {};
    return {o.z() > 0 ? 1 : -1, std::min(spare, helix_.max_layers())};
  }
  const LatticeHelix& helix() const { return helix_; }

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
    const LegHeuristic& leg = legs_[gate];
    const double free_lattice = heuristic_->leg_as(leg.kind, cell, parent, g.cell, g.direction);
    if (!leg.cells) return free_lattice;
    return std::max(free_lattice, leg.cells->cost_from(cell));
  }

  const LatticeOccupancy* occupancy_;
  const SuccessorTable* successors_;
  const GlobalHeuristic* heuristic_;
  GlobalQuery query_;
  State start_;
  struct LegHeuristic {
    GlobalHeuristicKind kind;             // never per_leg
    std::unique_ptr<CellCostToGo> cells;  // obstacle-aware legs only
  };
  std::vector<LegHeuristic> legs_;  // per gate: the leg that ends at it
  std::vector<double> tail_;  // per gate: its exit move plus the lower bounds of every later leg
  std::array<double, Direction26::kCount> move_length_{};  // on the cost grid (lattice_geometry.hpp)
  LatticeHelix helix_;
  double helix_layer_cost_ = 0.0;  // on the cost grid: a straight climb's cost under successive
  int helix_cells_per_layer_ = 1;  // horizontal cells a straight climb needs per layer
  bool gates_passable_ = true;
};

static_assert(SearchProblem<GlobalProblem>);
static_assert(DenselyKeyed<GlobalProblem>);

using GlobalSearch = BestFirstSearch<GlobalProblem>;

}  // namespace slalom::planning
