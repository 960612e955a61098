#pragma once

#include "slalom/planning/direction26.hpp"
#include "slalom/planning/lattice_geometry.hpp"
#include "slalom/planning/lattice_helix.hpp"
#include "slalom/planning/space_query.hpp"
#include "slalom/planning/zeroed_array.hpp"

#include <cstdint>
#include <optional>
#include <unordered_map>

namespace slalom::planning {

// Which lattice moves are collision-free, asked of a SpaceQuery lazily and cached per (cell, direction).
// A move is free when the segment between the two cell centres, swept by `margin`, meets no known
// obstacle and stays in the world. One clearance() per cell settles most moves: when the centre's
// clearance exceeds margin + move length, every move from it is free; segment_free() is asked only near
// obstacles. The caches make it stateful: one instance per search thread.
class LatticeOccupancy {
 public:
  LatticeOccupancy(const LatticeGeometry& geometry, const SpaceQuery& space, double margin);

  // The cell centre is clear by the margin.
  bool cell_free(const Eigen::Vector3i& cell) const;

  // The move from `cell` in direction d stays in the lattice and is collision-free.
  bool move_free(const Eigen::Vector3i& cell, Direction26 d) const {
    const Eigen::Vector3i next = cell + d.offset();
    if (!geometry_.contains(next)) return false;
    const std::uint64_t bits = moves_[geometry_.index(cell)] >> (2 * d.index());
    if (bits & 1u) return (bits & 2u) != 0;
    return settle(cell, d);
  }

  // The moves from `cell` that move_free() allows, as a mask over Direction26::index().
  std::uint32_t free_moves(const Eigen::Vector3i& cell) const {
    const bool interior = (cell.array() > 0).all() && (cell.array() < geometry_.counts.array() - 1).all();
    if (interior && (moves_[geometry_.index(cell)] & kAllKnownFree) == kAllKnownFree) return kAllDirections;
    std::uint32_t mask = 0;
    for (const Direction26 d : Direction26::all())
      if (move_free(cell, d)) mask |= std::uint32_t{1} << d.index();
    return mask;
  }

  // The side to which the helix of `layers` from `cell` along parent's heading, climbing (sign +1) or descending
  // (-1), is collision-free (left tried first), or nullopt. The end cell must be in the lattice. Free
  // means every chord, swept by the margin plus its deviation from the circle, and the vertical segment
  // between the two centres (so that the cell chains of CellCostToGo stay a lower bound) are free.
  std::optional<HelixSide> helix_side(const Eigen::Vector3i& cell, Direction26 parent, int sign, int layers,
                                      const LatticeHelix& helix) const;

  // A hint that the cell at this linear index will be asked about soon.
  void prefetch(std::uint32_t cell_index) const { __builtin_prefetch(&moves_[cell_index]); }

  const LatticeGeometry& geometry() const { return geometry_; }
  double margin() const { return margin_; }
  std::uint64_t segment_queries() const { return segment_queries_; }

 private:
  bool settle(const Eigen::Vector3i& cell, Direction26 d) const;
  double clearance_at(const Eigen::Vector3i& cell) const;
  void store(const Eigen::Vector3i& cell, Direction26 d, bool free) const;

  LatticeGeometry geometry_;
  const SpaceQuery* space_;
  double margin_;
  double reach_;  // margin + the longest move: clearance beyond it frees every move from a cell
  // Per cell one word, so that a move test touches one cache line per cell: 2 bits per direction (known,
  // free) in bits 0-51, and the centre's clearance capped at reach_ + 1 in kClearanceSteps steps in bits
  // 52-63 as steps + 1 (0: not asked yet, so that a fresh cache is all zero bits).
  static constexpr std::uint32_t kAllDirections = (std::uint32_t{1} << Direction26::kCount) - 1;
  static constexpr std::uint64_t kAllKnownFree = (std::uint64_t{1} << (2 * Direction26::kCount)) - 1;
  static constexpr int kClearanceShift = 2 * Direction26::kCount;
  static constexpr std::uint64_t kClearanceSteps = (std::uint64_t{1} << (64 - kClearanceShift)) - 2;
  double clearance_unit_;
  mutable ZeroedArray<std::uint64_t> moves_;
  mutable std::uint64_t segment_queries_ = 0;
  // (cell, heading, sign, layers) -> 0 blocked, 1 left, 2 right. Helices are asked only on steep legs: a map.
  mutable std::unordered_map<std::uint64_t, std::uint8_t> helices_;
};

}  // namespace slalom::planning
