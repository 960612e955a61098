#include "slalom/scene/course_validation.hpp"

#include "course_fields.hpp"
#include "slalom/scene/environment.hpp"
#include "slalom/scene/shape_geometry.hpp"

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/lattice_geometry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <type_traits>
#include <variant>

namespace slalom::scene {

namespace {

constexpr const char* kAxis = "xyz";

class Checker {
 public:
  explicit Checker(std::vector<Problem>& out) : out_(out) {}

  void error(std::string field, std::string message, std::optional<ItemRef> item = std::nullopt) {
    out_.push_back({Problem::Severity::error, std::move(field), std::move(message), item});
  }
  void warning(std::string field, std::string message, std::optional<ItemRef> item = std::nullopt) {
    out_.push_back({Problem::Severity::warning, std::move(field), std::move(message), item});
  }

  // Written so that NaN fails too.
  void in_limit(const std::string& field, double v, const fields::Limit& limit, std::optional<ItemRef> item) {
    const bool above_min = limit.min_exclusive ? v > limit.min : v >= limit.min;
    if (above_min && v <= limit.max) return;
    const std::string lo = format_number(limit.min), hi = format_number(limit.max);
    std::string why;
    if (limit.max < fields::kMaxCoordinate)
      why = limit.min_exclusive ? "must be greater than " + lo + " and at most " + hi : "must be between " + lo + " and " + hi;
    else if (above_min)
      why = "must be at most " + hi;
    else
      why = limit.min_exclusive ? "must be greater than " + lo : limit.min == 0.0 ? "must not be negative" : "must be at least " + lo;
    error(field, format_number(v) + " " + why, item);
  }

  // Names, ids and file names: short, and free of control characters (NUL, newlines) that no export
  // format can carry.
  void text(const std::string& field, const std::string& s, std::optional<ItemRef> item) {
    if (s.size() > fields::kMaxTextBytes) {
      error(field, "is " + std::to_string(s.size()) + " bytes long, more than " + std::to_string(fields::kMaxTextBytes), item);
      return;
    }
    for (const char ch : s) {
      const auto u = static_cast<unsigned char>(ch);
      if (u < 0x20 || u == 0x7f) {
        char code[8];
        std::snprintf(code, sizeof code, "U+%04X", u);
        error(field, std::string("contains the control character ") + code, item);
        return;
      }
    }
  }

  // The static limits of every field in `table` (course_fields.hpp).
  template <class T, std::size_t N>
  void limits(const std::string& path, const std::array<fields::Field<T>, N>& table, const T& value,
              std::optional<ItemRef> item = std::nullopt) {
    for (const fields::Field<T>& f : table) {
      const std::string field = path.empty() ? std::string(f.name) : path + "." + std::string(f.name);
      std::visit(
          [&](auto member) {
            using V = std::remove_cvref_t<decltype(value.*member)>;
            if constexpr (std::is_same_v<V, double>) in_limit(field, value.*member, f.limit, item);
            else if constexpr (std::is_same_v<V, std::string>) text(field, value.*member, item);
            else if constexpr (std::is_same_v<V, Eigen::Vector3d>)
              for (int i = 0; i < 3; ++i) in_limit(field + "[" + std::to_string(i) + "]", (value.*member)[i], f.limit, item);
          },
          f.member);
    }
  }

  void min_below_max(const std::string& prefix, const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                     std::optional<ItemRef> item) {
    for (int i = 0; i < 3; ++i) {
      if (!(min[i] < max[i])) {
        error(prefix + ".max", std::string("max ") + kAxis[i] + " " + format_number(max[i]) +
                                   " must be greater than min " + kAxis[i] + " " + format_number(min[i]),
              item);
        return;
      }
    }
  }

