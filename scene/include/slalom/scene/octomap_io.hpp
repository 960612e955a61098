#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <stdexcept>
#include <string>

namespace slalom::scene {

// A `.bt` map that cannot be used: the message names the file and the reason.
class OctomapLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a `.bt` file holds, without OctoMap types.
struct OctomapSummary {
  double resolution = 0.0;
  std::size_t leaves = 0;
  std::size_t occupied_leaves = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // bounds of the stored nodes
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

// Reads an OctoMap binary tree (`.bt`); `name` is what messages call the stream. Throws OctomapLoadError
// when the data is not a `.bt` map, is truncated, or holds no node.
OctomapSummary read_octomap_summary(std::istream& in, const std::string& name);
OctomapSummary load_octomap_summary(const std::filesystem::path& file, std::uint64_t max_bytes = std::uint64_t{2} << 30);

}  // namespace slalom::scene
