#pragma once

#include "slalom/scene/voxel_grid.hpp"

#include <Eigen/Core>

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace slalom::scene {

// Occupancy and capped clearance of a box of cells, stored in 8x8x8 blocks in a hash map (as Voxblox,
// nvblox and OpenVDB do): a block exists only where a cell is occupied or within the cap of one, so free
// space costs nothing. Each block holds one occupancy bit per cell and, unless every cell in it is
// occupied, the squared distance in cells from each cell centre to the nearest occupied cell centre,
// exact up to cap_cells and saturated beyond.
//
// Cells are only ever added (the map only gains obstacles). add() marks cells; update_clearance() then
// brings the field up to date for the whole batch at once, touching only the blocks within the cap of
// what was added, folded in by minimum (the distance to a union is the minimum over its parts): an exact
// Felzenszwalb-Huttenlocher transform of the added blocks' boundary cells over windows around them, and
// for the solid boxes of add_solid() their distance in closed form, which needs no transform at all.
//
// Blocks are found through a dense index of the box's blocks when that index is small (at most
// kMaxDenseIndex entries, 16 MB: a 1 m world up to about 2.1e9 cells), as fast as a dense grid's
// brick table, and through an open-addressing hash map otherwise, so a city costs its buildings.
class SparseMap {
 public:
  static constexpr int kBlock = 8;
  static constexpr int kBlockCells = kBlock * kBlock * kBlock;
  static constexpr std::size_t kMaxDenseIndex = std::size_t{1} << 22;

  SparseMap() = default;
  // cap_cells in [1, 255], so squared distances fit 16 bits. Throws std::invalid_argument for a box wider
  // than 2^21 blocks on an axis.
  SparseMap(const CellBox& box, int cap_cells);

  // Mark cells occupied (those outside box() are ignored) and return how many were free before; the
  // one-cell form and the list form also append the newly occupied cells to `added` when given.
  bool add(const Eigen::Vector3i& cell);
  std::size_t add(std::span<const Eigen::Vector3i> cells, std::vector<Eigen::Vector3i>* added = nullptr);
  std::size_t add(const CellBox& cells);
  // The same cells as add(cells), for a box that is one solid obstacle: its field is computed in closed
  // form (cost: the blocks of its shell), not by the transform (cost: windows over every nearby site).
  std::size_t add_solid(const CellBox& cells);
  // Brings squared() up to date with every add() since the last call.
  void update_clearance();

  // The cell must be inside box().
  bool occupied(const Eigen::Vector3i& cell) const {
    const Block* b = find(cell);
    return b != nullptr && test(*b, offset(cell));
  }
  // min(squared distance in cells to the nearest occupied cell centre, cap_cells^2); 0 in an occupied cell.
  std::uint32_t squared(const Eigen::Vector3i& cell) const {
    const Block* b = find(cell);
    if (b == nullptr) return cap2_;
    const int i = offset(cell);
    if (test(*b, i)) return 0;
    return b->field ? (*b->field)[static_cast<std::size_t>(i)] : cap2_;
  }

  const CellBox& box() const { return box_; }
  int cap_cells() const { return cap_; }
  std::size_t occupied_count() const { return occupied_; }
  std::size_t block_count() const { return blocks_.size(); }
  std::size_t field_block_count() const { return field_blocks_; }
  // Memory held by blocks, fields and the hash table.
  std::size_t bytes() const;
  // At most what one block with a field costs, its share of the hash table included.
  static constexpr std::size_t bytes_per_block() { return sizeof(Block) + sizeof(Field) + 4 * sizeof(Slot); }
  // What the dense block index of a map of this box costs: 0 when the box is hashed.
  static std::size_t index_bytes(const CellBox& box);

  // Calls f(cell) for every occupied cell, block by block in the order blocks were created.
  template <class F>
  void for_each_occupied(F&& f) const {
    for (const Block& b : blocks_)
      for (int z = 0; z < kBlock; ++z)
        for (std::uint64_t w = b.bits[static_cast<std::size_t>(z)]; w != 0; w &= w - 1) {
          const int i = std::countr_zero(w);
          f(Eigen::Vector3i(b.origin.x() + (i & 7), b.origin.y() + (i >> 3), b.origin.z() + z));
        }
  }

 private:
  using Field = std::array<std::uint16_t, kBlockCells>;
  struct Block {
    std::array<std::uint64_t, kBlock> bits{};  // word z, bit y * 8 + x
    Eigen::Vector3i origin = Eigen::Vector3i::Zero();  // global cell of the block's (0, 0, 0)
    std::unique_ptr<Field> field;                    // null: every free cell is at the cap
    bool dirty = false;                              // cells added since update_clearance()
  };
  struct Slot {
    std::uint64_t key = kEmpty;
    std::int32_t block = -1;
  };
  struct Sites {
    Eigen::Vector3i block = Eigen::Vector3i::Zero();  // block coordinates
    std::array<std::uint64_t, kBlock> bits{};
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  static int offset(const Eigen::Vector3i& cell) {
    return ((cell.z() & 7) << 6) | ((cell.y() & 7) << 3) | (cell.x() & 7);
  }
  static bool test(const Block& b, int i) { return (b.bits[static_cast<std::size_t>(i >> 6)] >> (i & 63)) & 1u; }
  std::uint64_t key_of_block(const Eigen::Vector3i& block) const {
    const Eigen::Vector3i k = block - block_min_;
    return (static_cast<std::uint64_t>(k.x()) << 42) | (static_cast<std::uint64_t>(k.y()) << 21) |
           static_cast<std::uint64_t>(k.z());
  }
  std::size_t dense_slot(const Eigen::Vector3i& block) const {
    const Eigen::Vector3i k = block - block_min_;
    return (static_cast<std::size_t>(k.z()) * static_cast<std::size_t>(blocks_per_axis_.y()) + static_cast<std::size_t>(k.y())) *
               static_cast<std::size_t>(blocks_per_axis_.x()) +
           static_cast<std::size_t>(k.x());
  }
  std::size_t slot_of(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  const Block* find(const Eigen::Vector3i& cell) const {
    if (!index_.empty()) {
      const std::int32_t id = index_[dense_slot(Eigen::Vector3i(cell.x() >> 3, cell.y() >> 3, cell.z() >> 3))];
      return id < 0 ? nullptr : &blocks_[static_cast<std::size_t>(id)];
    }
    if (slots_.empty()) return nullptr;
    const std::uint64_t key = key_of_block(Eigen::Vector3i(cell.x() >> 3, cell.y() >> 3, cell.z() >> 3));
    for (std::size_t s = slot_of(key);; s = (s + 1) & (slots_.size() - 1)) {
      const Slot& slot = slots_[s];
      if (slot.key == key) return &blocks_[static_cast<std::size_t>(slot.block)];
      if (slot.key == kEmpty) return nullptr;
    }
  }
  Block& block_at(const Eigen::Vector3i& block);  // created when absent
  void mark_dirty(Block& b);
  // Marks the cells of the box; dirty: their blocks go to the transform at the next update.
  std::size_t mark_box(const CellBox& cells, bool dirty);
  std::array<std::uint64_t, kBlock> boundary(const Block& b) const;
  void transform(std::span<Sites> sites);
  void transform_window(const CellBox& window, std::span<const Sites> sites);
  void fold_solid(const CellBox& solid);
  std::uint16_t* field_of(Block& b);  // created at the cap when absent

  CellBox box_;
  Eigen::Vector3i block_min_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i blocks_per_axis_ = Eigen::Vector3i::Zero();
  int cap_ = 1;
  std::uint16_t cap2_ = 1;
  std::size_t occupied_ = 0;
  std::size_t field_blocks_ = 0;
  int shift_ = 64;
  std::vector<std::int32_t> index_;  // dense: block id per block of the box, -1 when absent; else empty
  std::vector<Slot> slots_;          // the hash map when index_ is empty
  std::vector<Block> blocks_;
  std::vector<CellBox> solids_;  // add_solid() boxes since update_clearance()
  std::vector<std::int32_t> dirty_;
  std::vector<std::uint16_t> scratch_;
};

}  // namespace slalom::scene
