// Drawing a `.bt` map as octovis does: its occupied leaves, without a voxel grid (issue 16, defect 2).
#include "slalom/scene/octomap_io.hpp"
#include "slalom/scene/octomap_leaves.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace slalom::scene {
namespace {

const std::filesystem::path kGeb079 = std::filesystem::path(SLALOM_SOURCE_DIR) / "assets/maps/geb079.bt";

TEST(OctomapLeaves, AreTheMapsOccupiedLeavesAtTheirOwnSizes) {
  const OctomapSummary summary = load_octomap_summary(kGeb079);
  const OctomapLeaves leaves = load_occupied_leaves(kGeb079, 10'000'000);
  EXPECT_EQ(leaves.depth, 16);
  ASSERT_EQ(leaves.occupied.size(), summary.occupied_leaves);
  for (const OctomapLeaf& leaf : leaves.occupied) {
    // A leaf is the resolution times a power of two (pruned leaves are larger), inside the map's bounds.
    const double k = std::log2(leaf.size / summary.resolution);
    EXPECT_NEAR(k, std::round(k), 1e-6);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(leaf.centre[i], summary.min[i] - 1e-6);
      EXPECT_LE(leaf.centre[i], summary.max[i] + 1e-6);
    }
  }
}

TEST(OctomapLeaves, TooManyLeavesAreDrawnAtACoarserDepth) {
  const std::size_t all = load_occupied_leaves(kGeb079, 10'000'000).occupied.size();
  const OctomapLeaves coarse = load_occupied_leaves(kGeb079, all / 4);
  EXPECT_LT(coarse.depth, 16);
  EXPECT_LE(coarse.occupied.size(), all / 4);
  EXPECT_GT(coarse.occupied.size(), 0u);
}

TEST(OctomapLeaves, AMissingFileNamesTheFile) {
  try {
    load_occupied_leaves("/nonexistent/site.bt", 100);
    FAIL() << "no error";
  } catch (const OctomapLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("site.bt"), std::string::npos);
  }
}

}  // namespace
}  // namespace slalom::scene
