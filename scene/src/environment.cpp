#include "slalom/scene/environment.hpp"
#include "slalom/planning/angle_constants.hpp"

#include "octree_io.hpp"
#include "slalom/scene/mesh_import.hpp"
#include "slalom/scene/octomap_io.hpp"
#include "slalom/scene/voxelize.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace slalom::scene {

namespace {

constexpr int kMaxCapCells = 255;
// The fine layer's own cap, in its voxels: beyond it the coarse cover bounds the distance. Small enough that
// one block's transform window stays a few MB at any resolution.
constexpr int kFineCapCells = 34;
const double kHalfDiagonal = 0.5 * std::sqrt(3.0);
using planning::kDegToRad;

double distance_to_cube(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
}

// Distance from p to the nearest part of an obstacle; meshes are measured on their voxels.
double distance_to(const ObstacleShape& shape, const std::vector<Eigen::Vector3i>& cells, double r,
                   const Eigen::Vector3d& p, double range) {
  if (const auto* box = std::get_if<BoxShape>(&shape)) return distance_to_cube(p, box->min, box->max);
  if (const auto* sphere = std::get_if<SphereShape>(&shape)) return std::max(0.0, (p - sphere->center).norm() - sphere->radius);
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max()), hi = -lo;
  for (const Eigen::Vector3i& c : cells) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const Eigen::Vector3d side = Eigen::Vector3d::Constant(r);
  if (cells.empty() || distance_to_cube(p, lo.cast<double>() * r, hi.cast<double>() * r + side) > range)
    return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& c : cells) best = std::min(best, distance_to_cube(p, c.cast<double>() * r, c.cast<double>() * r + side));
  return best;
}

std::filesystem::path resolve(const std::filesystem::path& dir, const std::string& file) {
  const std::filesystem::path path(file);
  return path.is_absolute() ? path : dir / path;
}

std::vector<Eigen::Vector3i> voxelize(const ObstacleShape& shape, const std::filesystem::path& dir, double r,
                                      const CellBox& clip) {
  if (const auto* box = std::get_if<BoxShape>(&shape)) return voxelize_box(*box, r, clip);
  if (const auto* sphere = std::get_if<SphereShape>(&shape)) return voxelize_sphere(*sphere, r, clip);
  const auto& mesh = std::get<MeshShape>(shape);
  const std::filesystem::path file = resolve(dir, mesh.file);
  std::vector<Eigen::Vector3i> cells = voxelize_mesh(placed(load_mesh(file), mesh), r, clip);
  if (cells.empty()) throw MeshImportError("mesh '" + file.string() + "': occupies no voxel inside the world");
  return cells;
}

// A lower bound on the distance from p to the occupied cubes of a layer whose cell holding p has the given
// squared centre distance: both the occupied cube and p lie within half a diagonal of their cell centres.
double bound_from(std::uint32_t squared, const Eigen::Vector3d& p, const Eigen::Vector3i& cell, double r) {
  if (squared == 0) return 0.0;
  return std::sqrt(static_cast<double>(squared)) * r - (p - cell_centre(cell, r)).norm() - kHalfDiagonal * r;
}

// Amanatides-Woo voxel traversal: false as soon as a cell the segment passes through is blocked.
template <class Blocked>
bool walk(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, Blocked&& blocked) {
  Eigen::Vector3i cell = cell_of(a, r);
  const Eigen::Vector3i last = cell_of(b, r);
  const Eigen::Vector3d d = b - a;
  Eigen::Vector3i step;
  Eigen::Vector3d t_max, t_delta;
  for (int i = 0; i < 3; ++i) {
    const double inf = std::numeric_limits<double>::infinity();
    step[i] = d[i] > 0 ? 1 : (d[i] < 0 ? -1 : 0);
    t_delta[i] = step[i] != 0 ? r / std::abs(d[i]) : inf;
    const double boundary = (cell[i] + (step[i] > 0 ? 1 : 0)) * r;
    t_max[i] = step[i] != 0 ? (boundary - a[i]) / d[i] : inf;
  }
  for (;;) {
    if (blocked(cell)) return false;
    if (cell == last) return true;
    int axis = 0;
    t_max.minCoeff(&axis);
    if (t_max[axis] > 1.0) return true;  // rounding: b's cell is reached
    cell[axis] += step[axis];
    t_max[axis] += t_delta[axis];
  }
}

}  // namespace

struct Environment::Octree {
  std::mutex mutex;
  std::unique_ptr<octomap::OcTree> tree;  // the `.bt` as read when it is at our resolution and not moved
  bool built = false;
  std::size_t sensed_in_tree = 0;
};

