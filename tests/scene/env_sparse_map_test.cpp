#include "slalom/scene/sparse_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace slalom::scene {
namespace {

// The reference: occupancy as a plain list, distances by brute force over every occupied cell.
struct Reference {
  CellBox box;
  int cap = 1;
  std::vector<Eigen::Vector3i> cells;

  void add(const Eigen::Vector3i& c) {
    if (box.contains(c) && std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
  }
  void add(const CellBox& b) {
    const CellBox k = b.intersected(box);
    for (int z = k.min.z(); z <= k.max.z(); ++z)
      for (int y = k.min.y(); y <= k.max.y(); ++y)
        for (int x = k.min.x(); x <= k.max.x(); ++x) add({x, y, z});
  }
  std::uint32_t squared(const Eigen::Vector3i& c) const {
    std::uint32_t best = static_cast<std::uint32_t>(cap * cap);
    for (const auto& s : cells) best = std::min<std::uint32_t>(best, static_cast<std::uint32_t>((s - c).squaredNorm()));
    return best;
  }
};

Eigen::Vector3i random_cell(std::mt19937& rng, const CellBox& box, int beyond) {
  std::uniform_int_distribution<int> x(box.min.x() - beyond, box.max.x() + beyond),
      y(box.min.y() - beyond, box.max.y() + beyond), z(box.min.z() - beyond, box.max.z() + beyond);
  return {x(rng), y(rng), z(rng)};
}

// A random world: boxes of every size up to a third of the world (some reaching outside it; half of them
// solid, whose field is computed in closed form) and single cells, added in `batches` batches with a
// clearance update after each. `inside` keeps every cell in ref.box, for a map whose box is larger.
void fill_randomly(SparseMap& map, Reference& ref, std::mt19937& rng, int batches, bool inside = false) {
  std::uniform_int_distribution<int> size(0, (ref.box.max - ref.box.min).maxCoeff() / 3), count(1, 4);
  const int beyond = inside ? 0 : 3;
  for (int b = 0; b < batches; ++b) {
    for (int i = count(rng); i > 0; --i) {
      const Eigen::Vector3i lo = random_cell(rng, ref.box, beyond);
      CellBox box{lo, lo + Eigen::Vector3i(size(rng), size(rng), size(rng))};
      if (inside) box = box.intersected(ref.box);
      if (rng() % 2 == 0)
        map.add(box);
      else
        map.add_solid(box);
      ref.add(box);
    }
    std::vector<Eigen::Vector3i> singles;
    for (int i = count(rng) * 3; i > 0; --i) singles.push_back(random_cell(rng, ref.box, inside ? 0 : 2));
    map.add(singles);
    for (const auto& c : singles) ref.add(c);
    map.update_clearance();
  }
}

void expect_equal_everywhere(const SparseMap& map, const Reference& ref) {
  ASSERT_EQ(map.occupied_count(), ref.cells.size());
  for (int z = ref.box.min.z(); z <= ref.box.max.z(); ++z)
    for (int y = ref.box.min.y(); y <= ref.box.max.y(); ++y)
      for (int x = ref.box.min.x(); x <= ref.box.max.x(); ++x) {
        const Eigen::Vector3i c(x, y, z);
        const std::uint32_t want = ref.squared(c);
        ASSERT_EQ(map.squared(c), want) << c.transpose();
        ASSERT_EQ(map.occupied(c), want == 0) << c.transpose();
      }
}

TEST(SparseMap, ClearanceIsExactUnderTheCapOnRandomWorlds) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> origin(-40, 40), extent(8, 45), cap(1, 12);
    const Eigen::Vector3i lo(origin(rng), origin(rng), origin(rng));
    const CellBox box{lo, lo + Eigen::Vector3i(extent(rng), extent(rng), extent(rng))};
    Reference ref{box, cap(rng), {}};
    SparseMap map(box, ref.cap);
    fill_randomly(map, ref, rng, 1);
    SCOPED_TRACE(seed);
    expect_equal_everywhere(map, ref);
  }
}

TEST(SparseMap, SolidBoxesInClosedFormEqualTheTransformOfTheirCells) {
  // Overlapping solids, solids touching cells added one by one, and solids beside the box's faces, each
  // against the same cells added as plain cells (the transform's result).
  for (unsigned seed = 20; seed <= 25; ++seed) {
    std::mt19937 rng(seed);
    const CellBox box{Eigen::Vector3i(-13, 0, -9), Eigen::Vector3i(30, 27, 22)};
    const int cap = 3 + static_cast<int>(seed % 9);
    SparseMap solid(box, cap), plain(box, cap);
    std::uniform_int_distribution<int> size(0, 14);
    for (int i = 0; i < 6; ++i) {
      const Eigen::Vector3i lo = random_cell(rng, box, 4);
      const CellBox b{lo, lo + Eigen::Vector3i(size(rng), size(rng), size(rng))};
      EXPECT_EQ(solid.add_solid(b), plain.add(b));
    }
    const Eigen::Vector3i single = random_cell(rng, box, 0);
    solid.add(single);
    plain.add(single);
    solid.update_clearance();
    plain.update_clearance();
    ASSERT_EQ(solid.occupied_count(), plain.occupied_count());
    for (int z = box.min.z(); z <= box.max.z(); ++z)
      for (int y = box.min.y(); y <= box.max.y(); ++y)
        for (int x = box.min.x(); x <= box.max.x(); ++x) {
          const Eigen::Vector3i c(x, y, z);
          ASSERT_EQ(solid.squared(c), plain.squared(c)) << "seed " << seed << " at " << c.transpose();
        }
  }
}

