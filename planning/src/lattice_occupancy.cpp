#include "slalom/planning/lattice_occupancy.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace slalom::planning {

LatticeOccupancy::LatticeOccupancy(const LatticeGeometry& geometry, const SpaceQuery& space, double margin)
    : geometry_(geometry),
      space_(&space),
      margin_(margin),
      reach_(margin + geometry.move_length(Direction26(1, 1, 1))),
      clearance_unit_((reach_ + 1.0) / kClearanceSteps),
      moves_(geometry.cell_count(), kClearanceUnknown << kClearanceShift) {
  assert(margin >= 0);
}

double LatticeOccupancy::clearance_at(const Eigen::Vector3i& cell) const {
  std::uint64_t& word = moves_[geometry_.index(cell)];
  std::uint64_t q = word >> kClearanceShift;
  if (q == kClearanceUnknown) {
    // Rounded down: a smaller clearance only makes the move tests more careful.
    const double c = space_->clearance(geometry_.centre(cell), reach_ + 1.0);
    q = static_cast<std::uint64_t>(std::clamp(std::floor(c / clearance_unit_), 0.0, double{kClearanceSteps}));
    word = (word & kAllKnownFree) | (q << kClearanceShift);
  }
  return static_cast<double>(q) * clearance_unit_;
}

bool LatticeOccupancy::cell_free(const Eigen::Vector3i& cell) const {
  assert(geometry_.contains(cell));
  return clearance_at(cell) > margin_;
}

void LatticeOccupancy::store(const Eigen::Vector3i& cell, Direction26 d, bool free) const {
  const std::uint64_t bits = free ? 3u : 1u;
  moves_[geometry_.index(cell)] |= bits << (2 * d.index());
}

bool LatticeOccupancy::settle(const Eigen::Vector3i& cell, Direction26 d) const {
  const Eigen::Vector3i next = cell + d.offset();
  const double length = geometry_.move_length(d);
  const double ca = clearance_at(cell);
  if (ca > reach_ + 0.01) {
    // Every move from the cell lies in its free ball: settle all 26 at once, without touching the
    // neighbours (moves leaving the lattice are refused before the cache is read).
    moves_[geometry_.index(cell)] |= kAllKnownFree;
    return true;
  }
  bool free;
  // Clearance is 1-Lipschitz: a point at distance t from the start has clearance at least ca - t and at
  // least cb - (L - t), so the whole segment is clear by the margin when ca + cb > L + 2 margin. The
  // float cache rounds, so demand a centimetre more.
  const double cb = clearance_at(next);
  if (ca <= margin_ || cb <= margin_) {
    free = false;
  } else if (ca + cb > length + 2.0 * margin_ + 0.01) {
    free = true;
  } else {
    ++segment_queries_;
    free = space_->segment_free(geometry_.centre(cell), geometry_.centre(next), margin_);
  }
  store(cell, d, free);
  store(next, d.opposite(), free);  // the same segment
  return free;
}

}  // namespace slalom::planning
