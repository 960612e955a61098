#include "slalom/planning/lattice_occupancy.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <vector>

namespace slalom::planning {

LatticeOccupancy::LatticeOccupancy(const LatticeGeometry& geometry, const SpaceQuery& space, double margin)
    : geometry_(geometry),
      space_(&space),
      margin_(margin),
      reach_(margin + geometry.move_length(Direction26(1, 1, 1))),
      clearance_unit_((reach_ + 1.0) / kClearanceSteps),
      moves_(geometry.cell_count()) {
  assert(margin >= 0);
}

double LatticeOccupancy::clearance_at(const Eigen::Vector3i& cell) const {
  std::uint64_t& word = moves_[geometry_.index(cell)];
  std::uint64_t stored = word >> kClearanceShift;
  if (stored == 0) {
    // Rounded down: a smaller clearance only makes the move tests more careful.
    const double c = space_->clearance(geometry_.centre(cell), reach_ + 1.0);
    stored = 1 + static_cast<std::uint64_t>(std::clamp(std::floor(c / clearance_unit_), 0.0, double{kClearanceSteps}));
    word = (word & kAllKnownFree) | (stored << kClearanceShift);
  }
  return static_cast<double>(stored - 1) * clearance_unit_;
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

std::optional<HelixSide> LatticeOccupancy::helix_side(const Eigen::Vector3i& cell, Direction26 parent, int sign,
                                                     int layers, const LatticeHelix& helix) const {
  assert(helix.enabled() && !parent.is_vertical() && geometry_.contains(cell + Eigen::Vector3i(0, 0, sign * layers)));
  const std::uint64_t key =
      ((std::uint64_t{geometry_.index(cell)} * 9 + static_cast<std::uint64_t>((parent.dx() + 1) * 3 + parent.dy() + 1)) * 2 +
       (sign > 0 ? 1 : 0)) * 64 + static_cast<std::uint64_t>(layers);
  if (const auto it = helices_.find(key); it != helices_.end()) {
    if (it->second == 0) return std::nullopt;
    return it->second == 1 ? HelixSide::left : HelixSide::right;
  }
  const Eigen::Vector3d start = geometry_.centre(cell);
  const double climb = sign * layers * geometry_.cell_size.z();
  const double radius = helix.radius(layers);
  const double chord_error = radius * (1.0 - std::cos(std::numbers::pi / kHelixSegments));
  const auto free_side = [&](HelixSide side) {
    const std::vector<Eigen::Vector3d> points =
        helix_points(helix, layers, start, parent, sign, side, geometry_.cell_size.z());
    // Every point of the helix and of the column is within hypot(R, climb / 2) of the axis's midpoint.
    const Eigen::Vector3d axis_mid = (points[points.size() / 2 - 1] + start) / 2.0 + Eigen::Vector3d(0, 0, climb / 4.0);
    const double reach = std::hypot(radius, climb / 2.0) + margin_ + chord_error + 0.01;
    if (space_->clearance(axis_mid, reach + 1.0) > reach) return true;
    segment_queries_ += points.size() + 1;
    if (!space_->segment_free(start, points.back(), margin_)) return false;
    Eigen::Vector3d from = start;
    for (const Eigen::Vector3d& p : points) {
      if (!space_->segment_free(from, p, margin_ + chord_error)) return false;
      from = p;
    }
    return true;
  };
  std::uint8_t found = 0;
  if (free_side(HelixSide::left)) found = 1;
  else if (free_side(HelixSide::right)) found = 2;
  helices_.emplace(key, found);
  if (found == 0) return std::nullopt;
  return found == 1 ? HelixSide::left : HelixSide::right;
}

}  // namespace slalom::planning
