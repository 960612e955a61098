#include "slalom/ui/debugger/local_search_recording.hpp"

#include "slalom/ui/debugger/trace_player_overlays.hpp"

#include "slalom/planning/angle_constants.hpp"
#include "slalom/planning/dubins_airplane.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace slalom::ui {

namespace {


planning::SearchTrace search_with_trace(planning::LocalPlanner& planner, const LocalSearchQuery& query, double& time_ms) {
  planning::SearchTrace trace;
  planner.set_trace(&trace);
  const auto t0 = std::chrono::steady_clock::now();
  planner.reset(query.start, query.goal);
  planner.run(planning::StopCondition::after_expansions(query.max_expansions));
  time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  planner.set_trace(nullptr);
  return trace;
}

void circle(Overlays& o, const Eigen::Vector3d& centre, double radius, int axis, const Eigen::Vector4f& rgba) {
  constexpr int kSides = 32;
  Polyline p{{}, rgba};
  for (int i = 0; i <= kSides; ++i) {
    const double a = planning::kTwoPi * i / kSides;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[(axis + 1) % 3] = std::cos(a);
    d[(axis + 2) % 3] = std::sin(a);
    p.points.push_back((centre + radius * d).cast<float>());
  }
  o.polylines.push_back(std::move(p));
}

}  // namespace

std::optional<LocalSearchQuery> course_local_query(const scene::Course& course, planning::LocalHeuristic heuristic) {
  if (course.gates.empty()) return std::nullopt;
  LocalSearchQuery q;
  q.start.position = course.start.position;
  q.start.yaw = course.start.yaw_deg * planning::kDegToRad;
  q.start.pitch = course.start.pitch_deg * planning::kDegToRad;
  q.start.speed = course.aircraft.speed;
  const scene::Gate& g = course.gates.front();
  q.goal.pose = {g.position, g.yaw_deg * planning::kDegToRad, g.pitch_deg * planning::kDegToRad};
  q.settings.heuristic = heuristic;
  return q;
}

LocalSearchRecording::LocalSearchRecording(const planning::PrimitiveTable& table, const planning::SpaceQuery& space,
                                           const planning::AircraftModel& model, const LocalSearchQuery& query)
    : LocalSearchRecording(table, space, &model, model.limits(), query) {}

LocalSearchRecording::LocalSearchRecording(const planning::PrimitiveTable& table, const planning::SpaceQuery& space,
                                           const planning::AircraftLimits& limits, const LocalSearchQuery& query)
    : LocalSearchRecording(table, space, nullptr, limits, query) {}

LocalSearchRecording::LocalSearchRecording(const planning::PrimitiveTable& table, const planning::SpaceQuery& space,
                                           const planning::AircraftModel* model, const planning::AircraftLimits& limits,
                                           const LocalSearchQuery& query)
    : planner_(model != nullptr ? planning::LocalPlanner(table, space, *model, query.settings)
                                : planning::LocalPlanner(table, space, limits, query.settings)),
      query_(query),
      player_(search_with_trace(planner_, query_, time_ms_)) {
  const auto nodes = planner_.nodes();
  positions_.reserve(nodes.size());
  curves_.reserve(nodes.size());
  reference_.reserve(nodes.size());
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    positions_.push_back(nodes[i].state.aircraft.position.cast<float>());
    std::vector<Eigen::Vector3f> curve;
    for (const auto& p : planner_.primitive_points(i)) curve.push_back(p.cast<float>());
    curves_.push_back(std::move(curve));
    reference_.push_back(static_cast<float>(
        planning::dubins_airplane_length(nodes[i].state.pose(), query_.goal.pose, limits).length));
    max_reference_ = std::max(max_reference_, reference_.back());
  }
}

std::uint32_t LocalSearchRecording::nearest_node(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  const Eigen::Vector3d d = direction.normalized();
  std::uint32_t best = TracePlayer::kNoNode;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < positions_.size(); ++i) {
    if (player_.node(i).status == TraceNodeStatus::unseen) continue;
    const Eigen::Vector3d v = positions_[i].cast<double>() - origin;
    const double along = v.dot(d);
    if (along < 0) continue;
    const double off = (v - along * d).norm();
    if (off < best_distance) best_distance = off, best = i;
  }
  return best;
}

