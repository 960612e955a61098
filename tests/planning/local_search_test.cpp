#include "slalom/planning/analytic_shot.hpp"
#include "slalom/planning/dubins_airplane.hpp"
#include "slalom/planning/local_heuristics.hpp"
#include "slalom/planning/local_search.hpp"
#include "slalom/planning/point_mass_model.hpp"
#include "slalom/planning/primitive_generator.hpp"

#include "../support/fig8_scene.hpp"
#include "../support/random_subgoal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <iostream>
#include <numbers>
#include <random>

namespace slalom::planning {
namespace {

const AircraftLimits kLimits;

const PrimitiveTable& table() {
  static const PrimitiveTable t = generate_primitives(PointMassModel(kLimits));
  return t;
}

// A world box with axis-aligned box obstacles; exact segment tests (slabs), so the planner's checks
// and the test's own checks cannot share a sampling blind spot.
class BoxWorld final : public SpaceQuery {
 public:
  struct Box {
    Eigen::Vector3d min, max;
  };
  BoxWorld(Eigen::Vector3d min, Eigen::Vector3d max, std::vector<Box> boxes = {})
      : world_{min, max}, boxes_(std::move(boxes)) {}

  bool point_free(const Eigen::Vector3d& p) const override {
    if (!inside(world_, p, 0.0)) return false;
    return std::none_of(boxes_.begin(), boxes_.end(), [&](const Box& b) { return inside(b, p, 0.0); });
  }
  double clearance(const Eigen::Vector3d& p, double max_distance) const override {
    if (!point_free(p)) return 0.0;
    double c = std::min((p - world_.min).minCoeff(), (world_.max - p).minCoeff());
    for (const Box& b : boxes_) c = std::min(c, (p.cwiseMax(b.min).cwiseMin(b.max) - p).norm());
    return std::min(c, max_distance);
  }
  bool segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const override {
    if (!inside(world_, a, -margin) || !inside(world_, b, -margin)) return false;
    return std::none_of(boxes_.begin(), boxes_.end(), [&](const Box& box) { return hits(box, a, b, margin); });
  }

 private:
  static bool inside(const Box& b, const Eigen::Vector3d& p, double grow) {
    return ((p.array() >= b.min.array() - grow) && (p.array() <= b.max.array() + grow)).all();
  }
  static bool hits(const Box& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) {
    double t0 = 0.0, t1 = 1.0;
    const Eigen::Vector3d d = b - a;
    for (int k = 0; k < 3; ++k) {
      const double lo = box.min[k] - margin, hi = box.max[k] + margin;
      if (std::abs(d[k]) < 1e-15) {
        if (a[k] < lo || a[k] > hi) return false;
        continue;
      }
      double u0 = (lo - a[k]) / d[k], u1 = (hi - a[k]) / d[k];
      if (u0 > u1) std::swap(u0, u1);
      t0 = std::max(t0, u0);
      t1 = std::min(t1, u1);
      if (t0 > t1) return false;
    }
    return true;
  }