 private:
  std::vector<Problem>& out_;
};

// Why p is not inside the world, naming the first violated bound; empty when it is inside.
std::string outside_world(const WorldBounds& world, const Eigen::Vector3d& p) {
  for (int i = 0; i < 3; ++i) {
    if (!(p[i] >= world.min[i]))
      return format_point(p) + " is outside the world (min " + kAxis[i] + " " + format_number(world.min[i]) + ")";
    if (!(p[i] <= world.max[i]))
      return format_point(p) + " is outside the world (max " + kAxis[i] + " " + format_number(world.max[i]) + ")";
  }
  return {};
}

// Index of the first box or sphere obstacle with the given knownness containing p.
std::optional<std::size_t> obstacle_containing(const Course& course, const Eigen::Vector3d& p, bool known) {
  for (std::size_t i = 0; i < course.obstacles.size(); ++i) {
    const Obstacle& o = course.obstacles[i];
    if (o.known != known || o.motion) continue;  // a moving obstacle passes; the flight checks it in time
    const bool inside = std::visit(
        [&](const auto& shape) {
          if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, MeshShape>) return false;
          else return contains(shape, p);
        },
        o.shape);
    if (inside) return i;
  }
  return std::nullopt;
}

void check_point(Checker& check, const Course& course, const std::string& field, const Eigen::Vector3d& p,
                 const std::string& what, ItemRef item) {
  if (const std::string why = outside_world(course.world, p); !why.empty()) {
    check.error(field, why, item);
    return;
  }
  if (const auto i = obstacle_containing(course, p, true))
    check.error(field, format_point(p) + " is inside known obstacle obstacles[" + std::to_string(*i) + "]", item);
  else if (const auto j = obstacle_containing(course, p, false))
    check.warning(field, format_point(p) + " is inside unknown obstacle obstacles[" + std::to_string(*j) +
                             "]: the " + what + " cannot be flown through",
                  item);
}

}  // namespace

namespace {

// What the map and the lattice can hold (estimate_map_cost). The map is sparse (sparse_map.hpp): its memory
// follows the known obstacles' blocks, bounded by estimate_map_footprint; unknown obstacles are voxelised up
// front into lists, about 100 bytes and a microsecond a voxel; the lattice keeps 8 bytes per cell and
// indexes each axis in 16 bits.
constexpr double kMaxMapBytes = 8.0 * (1ull << 30);
constexpr double kMaxUnknownVoxels = 2e7;
constexpr double kMaxLatticeCells = 2e7;
constexpr double kMaxLatticeAxisCells = 65535;

// Cells of a box clipped to the world, at resolution r; 0 when they do not meet.
double clipped_cells(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const WorldBounds& world, double r) {
  double cells = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double a = std::max(lo[i], world.min[i]), b = std::min(hi[i], world.max[i]);
    if (!(b >= a)) return 0.0;
    cells *= std::floor(b / r) - std::floor(a / r) + 1.0;
  }
  return cells;
}

std::string cells_text(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, n < 1e7 ? "%.0f" : "%.3g", n);
  return buf;
}

}  // namespace

MapCost estimate_map_cost(const Course& c, const PlanScale& scale) {
  MapCost cost;
  const double r = scale.resolution;
  cost.map_bytes = static_cast<double>(estimate_map_footprint(c, {.resolution = r}).bytes);
  cost.obstacle_voxels.reserve(c.obstacles.size());
  for (const Obstacle& o : c.obstacles) {
    double cells = 0.0;
    if (o.known || o.motion) {
      // In the map's blocks (counted by map_bytes), or not in the map at all.
    } else if (const auto* box = std::get_if<BoxShape>(&o.shape)) {
      cells = clipped_cells(box->min, box->max, c.world, r);
    } else if (const auto* sphere = std::get_if<SphereShape>(&o.shape)) {
      const Eigen::Vector3d half = Eigen::Vector3d::Constant(sphere->radius);
      cells = clipped_cells(sphere->center - half, sphere->center + half, c.world, r);
    }
    cost.obstacle_voxels.push_back(cells);
  }
  const planning::AircraftLimits limits{.speed = c.aircraft.speed,
                                        .min_turn_radius = c.aircraft.min_turn_radius,
                                        .min_vertical_turn_radius = c.aircraft.min_vertical_turn_radius,
                                        .max_climb = c.aircraft.max_climb_deg * std::numbers::pi / 180.0};
  cost.lattice_cell = planning::lattice_cell_size(limits, scale.policy);
  cost.lattice_counts = ((c.world.max - c.world.min).array() / cost.lattice_cell.array()).floor().max(1.0);
  return cost;
}

