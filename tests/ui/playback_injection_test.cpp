#include "slalom/ui/playback/flight_overlays.hpp"
#include "slalom/ui/playback/flight_session.hpp"
#include "slalom/ui/playback/flight_worker.hpp"

#include "playback_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace slalom::ui {
namespace {

using planning::runtime::FlightStatus;
using planning::runtime::PlanEvent;

using testing::straight_course;

double min_distance(const std::vector<planning::runtime::TrajectorySample>& trajectory, const InjectedShape& shape,
                    double after_t) {
  double best = 1e9;
  for (const auto& s : trajectory)
    if (s.t >= after_t) best = std::min(best, distance(shape, s.position));
  return best;
}

bool replanned_after(const FlightSnapshot& s, double t) {
  return std::any_of(s.flown.events.begin(), s.flown.events.end(), [&](const PlanEvent& e) {
    return e.t >= t && e.success && (e.kind == PlanEvent::Kind::local_detour || e.kind == PlanEvent::Kind::global_replan);
  });
}

TEST(PlaybackInjection, PointAheadWalksThePathFromTheNearestPoint) {
  const std::vector<Eigen::Vector3d> path{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}};
  EXPECT_TRUE(point_ahead(path, {2, 1, 0}, 5).isApprox(Eigen::Vector3d(7, 0, 0)));
  EXPECT_TRUE(point_ahead(path, {2, 1, 0}, 12).isApprox(Eigen::Vector3d(10, 4, 0)));
  EXPECT_TRUE(point_ahead(path, {2, 1, 0}, 100).isApprox(Eigen::Vector3d(10, 10, 0)));
}

TEST(PlaybackInjection, AnObstacleDroppedAheadIsSensedAndTheFlownPathAvoidsIt) {
  FlightSession session(straight_course(), {});
  session.advance_to(10.0);
  ASSERT_FALSE(session.finished());
  const FlightSnapshot before = session.snapshot();
  // Beyond the sensor range, on the path being flown: unknown until the aircraft comes within 60 m.
  const Eigen::Vector3d centre = point_ahead(before.path, session.runtime().state().position, 120.0);
  const InjectedShape sphere = scene::SphereShape{centre, 15.0};
  session.inject(sphere);
  session.step();
  ASSERT_EQ(session.snapshot().injected.size(), 1u);
  EXPECT_FALSE(session.snapshot().injected[0].sensed);  // 120 m ahead, sensor range 60 m

  session.advance_to(1e9);
  const FlightSnapshot after = session.snapshot();
  EXPECT_EQ(after.status, FlightStatus::ok) << after.reason;
  ASSERT_TRUE(after.injected[0].sensed);
  ASSERT_EQ(after.sensed_at.size(), 1u);  // sensed once, about 60 m (30 s at 2 m/s) before reaching it
  EXPECT_GT(after.sensed_at[0], before.time);
  EXPECT_TRUE(replanned_after(after, before.time));
  // Samples are 0.5 s (1 m) apart: a path touching the sphere would show a sample within a metre of it.
  EXPECT_GT(min_distance(after.flown.trajectory, sphere, 0.0), 1.0);

  // The same flight without the obstacle would have gone through it.
  FlightSession plain(straight_course(), {});
  plain.advance_to(1e9);
  EXPECT_EQ(min_distance(plain.snapshot().flown.trajectory, sphere, 0.0), 0.0);
}

TEST(PlaybackInjection, OverlaysGhostTheObstacleUntilSensed) {
  FlightSession session(straight_course(), {});
  session.advance_to(2.0);
  const Eigen::Vector3d centre = point_ahead(session.snapshot().path, session.runtime().state().position, 150.0);
  session.inject(scene::BoxShape{centre - Eigen::Vector3d(10, 10, 10), centre + Eigen::Vector3d(10, 10, 10)});
  session.step();
  const auto count = [](const Overlays& o, const Eigen::Vector4f& rgba) {
    return std::count_if(o.polylines.begin(), o.polylines.end(), [&](const Polyline& p) { return p.rgba == rgba; });
  };
  const Overlays ghost = flight_overlays(session.snapshot(), session.course(), session.time());
  EXPECT_EQ(count(ghost, kGhostRgba), 6);  // the box's outline: two loops and four edges
  EXPECT_EQ(count(ghost, kSensedRgba), 0);
  EXPECT_EQ(count(ghost, kGlobalRouteRgba), 1);
  ASSERT_TRUE(ghost.aircraft_position);
  session.advance_to(1e9);
  const FlightSnapshot done = session.snapshot();
  const Overlays sensed = flight_overlays(done, session.course(), done.time);
  EXPECT_EQ(count(sensed, kSensedRgba), 6);
  ASSERT_TRUE(done.local);
  EXPECT_FALSE(sensed.segments.empty());  // the latest local plan's motion tree
}

TEST(PlaybackInjection, WorkerFliesOffTheCallingThreadUpToTheTarget) {
  FlightWorker worker([] { return std::make_unique<FlightSession>(straight_course(), std::filesystem::path{}); });
  const auto wait = [&](const std::function<bool()>& done) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!done() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return done();
  };
  ASSERT_TRUE(wait([&] { return worker.ready(); }));
  EXPECT_EQ(worker.error(), "");
  worker.set_target_time(5.0);
  ASSERT_TRUE(wait([&] { return worker.snapshot() && worker.snapshot()->time >= 5.0 - 1e-9; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_LT(worker.snapshot()->time, 5.0 + 0.1 + 1e-9);  // waits at the target
  EXPECT_FALSE(worker.finished());
  worker.set_target_time(1e9);
  ASSERT_TRUE(wait([&] { return worker.finished(); }));
  EXPECT_EQ(worker.snapshot()->status, FlightStatus::ok);
}

TEST(PlaybackInjection, WorkerReportsASessionThatCannotBeMade) {
  FlightWorker worker([]() -> std::unique_ptr<FlightSession> { throw std::runtime_error("course.json: broken"); });
  while (!worker.ready()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_TRUE(worker.finished());
  EXPECT_EQ(worker.error(), "course.json: broken");
  EXPECT_FALSE(worker.snapshot());
}

}  // namespace
}  // namespace slalom::ui