  Box world_;
  std::vector<Box> boxes_;
};

AircraftState level_start() {
  AircraftState s;
  s.position = {0, 0, 50};
  s.speed = kLimits.speed;
  return s;
}

TEST(LocalSearch, ReachesRandomSubgoalsInFreeSpace) {
  const BoxWorld space({-500, -500, -500}, {500, 500, 500});
  LocalPlanner planner(table(), space, kLimits);
  std::mt19937_64 rng(11);
  int reached = 0, trials = 0;
  double expanded = 0;
  while (trials < 200) {
    const auto goal = test::random_subgoal(rng, table(), space, level_start());
    if (!goal) continue;
    ++trials;
    planner.reset(level_start(), *goal);
    if (planner.run(StopCondition::after_expansions(3000)) == SearchStatus::found) {
      ++reached;
      const AircraftState end = planner.path().back();
      EXPECT_TRUE(goal->contains({end.position, end.yaw, end.pitch}));
      EXPECT_GE(planner.path_length(), dubins_airplane_length({level_start().position, 0, 0}, goal->pose, kLimits).length - goal->position_tolerance);
    }
    expanded += static_cast<double>(planner.stats().expanded);
  }
  std::cout << "free space, h2 greedy: " << reached << " / " << trials << " reached, " << expanded / trials
            << " expansions on average\n";
  EXPECT_GE(reached, 196);  // 98 %
}

TEST(LocalSearch, NoReturnedPathEntersAnObstacle) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(10, 90), y(-50, 50), z(30, 70), size(3, 10);
  std::vector<BoxWorld::Box> boxes;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d c(x(rng), y(rng), z(rng)), h(size(rng), size(rng), size(rng));
    boxes.push_back({c - h / 2, c + h / 2});
  }
  const BoxWorld space({-200, -200, 0}, {200, 200, 100}, boxes);
  LocalPlanner planner(table(), space, kLimits);
  int found = 0, trials = 0;
  while (trials < 40) {
    const auto goal = test::random_subgoal(rng, table(), space, level_start());
    if (!goal) continue;
    ++trials;
    planner.reset(level_start(), *goal);
    const SearchStatus status = planner.run(StopCondition::after_expansions(3000));
    if (status == SearchStatus::found) ++found;
    // Found or partial, every point and every segment between them is free (checked densely here, not
    // through the planner's own calls).
    const auto pts = planner.path_points();
    for (std::size_t i = 1; i < pts.size(); ++i) {
      for (int k = 0; k <= 20; ++k) ASSERT_TRUE(space.point_free(pts[i - 1] + (pts[i] - pts[i - 1]) * (k / 20.0)));
    }
  }
  std::cout << "40 boxes: " << found << " / " << trials << " reached\n";
  EXPECT_GE(found, trials * 9 / 10);
}

TEST(LocalSearch, RunEqualsRepeatedStep) {
  const BoxWorld space({-200, -200, 0}, {200, 200, 100}, {{{30, -10, 40}, {40, 10, 60}}});
  LocalGoal goal;
  goal.pose = {{70, 5, 52}, 0.2, 0.0};
  for (const auto weights : {SearchWeights{0, 1}, SearchWeights{1, 1.5}}) {
    LocalSearchSettings settings;
    settings.weights = weights;
    LocalPlanner a(table(), space, kLimits, settings), b(table(), space, kLimits, settings);
    SearchTrace ta, tb;
    a.set_trace(&ta);
    b.set_trace(&tb);
    a.reset(level_start(), goal);
    b.reset(level_start(), goal);
    const SearchStatus status = a.run(StopCondition::after_expansions(20000));
    while (b.status() == SearchStatus::running) b.step();
    EXPECT_EQ(status, b.status());
    EXPECT_EQ(status, SearchStatus::found);
    EXPECT_EQ(a.stats(), b.stats());
    EXPECT_EQ(a.path_nodes(), b.path_nodes());
    ASSERT_EQ(ta.size(), tb.size());
    for (std::size_t i = 0; i < ta.size(); ++i) {
      EXPECT_EQ(ta[i].kind, tb[i].kind);
      EXPECT_EQ(ta[i].node, tb[i].node);
    }
    EXPECT_EQ(ta.front().kind, SearchEventKind::opened);
    EXPECT_EQ(ta.back().kind, SearchEventKind::path);
  }
}

TEST(LocalSearch, MotionTreeAndPathAreConsistent) {
  const BoxWorld space({-200, -200, 0}, {200, 200, 100});
  LocalGoal goal;
  goal.pose = {{60, -20, 50}, -0.5, 0.0};
  LocalPlanner planner(table(), space, kLimits);
  planner.reset(level_start(), goal);
  ASSERT_EQ(planner.run(), SearchStatus::found);
  // Every node but the root was reached by one primitive from its parent: its points start at the
  // parent's position and end at its own.
  for (std::uint32_t i = 1; i < planner.nodes().size(); ++i) {
    const auto pts = planner.primitive_points(i);
    ASSERT_EQ(pts.size(), planner.nodes()[i].state.primitive->middle.size() + 2);
    EXPECT_TRUE(pts.front().isApprox(planner.nodes()[planner.nodes()[i].parent].state.aircraft.position));
    EXPECT_TRUE(pts.back().isApprox(planner.nodes()[i].state.aircraft.position));
  }
  const auto path = planner.path();
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i) length += kLimits.speed * (path[i].time - path[i - 1].time);
  EXPECT_NEAR(planner.path_length(), length, 1e-9);
  EXPECT_FALSE(planner.open_nodes().empty());
}

