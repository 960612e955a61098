#pragma once

#include "slalom/planning/space_query.hpp"
#include "slalom/scene/course.hpp"
#include "slalom/scene/sparse_map.hpp"
#include "slalom/scene/voxel_grid.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace slalom::scene {

struct EnvironmentSettings {
  double resolution = 1.0;      // metres per voxel
  double clearance_cap = 20.0;  // clearance() saturates here (and at 253 voxels)
};

// One occupied voxel as plain data for the renderer.
struct Voxel {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double size = 0.0;
};

struct SenseResult {
  bool changed = false;               // occupied voxels entered the map
  std::vector<std::size_t> obstacles;  // indices into Course::obstacles sensed by this call
};

// What the map of a course costs, for validation and benchmarks.
struct MapFootprint {
  std::size_t occupied_voxels = 0;
  std::size_t blocks = 0;        // 8^3 blocks allocated, over all layers
  std::size_t field_blocks = 0;  // of which hold a clearance field
  std::size_t bytes = 0;         // blocks, fields and hash tables
};

// An upper bound on what Environment(course, ..., settings) will allocate for the course's boxes and
// spheres, from their bounds alone (nothing is voxelised): each obstacle's box grown by the clearance cap,
// in 8^3 blocks, overlaps counted twice. Free space costs nothing, so a huge world with few obstacles is
// cheap (a world of at most 2^22 blocks adds its dense block index, <= 16 MB). Meshes and the `.bt` are
// not counted (their extent needs the file).
MapFootprint estimate_map_footprint(const Course& course, const EnvironmentSettings& settings = {});

// The aircraft's map of a course: sparse block maps (sparse_map.hpp) of the known obstacles and the
// course's `.bt` map, so memory and build time follow the obstacles, not the world's volume. Obstacles are
// at the course's resolution; a `.bt` finer than it keeps its own resolution in a layer of its own, in the
// map's frame (placed by OctomapRef::translate and yaw_deg), with a coarse cover of it in a third layer so
// clearance stays exact-to-a-voxel beyond the fine layer's small cap. The OctoMap tree (what we read and
// write) is built on demand, in one batch, for the reference queries; no planning query walks it.
// Unknown obstacles are voxelised up front and enter the map when sense() comes within range of them.
// Const methods are safe to call concurrently; sense() must not run concurrently with them.
class Environment final : public planning::SpaceQuery {
 public:
  // Relative mesh and map paths resolve against course_dir. Throws MeshImportError or OctomapLoadError
  // naming the file and the reason, std::invalid_argument for empty world bounds or a bad setting.
  Environment(const Course& course, const std::filesystem::path& course_dir, const EnvironmentSettings& settings = {});
  ~Environment() override;
  Environment(Environment&&) noexcept;
  Environment& operator=(Environment&&) noexcept;

  // Inside the world and in no occupied voxel.
  bool point_free(const Eigen::Vector3d& p) const override;
  // A lower bound on the distance from p to the nearest occupied voxel (as a cube) or world face, at most
  // sqrt(3) voxels of its layer under the true value, capped at min(max_distance, clearance_cap()).
  double clearance(const Eigen::Vector3d& p, double max_distance) const override;
  // margin <= 0: every voxel the segment passes through is free (exact voxel walk). margin > 0: sphere
  // tracing on clearance(); conservative, and false whenever margin >= clearance_cap().
  bool segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const override;

  // Inserts every not yet sensed unknown obstacle any part of which is within `range` of `position`.
  // Touches only the blocks within the clearance cap of what it adds.
  SenseResult sense(const Eigen::Vector3d& position, double range);
  // Unknown obstacles not yet in the map (indices into Course::obstacles).
  std::vector<std::size_t> unsensed() const;

  // The occupied voxels: those the map was built with first, then those sense() added in the order they
  // entered, so voxels(n) returns those after the first n and a renderer that remembers voxel_count()
  // redraws incrementally.
  std::size_t voxel_count() const;
  std::vector<Voxel> voxels(std::size_t first = 0) const;

  // The OctoMap reference path: search() in the tree (at resolution(); a finer `.bt` is in it as the
  // course-resolution voxels covering it). Built on the first call, updated with what sense() added since.
  bool octree_occupied(const Eigen::Vector3d& p) const;
  std::size_t octree_leaf_count() const;
  std::size_t octree_occupied_leaf_count() const;

  double resolution() const { return settings_.resolution; }
  // The `.bt`'s own resolution where it is finer than resolution(), else resolution().
  double finest_resolution() const;
  double clearance_cap() const { return cap_; }
  const WorldBounds& world() const { return world_; }
  MapFootprint footprint() const;
  // Things the user should know that did not stop the build, e.g. a `.bt` clipped to the world.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Octree;
  struct FineMap;
  struct Pending {
    std::size_t obstacle = 0;
    ObstacleShape shape;
    std::vector<Eigen::Vector3i> cells;
    bool sensed = false;
  };

  bool walk_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  Octree& synced_octree() const;  // built or brought up to date with sense()

  EnvironmentSettings settings_;
  WorldBounds world_;
  double cap_ = 0.0;
  SparseMap map_;
  std::unique_ptr<FineMap> fine_;
  std::size_t built_voxels_ = 0;
  std::vector<Eigen::Vector3i> sensed_cells_;
  std::unique_ptr<Octree> octree_;
  std::vector<Pending> pending_;
  std::vector<std::string> warnings_;
};

}  // namespace slalom::scene
