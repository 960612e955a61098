#include "slalom/planning/cell_cost_to_go.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

namespace slalom::planning {

CellCostToGo::CellCostToGo(const LatticeOccupancy& occupancy, const Eigen::Vector3i& target,
                           const Eigen::Vector3i& focus)
    : occupancy_(&occupancy),
      focus_(focus),
      g_(occupancy.geometry().cell_count(), std::numeric_limits<float>::infinity()),
      open_(occupancy.geometry().cell_size.minCoeff() / 64.0) {
  const LatticeGeometry& geometry = occupancy.geometry();
  assert(geometry.contains(target) && geometry.contains(focus));
  assert(geometry.cell_size.x() == geometry.cell_size.y());
  for (const Direction26 d : Direction26::all()) {
    const auto n = static_cast<std::size_t>(d.index());
    index_delta_[n] = (std::int64_t{d.dz()} * geometry.counts.y() + d.dy()) * geometry.counts.x() + d.dx();
    move_length_[n] = geometry.move_length(d);
  }
  const std::uint32_t t = geometry.index(target);
  g_[t] = 0.0f;
  open_.push({estimate(target), 0.0, t});
}

void CellCostToGo::BucketQueue::push(const Entry& e) {
  const std::size_t b = std::max(current_, static_cast<std::size_t>(e.f / width_));
  if (b >= buckets_.size()) buckets_.resize(b + 1);
  std::vector<Entry>& bucket = buckets_[b];
  bucket.push_back(e);
  if (b == current_) std::push_heap(bucket.begin(), bucket.end(), Later{});
  ++size_;
}

double CellCostToGo::BucketQueue::min_f() {
  assert(size_ > 0);
  while (buckets_[current_].empty()) {
    ++current_;
    std::make_heap(buckets_[current_].begin(), buckets_[current_].end(), Later{});
  }
  return buckets_[current_].front().f;
}

CellCostToGo::Entry CellCostToGo::BucketQueue::pop() {
  min_f();  // makes the first non-empty bucket current
  std::vector<Entry>& bucket = buckets_[current_];
  std::pop_heap(bucket.begin(), bucket.end(), Later{});
  const Entry e = bucket.back();
  bucket.pop_back();
  --size_;
  return e;
}

double CellCostToGo::estimate(const Eigen::Vector3i& cell) const {
  return lattice_metres(cell - focus_, occupancy_->geometry().cell_size);
}

namespace {

// The largest float not above x (x >= 0): a stored cost never exceeds the true one, so the bound stays
// admissible with half the memory of doubles.
float float_below(double x) {
  float f = static_cast<float>(x);
  if (f > x) f = std::bit_cast<float>(std::bit_cast<std::uint32_t>(f) - 1u);
  return f;
}

}  // namespace

void CellCostToGo::settle_next() const {
  const Entry e = open_.pop();
  float& mine = g_[e.cell];
  if (std::signbit(mine) || e.g > mine) return;  // settled already, or superseded
  mine = -mine;
  ++settled_;
  const LatticeGeometry& geometry = occupancy_->geometry();
  const Eigen::Vector3i cell = geometry.cell(e.cell);
  for (std::size_t n = 0; n < Direction26::kCount; ++n) {
    const Direction26 d = Direction26::from_index(static_cast<int>(n));
    // A forward move from `from` in direction d ends here; moves are symmetric, so ask it from here.
    if (!occupancy_->move_free(cell, d.opposite())) continue;
    const auto i = static_cast<std::uint32_t>(e.cell - index_delta_[n]);
    float& theirs = g_[i];
    const float g = float_below(e.g + move_length_[n]);
    if (g < theirs) {  // false for settled cells (negative)
      theirs = g;
      open_.push({g + estimate(cell - d.offset()), g, i});
    }
  }
}

double CellCostToGo::cost_from(const Eigen::Vector3i& cell) const {
  const float& g = g_[occupancy_->geometry().index(cell)];
  while (!std::signbit(g)) {
    if (open_.empty()) return std::numeric_limits<double>::infinity();
    settle_next();
  }
  return -g;
}

}  // namespace slalom::planning