TEST(LocalSearch, InvalidStartAndBestPartialPath) {
  const BoxWorld space({-200, -200, 0}, {200, 200, 100}, {{{-5, -5, 45}, {5, 5, 55}}});
  LocalGoal goal;
  goal.pose = {{80, 0, 50}, 0.0, 0.0};
  LocalPlanner planner(table(), space, kLimits);
  planner.reset(level_start(), goal);  // inside the box
  EXPECT_EQ(planner.status(), SearchStatus::invalid_start);

  // A goal walled in on all sides: the search stops at its limit with the closest node as partial end.
  const BoxWorld walled({-200, -200, 0}, {200, 200, 100},
                        {{{70, -15, 0}, {72, 15, 100}}, {{88, -15, 0}, {90, 15, 100}}, {{70, -15, 0}, {90, -13, 100}},
                         {{70, 13, 0}, {90, 15, 100}}});
  LocalPlanner stuck(table(), walled, kLimits);
  stuck.reset(level_start(), goal);
  EXPECT_EQ(stuck.run(StopCondition::after_expansions(300)), SearchStatus::stopped);
  const auto partial = stuck.path();
  ASSERT_GE(partial.size(), 2u);
  const double h_best = stuck.nodes()[stuck.best_node()].h;
  for (const auto& n : stuck.nodes()) EXPECT_GE(n.h, h_best);
  EXPECT_LT(h_best, stuck.nodes()[0].h);
}

// The paper's Fig. 8 (tests/support/fig8_scene.hpp): before a wall whose top lies in h1's helix cone,
// h1 turns around before it climbs, h2 climbs straight over.
TEST(LocalSearch, FigEightHTwoClimbsStraightOverWhereHOneTurnsAround) {
  const test::Fig8Scene scene;
  const AircraftLimits limits = test::fig8_limits();
  // Why: just over the wall, h1 charges a helix turn and h2 about a metre.
  const Pose over{{scene.wall_max.x(), 0, scene.wall_max.z() + 0.5}, 0, 0}, goal_pose{scene.goal, 0, 0};
  const double l = scene.goal.x() - scene.wall_max.x();
  const double helix = 2 * std::numbers::pi * limits.min_turn_radius;
  EXPECT_NEAR(h1_heuristic(over, goal_pose, limits), l + helix, 1e-9);
  EXPECT_LT(h2_heuristic(over, goal_pose, limits), l + 1.0);

  const PrimitiveTable slope_table = generate_primitives(PointMassModel(limits));
  const BoxWorld space({-200, -200, 0}, {200, 200, 100}, {{scene.wall_min, scene.wall_max}});
  AircraftState start;
  start.position = scene.start;
  start.speed = limits.speed;
  LocalGoal goal;
  goal.pose = goal_pose;
  std::map<LocalHeuristic, test::Fig8Passage> passage;
  for (const LocalHeuristic h : {LocalHeuristic::h1, LocalHeuristic::h2}) {
    LocalSearchSettings settings;
    settings.heuristic = h;
    LocalPlanner planner(slope_table, space, limits, settings);
    planner.reset(start, goal);
    ASSERT_EQ(planner.run(StopCondition::after_expansions(test::kFig8MaxExpansions)), SearchStatus::found) << to_string(h);
    passage[h] = test::fig8_passage(scene, planner.path_points(), planner.path());
  }
  const double wall_height = scene.wall_max.z() - scene.start.z();
  // Both pass over the wall (it is too wide to go round) ...
  EXPECT_GE(passage[LocalHeuristic::h1].climb_m, wall_height);
  EXPECT_GE(passage[LocalHeuristic::h2].climb_m, wall_height);
  // ... h2 straight on, h1 after a turn-around: horizontal motion of about a helix.
  EXPECT_LT(passage[LocalHeuristic::h2].turn_deg, 30.0);
  EXPECT_LT(passage[LocalHeuristic::h2].lateral_m, 0.25 * limits.min_turn_radius);
  EXPECT_GT(passage[LocalHeuristic::h1].turn_deg, 150.0);
  EXPECT_GT(passage[LocalHeuristic::h1].lateral_m, limits.min_turn_radius);
}