// A `.bt` finer than the course: its voxels in its own frame and resolution, and the course-resolution
// cells covering them in the world frame.
struct Environment::FineMap {
  double resolution = 0.0;
  Eigen::Matrix3d to_map = Eigen::Matrix3d::Identity();  // world to map rotation
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  SparseMap map;
  SparseMap cover;

  Eigen::Vector3d local(const Eigen::Vector3d& p) const { return to_map * (p - translate); }
  bool occupied(const Eigen::Vector3d& p) const {
    const Eigen::Vector3i c = cell_of(local(p), resolution);
    return map.box().contains(c) && map.occupied(c);
  }
  // A lower bound on the distance from p to the fine voxels: the better of the fine field and the cover's.
  double clearance(const Eigen::Vector3d& p, double r) const {
    const Eigen::Vector3i cc = cell_of(p, r);
    double best = bound_from(cover.squared(cc), p, cc, r);
    const Eigen::Vector3d q = local(p);
    const Eigen::Vector3i fc = cell_of(q, resolution);
    if (map.box().contains(fc)) best = std::max(best, bound_from(map.squared(fc), q, fc, resolution));
    return best;
  }
};

Environment::Environment(const Course& course, const std::filesystem::path& course_dir,
                         const EnvironmentSettings& settings)
    : settings_(settings), world_(course.world), octree_(std::make_unique<Octree>()) {
  const double r = settings.resolution;
  if (!(r > 0.0) || !(settings.clearance_cap > 0.0))
    throw std::invalid_argument("environment: resolution and clearance_cap must be positive");
  if ((world_.max.array() <= world_.min.array()).any()) throw std::invalid_argument("environment: world bounds are empty");
  // Two voxels of slack make the lower bound in clearance() reach the cap where the field saturates.
  const int cap_cells = std::min(kMaxCapCells, static_cast<int>(std::ceil(settings.clearance_cap / r)) + 2);
  cap_ = std::min(settings.clearance_cap, (cap_cells - 2) * r);
  const CellBox box{cell_of(world_.min, r), cell_of(world_.max, r)};
  map_ = SparseMap(box, cap_cells);

  if (course.octomap) {
    const OctomapRef& ref = *course.octomap;
    const std::filesystem::path file = resolve(course_dir, ref.file);
    std::unique_ptr<octomap::OcTree> tree = detail::load_octree(file);
    const double rm = tree->getResolution();
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(ref.yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d spread = rotation.cwiseAbs();  // a rotated cube's half extents from its own
    const bool fine = rm < r * (1.0 - 1e-9);
    if (fine) {
      fine_ = std::make_unique<FineMap>();
      fine_->resolution = rm;
      fine_->to_map = rotation.transpose();
      fine_->translate = ref.translate;
      double x0, y0, z0, x1, y1, z1;
      tree->getMetricMin(x0, y0, z0);
      tree->getMetricMax(x1, y1, z1);
      const int fine_cap = std::min(kFineCapCells, static_cast<int>(std::ceil(settings.clearance_cap / rm)) + 2);
      const CellBox bounds = cells_overlapping({x0, y0, z0}, {x1, y1, z1}, rm);
      fine_->map = SparseMap({bounds.min - Eigen::Vector3i::Constant(fine_cap), bounds.max + Eigen::Vector3i::Constant(fine_cap)},
                             fine_cap);
      fine_->cover = SparseMap(box, cap_cells);
    }
    std::size_t leaves = 0, outside = 0;
    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
      if (!tree->isNodeOccupied(*it)) continue;
      ++leaves;
      const Eigen::Vector3d centre(it.getX(), it.getY(), it.getZ());
      const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * it.getSize());
      const Eigen::Vector3d placed = rotation * centre + ref.translate;
      if (!world_.contains(placed)) {
        ++outside;
        continue;
      }
      const Eigen::Vector3d extent = spread * half;
      if (fine) {
        fine_->map.add(cells_overlapping(centre - half, centre + half, rm));
        fine_->cover.add(cells_overlapping(placed - extent, placed + extent, r));
      } else {
        map_.add(cells_overlapping(placed - extent, placed + extent, r));
      }
    }
    if (outside > 0)
      warnings_.push_back("map '" + file.string() + "': " + std::to_string(outside) + " of " + std::to_string(leaves) +
                          " occupied leaves lie outside the world and were clipped");
    // At the map's own resolution and place the map is the tree (its free space and pruning kept).
    if (!fine && std::abs(rm - r) <= 1e-9 * r && ref.translate.isZero() && ref.yaw_deg == 0.0) octree_->tree = std::move(tree);
  }

  for (std::size_t i = 0; i < course.obstacles.size(); ++i) {
    const Obstacle& o = course.obstacles[i];
    if (o.motion) continue;  // not in the map: the runtime senses and predicts it (moving_obstacle.hpp)
    if (const auto* b = std::get_if<BoxShape>(&o.shape); b != nullptr && o.known) {
      map_.add_solid(cells_overlapping(b->min, b->max, r));
      continue;
    }
    std::vector<Eigen::Vector3i> cells = voxelize(o.shape, course_dir, r, box);
    if (o.known)
      map_.add(cells);
    else
      pending_.push_back({i, o.shape, std::move(cells), false});
  }
  // One field update for the whole batch.
  map_.update_clearance();
  if (fine_) {
    fine_->map.update_clearance();
    fine_->cover.update_clearance();
  }
  built_voxels_ = voxel_count();
}

