#pragma once

// The occupied leaves of a `.bt` map as cubes, for drawing it as OctoMap's octovis does (at the leaf size).
// Reading the tree needs no voxel grid, so a map finer than the environment's voxel budget is still shown.

#include <Eigen/Core>

#include <cstddef>
#include <filesystem>
#include <vector>

namespace slalom::scene {

struct OctomapLeaf {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double size = 0.0;  // side of the cube
};

struct OctomapLeaves {
  std::vector<OctomapLeaf> occupied;
  int depth = 0;  // the tree depth they were read at: 16 is the map's own leaves, less when they were too many
};

// The occupied leaves, read at the finest depth that gives at most `max_leaves` (coarser nodes stand for
// their children). Throws OctomapLoadError naming the file.
OctomapLeaves load_occupied_leaves(const std::filesystem::path& file, std::size_t max_leaves);

}  // namespace slalom::scene