// Every flown stretch keeps `margin` from the boxes, checked densely here and not through the shot's calls.
void expect_clear(const BoxWorld& space, const std::vector<Eigen::Vector3d>& pts, double margin) {
  for (std::size_t i = 1; i < pts.size(); ++i)
    for (int k = 0; k <= 10; ++k)
      ASSERT_GE(space.clearance(pts[i - 1] + (pts[i] - pts[i - 1]) * (k / 10.0), margin), margin * (1 - 1e-9));
}

TEST(AnalyticShot, IsFlownByTheModelIntoTheGoalRegion) {
  const BoxWorld space({-200, -200, 0}, {200, 200, 100});
  const PointMassModel model(kLimits);
  LocalGoal goal;
  goal.pose = {{90, 50, 70}, std::numbers::pi / 2, 0.0};
  const AnalyticShot shot = fly_analytic_shot(model, level_start(), goal, space, 1.0);
  ASSERT_EQ(shot.outcome, ShotOutcome::accepted);
  EXPECT_TRUE(goal.contains({shot.end().position, shot.end().yaw, shot.end().pitch}));
  // Flown, not drawn: the states are the model's, a control step apart, at its airspeed.
  for (std::size_t i = 1; i < shot.flown.size(); ++i) {
    EXPECT_NEAR(shot.flown[i].time - shot.flown[i - 1].time, 0.1, 1e-9);
    EXPECT_NEAR((shot.flown[i].position - shot.flown[i - 1].position).norm(), 0.2, 1e-3);
  }
  EXPECT_EQ(shot.points.front(), level_start().position);
  EXPECT_EQ(shot.points.back(), shot.end().position);
  // It flies the curve: its length is that of the Dubins-airplane path to within the goal's radius.
  EXPECT_NEAR(shot.flown_length(), shot.path.length(), goal.position_tolerance + 0.5);
  expect_clear(space, shot.points, 1.0);
}

TEST(AnalyticShot, ThroughAnObstacleIsRejected) {
  const PointMassModel model(kLimits);
  LocalGoal goal;
  goal.pose = {{90, 50, 70}, std::numbers::pi / 2, 0.0};
  const BoxWorld free_space({-200, -200, 0}, {200, 200, 100});
  const AnalyticShot clear = fly_analytic_shot(model, level_start(), goal, free_space, 1.0);
  ASSERT_TRUE(clear.accepted());
  // A 4 m box on the middle of the path, then one 1.5 m beside it (inside the 2 m margin, outside 1 m).
  const Eigen::Vector3d middle = clear.path.at(0.5 * clear.path.length()).position;
  const Eigen::Vector3d half(2, 2, 2);
  const BoxWorld blocked({-200, -200, 0}, {200, 200, 100}, {{middle - half, middle + half}});
  EXPECT_EQ(fly_analytic_shot(model, level_start(), goal, blocked, 1.0).outcome, ShotOutcome::blocked);
  const Eigen::Vector3d beside = middle + Eigen::Vector3d(0, 0, 3.5);
  const BoxWorld near({-200, -200, 0}, {200, 200, 100}, {{beside - half, beside + half}});
  EXPECT_EQ(fly_analytic_shot(model, level_start(), goal, near, 2.0).outcome, ShotOutcome::blocked);
  EXPECT_TRUE(fly_analytic_shot(model, level_start(), goal, near, 0.5).accepted());
}