Overlays local_search_overlays(const LocalSearchRecording& recording, LocalColourBy colour_by, std::uint32_t selected) {
  const TracePlayer& player = recording.player();
  const auto nodes = player.nodes();
  const auto positions = recording.positions();
  const auto tree = recording.planner().nodes();
  const std::vector<int> depth = colour_by == LocalColourBy::depth ? trace_depths(player) : std::vector<int>{};
  const int max_depth = depth.empty() ? 1 : std::max(1, *std::max_element(depth.begin(), depth.end()));
  const auto value = [&](std::uint32_t i) {
    switch (colour_by) {
      case LocalColourBy::depth: return static_cast<float>(depth[i]) / static_cast<float>(max_depth);
      case LocalColourBy::h: return player.max_h() > 0 ? nodes[i].h / player.max_h() : 0.0f;
      case LocalColourBy::reference:
        return recording.max_reference_length() > 0 ? recording.reference_length(i) / recording.max_reference_length() : 0.0f;
    }
    return 0.0f;
  };
  Overlays o;
  const auto add_curve = [&](std::uint32_t i, const Eigen::Vector4f& rgba) {
    // The recorded curve is from the node's final parent; while the cursor shows an earlier parent
    // (a cheaper path re-parented it later) the edge is drawn straight.
    const std::uint32_t parent = nodes[i].parent;
    if (parent == TracePlayer::kNoNode) return;
    const auto& curve = recording.curve(i);
    if (parent == tree[i].parent && curve.size() >= 2) {
      for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
        o.segments.push_back(curve[k]);
        o.segments.push_back(curve[k + 1]);
        o.segment_rgba.push_back(rgba);
      }
    } else {
      o.segments.push_back(positions[parent]);
      o.segments.push_back(positions[i]);
      o.segment_rgba.push_back(rgba);
    }
  };
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    const TraceNodeState& s = nodes[i];
    if (s.status == TraceNodeStatus::unseen) continue;
    const bool open = s.status == TraceNodeStatus::open;
    const Eigen::Vector4f colour = heat_colour(value(i), open ? 1.0f : 0.45f);
    add_curve(i, colour);
    if (open) {
      o.points.push_back(positions[i]);
      o.point_rgba.push_back(colour);
    }
  }
  const planning::LocalGoal& goal = recording.query().goal;
  for (int axis = 0; axis < 3; ++axis) circle(o, goal.pose.position, goal.position_tolerance, axis, kGoalRegionRgba);
  const Eigen::Vector3d heading = goal.pose.direction() * 4.0 * goal.position_tolerance;
  o.polylines.push_back({{goal.pose.position.cast<float>(), (goal.pose.position + heading).cast<float>()}, kGoalRegionRgba});
  if (!player.path().empty()) {
    Polyline path{{}, {1.0f, 0.9f, 0.1f, 1.0f}};
    for (const std::uint32_t i : player.path())
      for (const auto& p : recording.curve(i)) path.points.push_back(p);
    o.polylines.push_back(std::move(path));
  }
  const auto label = [&](std::uint32_t i, const char* mark) {
    char text[96];
    std::snprintf(text, sizeof text, "%s%u h=%.1f", mark, i, static_cast<double>(nodes[i].h));
    o.labels.push_back({positions[i], text, {1, 1, 1, 1}});
  };
  const std::uint32_t current = player.current_node();
  if (current != TracePlayer::kNoNode) label(current, "* ");
  if (selected != TracePlayer::kNoNode && selected < nodes.size() && nodes[selected].status != TraceNodeStatus::unseen) {
    add_curve(selected, kSelectedNodeRgba);
    o.points.push_back(positions[selected]);
    o.point_rgba.push_back(kSelectedNodeRgba);
    if (selected != current) label(selected, "#");
  }
  return o;
}

}  // namespace slalom::ui
