#pragma once

#include "slalom/planning/zeroed_array.hpp"

#include <cassert>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace slalom::planning {

// Maps a search state's key to its index in the node store. Two modes behind one interface:
// - dense: the key space is [0, n) and small enough for an array. Each slot holds (stamp << 32 | node);
//   a slot whose stamp is not the current one is empty, so reset() costs O(1), not a full clear. The
//   array is zeroed memory (ZeroedArray): growing it costs the pages a query touches, not its size (a
//   replan of the F-16's thin-layered lattice grew it to 200 MB, 85 ms of page zeroing for 393 nodes).
// - hashed: open addressing with linear probing, for keys made on the fly (continuous states keyed by a
//   discretisation) or key spaces too large for an array. reset() clears only the table the previous
//   query grew, so its cost is proportional to that query's work.
class NodeIndex {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  // dense_key_count == 0 selects the hashed mode.
  void reset(std::uint64_t dense_key_count) {
    dense_mode_ = dense_key_count > 0;
    if (dense_mode_) {
      if (dense_.size() < dense_key_count) dense_ = ZeroedArray<std::uint64_t>(dense_key_count);
      if (++stamp_ == 0) {  // the stamp wrapped: old slots could alias, so clear once every 2^32 queries
        dense_ = ZeroedArray<std::uint64_t>(dense_.size());
        stamp_ = 1;
      }
      return;
    }
    if (keys_.empty()) {
      keys_.assign(kInitialCapacity, kEmptyKey);
      values_.assign(kInitialCapacity, kNone);
    } else if (size_ > 0) {
      std::fill(keys_.begin(), keys_.end(), kEmptyKey);
    }
    size_ = 0;
  }

  // The node stored under `key`, or kNone.
  std::uint32_t find(std::uint64_t key) const {
    if (dense_mode_) {
      assert(key < dense_.size());
      const std::uint64_t slot = dense_[key];
      return (slot >> 32) == stamp_ ? static_cast<std::uint32_t>(slot) : kNone;
    }
    for (std::size_t i = bucket(key);; i = (i + 1) & mask()) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmptyKey) return kNone;
    }
  }

  // Stores `node` under a key that find() reported absent.
  void insert(std::uint64_t key, std::uint32_t node) {
    if (dense_mode_) {
      assert(key < dense_.size());
      dense_[key] = (std::uint64_t{stamp_} << 32) | node;
      return;
    }
    assert(key != kEmptyKey);
    if (2 * (size_ + 1) > keys_.size()) grow();
    place(key, node);
    ++size_;
  }

  bool dense() const { return dense_mode_; }

 private:
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};
  static constexpr std::size_t kInitialCapacity = 1u << 12;

  std::size_t mask() const { return keys_.size() - 1; }
  std::size_t bucket(std::uint64_t key) const {
    // Fibonacci hashing spreads lattice keys (which are consecutive integers) over the table.
    std::uint64_t h = key * 0x9E3779B97F4A7C15ull;
    h ^= h >> 29;
    return static_cast<std::size_t>(h) & mask();
  }
  void place(std::uint64_t key, std::uint32_t node) {
    std::size_t i = bucket(key);
    while (keys_[i] != kEmptyKey) i = (i + 1) & mask();
    keys_[i] = key;
    values_[i] = node;
  }
  void grow() {
    std::vector<std::uint64_t> old_keys(keys_.size() * 2, kEmptyKey);
    std::vector<std::uint32_t> old_values(values_.size() * 2, kNone);
    old_keys.swap(keys_);
    old_values.swap(values_);
    for (std::size_t i = 0; i < old_keys.size(); ++i)
      if (old_keys[i] != kEmptyKey) place(old_keys[i], old_values[i]);
  }

  bool dense_mode_ = false;
  ZeroedArray<std::uint64_t> dense_{0};
  std::uint32_t stamp_ = 0;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t size_ = 0;
};

}  // namespace slalom::planning
