#include "slalom/ui/debugger/local_search_debugger.hpp"

#include "editor_test_support.hpp"

#include "slalom/ui/debugger/search_controls.hpp"

#include "slalom/scene/analytic_space.hpp"
#include "slalom/scene/course_flight.hpp"

#include "slalom/planning/primitive_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace slalom::ui {
namespace {

// Start west of a known sphere, the first gate east of it: the tree must grow around the sphere.
scene::Course local_course() {
  scene::Course c;
  c.name = "local";
  c.world = {{0, 0, 0}, {300, 200, 100}};
  c.start = {{40, 100, 50}, 0, 0};
  c.gates = {{"G1", {170, 100, 50}, 0, 0, 8}};
  c.obstacles = {{scene::SphereShape{{105, 100, 50}, 14}, true}};
  return c;
}

struct Fixture {
  scene::Course course = local_course();
  scene::AnalyticSpace space{course};
  std::unique_ptr<planning::AircraftModel> model = scene::make_aircraft_model("point-mass", course.aircraft);
  planning::PrimitiveTable table = planning::generate_primitives(*model);
  LocalSearchRecording recording{table, space, model->limits(), *course_local_query(course, planning::LocalHeuristic::h2)};
};

std::vector<TraceNodeState> snapshot(const TracePlayer& p) { return {p.nodes().begin(), p.nodes().end()}; }

TEST(DebuggerLocalSearch, StepsForwardThenBackReturnTheSameState) {
  Fixture f;
  TracePlayer& player = f.recording.player();
  ASSERT_EQ(f.recording.planner().status(), planning::SearchStatus::found);
  EXPECT_EQ(step_expansions(player, 3), 3);
  const auto before = snapshot(player);
  const TraceCounts counts = player.counts();
  const Overlays drawn = local_search_overlays(f.recording, LocalColourBy::depth);
  EXPECT_EQ(step_expansions(player, 12), 12);
  EXPECT_EQ(player.counts().expanded, 15u);
  EXPECT_EQ(step_back_expansions(player, 12), 12);
  EXPECT_EQ(snapshot(player), before);
  EXPECT_EQ(player.counts(), counts);
  const Overlays again = local_search_overlays(f.recording, LocalColourBy::depth);
  EXPECT_EQ(again.segments, drawn.segments);
  EXPECT_EQ(again.points, drawn.points);
}

TEST(DebuggerLocalSearch, ScrubbingToTheEndEqualsTheFinishedSearch) {
  Fixture f;
  TracePlayer& player = f.recording.player();
  const planning::LocalPlanner& planner = f.recording.planner();
  player.seek(player.size() / 3);
  player.seek(player.size());
  EXPECT_EQ(player.counts().expanded, planner.stats().expanded);
  EXPECT_EQ(player.counts().generated, planner.stats().generated);
  std::vector<std::uint32_t> open = planner.open_nodes();
  std::sort(open.begin(), open.end());
  EXPECT_EQ(player.open_nodes(), open);
  ASSERT_EQ(player.nodes().size(), planner.nodes().size());
  for (std::uint32_t i = 0; i < planner.nodes().size(); ++i) {
    EXPECT_EQ(player.node(i).parent, planner.nodes()[i].parent);
    EXPECT_FLOAT_EQ(player.node(i).h, static_cast<float>(planner.nodes()[i].h));
  }
  const std::vector<std::uint32_t> path = planner.path_nodes();
  EXPECT_TRUE(std::equal(player.path().begin(), player.path().end(), path.begin(), path.end()));

  // The tree is drawn as primitive curves: every seen non-root node's primitive points, in segments.
  const Overlays o = local_search_overlays(f.recording, LocalColourBy::h);
  std::size_t expected = 0;
  for (std::uint32_t i = 1; i < planner.nodes().size(); ++i) expected += f.recording.curve(i).size() - 1;
  EXPECT_EQ(o.segments.size(), 2 * expected);
  EXPECT_EQ(o.points.size(), open.size());  // the queue
  EXPECT_EQ(std::count_if(o.polylines.begin(), o.polylines.end(), [](const Polyline& p) { return p.rgba == kGoalRegionRgba; }), 4);
  // The path follows the primitives and ends in the goal region.
  const Polyline& drawn_path = o.polylines.back();
  EXPECT_LE((drawn_path.points.back().cast<double>() - f.course.gates[0].position).norm(), 3.0 + 1e-3);
  EXPECT_GT(drawn_path.points.size(), path.size());
}

TEST(DebuggerLocalSearch, ColouringByReferenceLengthUsesTheDubinsAirplaneLength) {
  Fixture f;
  f.recording.player().seek(f.recording.player().size());
  const Overlays depth = local_search_overlays(f.recording, LocalColourBy::depth);
  const Overlays reference = local_search_overlays(f.recording, LocalColourBy::reference);
  EXPECT_EQ(depth.segments, reference.segments);
  EXPECT_NE(depth.segment_rgba, reference.segment_rgba);
  // At the start the reference is at least the straight distance to the gate.
  EXPECT_GE(f.recording.reference_length(0), 130.0f - 1e-3f);
}

TEST(DebuggerLocalSearch, NearestNodeIsTheOneUnderTheRay) {
  Fixture f;
  f.recording.player().seek(f.recording.player().size());
  const std::uint32_t target = f.recording.planner().path_nodes()[3];
  const Eigen::Vector3d above = f.recording.positions()[target].cast<double>() + Eigen::Vector3d(0, 0, 80);
  EXPECT_EQ(f.recording.nearest_node(above, {0, 0, -1}), target);
}

TEST(DebuggerLocalSearch, WithTheModelItsShotIsANodeDrawnAsTheFlownCurve) {
  // As the runtime searches: the analytic shot that ends the path is a node of the trace, and the tree
  // and the path draw the points the model flew along it.
  Fixture f;
  LocalSearchRecording recording{f.table, f.space, *f.model, *course_local_query(f.course, planning::LocalHeuristic::h2)};
  const planning::LocalPlanner& planner = recording.planner();
  ASSERT_EQ(planner.status(), planning::SearchStatus::found);
  const planning::AnalyticShot* shot = planner.goal_shot();
  ASSERT_NE(shot, nullptr);
  EXPECT_LT(planner.stats().expanded, f.recording.planner().stats().expanded);
  const std::uint32_t end = planner.path_nodes().back();
  ASSERT_EQ(recording.curve(end).size(), shot->points.size());
  ASSERT_GT(shot->points.size(), 10u);
  for (std::size_t i = 0; i < shot->points.size(); ++i) EXPECT_EQ(recording.curve(end)[i], shot->points[i].cast<float>());
  recording.player().seek(recording.player().size());
  const Overlays o = local_search_overlays(recording, LocalColourBy::depth);
  std::size_t drawn = 0;
  for (std::size_t i = 0; i + 1 < o.segments.size(); i += 2)
    for (std::size_t k = 0; k + 1 < shot->points.size(); ++k)
      if (o.segments[i] == shot->points[k].cast<float>() && o.segments[i + 1] == shot->points[k + 1].cast<float>()) ++drawn;
  EXPECT_EQ(drawn, shot->points.size() - 1);
  EXPECT_EQ(o.polylines.back().points.back(), shot->points.back().cast<float>());
  EXPECT_LE((shot->points.back() - f.course.gates[0].position).norm(), 3.0 + 1e-9);
}

TEST(DebuggerLocalSearchDock, StepsSwitchesHeuristicsAndPicksNodes) {
  test::app();
  Overlays shown;
  LocalSearchDebugger dock([&](Overlays o) { shown = std::move(o); });
  EXPECT_FALSE(dock.search());
  dock.set_course(local_course(), {});
  ASSERT_TRUE(dock.search());
  const TracePlayer& player = dock.recording()->player();
  dock.controls().step(5);
  EXPECT_EQ(player.counts().expanded, 5u);
  EXPECT_FALSE(shown.segments.empty());
  EXPECT_TRUE(dock.node_text().contains("primitive: length"));
  dock.controls().step_back(5);
  EXPECT_EQ(player.counts().expanded, 0u);
  dock.controls().seek(player.size());
  EXPECT_TRUE(dock.status_text().contains("found"));
  EXPECT_TRUE(dock.status_text().contains("reference length"));

  const std::uint32_t node = dock.recording()->planner().path_nodes()[2];
  dock.pick(dock.recording()->positions()[node].cast<double>() + Eigen::Vector3d(0, 0, 80), {0, 0, -1});
  EXPECT_EQ(dock.selected(), node);
  EXPECT_TRUE(dock.node_text().startsWith(QString("node %1").arg(node)));
  EXPECT_NE(std::find(shown.point_rgba.begin(), shown.point_rgba.end(), kSelectedNodeRgba), shown.point_rgba.end());

  // A click in the view picks the node drawn under it.
  const scene::Course course = local_course();
  const auto view = test::top_view(course, dock.pick_tool());
  const std::uint32_t clicked = dock.recording()->planner().path_nodes()[4];
  ASSERT_TRUE(test::press_at(*view, dock.recording()->positions()[clicked].cast<double>()));
  EXPECT_EQ(dock.selected(), clicked);

  for (const auto h : {planning::LocalHeuristic::h1, planning::LocalHeuristic::euclidean}) {
    dock.set_heuristic(h);
    ASSERT_TRUE(dock.search());
    EXPECT_EQ(dock.recording()->query().settings.heuristic, h);
    EXPECT_EQ(dock.selected(), TracePlayer::kNoNode);
  }
  dock.controls().set_speed(100000);
  dock.controls().set_running(true);
  EXPECT_TRUE(test::wait_until([&] { return dock.recording()->player().at_end(); }, 60'000));
}

}  // namespace
}  // namespace slalom::ui
