#include "slalom/planning/runtime/flight_runtime.hpp"

#include "aircraft_test_util.hpp"
#include "runtime_test_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace slalom::planning {
namespace {

using runtime::FlightRuntime;
using runtime::FlightStatus;
using runtime::Gate;
using runtime::PlanEvent;
using runtime::RuntimeProblem;
using runtime::RuntimeResult;
using test::ShapeWorld;

constexpr double kDeg = std::numbers::pi / 180;
const AircraftLimits kLimits;

Eigen::Vector3d direction(double yaw_deg, double pitch_deg = 0) {
  return Pose{{}, yaw_deg * kDeg, pitch_deg * kDeg}.direction();
}

// An independent flight checker, from course-format.md alone: samples at most 0.5 s apart, the gates
// crossed in order inside the disc and aligned, no sample or interpolated point in any obstacle (known or
// not), horizontal turns no tighter than Rh,min, climbs within mu_max, constant speed.
struct FlightCheck {
  std::vector<std::size_t> gates_in_order;
  double min_obstacle_distance = 1e9;
  double min_turn_radius = 1e9;
  double max_climb = 0;
  double max_gap = 0;
};

FlightCheck check_flight(const RuntimeResult& r, const std::vector<Gate>& gates, double align_tolerance, const ShapeWorld& world) {
  FlightCheck c;
  const auto& tr = r.trajectory;
  std::size_t next = 0;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const Eigen::Vector3d a = tr[i - 1].position, b = tr[i].position;
    c.max_gap = std::max(c.max_gap, tr[i].t - tr[i - 1].t);
    for (int k = 0; k <= 8; ++k) c.min_obstacle_distance = std::min(c.min_obstacle_distance, world.distance(a + (b - a) * (k / 8.0), false));
    const double h = std::hypot(b.x() - a.x(), b.y() - a.y());
    if (h > 1e-9) c.max_climb = std::max(c.max_climb, std::atan2(std::abs(b.z() - a.z()), h));
    if (next < gates.size()) {
      const Gate& g = gates[next];
      const double da = (a - g.position).dot(g.normal), db = (b - g.position).dot(g.normal);
      if (da < 0 && db >= 0) {
        const Eigen::Vector3d p = a + (b - a) * (-da / (db - da));
        if ((p - g.position).norm() <= g.radius && std::acos((b - a).normalized().dot(g.normal)) <= align_tolerance)
          c.gates_in_order.push_back(next++);
      }
    }
    if (i >= 2) {
      // Curvature of the plan view over three consecutive samples (1 m apart at 2 m/s).
      const double radius = test::circumradius(test::horizontal(tr[i - 2].position), test::horizontal(a), test::horizontal(b));
      c.min_turn_radius = std::min(c.min_turn_radius, radius);
    }
  }
  return c;
}

RuntimeProblem problem_for(ShapeWorld& world, std::vector<Gate> gates) {
  RuntimeProblem p;
  p.start.position = {0, 0, 50};
  p.start.speed = kLimits.speed;
  p.gates = std::move(gates);
  p.world = &world;
  return p;
}

// The course of the detour and fallback tests: one gate 300 m east, level, and an unknown 12 m sphere
// halfway along the straight leg to it.
ShapeWorld sphere_on_the_leg() {
  ShapeWorld world;
  world.spheres.push_back({{150, 0, 50}, 12, false});
  return world;
}
std::vector<Gate> one_gate_east() { return {{{300, 0, 50}, direction(0), 8}}; }