// A box on the first path's arc but clear of the wider second path's: blocked as asked by default, flown
// the wider way and accepted with `wider_when_blocked` (what a search past wide_shots_after asks).
TEST(AnalyticShot, ABlockedShotIsFlownWiderWhenAsked) {
  const PointMassModel model(kLimits);
  LocalGoal goal;
  goal.pose = {{90, 50, 70}, std::numbers::pi / 2, 0.0};
  const BoxWorld free_space({-200, -200, 0}, {200, 200, 100});
  const AnalyticShot first = fly_analytic_shot(model, level_start(), goal, free_space, 1.0);
  ASSERT_TRUE(first.accepted());
  AnalyticShotSettings wide;
  wide.wider_when_blocked = true;
  // The box goes where the first curve lies furthest from the wider one (turns at 1.2 Rh,min to a pose
  // Rh,min / 2 before the goal, then straight on to it: analytic_shot.cpp).
  AircraftLimits wider_limits = kLimits;
  wider_limits.min_turn_radius *= 1.2;
  Pose before = goal.pose;
  before.position -= 0.5 * kLimits.min_turn_radius * goal.pose.direction();
  std::vector<Eigen::Vector3d> second;
  for (const Pose& q : dubins_airplane_path({level_start().position, 0.0, 0.0}, before, wider_limits,
                                            VerticalProfile::match_pitch).sample(1.0))
    second.push_back(q.position);
  for (double t = 0.0; t <= 1.0; t += 0.05) second.push_back(before.position + t * (goal.pose.position - before.position));
  double best = 0.0;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  for (const Pose& p : first.path.sample(1.0)) {
    double nearest = 1e9;
    for (const Eigen::Vector3d& q : second) nearest = std::min(nearest, (p.position - q).norm());
    if (nearest > best) best = nearest, at = p.position;
  }
  ASSERT_GT(best, 6.0);  // the curves part by more than a box and both margins
  const Eigen::Vector3d half(1, 1, 1);
  const BoxWorld blocked({-200, -200, 0}, {200, 200, 100}, {{at - half, at + half}});
  EXPECT_EQ(fly_analytic_shot(model, level_start(), goal, blocked, 1.0).outcome, ShotOutcome::blocked);
  const AnalyticShot shot = fly_analytic_shot(model, level_start(), goal, blocked, 1.0, wide);
  ASSERT_TRUE(shot.accepted());
  EXPECT_TRUE(goal.contains({shot.end().position, shot.end().yaw, shot.end().pitch}));
  EXPECT_GT(shot.flown_length(), first.flown_length());  // the wider way is the longer one
  expect_clear(blocked, shot.points, 1.0);
}

TEST(AnalyticShot, AFlightThatMissesTheGoalRegionIsRejected) {
  // A half turn at Rh,min straight into the goal: the follower's roll lag cuts inside the last arc, and
  // a 5 cm goal ball is not entered (checked here over every flown state), on the second, wider try
  // either (a 0.2 m ball that one enters).
  const BoxWorld space({-200, -200, 0}, {200, 200, 100});
  const PointMassModel model(kLimits);
  LocalGoal goal;
  goal.pose = {{10, 40, 50}, std::numbers::pi, 0.0};
  goal.position_tolerance = 0.05;
  const AnalyticShot shot = fly_analytic_shot(model, level_start(), goal, space, 1.0);
  EXPECT_EQ(shot.outcome, ShotOutcome::missed_goal);
  for (const AircraftState& s : shot.flown) EXPECT_FALSE(goal.contains({s.position, s.yaw, s.pitch}));
  // With the default 3 m ball the same shot arrives.
  goal.position_tolerance = 3.0;
  EXPECT_TRUE(fly_analytic_shot(model, level_start(), goal, space, 1.0).accepted());
}

