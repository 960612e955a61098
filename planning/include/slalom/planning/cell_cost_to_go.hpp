#pragma once

#include "slalom/planning/lattice_occupancy.hpp"
#include "slalom/planning/zeroed_array.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace slalom::planning {

// The cost of the cheapest chain of free lattice moves from a cell to a target cell, ignoring the
// parent-direction rules: every move of the directed lattice is one of these 26-connected moves at the
// same cost, so this is a lower bound on every lattice path, and it sees the obstacles that the
// free-lattice table and the Euclidean distance do not (a detour around a tower is most of the gap
// between them and the true cost in cluttered worlds).
//
// Found lazily by a reverse resumable A* (Silver, "Cooperative Pathfinding", 2005): a search from the
// target towards `focus` (where the queries come from), resumed only until the asked cell is settled,
// so a query costs what the forward search's corridor needs, not a Dijkstra over the whole lattice.
// Stateful (caches and the paused search): one instance per search thread. Borrows the occupancy.
class CellCostToGo {
 public:
  CellCostToGo(const LatticeOccupancy& occupancy, const Eigen::Vector3i& target, const Eigen::Vector3i& focus);

  // +infinity when no chain of free moves joins the cell to the target.
  double cost_from(const Eigen::Vector3i& cell) const;

  std::uint64_t settled() const { return settled_; }

 private:
  struct Entry {
    double f;
    std::uint32_t cell;
  };
  // Lowest f first; ties to the lower index, for determinism.
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const { return a.f != b.f ? a.f > b.f : a.cell > b.cell; }
  };
  // An exact priority queue that stays cache-friendly at millions of entries: entries go to buckets of f
  // by value; only the current bucket is a heap. A consistent estimate never pushes below the current
  // bucket (rounding that would is clamped into it, still popped in f order within it).
  class BucketQueue {
   public:
    explicit BucketQueue(double width) : width_(width) {}
    bool empty() const { return size_ == 0; }
    void push(const Entry& e);
    Entry pop();
    const Entry& top();  // the next entry pop() returns

   private:
    double width_;
    std::size_t current_ = 0;
    std::size_t size_ = 0;
    std::vector<std::vector<Entry>> buckets_;
  };

  // A consistent estimate of the cost from the focus to a cell: lattice_metres().
  double estimate(const Eigen::Vector3i& cell) const;
  void settle_next() const;
  void expand(std::uint32_t index, const Eigen::Vector3i& cell, float g) const;

  const LatticeOccupancy* occupancy_;
  Eigen::Vector3i focus_;
  // Per cell, the best known cost to the target: +0 not reached; negated (sign bit set, -0 for the
  // target) once settled and exact. One zero-initialised array, so a relaxation touches one cache line
  // per neighbour and untouched parts of the lattice cost nothing.
  mutable ZeroedArray<float> g_;
  std::array<std::int64_t, Direction26::kCount> index_delta_{};  // linear index step of each move
  std::array<std::int64_t, 9> row_delta_{};  // linear index step to the x-rows around a cell
  std::array<double, Direction26::kCount> move_length_{};
  mutable BucketQueue open_;

  mutable std::uint64_t settled_ = 0;
};

}  // namespace slalom::planning