Environment::~Environment() = default;
Environment::Environment(Environment&&) noexcept = default;
Environment& Environment::operator=(Environment&&) noexcept = default;

bool Environment::point_free(const Eigen::Vector3d& p) const {
  return world_.contains(p) && !map_.occupied(cell_of(p, settings_.resolution)) && !(fine_ && fine_->occupied(p));
}

double Environment::clearance(const Eigen::Vector3d& p, double max_distance) const {
  if (!world_.contains(p)) return 0.0;
  const double r = settings_.resolution;
  const Eigen::Vector3i cell = cell_of(p, r);
  const std::uint32_t squared = map_.squared(cell);  // 0 in an occupied cell
  if (squared == 0) return 0.0;
  double obstacle = bound_from(squared, p, cell, r);
  if (fine_) obstacle = std::min(obstacle, fine_->clearance(p, r));
  const double boundary = std::min((p - world_.min).minCoeff(), (world_.max - p).minCoeff());
  return std::max(0.0, std::min({max_distance, cap_, boundary, obstacle}));
}

bool Environment::walk_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const SparseMap& map = map_;
  if (!walk(a, b, settings_.resolution, [&](const Eigen::Vector3i& c) { return !map.box().contains(c) || map.occupied(c); }))
    return false;
  if (!fine_) return true;
  const SparseMap& fine = fine_->map;
  const Eigen::Vector3d la = fine_->local(a), lb = fine_->local(b);
  const CellBox span{cell_of(la.cwiseMin(lb), fine_->resolution), cell_of(la.cwiseMax(lb), fine_->resolution)};
  if (span.intersected(fine.box()).empty()) return true;  // nowhere near the map: no fine voxel to meet
  return walk(la, lb, fine_->resolution,
              [&](const Eigen::Vector3i& c) { return fine.box().contains(c) && fine.occupied(c); });
}

bool Environment::segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const {
  if (!world_.contains(a) || !world_.contains(b)) return false;
  if (margin <= 0.0) return walk_free(a, b);
  if (margin >= cap_) return false;
  // Each clearance value proves a ball free: step by what it leaves beyond the margin.
  const double length = (b - a).norm();
  const Eigen::Vector3d dir = length > 0 ? Eigen::Vector3d((b - a) / length) : Eigen::Vector3d::Zero();
  for (double s = 0.0;;) {
    const double c = clearance(a + dir * std::min(s, length), cap_);
    if (c <= margin) return false;
    if (s >= length) return true;
    s += std::max(c - margin, 1e-3);
  }
}

SenseResult Environment::sense(const Eigen::Vector3d& position, double range) {
  SenseResult result;
  const std::size_t before = sensed_cells_.size();
  for (Pending& p : pending_) {
    if (p.sensed || distance_to(p.shape, p.cells, settings_.resolution, position, range) > range) continue;
    p.sensed = true;
    result.obstacles.push_back(p.obstacle);
    map_.add(p.cells, &sensed_cells_);
  }
  result.changed = sensed_cells_.size() > before;
  if (result.changed) map_.update_clearance();
  return result;
}

std::vector<std::size_t> Environment::unsensed() const {
  std::vector<std::size_t> out;
  for (const Pending& p : pending_)
    if (!p.sensed) out.push_back(p.obstacle);
  return out;
}

std::size_t Environment::voxel_count() const {
  return map_.occupied_count() + (fine_ ? fine_->map.occupied_count() : 0);
}