std::vector<Problem> check_map_cost(const Course& c, const PlanScale& scale) {
  std::vector<Problem> problems;
  Checker check(problems);
  const MapCost cost = estimate_map_cost(c, scale);
  const std::string at = " at the map resolution of " + format_number(scale.resolution) + " m";
  if (!(cost.map_bytes <= kMaxMapBytes))
    check.error("obstacles", "the map of the known obstacles would take about " + cells_text(cost.map_bytes / 1e6) +
                                 " MB" + at + ", more than the " + cells_text(kMaxMapBytes / 1e6) + " MB it may use");
  double total = 0.0;
  for (std::size_t i = 0; i < cost.obstacle_voxels.size(); ++i) {
    total += cost.obstacle_voxels[i];
    if (!(total <= kMaxUnknownVoxels)) {
      check.error("obstacles[" + std::to_string(i) + "]",
                  "covers " + cells_text(cost.obstacle_voxels[i]) + " voxels" + at + ": the unknown obstacles together may cover at most " +
                      cells_text(kMaxUnknownVoxels) + " (" + cells_text(total) + " so far)",
                  ItemRef{ItemRef::Kind::obstacle, static_cast<int>(i)});
      break;
    }
  }
  const Eigen::Vector3d& n = cost.lattice_counts;
  const double lattice = n.prod();
  if (!(lattice <= kMaxLatticeCells) || !(n.maxCoeff() <= kMaxLatticeAxisCells)) {
    // Horizontal cells follow the turn radius, vertical ones the climb angle (or the vertical radius).
    const bool horizontal = !(std::max(n.x(), n.y()) <= kMaxLatticeAxisCells) || n.x() * n.y() > n.z() * n.z();
    const std::string field = horizontal ? "aircraft.min_turn_radius"
                              : scale.policy == planning::VerticalPolicy::looping ? "aircraft.min_vertical_turn_radius"
                                                                                   : "aircraft.max_climb_deg";
    check.error(field, "the planner's lattice would be " + cells_text(n.x()) + " x " + cells_text(n.y()) + " x " +
                           cells_text(n.z()) + " cells of " + format_number(cost.lattice_cell.x()) + " x " +
                           format_number(cost.lattice_cell.y()) + " x " + format_number(cost.lattice_cell.z()) +
                           " m, more than the " + cells_text(kMaxLatticeCells) + " (and " +
                           cells_text(kMaxLatticeAxisCells) + " per axis) it can search");
  }
  return problems;
}

