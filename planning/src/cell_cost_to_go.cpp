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
      g_(occupancy.geometry().cell_count()),
      open_(occupancy.geometry().cell_size.minCoeff() / 64.0) {
  const LatticeGeometry& geometry = occupancy.geometry();
  assert(geometry.contains(target) && geometry.contains(focus));
  assert(geometry.cell_size.x() == geometry.cell_size.y());
  for (const Direction26 d : Direction26::all()) {
    const auto n = static_cast<std::size_t>(d.index());
    index_delta_[n] = (std::int64_t{d.dz()} * geometry.counts.y() + d.dy()) * geometry.counts.x() + d.dx();
    move_length_[n] = geometry.move_length(d);
  }
  for (int dz = -1, k = 0; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy, ++k)
      row_delta_[static_cast<std::size_t>(k)] = (std::int64_t{dz} * geometry.counts.y() + dy) * geometry.counts.x();
  // Settled at once (-0: the sign bit marks it), since +0 means "not reached".
  const std::uint32_t t = geometry.index(target);
  g_[t] = -0.0f;
  ++settled_;
  expand(t, target, 0.0f);
}

void CellCostToGo::BucketQueue::push(const Entry& e) {
  const std::size_t b = std::max(current_, static_cast<std::size_t>(e.f / width_));
  if (b >= buckets_.size()) buckets_.resize(b + 1);
  std::vector<Entry>& bucket = buckets_[b];
  bucket.push_back(e);
  if (b == current_) std::push_heap(bucket.begin(), bucket.end(), Later{});
  ++size_;
}

const CellCostToGo::Entry& CellCostToGo::BucketQueue::top() {
  assert(size_ > 0);
  while (buckets_[current_].empty()) {
    ++current_;
    std::make_heap(buckets_[current_].begin(), buckets_[current_].end(), Later{});
  }
  return buckets_[current_].front();
}

CellCostToGo::Entry CellCostToGo::BucketQueue::pop() {
  top();  // makes the first non-empty bucket current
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
  // The next cell to settle is known now: start loading its lines while this one is expanded (each pop
  // lands on a cold part of the lattice, and these two misses were a third of the time).
  if (!open_.empty()) {
    const std::uint32_t next = open_.top().cell;
    occupancy_->prefetch(next);
    for (const std::int64_t row : row_delta_) {  // its own and its neighbours' costs, three rows a plane
      const std::int64_t i = std::int64_t{next} + row;
      if (i >= 0 && i < static_cast<std::int64_t>(g_.size())) __builtin_prefetch(&g_[static_cast<std::size_t>(i)]);
    }
  }
  float& mine = g_[e.cell];
  // With a consistent estimate a cell's cheapest entry pops first, so a settled cell is the only stale case.
  if (std::signbit(mine)) return;
  const float g = mine;
  mine = -g;
  ++settled_;
  expand(e.cell, occupancy_->geometry().cell(e.cell), g);
}

void CellCostToGo::expand(std::uint32_t index, const Eigen::Vector3i& cell, float g) const {
  // A forward move from a neighbour ends here; moves are symmetric, so the free moves from here are the
  // free moves into here, at the same cost.
  for (std::uint32_t free = occupancy_->free_moves(cell); free != 0; free &= free - 1) {
    const auto n = static_cast<std::size_t>(std::countr_zero(free));
    const auto i = static_cast<std::uint32_t>(index + index_delta_[n]);
    float& theirs = g_[i];
    if (std::signbit(theirs)) continue;  // settled
    const float through = float_below(g + move_length_[n]);
    if (theirs == 0.0f || through < theirs) {  // +0: not reached yet
      theirs = through;
      open_.push({through + estimate(cell + Direction26::from_index(static_cast<int>(n)).offset()), i});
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