std::vector<Voxel> Environment::voxels(std::size_t first) const {
  std::vector<Voxel> out;
  std::size_t index = 0;
  const auto emit = [&](const Eigen::Vector3d& centre, double size) {
    if (index++ >= first) out.push_back({centre, size});
  };
  if (first < built_voxels_) {
    const double r = settings_.resolution;
    const auto key = [](const Eigen::Vector3i& c) {
      return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x()) & 0x1FFFFF) << 42) |
             (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y()) & 0x1FFFFF) << 21) |
             (static_cast<std::uint32_t>(c.z()) & 0x1FFFFF);
    };
    std::unordered_set<std::uint64_t> sensed;
    for (const Eigen::Vector3i& c : sensed_cells_) sensed.insert(key(c));
    map_.for_each_occupied([&](const Eigen::Vector3i& c) {
      if (sensed.empty() || !sensed.contains(key(c))) emit(cell_centre(c, r), r);
    });
    if (fine_) {
      const Eigen::Matrix3d to_world = fine_->to_map.transpose();
      fine_->map.for_each_occupied([&](const Eigen::Vector3i& c) {
        emit(to_world * cell_centre(c, fine_->resolution) + fine_->translate, fine_->resolution);
      });
    }
  }
  index = std::max(index, built_voxels_);
  for (const Eigen::Vector3i& c : sensed_cells_) emit(cell_centre(c, settings_.resolution), settings_.resolution);
  return out;
}

Environment::Octree& Environment::synced_octree() const {
  Octree& o = *octree_;
  std::lock_guard lock(o.mutex);
  const double r = settings_.resolution;
  const auto insert = [&](const Eigen::Vector3i& c) {
    const Eigen::Vector3d p = cell_centre(c, r);
    octomap::OcTreeKey key;
    if (!o.tree->coordToKeyChecked(p.x(), p.y(), p.z(), key)) return;
    const octomap::OcTreeNode* node = o.tree->search(key);
    if (node == nullptr || !o.tree->isNodeOccupied(node)) o.tree->setNodeValue(key, o.tree->getClampingThresMaxLog(), true);
  };
  if (!o.built) {
    if (!o.tree) o.tree = std::make_unique<octomap::OcTree>(r);
    map_.for_each_occupied(insert);
    if (fine_) fine_->cover.for_each_occupied(insert);
    o.sensed_in_tree = sensed_cells_.size();
    o.built = true;
    o.tree->updateInnerOccupancy();
  } else if (o.sensed_in_tree < sensed_cells_.size()) {
    for (std::size_t i = o.sensed_in_tree; i < sensed_cells_.size(); ++i) insert(sensed_cells_[i]);
    o.sensed_in_tree = sensed_cells_.size();
    o.tree->updateInnerOccupancy();
  }
  return o;
}

bool Environment::octree_occupied(const Eigen::Vector3d& p) const {
  const octomap::OcTree& tree = *synced_octree().tree;
  const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
  return node != nullptr && tree.isNodeOccupied(node);
}

std::size_t Environment::octree_leaf_count() const { return synced_octree().tree->getNumLeafNodes(); }

std::size_t Environment::octree_occupied_leaf_count() const {
  const octomap::OcTree& tree = *synced_octree().tree;
  std::size_t n = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it)) ++n;
  return n;
}

double Environment::finest_resolution() const { return fine_ ? fine_->resolution : settings_.resolution; }

MapFootprint estimate_map_footprint(const Course& course, const EnvironmentSettings& settings) {
  MapFootprint f;
  const double r = settings.resolution;
  if (!(r > 0.0) || !(settings.clearance_cap > 0.0)) return f;
  const double reach = std::min(settings.clearance_cap, kMaxCapCells * r) + 2 * r;
  const double block = SparseMap::kBlock * r;
  for (const Obstacle& o : course.obstacles) {
    if (o.motion) continue;
    Eigen::Vector3d lo, hi;
    if (const auto* b = std::get_if<BoxShape>(&o.shape)) {
      lo = b->min;
      hi = b->max;
    } else if (const auto* s = std::get_if<SphereShape>(&o.shape)) {
      lo = s->center.array() - s->radius;
      hi = s->center.array() + s->radius;
    } else {
      continue;
    }
    f.occupied_voxels += static_cast<std::size_t>(((hi - lo) / r).array().max(0.0).prod());
    lo = (lo.array() - reach).max(course.world.min.array());
    hi = (hi.array() + reach).min(course.world.max.array());
    if ((hi.array() < lo.array()).any()) continue;
    const Eigen::Vector3d blocks = ((hi - lo) / block).array().floor() + 2.0;
    const double n = blocks.prod();
    f.blocks += static_cast<std::size_t>(n);
    f.field_blocks += static_cast<std::size_t>(n);
  }
  f.bytes = f.blocks * SparseMap::bytes_per_block() + SparseMap::index_bytes({cell_of(course.world.min, r), cell_of(course.world.max, r)});
  return f;
}

MapFootprint Environment::footprint() const {
  MapFootprint f;
  const SparseMap* none = nullptr;
  for (const SparseMap* m : {&map_, fine_ ? &fine_->map : none, fine_ ? &fine_->cover : none}) {
    if (m == nullptr) continue;
    f.blocks += m->block_count();
    f.field_blocks += m->field_block_count();
    f.bytes += m->bytes();
  }
  f.occupied_voxels = voxel_count();
  return f;
}

}  // namespace slalom::scene