std::vector<Problem> validate(const Course& c) {
  std::vector<Problem> problems;
  Checker check(problems);

  // Static limits first: the checks below compare fields with each other and assume sane magnitudes.
  check.limits("", fields::kCourse, c);
  check.limits("world", fields::kWorld, c.world);
  check.limits("aircraft", fields::kAircraft, c.aircraft);
  const ItemRef start_ref{ItemRef::Kind::start, 0};
  check.limits("start", fields::kStart, c.start, start_ref);
  for (std::size_t i = 0; i < c.gates.size(); ++i)
    check.limits("gates[" + std::to_string(i) + "]", fields::kGate, c.gates[i], ItemRef{ItemRef::Kind::gate, static_cast<int>(i)});
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    const ItemRef ref{ItemRef::Kind::obstacle, static_cast<int>(i)};
    std::visit(
        [&](const auto& shape) {
          using S = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<S, BoxShape>) check.limits(f, fields::kBox, shape, ref);
          else if constexpr (std::is_same_v<S, SphereShape>) check.limits(f, fields::kSphere, shape, ref);
          else check.limits(f, fields::kMesh, shape, ref);
        },
        c.obstacles[i].shape);
    if (const auto& m = c.obstacles[i].motion) {
      check.limits(f + ".motion", fields::kMotion, *m, ref);
      for (std::size_t k = 0; k < m->waypoints.size(); ++k)
        for (int a = 0; a < 3; ++a)
          check.in_limit(f + ".motion.waypoints[" + std::to_string(k) + "][" + std::to_string(a) + "]", m->waypoints[k][a],
                         fields::Limit{}, ref);
    }
  }
  if (c.octomap) check.limits("octomap", fields::kOctomap, *c.octomap);
  if (c.home) check.limits("home", fields::kHome, *c.home);
  if (c.gates.size() > fields::kMaxGates)
    check.error("gates", std::to_string(c.gates.size()) + " gates, more than the " + std::to_string(fields::kMaxGates) + " a course may have");
  if (c.obstacles.size() > fields::kMaxObstacles)
    check.error("obstacles", std::to_string(c.obstacles.size()) + " obstacles, more than the " +
                                 std::to_string(fields::kMaxObstacles) + " a course may have");
  const bool sane = !has_errors(problems);

  check.min_below_max("world", c.world.min, c.world.max, std::nullopt);
  const Eigen::Vector3d extent = c.world.max - c.world.min;

  const AircraftSpec& a = c.aircraft;
  if (a.model != "point-mass" && a.model != "f16")
    check.error("aircraft.model", "\"" + a.model + "\" is not a known model (\"point-mass\" or \"f16\")");
  // A full turning circle must fit in the world, or the lattice has no room to turn.
  const double half_width = 0.5 * std::min(extent.x(), extent.y());
  if (sane && a.min_turn_radius > half_width)
    check.error("aircraft.min_turn_radius", format_number(a.min_turn_radius) + " m is more than half the world's width (" +
                                                format_number(half_width) + " m): no turn fits");
  if (sane && a.min_vertical_turn_radius > 0.5 * extent.z())
    check.error("aircraft.min_vertical_turn_radius", format_number(a.min_vertical_turn_radius) +
                                                         " m is more than half the world's height (" +
                                                         format_number(0.5 * extent.z()) + " m): no pull-up fits");
  const double diagonal = extent.norm();
  if (sane && a.sensor_range > diagonal)
    check.error("aircraft.sensor_range", format_number(a.sensor_range) + " m is more than the world's diagonal (" +
                                             format_number(diagonal) + " m)");

  if (const auto& n = c.expect.max_replans; n && !(*n >= 0.0 && *n == std::floor(*n)))
    check.error("expect.max_replans", format_number(*n) + " must be a whole number, 0 or more");
  if (const auto& t = c.expect.max_flight_time_s; t && !(*t > 0.0))
    check.error("expect.max_flight_time_s", format_number(*t) + " must be greater than 0");

  check_point(check, c, "start.position", c.start.position, "start", start_ref);
  if (!(std::abs(c.start.pitch_deg) <= a.max_climb_deg))
    check.error("start.pitch_deg", format_number(c.start.pitch_deg) + " is steeper than aircraft.max_climb_deg " +
                                       format_number(a.max_climb_deg),
                start_ref);

  if (c.gates.empty()) check.error("gates", "the course needs at least one gate");
  std::map<std::string, std::size_t, std::less<>> first_with_id;
  for (std::size_t i = 0; i < c.gates.size(); ++i) {
    const Gate& g = c.gates[i];
    const std::string f = "gates[" + std::to_string(i) + "]";
    const ItemRef ref{ItemRef::Kind::gate, static_cast<int>(i)};
    if (g.id.empty()) check.error(f + ".id", "a gate needs a non-empty id", ref);
    else if (const auto [it, fresh] = first_with_id.emplace(g.id, i); !fresh)
      check.error(f + ".id", "\"" + g.id + "\" is already the id of gates[" + std::to_string(it->second) + "]", ref);
    check_point(check, c, f + ".position", g.position, "gate", ref);
    if (std::abs(g.pitch_deg) > a.max_climb_deg + c.align_tolerance_deg)
      check.warning(f + ".pitch_deg", format_number(g.pitch_deg) + " is steeper than max_climb_deg " +
                                          format_number(a.max_climb_deg) + " plus align_tolerance_deg " +
                                          format_number(c.align_tolerance_deg) + ": the gate cannot be passed aligned",
                    ref);
  }

  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    const ItemRef ref{ItemRef::Kind::obstacle, static_cast<int>(i)};
    const ObstacleShape& shape = c.obstacles[i].shape;
    if (const auto* box = std::get_if<BoxShape>(&shape)) check.min_below_max(f, box->min, box->max, ref);
    else if (const auto* mesh = std::get_if<MeshShape>(&shape); mesh && mesh->file.empty())
      check.error(f + ".file", "a mesh needs a file", ref);
    if (const auto& m = c.obstacles[i].motion) {
      if (std::holds_alternative<MeshShape>(shape)) check.error(f + ".motion", "only a box or a sphere can move, not a mesh", ref);
      if (m->waypoints.empty()) check.error(f + ".motion.waypoints", "a motion needs at least one waypoint", ref);
      for (std::size_t k = 0; k < m->waypoints.size(); ++k)
        if (const std::string why = outside_world(c.world, m->waypoints[k]); !why.empty())
          check.error(f + ".motion.waypoints[" + std::to_string(k) + "]", why, ref);
    }
  }

  if (c.octomap && c.octomap->file.empty()) check.error("octomap.file", "the octomap entry needs a file");
  // The size estimate means something only for a course whose numbers are each in range.
  if (!has_errors(problems)) {
    const std::vector<Problem> cost = check_map_cost(c);
    problems.insert(problems.end(), cost.begin(), cost.end());
  }
  return problems;
}

bool has_errors(const std::vector<Problem>& problems) {
  return std::any_of(problems.begin(), problems.end(), [](const Problem& p) { return p.severity == Problem::Severity::error; });
}

std::string format_problem(const Problem& problem, std::string_view source) {
  std::string out(source);
  if (!problem.field.empty()) out += ": " + problem.field;
  out += ": ";
  if (problem.severity == Problem::Severity::warning) out += "warning: ";
  return out + problem.message;
}

std::string format_number(double value) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

std::string format_point(const Eigen::Vector3d& p) {
  return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ", " + format_number(p.z()) + ")";
}

}  // namespace slalom::scene