// Gate poses as the runtime meets them, not on the primitive lattice: 60-150 m ahead (bearing within
// 80 degrees), a height change up to 0.4 of the distance, any yaw, pitch up to 20 degrees.
std::vector<LocalGoal> gate_poses(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(60, 150), bearing(-80, 80), rise(-0.4, 0.4), yaw(-180, 180), pitch(-20, 20);
  constexpr double kDeg = std::numbers::pi / 180;
  std::vector<LocalGoal> out;
  for (int i = 0; i < count; ++i) {
    const double r = d(rng), b = bearing(rng) * kDeg;
    LocalGoal g;
    g.pose = {level_start().position + Eigen::Vector3d(r * std::cos(b), r * std::sin(b), rise(rng) * r), yaw(rng) * kDeg,
              pitch(rng) * kDeg};
    out.push_back(g);
  }
  return out;
}

TEST(LocalSearch, ShotsReachGatePosesThatPrimitivesAloneMiss) {
  const BoxWorld space({-500, -500, -500}, {500, 500, 500});
  const PointMassModel model(kLimits);
  LocalSearchSettings without;
  without.shot_interval = 0;
  LocalPlanner primitives(table(), space, model, without);
  LocalPlanner shots(table(), space, model);
  const auto goals = gate_poses(91, 100);
  int found_without = 0, found_with = 0, only_with = 0;
  for (const LocalGoal& goal : goals) {
    primitives.reset(level_start(), goal);
    shots.reset(level_start(), goal);
    const bool a = primitives.run(StopCondition::after_expansions(2500)) == SearchStatus::found;
    const bool b = shots.run(StopCondition::after_expansions(2500)) == SearchStatus::found;
    found_without += a;
    found_with += b;
    only_with += b && !a;
    if (!b) continue;
    const AircraftState end = shots.path().back();
    EXPECT_TRUE(goal.contains({end.position, end.yaw, end.pitch}));
    const auto pts = shots.path_points();
    EXPECT_EQ(pts.front(), level_start().position);
    EXPECT_EQ(pts.back(), end.position);
  }
  std::cout << "gate poses: " << found_without << " / 100 without shots, " << found_with << " / 100 with, "
            << only_with << " only with\n";
  EXPECT_GE(found_with, 95);
  EXPECT_GE(only_with, 20);
  EXPECT_LE(found_without, 80);
}

TEST(LocalSearch, TheShotIsANodeOfTheTrace) {
  const BoxWorld space({-200, -200, 0}, {200, 200, 100});
  const PointMassModel model(kLimits);
  LocalPlanner planner(table(), space, model);
  SearchTrace trace;
  planner.set_trace(&trace);
  LocalGoal goal;
  goal.pose = {{100, -30, 60}, -2.0, 0.1};
  planner.reset(level_start(), goal);
  ASSERT_EQ(planner.run(), SearchStatus::found);
  const AnalyticShot* shot = planner.goal_shot();
  ASSERT_NE(shot, nullptr);
  EXPECT_GE(planner.shots_tried(), 1u);
  const std::uint32_t goal_node = planner.path_nodes().back();
  EXPECT_EQ(planner.nodes()[goal_node].state.shot, shot);
  EXPECT_EQ(planner.primitive_points(goal_node), shot->points);
  // Opened when it was flown, closed (the goal test) when expanded, and the last node of the path.
  auto has = [&](SearchEventKind kind) {
    return std::any_of(trace.begin(), trace.end(), [&](const SearchEvent& e) { return e.kind == kind && e.node == goal_node; });
  };
  EXPECT_TRUE(has(SearchEventKind::opened));
  EXPECT_TRUE(has(SearchEventKind::closed));
  EXPECT_TRUE(has(SearchEventKind::path));
  // The path's length is its primitives' plus the shot's, and the polyline ends with the shot's points.
  double length = 0;
  for (const std::uint32_t i : planner.path_nodes())
    if (const auto* m = planner.nodes()[i].state.primitive) length += m->length;
  EXPECT_NEAR(planner.path_length(), length + shot->flown_length(), 1e-9);
  EXPECT_EQ(planner.path_points().back(), shot->end().position);
}

}  // namespace
}  // namespace slalom::planning
