#include "slalom/scene/course_checks.hpp"
#include "slalom/planning/angle_constants.hpp"

#include "slalom/scene/course_flight.hpp"

#include "slalom/planning/dubins.hpp"
#include "slalom/scene/shape_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

namespace slalom::scene {
namespace {

using planning::kDegToRad;

std::string fixed1(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

std::optional<double> distance_to(const Obstacle& obstacle, const Eigen::Vector3d& p) {
  if (const auto* box = std::get_if<BoxShape>(&obstacle.shape)) return distance(*box, p);
  if (const auto* sphere = std::get_if<SphereShape>(&obstacle.shape)) return distance(*sphere, p);
  return std::nullopt;
}

// How far a disc of radius r with unit normal n reaches along each axis from its centre.
Eigen::Vector3d disc_half_extent(const Eigen::Vector3d& n, double r) {
  return (r * (Eigen::Vector3d::Ones() - n.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt()).eval();
}

void check_hoop(const Course& c, std::size_t index, std::vector<Problem>& out) {
  const Gate& g = c.gates[index];
  const ItemRef ref{ItemRef::Kind::gate, static_cast<int>(index)};
  const std::string field = "gates[" + std::to_string(index) + "]";
  if (!c.world.contains(g.position)) return;  // validate() says so
  const Eigen::Vector3d reach = disc_half_extent(direction_from_deg(g.yaw_deg, g.pitch_deg), g.radius);
  if (!c.world.contains(g.position + reach) || !c.world.contains(g.position - reach)) {
    out.push_back({Problem::Severity::warning, field + ".radius",
                   "the hoop of gate " + g.id + " reaches outside the world", ref});
  }
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    if (c.obstacles[i].motion) continue;  // it moves on; the flight is checked against it in time
    const auto d = distance_to(c.obstacles[i], g.position);
    if (!d || *d == 0.0 || *d >= g.radius) continue;  // inside: validate() says so
    out.push_back({Problem::Severity::warning, field + ".radius",
                   "the hoop of gate " + g.id + " (radius " + fixed1(g.radius) + " m) is only " + fixed1(*d) +
                       " m from " + (c.obstacles[i].known ? "known" : "unknown") + " obstacle obstacles[" +
                       std::to_string(i) + "]",
                   ref});
  }
}

// Leaving `from` along its heading, the aircraft must arrive at gate `to` along the gate's heading,
// climbing no steeper than mu_max on the way.
void check_leg(const Course& c, const planning::AircraftLimits& limits, const std::string& from_name,
               const Eigen::Vector3d& from, double from_yaw_deg, std::size_t to, std::vector<Problem>& out) {
  const Gate& g = c.gates[to];
  const double r = limits.min_turn_radius;
  const double path = planning::dubins_length({from.x(), from.y(), from_yaw_deg * kDegToRad},
                                              {g.position.x(), g.position.y(), g.yaw_deg * kDegToRad}, r);
  const double climb = std::abs(g.position.z() - from.z());
  const double max_climb = path * std::tan(limits.max_climb);
  if (!(climb > max_climb)) return;
  out.push_back({Problem::Severity::warning, "gates[" + std::to_string(to) + "].position",
                 from_name + " -> gate " + g.id + ": too close to be flown directly: " + fixed1(climb) +
                     " m of height change, but the shortest path (Dubins distance " + fixed1(path) +
                     " m with turn radius " + fixed1(r) + " m) allows " + fixed1(max_climb) +
                     " m at the maximum climb; the aircraft must circle to make up the height",
                 ItemRef{ItemRef::Kind::gate, static_cast<int>(to)}});
}

// validate() checks gate pitch against the block's max_climb_deg; the F-16 flies its own, measured one.
void check_measured_pitch(const Course& c, const planning::AircraftLimits& limits, std::size_t i,
                          std::vector<Problem>& out) {
  const Gate& g = c.gates[i];
  const double max_pitch_deg = limits.max_climb / kDegToRad + c.align_tolerance_deg;
  if (c.aircraft.model != "f16" || !(std::abs(g.pitch_deg) > max_pitch_deg)) return;
  out.push_back({Problem::Severity::warning, "gates[" + std::to_string(i) + "].pitch_deg",
                 fixed1(g.pitch_deg) + " is steeper than the F-16's measured climb limit " +
                     fixed1(limits.max_climb / kDegToRad) + " plus align_tolerance_deg " +
                     fixed1(c.align_tolerance_deg) + ": the gate cannot be passed aligned",
                 ItemRef{ItemRef::Kind::gate, static_cast<int>(i)}});
}

}  // namespace

std::vector<Problem> check_flyability(const Course& c) {
  std::vector<Problem> out;
  const planning::AircraftLimits limits = flown_limits(c.aircraft.model, c.aircraft);
  std::string from_name = "start";
  Eigen::Vector3d from = c.start.position;
  double from_yaw_deg = c.start.yaw_deg;
  for (std::size_t i = 0; i < c.gates.size(); ++i) {
    check_hoop(c, i, out);
    check_measured_pitch(c, limits, i, out);
    check_leg(c, limits, from_name, from, from_yaw_deg, i, out);
    from_name = "gate " + c.gates[i].id;
    from = c.gates[i].position;
    from_yaw_deg = c.gates[i].yaw_deg;
  }
  return out;
}

std::vector<Problem> live_problems(const Course& course) {
  auto problems = validate(course);
  const auto more = check_flyability(course);
  problems.insert(problems.end(), more.begin(), more.end());
  return problems;
}

}  // namespace slalom::scene
