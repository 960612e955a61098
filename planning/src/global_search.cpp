#include "slalom/planning/global_search.hpp"

#include <cassert>

namespace slalom::planning {

namespace {

// Dense node index above this many keys would cost more memory (8 bytes a key) than it saves time.
constexpr std::uint64_t kDenseKeyBudget = std::uint64_t{40} << 20;

// Under the per-leg heuristic, a leg that crosses more cells than this (the larger horizontal offset from
// the leg's start to its gate) gets the obstacle-aware estimate. Measured: docs/benchmarks.md, Global.
constexpr int kLongLegCells = 32;

GlobalState state_of(const LatticeNode& n, std::uint16_t next_gate) {
  GlobalState s;
  s.i = static_cast<std::uint16_t>(n.cell.x());
  s.j = static_cast<std::uint16_t>(n.cell.y());
  s.k = static_cast<std::uint16_t>(n.cell.z());
  s.direction = static_cast<std::uint8_t>(n.direction.index());
  s.next_gate = next_gate;
  return s;
}

}  // namespace

GlobalProblem::GlobalProblem(const LatticeOccupancy& occupancy, const SuccessorTable& successors,
                             const GlobalHeuristic& heuristic, GlobalQuery query, bool helix_moves)
    : occupancy_(&occupancy), successors_(&successors), heuristic_(&heuristic), query_(std::move(query)) {
  const LatticeGeometry& g = occupancy.geometry();
  assert(g.contains(query_.start.cell) && (g.counts.array() <= 0xffff).all());
  for (const Direction26 d : Direction26::all())
    move_length_[static_cast<std::size_t>(d.index())] = on_cost_grid(g.move_length(d));
  start_ = state_of(query_.start, 0);
  if (helix_moves) helix_ = lattice_helix(successors.policy(), g.cell_size);
  helix_layer_cost_ = on_cost_grid(helix_.layer_length);
  helix_cells_per_layer_ = successors.policy() == VerticalPolicy::alternating ? 2 : 1;

  const std::size_t n = query_.gates.size();
  legs_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const LatticeNode& gate = query_.gates[k];
    const Eigen::Vector3i from = k == 0 ? query_.start.cell : query_.gates[k - 1].cell;
    GlobalHeuristicKind kind = heuristic.kind();
    if (kind == GlobalHeuristicKind::per_leg)
      kind = (gate.cell - from).head<2>().cwiseAbs().maxCoeff() > kLongLegCells ? GlobalHeuristicKind::obstacle_aware
                                                                              : GlobalHeuristicKind::precomputed_admissible;
    legs_[k].kind = kind;
    // Each gate's queries come from the leg before it: focus its search on that leg's start.
    if (kind == GlobalHeuristicKind::obstacle_aware) legs_[k].cells = std::make_unique<CellCostToGo>(occupancy, gate.cell, from);
  }
  tail_.assign(n, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    const LatticeNode& gate = query_.gates[k];
    double rest = move_length_[static_cast<std::size_t>(gate.direction.index())];
    if (k + 1 < n) {
      const Eigen::Vector3i exit = gate.cell + gate.direction.offset();
      rest += (g.contains(exit) ? leg_estimate(k + 1, exit, gate.direction) : 0.0) + tail_[k + 1];
    }
    tail_[k] = rest;
  }

  for (const LatticeNode& gate : query_.gates) {
    assert(g.contains(gate.cell));
    const Eigen::Vector3i before = gate.cell - gate.direction.offset();
    const bool enterable = gate == query_.start || (g.contains(before) && occupancy.move_free(before, gate.direction));
    const bool leavable = occupancy.move_free(gate.cell, gate.direction);
    const bool allowed = can_pass_gate_with(gate.direction, successors.policy());
    if (!enterable || !leavable || !allowed) gates_passable_ = false;
  }
}

bool GlobalProblem::start_valid() const {
  return occupancy_->cell_free(query_.start.cell) && can_start_with(query_.start.direction, successors_->policy());
}

std::uint64_t GlobalProblem::dense_key_count() const {
  const std::uint64_t count =
      std::uint64_t{gate_count()} * occupancy_->geometry().cell_count() * Direction26::kCount + 1;
  return count <= kDenseKeyBudget ? count : 0;
}

}  // namespace slalom::planning
