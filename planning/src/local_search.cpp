#include "slalom/planning/local_search.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slalom::planning {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// A coordinate relative to the start, in cells, offset into 16 bits (+-32768 cells: far beyond a
// local horizon) so three fit a key with the angle bins.
std::uint64_t cell(double value, double origin, double size) {
  const double c = std::floor((value - origin) / size) + 32768.0;
  return static_cast<std::uint64_t>(std::clamp(c, 0.0, 65535.0));
}
}  // namespace

std::uint64_t LocalProblem::key(const State& s) const {
  // The shot's end is a node of its own, never merged with a primitive's end in the same cell: pitch
  // bins fill the low byte up to 180 / pitch_bin_deg, never 0xff at sane bin sizes.
  if (s.shot != nullptr) return 0xffu;
  const Eigen::Vector3d& p = s.aircraft.position;
  const double yaw = s.aircraft.yaw - 2 * std::numbers::pi * std::floor(s.aircraft.yaw / (2 * std::numbers::pi));
  const auto yaw_bin = static_cast<std::uint64_t>(yaw / (settings_.yaw_bin_deg * kDeg)) & 0xffu;
  const auto pitch_bin =
      static_cast<std::uint64_t>(std::max(0.0, (s.aircraft.pitch + std::numbers::pi / 2) / (settings_.pitch_bin_deg * kDeg))) & 0xffu;
  return cell(p.x(), start_.position.x(), settings_.cell_size) << 48 |
         cell(p.y(), start_.position.y(), settings_.cell_size) << 32 |
         cell(p.z(), start_.position.z(), settings_.cell_size) << 16 | yaw_bin << 8 | pitch_bin;
}

bool LocalProblem::primitive_free(const PrimitivePlacement& place, const MotionPrimitive& m,
                                  const Eigen::Vector3d& from) const {
  Eigen::Vector3d previous = from;
  for (const Eigen::Vector3d& local : m.middle) {
    const Eigen::Vector3d p = place.point(local);
    if (!space_->segment_free(previous, p, settings_.margin)) return false;
    previous = p;
  }
  return space_->segment_free(previous, place.point(m.end.position), settings_.margin);
}