TEST(SparseMap, AHugeBoxIsHashedAndAgreesWithTheReference) {
  // 2^24 cells wide: a dense block index would be 4 bytes a block of 8^3 cells over 2e12 blocks.
  const CellBox huge{Eigen::Vector3i(-(1 << 23), -(1 << 23), -100), Eigen::Vector3i((1 << 23) - 1, (1 << 23) - 1, 400)};
  for (unsigned seed = 30; seed <= 32; ++seed) {
    std::mt19937 rng(seed);
    const Eigen::Vector3i lo(1 << 22, -77, 3);
    Reference ref{{lo, lo + Eigen::Vector3i(40, 33, 29)}, 6, {}};
    SparseMap map(huge, ref.cap);
    fill_randomly(map, ref, rng, 3, true);
    SCOPED_TRACE(seed);
    expect_equal_everywhere(map, ref);
    EXPECT_LT(map.bytes(), 4'000'000u);
  }
}

TEST(SparseMap, IncrementalUpdatesEqualARebuild) {
  for (unsigned seed = 10; seed <= 14; ++seed) {
    const CellBox box{Eigen::Vector3i(-20, 3, -7), Eigen::Vector3i(21, 40, 19)};
    std::mt19937 rng(seed);
    Reference ref{box, 7, {}};
    SparseMap incremental(box, ref.cap);
    fill_randomly(incremental, ref, rng, 4);
    SparseMap rebuilt(box, ref.cap);
    rebuilt.add(ref.cells);
    rebuilt.update_clearance();
    for (int z = box.min.z(); z <= box.max.z(); ++z)
      for (int y = box.min.y(); y <= box.max.y(); ++y)
        for (int x = box.min.x(); x <= box.max.x(); ++x) {
          const Eigen::Vector3i c(x, y, z);
          ASSERT_EQ(incremental.squared(c), rebuilt.squared(c)) << "seed " << seed << " at " << c.transpose();
        }
    SCOPED_TRACE(seed);
    expect_equal_everywhere(incremental, ref);
  }
}

TEST(SparseMap, DistantObstaclesAreTransformedApartAndFreeSpaceIsNotStored) {
  // Two boxes 900 cells apart in a 1000-cell world: one window over both would be 10^8 cells.
  const CellBox box{Eigen::Vector3i::Zero(), Eigen::Vector3i(999, 999, 99)};
  SparseMap map(box, 5);
  Reference ref{box, 5, {}};
  for (const CellBox& b : {CellBox{Eigen::Vector3i(10, 10, 0), Eigen::Vector3i(19, 14, 30)},
                           CellBox{Eigen::Vector3i(950, 960, 40), Eigen::Vector3i(953, 961, 41)}}) {
    map.add(b);
    ref.add(b);
  }
  map.update_clearance();
  for (const Eigen::Vector3i& centre : {Eigen::Vector3i(15, 12, 15), Eigen::Vector3i(951, 960, 40)})
    for (int z = -8; z <= 8; ++z)
      for (int y = -12; y <= 12; ++y)
        for (int x = -12; x <= 12; ++x) {
          const Eigen::Vector3i c = centre + Eigen::Vector3i(x, y, z);
          if (box.contains(c)) {
            ASSERT_EQ(map.squared(c), ref.squared(c)) << c.transpose();
          }
        }
  EXPECT_EQ(map.squared({500, 500, 50}), 25u);
  // The blocks the boxes and their 5-cell shells touch, not the world's 125 * 125 * 13.
  EXPECT_LT(map.block_count(), 100u);
}

TEST(SparseMap, EmptyMapIsAtTheCapEverywhereAndCellsOutsideTheBoxAreIgnored) {
  const CellBox box{Eigen::Vector3i::Zero(), Eigen::Vector3i::Constant(9)};
  SparseMap map(box, 3);
  EXPECT_EQ(map.squared({4, 4, 4}), 9u);
  EXPECT_FALSE(map.add(Eigen::Vector3i(-1, 0, 0)));
  EXPECT_EQ(map.add(CellBox{Eigen::Vector3i::Constant(20), Eigen::Vector3i::Constant(30)}), 0u);
  map.update_clearance();
  EXPECT_EQ(map.block_count(), 0u);
  EXPECT_EQ(map.occupied_count(), 0u);
}

}  // namespace
}  // namespace slalom::scene