TEST(RuntimeFlight, PassesGatesInOrderInsideAndAligned) {
  ShapeWorld world;
  world.boxes.push_back({{250, -100, 0}, {330, -10, 120}});  // beside the way, known
  const std::vector<Gate> gates{{{200, 20, 60}, direction(0), 8},
                                {{400, 100, 70}, direction(30), 8},
                                {{500, 300, 60}, direction(90, -10), 8}};
  const PointMassModel model(kLimits);
  test::LegRoutePlanner global(kLimits);
  test::PrimitivePlanner local(model);
  // The stub plans with primitives only (no shots): within its reach, 100 m, and no far shot before it.
  runtime::RuntimeSettings settings;
  settings.gate_refine_distance = 100.0;
  settings.gate_shot_distance = 0.0;
  FlightRuntime runtime(model, global, local, settings);
  auto problem = problem_for(world, gates);
  runtime.reset(problem);
  const FlightStatus status = runtime.run();
  const RuntimeResult& r = runtime.result();
  ASSERT_EQ(status, FlightStatus::ok) << r.reason;
  ASSERT_EQ(r.gates_passed.size(), 3u);
  const FlightCheck c = check_flight(r, gates, problem.align_tolerance, world);
  EXPECT_EQ(c.gates_in_order, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_GT(c.min_obstacle_distance, 0.0);
  EXPECT_GE(c.min_turn_radius, 0.98 * kLimits.min_turn_radius);
  EXPECT_LE(c.max_climb, kLimits.max_climb + 1e-6);
  EXPECT_LE(c.max_gap, 0.5 + 1e-9);
  // The gate approaches were refined locally, and they met the gate better than the tolerance.
  const auto refined = std::count_if(r.events.begin(), r.events.end(), [](const PlanEvent& e) {
    return e.kind == PlanEvent::Kind::local_gate && e.success;
  });
  EXPECT_EQ(refined, 3);
  for (const auto& g : r.gates_passed) {
    EXPECT_LT(g.offset, gates[g.gate].radius);
    EXPECT_LT(g.angle, problem.align_tolerance);
  }
  EXPECT_EQ(r.replans, 0u);
  EXPECT_FALSE(r.emergency_update_ms.empty());
}

TEST(RuntimeFlight, UnknownSphereOnThePathCausesALocalDetourAroundIt) {
  ShapeWorld world = sphere_on_the_leg();
  const std::vector<Gate> gates = one_gate_east();
  const PointMassModel model(kLimits);
  test::LegRoutePlanner global(kLimits);
  test::PrimitivePlanner local(model);
  FlightRuntime runtime(model, global, local);
  auto problem = problem_for(world, gates);
  runtime.reset(problem);
  ASSERT_EQ(runtime.run(), FlightStatus::ok) << runtime.result().reason;
  const RuntimeResult& r = runtime.result();
  EXPECT_TRUE(world.spheres[0].known);
  EXPECT_GE(r.replans, 1u);
  EXPECT_TRUE(std::any_of(r.events.begin(), r.events.end(), [](const PlanEvent& e) {
    return e.kind == PlanEvent::Kind::local_detour && e.success;
  }));
  EXPECT_EQ(global.calls, 1);  // the local planner handled it
  const FlightCheck c = check_flight(r, gates, problem.align_tolerance, world);
  EXPECT_EQ(c.gates_in_order.size(), 1u);
  EXPECT_GT(c.min_obstacle_distance, 0.0);
  EXPECT_GE(c.min_turn_radius, 0.98 * kLimits.min_turn_radius);
}

TEST(RuntimeFlight, LocalFailureFallsBackToAGlobalReplan) {
  ShapeWorld world = sphere_on_the_leg();
  const std::vector<Gate> gates = one_gate_east();
  const PointMassModel model(kLimits);
  test::LegRoutePlanner global(kLimits);
  test::FailingLocalPlanner local;
  FlightRuntime runtime(model, global, local);
  auto problem = problem_for(world, gates);
  runtime.reset(problem);
  ASSERT_EQ(runtime.run(), FlightStatus::ok) << runtime.result().reason;
  const RuntimeResult& r = runtime.result();
  EXPECT_GE(global.calls, 2);
  EXPECT_TRUE(std::any_of(r.events.begin(), r.events.end(), [](const PlanEvent& e) {
    return e.kind == PlanEvent::Kind::global_replan && e.success;
  }));
  EXPECT_EQ(r.global_routes.size(), 2u);
  EXPECT_EQ(r.emergencies, 0u);
  const FlightCheck c = check_flight(r, gates, problem.align_tolerance, world);
  EXPECT_EQ(c.gates_in_order.size(), 1u);
  EXPECT_GT(c.min_obstacle_distance, 0.0);
}

// Regression (F-16, generated seed 5): a detour subgoal the local planner cannot reach is tried once more
// `subgoal_beyond` further along the path before the global planner is asked.
TEST(RuntimeFlight, AnUnreachedDetourSubgoalIsTriedOnceMoreFurtherOn) {
  ShapeWorld world = sphere_on_the_leg();
  const std::vector<Gate> gates = one_gate_east();
  const PointMassModel model(kLimits);
  test::LegRoutePlanner global(kLimits);
  test::PrimitivePlanner primitives(model);
  test::EveryOtherFailsPlanner local(primitives);
  FlightRuntime runtime(model, global, local);
  auto problem = problem_for(world, gates);
  runtime.reset(problem);
  ASSERT_EQ(runtime.run(), FlightStatus::ok) << runtime.result().reason;
  const RuntimeResult& r = runtime.result();
  EXPECT_EQ(global.calls, 1);
  ASSERT_GE(local.goals.size(), 2u);
  ASSERT_GE(r.events.size(), 3u);
  EXPECT_EQ(r.events[1].kind, PlanEvent::Kind::local_detour);
  EXPECT_FALSE(r.events[1].success);
  EXPECT_EQ(r.events[2].kind, PlanEvent::Kind::local_detour);
  EXPECT_TRUE(r.events[2].success);
  // Along the straight leg: the second subgoal lies subgoal_beyond (40 m) past the first.
  EXPECT_NEAR(local.goals[1].pose.position.x() - local.goals[0].pose.position.x(), 40.0, 2.0);
  const FlightCheck c = check_flight(r, gates, problem.align_tolerance, world);
  EXPECT_EQ(c.gates_in_order.size(), 1u);
  EXPECT_GT(c.min_obstacle_distance, 0.0);
  EXPECT_GE(c.min_turn_radius, 0.98 * kLimits.min_turn_radius);
}

// Regression (ten-gates course): detours that each succeed but never clear the path used to end in the
// emergency plan after eight rounds without ever asking the global planner.
TEST(RuntimeFlight, DetoursThatNeverClearTheBlockageFallBackToAGlobalReplan) {
  ShapeWorld world = sphere_on_the_leg();
  const std::vector<Gate> gates = one_gate_east();
  const PointMassModel model(kLimits);
  test::LegRoutePlanner global(kLimits);
  test::NoProgressLocalPlanner local;
  runtime::RuntimeSettings settings;
  settings.gate_refine_distance = -1.0;  // the stub would skip the gate
  FlightRuntime runtime(model, global, local, settings);
  auto problem = problem_for(world, gates);
  runtime.reset(problem);
  ASSERT_EQ(runtime.run(), FlightStatus::ok) << runtime.result().reason;
  const RuntimeResult& r = runtime.result();
  EXPECT_GE(local.calls, 8);
  EXPECT_GE(global.calls, 2);
  EXPECT_EQ(r.emergencies, 0u);
  const FlightCheck c = check_flight(r, gates, problem.align_tolerance, world);
  EXPECT_EQ(c.gates_in_order.size(), 1u);
  EXPECT_GT(c.min_obstacle_distance, 0.0);
}

TEST(RuntimeFlight, BothPlannersFailingHandsOverToACollisionFreeLoiter) {
  ShapeWorld world = sphere_on_the_leg();
  world.boxes.push_back({{60, -200, 0}, {300, -15, 150}});  // a wall on the right: the loiter must go left
  const std::vector<Gate> gates = one_gate_east();
  const PointMassModel model(kLimits);
  test::LegRoutePlanner global(kLimits);
  global.fail_after = 1;
  test::FailingLocalPlanner local;
  FlightRuntime runtime(model, global, local);
  auto problem = problem_for(world, gates);
  runtime.reset(problem);
  ASSERT_EQ(runtime.run(), FlightStatus::emergency);
  const RuntimeResult& r = runtime.result();
  EXPECT_EQ(r.emergencies, 1u);
  ASSERT_TRUE(r.emergency.has_value());
  EXPECT_TRUE(r.emergency->safe);
  EXPECT_TRUE(r.emergency->left);
  EXPECT_GE(r.emergency->radius, kLimits.min_turn_radius);
  EXPECT_FALSE(r.reason.empty());
  const FlightCheck c = check_flight(r, gates, problem.align_tolerance, world);
  EXPECT_GT(c.min_obstacle_distance, 0.0);
  EXPECT_TRUE(c.gates_in_order.empty());
  // The last full circle is flown on the loiter.
  const double circle_time = 2 * std::numbers::pi * r.emergency->radius / kLimits.speed;
  for (const auto& s : r.trajectory) {
    if (s.t < r.trajectory.back().t - 0.8 * circle_time) continue;
    const Eigen::Vector3d d = s.position - r.emergency->centre;
    EXPECT_NEAR(std::hypot(d.x(), d.y()), r.emergency->radius, 1.5) << "t=" << s.t;
  }
  // Kept up to date: refreshed at least every second of flight and whenever the map changed.
  EXPECT_GE(r.emergency_update_ms.size(), static_cast<std::size_t>(r.trajectory.back().t / 1.0));
}

// Issue 12's off-axis course: a route 30 m to the side of both gates (the second at 120 degrees), a known
// box beside the first approach, and a local search that always fails.
struct OffAxisCourse {
  ShapeWorld world;
  std::vector<Gate> gates{{{300, 0, 60}, direction(0), 8}, {{450, 200, 70}, direction(120), 8}};
  OffAxisCourse() { world.boxes.push_back({{250, 40, 0}, {330, 120, 150}}); }

  RuntimeResult fly(const runtime::RuntimeSettings& settings) {
    const PointMassModel model(kLimits);
    test::LegRoutePlanner global(kLimits);
    global.aim_off = {0, -30, 0};
    test::FailingLocalPlanner local;
    FlightRuntime runtime(model, global, local, settings);
    auto problem = problem_for(world, gates);
    runtime.reset(problem);
    runtime.run();
    return runtime.result();
  }
  // Flown as the checker sees it: both gates in order, clear of the boxes, within the aircraft's limits.
  void expect_flown(const RuntimeResult& r) {
    ASSERT_EQ(r.status, FlightStatus::ok) << r.reason;
    const FlightCheck c = check_flight(r, gates, RuntimeProblem{}.align_tolerance, world);
    EXPECT_EQ(c.gates_in_order, (std::vector<std::size_t>{0, 1}));
    EXPECT_GT(c.min_obstacle_distance, 0.0);
    EXPECT_GE(c.min_turn_radius, 0.98 * kLimits.min_turn_radius);
    EXPECT_LE(c.max_climb, kLimits.max_climb + 1e-6);
    ASSERT_EQ(r.gates_passed.size(), 2u);
  }
};

// The come-around (out along the axis and back in on a Dubins-airplane path, flown and checked) gets
// through where the refinement cannot.
TEST(RuntimeFlight, AGateTheRefinementCannotReachIsFlownByTheComeAround) {
  OffAxisCourse course;
  runtime::RuntimeSettings settings;
  settings.gate_shot_distance = 0.0;  // the far shot would get there first (next test)
  const RuntimeResult r = course.fly(settings);
  ASSERT_NO_FATAL_FAILURE(course.expect_flown(r));
  for (const auto& g : r.gates_passed) {
    EXPECT_EQ(g.approach, runtime::GateApproach::come_around);
    EXPECT_EQ(g.misses, 0u);  // tried as soon as both refinements failed, before the route missed
  }
}

// With the far shot (the default), each approach is one analytic shot from gate_shot_distance out, flown
// and checked, and no search is asked. A gate whose direct curve a known wall blocks falls back to the
// search nearer the gate.
TEST(RuntimeFlight, TheApproachIsFirstTriedAsOneShotFromFurtherOut) {
  OffAxisCourse course;
  const runtime::RuntimeSettings settings;
  ASSERT_EQ(settings.gate_shot_distance, 200.0);
  const RuntimeResult r = course.fly(settings);
  ASSERT_NO_FATAL_FAILURE(course.expect_flown(r));
  for (const auto& g : r.gates_passed) {
    EXPECT_EQ(g.approach, runtime::GateApproach::shot);
    EXPECT_LT(g.offset, 0.5 * course.gates[g.gate].radius);
    EXPECT_EQ(g.misses, 0u);
  }
  std::vector<PlanEvent> shots;
  for (const PlanEvent& e : r.events) {
    EXPECT_NE(e.kind, PlanEvent::Kind::local_gate);
    EXPECT_NE(e.kind, PlanEvent::Kind::come_around);
    if (e.kind == PlanEvent::Kind::gate_shot) shots.push_back(e);
  }
  ASSERT_EQ(shots.size(), 2u);
  for (std::size_t k = 0; k < shots.size(); ++k) {
    EXPECT_TRUE(shots[k].success);
    EXPECT_EQ(shots[k].gate, k);
    // Tried at about 200 m: the aircraft flies 2 m/s, and the passage is 200 m of curve or a little more on.
    EXPECT_GT(r.gates_passed[k].t - shots[k].t, 190.0 / kLimits.speed);
  }

  // A wall across the first leg's direct curve (near y = -8 at x = 160), clear of the route (y = -18.5
  // there): that shot is turned down and the search (here failing) is asked, then the come-around.
  OffAxisCourse walled;
  walled.world.boxes.push_back({{150, -12, 0}, {170, 8, 150}});
  const RuntimeResult w = walled.fly(settings);
  ASSERT_NO_FATAL_FAILURE(walled.expect_flown(w));
  EXPECT_EQ(w.gates_passed[0].approach, runtime::GateApproach::come_around);
  EXPECT_EQ(w.gates_passed[1].approach, runtime::GateApproach::shot);
  const auto failed_shot = std::find_if(w.events.begin(), w.events.end(), [](const PlanEvent& e) {
    return e.kind == PlanEvent::Kind::gate_shot && e.gate == 0;
  });
  ASSERT_NE(failed_shot, w.events.end());
  EXPECT_FALSE(failed_shot->success);
  EXPECT_TRUE(std::any_of(failed_shot, w.events.end(), [](const PlanEvent& e) { return e.kind == PlanEvent::Kind::local_gate; }));
}

// A gate pitched 80 degrees cannot be crossed within the 20-degree alignment by an aircraft that climbs
// at most 45: the flight ends failed within a few misses (not by the time limit), naming the gate.
TEST(RuntimeFlight, AGateThatCannotBeFlownEndsTheFlightAtOnceNamingIt) {
  ShapeWorld world;
  const std::vector<Gate> gates{{{300, 0, 60}, direction(0, 80), 8}};
  const PointMassModel model(kLimits);
  test::LegRoutePlanner global(kLimits);
  test::PrimitivePlanner local(model);
  FlightRuntime runtime(model, global, local);
  runtime.reset(problem_for(world, gates));
  ASSERT_EQ(runtime.run(), FlightStatus::failed);
  const RuntimeResult& r = runtime.result();
  EXPECT_NE(r.reason, "time limit");
  EXPECT_NE(r.reason.find("gate 1 cannot be flown"), std::string::npos) << r.reason;
  ASSERT_TRUE(r.failed_gate.has_value());
  EXPECT_EQ(*r.failed_gate, 0u);
  EXPECT_TRUE(r.gates_passed.empty());
  EXPECT_LE(r.replans, 12u);
  const auto come_arounds = std::count_if(r.events.begin(), r.events.end(),
                                          [](const PlanEvent& e) { return e.kind == PlanEvent::Kind::come_around; });
  EXPECT_GE(come_arounds, 1);
}

TEST(RuntimeFlight, IsDeterministic) {
  const auto fly = [] {
    ShapeWorld world = sphere_on_the_leg();
    const PointMassModel model(kLimits);
    test::LegRoutePlanner global(kLimits);
    test::PrimitivePlanner local(model);
    FlightRuntime runtime(model, global, local);
    runtime.reset(problem_for(world, one_gate_east()));
    runtime.run();
    return runtime.result().trajectory;
  };
  const auto a = fly(), b = fly();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t);
    EXPECT_EQ(a[i].position, b[i].position);
  }
}

}  // namespace
}  // namespace slalom::planning
