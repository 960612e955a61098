#include "slalom/scene/course_validation.hpp"

#include "slalom/scene/shape_geometry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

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

  // Written as !(v > 0) so that NaN fails too.
  void positive(const std::string& field, double v, std::optional<ItemRef> item = std::nullopt) {
    if (!(v > 0.0)) error(field, format_number(v) + " must be greater than 0", item);
  }
  void non_negative(const std::string& field, double v) {
    if (!(v >= 0.0)) error(field, format_number(v) + " must not be negative");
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
    if (o.known != known) continue;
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

std::vector<Problem> validate(const Course& c) {
  std::vector<Problem> problems;
  Checker check(problems);

  check.min_below_max("world", c.world.min, c.world.max, std::nullopt);

  const AircraftSpec& a = c.aircraft;
  if (a.model != "point-mass" && a.model != "f16")
    check.error("aircraft.model", "\"" + a.model + "\" is not a known model (\"point-mass\" or \"f16\")");
  check.positive("aircraft.speed", a.speed);
  check.positive("aircraft.min_turn_radius", a.min_turn_radius);
  check.positive("aircraft.min_vertical_turn_radius", a.min_vertical_turn_radius);
  if (!(a.max_climb_deg > 0.0 && a.max_climb_deg < 90.0))
    check.error("aircraft.max_climb_deg", format_number(a.max_climb_deg) + " must be between 0 and 90 (exclusive)");
  check.non_negative("aircraft.sensor_range", a.sensor_range);
  if (!(c.align_tolerance_deg > 0.0 && c.align_tolerance_deg <= 90.0))
    check.error("align_tolerance_deg", format_number(c.align_tolerance_deg) + " must be greater than 0 and at most 90");

  if (const auto& n = c.expect.max_replans; n && !(*n >= 0.0 && *n == std::floor(*n)))
    check.error("expect.max_replans", format_number(*n) + " must be a whole number, 0 or more");
  if (const auto& t = c.expect.max_flight_time_s) check.positive("expect.max_flight_time_s", *t);

  const ItemRef start_ref{ItemRef::Kind::start, 0};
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
    check.positive(f + ".radius", g.radius, ref);
    check_point(check, c, f + ".position", g.position, "gate", ref);
    if (!(std::abs(g.pitch_deg) <= 90.0))
      check.error(f + ".pitch_deg", format_number(g.pitch_deg) + " must be between -90 and 90", ref);
    else if (std::abs(g.pitch_deg) > a.max_climb_deg + c.align_tolerance_deg)
      check.warning(f + ".pitch_deg", format_number(g.pitch_deg) + " is steeper than max_climb_deg " +
                                          format_number(a.max_climb_deg) + " plus align_tolerance_deg " +
                                          format_number(c.align_tolerance_deg) + ": the gate cannot be passed aligned",
                    ref);
  }

  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    const ItemRef ref{ItemRef::Kind::obstacle, static_cast<int>(i)};
    const ObstacleShape& shape = c.obstacles[i].shape;
    if (const auto* box = std::get_if<BoxShape>(&shape)) {
      check.min_below_max(f, box->min, box->max, ref);
    } else if (const auto* sphere = std::get_if<SphereShape>(&shape)) {
      check.positive(f + ".radius", sphere->radius, ref);
    } else if (const auto* mesh = std::get_if<MeshShape>(&shape)) {
      if (mesh->file.empty()) check.error(f + ".file", "a mesh needs a file", ref);
      check.positive(f + ".scale", mesh->scale, ref);
    }
  }

  if (c.octomap && c.octomap->file.empty()) check.error("octomap.file", "the octomap entry needs a file");
  if (c.home) {
    if (!(std::abs(c.home->lat) <= 90.0)) check.error("home.lat", format_number(c.home->lat) + " must be between -90 and 90");
    if (!(std::abs(c.home->lon) <= 180.0)) check.error("home.lon", format_number(c.home->lon) + " must be between -180 and 180");
    if (!std::isfinite(c.home->alt)) check.error("home.alt", "must be a finite number");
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