bool LocalProblem::clear_of_traffic(const PrimitivePlacement& place, const MotionPrimitive& m,
                                    const AircraftState& from) const {
  if (traffic_ == nullptr || traffic_->empty()) return true;
  // Most primitives are nowhere near any track: every point lies within the primitive's length of its
  // start (1 % for rounding), and over its duration a track's predicted centre moves along the segment
  // between its predictions at the two ends, with an uncertainty no larger than at the end. Only a
  // primitive that may come within the margin of one is checked point by point (about half of a local
  // search's time went to those checks among traffic).
  const double t_end = from.time + m.duration;
  const bool near = std::any_of(traffic_->tracks().begin(), traffic_->tracks().end(), [&](const TrafficTrack& track) {
    const Eigen::Vector3d a = track.predicted_at(from.time), ab = track.predicted_at(t_end) - a;
    const double f = ab.squaredNorm() > 0.0 ? std::clamp((from.position - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double gap = (from.position - (a + f * ab)).norm() - 1.01 * m.length - track.shape.bounding_radius() -
                       traffic_->uncertainty(track, t_end);
    return gap <= settings_.margin;
  });
  if (!near) return true;
  // The primitive flies at constant speed: a point's time follows its arc length along the chain.
  const Eigen::Vector3d end = place.point(m.end.position);
  double total = 0.0;
  Eigen::Vector3d previous = from.position;
  for (const Eigen::Vector3d& local : m.middle) {
    const Eigen::Vector3d p = place.point(local);
    total += (p - previous).norm();
    previous = p;
  }
  total += (end - previous).norm();
  const auto clear = [&](const Eigen::Vector3d& p, double arc) {
    const double t = from.time + (total > 0.0 ? m.duration * arc / total : m.duration);
    return traffic_->clearance(p, t) > settings_.margin;
  };
  double arc = 0.0;
  previous = from.position;
  for (const Eigen::Vector3d& local : m.middle) {
    const Eigen::Vector3d p = place.point(local);
    arc += (p - previous).norm();
    previous = p;
    if (!clear(p, arc)) return false;
  }
  return clear(end, total);
}

bool LocalProblem::shot_due(const State& s) const {
  if (model_ == nullptr || settings_.shot_interval <= 0 || shot_) return false;
  const std::uint64_t n = expansions_++;
  if (n % static_cast<std::uint64_t>(settings_.shot_interval) != 0) return false;
  const double h = heuristic(s);
  const bool first_wide = n >= settings_.wide_shots_after && n < settings_.wide_shots_after + settings_.shot_interval;
  if (shots_tried_ > 0 && !first_wide && h >= settings_.shot_progress * last_shot_h_) return false;
  last_shot_h_ = h;
  return true;
}

const AnalyticShot* LocalProblem::try_shot(const AircraftState& from) const {
  ++shots_tried_;
  AnalyticShotSettings shot_settings;
  shot_settings.wider_when_blocked = expansions_ > settings_.wide_shots_after;
  AnalyticShot shot = fly_analytic_shot(*model_, from, goal_, *space_, settings_.margin, shot_settings, traffic_);
  if (!shot.accepted()) return nullptr;
  if (traffic_ != nullptr && !traffic_->empty())
    for (const AircraftState& x : shot.flown)
      if (traffic_->clearance(x.position, x.time) <= settings_.margin) return nullptr;
  shot_ = std::move(shot);
  return &*shot_;
}

LocalProblem::LocalProblem(const PrimitiveTable& table, const SpaceQuery& space, const AircraftLimits& limits,
                           const LocalSearchSettings& settings, const AircraftState& start, const LocalGoal& goal,
                           const AircraftModel* model, const TrafficPrediction* traffic)
    : table_(&table), space_(&space), limits_(limits), settings_(settings), start_(start), goal_(goal), model_(model),
      traffic_(traffic) {
  // A point of a primitive is at most its arc length from the start; 1 % for rounding.
  double longest = 0.0;
  for (int r = 0; r < table.roll_bins().count(); ++r)
    for (int q = 0; q < table.pitch_bins().count(); ++q)
      for (const MotionPrimitive& m : table.entry(r, q)) longest = std::max(longest, m.length);
  reach_ = longest * 1.01 + settings.margin;
}

LocalPlanner::LocalPlanner(const PrimitiveTable& table, const SpaceQuery& space, const AircraftLimits& limits,
                           const LocalSearchSettings& settings)
    : table_(&table), space_(&space), limits_(limits), settings_(settings) {}

LocalPlanner::LocalPlanner(const PrimitiveTable& table, const SpaceQuery& space, const AircraftModel& model,
                           const LocalSearchSettings& settings)
    : table_(&table), space_(&space), limits_(model.limits()), settings_(settings), model_(&model) {}

void LocalPlanner::reset(const AircraftState& start, const LocalGoal& goal) {
  problem_ = std::make_unique<LocalProblem>(*table_, *space_, limits_, settings_, start, goal, model_, traffic_);
  search_.reset(*problem_, settings_.weights);
}

const AnalyticShot* LocalPlanner::goal_shot() const {
  if (search_.status() != SearchStatus::found) return nullptr;
  return search_.node(search_.goal_node()).state.shot;
}

std::vector<Eigen::Vector3d> LocalPlanner::primitive_points(std::uint32_t node) const {
  const Node& n = search_.node(node);
  if (n.state.shot != nullptr) return n.state.shot->points;
  if (n.parent == SearchEvent::kNoNode || n.state.primitive == nullptr) return {n.state.aircraft.position};
  const AircraftState& from = search_.node(n.parent).state.aircraft;
  std::vector<Eigen::Vector3d> out{from.position};
  for (const Eigen::Vector3d& p : world_points(*n.state.primitive, from)) out.push_back(p);
  return out;
}

std::vector<AircraftState> LocalPlanner::path() const {
  std::vector<AircraftState> out;
  for (const std::uint32_t i : search_.path()) out.push_back(search_.node(i).state.aircraft);
  return out;
}

std::vector<Eigen::Vector3d> LocalPlanner::path_points() const {
  std::vector<Eigen::Vector3d> out;
  for (const std::uint32_t i : search_.path()) {
    const auto pts = primitive_points(i);
    // Each primitive starts where the previous one ended: skip the repeated point.
    out.insert(out.end(), out.empty() ? pts.begin() : pts.begin() + 1, pts.end());
  }
  return out;
}

double LocalPlanner::path_length() const {
  double length = 0.0;
  for (const std::uint32_t i : search_.path()) {
    const LocalState& s = search_.node(i).state;
    if (s.primitive != nullptr) length += s.primitive->length;
    if (s.shot != nullptr) length += s.shot->flown_length();
  }
  return length;
}

}  // namespace slalom::planning
