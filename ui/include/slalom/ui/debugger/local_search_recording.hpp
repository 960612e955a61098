#pragma once

// The local best-first search run once with an event trace, for the local search debugger: the planner
// (its motion tree), a TracePlayer over the trace, each node's primitive curve and its reference length
// (the Dubins airplane length to the goal, dubins_airplane.hpp), and the overlays of any cursor. No Qt.

#include "slalom/scene/course.hpp"
#include "slalom/ui/render/render_scene.hpp"
#include "slalom/ui/debugger/trace_player.hpp"

#include "slalom/planning/local_search.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace slalom::ui {

struct LocalSearchQuery {
  planning::AircraftState start;
  planning::LocalGoal goal;
  planning::LocalSearchSettings settings;
  std::uint64_t max_expansions = 5000;  // the runtime's bound (LocalSearchPlanner)
};

// What the debugger searches on a course: from the start pose to the first gate's pose, at the course's
// speed; nullopt when the course has no gate.
std::optional<LocalSearchQuery> course_local_query(const scene::Course& course, planning::LocalHeuristic heuristic);

class LocalSearchRecording {
 public:
  // Runs the search to the end (found, unreachable or max_expansions). The table, the space and the
  // model are borrowed and must outlive the recording. With the model, as the runtime searches: its
  // analytic shots are nodes of the trace, drawn as the flown curve; with the limits alone, the paper's
  // primitive-only search.
  LocalSearchRecording(const planning::PrimitiveTable& table, const planning::SpaceQuery& space,
                       const planning::AircraftModel& model, const LocalSearchQuery& query);
  LocalSearchRecording(const planning::PrimitiveTable& table, const planning::SpaceQuery& space,
                       const planning::AircraftLimits& limits, const LocalSearchQuery& query);
  LocalSearchRecording(const LocalSearchRecording&) = delete;
  LocalSearchRecording& operator=(const LocalSearchRecording&) = delete;

  const planning::LocalPlanner& planner() const { return planner_; }
  const LocalSearchQuery& query() const { return query_; }
  TracePlayer& player() { return player_; }
  const TracePlayer& player() const { return player_; }
  double time_ms() const { return time_ms_; }

  std::span<const Eigen::Vector3f> positions() const { return positions_; }  // per node: the primitive's end
  // The node's primitive from its (final) parent, as world points; one point for the root.
  const std::vector<Eigen::Vector3f>& curve(std::uint32_t node) const { return curves_[node]; }
  float reference_length(std::uint32_t node) const { return reference_[node]; }
  float max_reference_length() const { return max_reference_; }

  // The seen node whose end is nearest to the ray (perpendicular distance, in front of the origin).
  std::uint32_t nearest_node(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

 private:
  LocalSearchRecording(const planning::PrimitiveTable& table, const planning::SpaceQuery& space,
                       const planning::AircraftModel* model, const planning::AircraftLimits& limits,
                       const LocalSearchQuery& query);

  planning::LocalPlanner planner_;
  LocalSearchQuery query_;
  double time_ms_ = 0.0;
  TracePlayer player_;
  std::vector<Eigen::Vector3f> positions_;
  std::vector<std::vector<Eigen::Vector3f>> curves_;
  std::vector<float> reference_;
  float max_reference_ = 0.0f;
};

enum class LocalColourBy { depth, h, reference };

constexpr std::string_view to_string(LocalColourBy c) {
  switch (c) {
    case LocalColourBy::depth: return "depth";
    case LocalColourBy::h: return "h";
    case LocalColourBy::reference: return "reference length";
  }
  return "?";
}

inline const Eigen::Vector4f kGoalRegionRgba{0.3f, 1.0f, 0.4f, 1.0f};
inline const Eigen::Vector4f kSelectedNodeRgba{1.0f, 1.0f, 1.0f, 1.0f};

// The motion tree at the player's cursor: every seen node's primitive curve (open opaque, closed faded),
// coloured blue (low) to red (high) by depth, h or reference length over the whole trace's range; the
// queue as points; the goal region (its position ball and heading); the current node labelled; the
// selected node's curve white; the path once found.
Overlays local_search_overlays(const LocalSearchRecording& recording, LocalColourBy colour_by,
                               std::uint32_t selected = TracePlayer::kNoNode);

}  // namespace slalom::ui
