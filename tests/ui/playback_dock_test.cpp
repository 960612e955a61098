#include "slalom/ui/playback/playback_dock.hpp"

#include "editor_test_support.hpp"
#include "slalom/ui/playback/flight_overlays.hpp"
#include "slalom/ui/playback/playback_timeline.hpp"

#include <QTimer>

#include "playback_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>

namespace slalom::ui {
namespace {

using planning::runtime::FlightStatus;
using planning::runtime::PlanEvent;

using testing::straight_course;

struct View {
  QApplication& app = test::app();
  scene::Course course = straight_course();
  Viewport viewport;
  PlaybackDock dock{&viewport};
  View() {
    viewport.set_course(&course);
    viewport.resize(640, 480);
    viewport.show();
    dock.set_course(straight_course(), {});
  }
};

double min_distance(const FlightSnapshot& s, const InjectedShape& shape) {
  double best = 1e9;
  for (const auto& p : s.flown.trajectory) best = std::min(best, distance(shape, p.position));
  return best;
}

TEST(PlaybackDock, InjectingDuringPlaybackMakesAReplanWhoseFlownPathAvoidsTheObstacle) {
  View v;
  v.dock.start();
  v.dock.set_speed(100);
  v.dock.set_playing(true);
  ASSERT_TRUE(test::wait_until([&] { return v.dock.time() >= 10.0; }, 60'000));
  const FlightSnapshot& live = *v.dock.snapshot();
  EXPECT_EQ(live.status, FlightStatus::running);
  // The runtime flies only a little ahead of the playback.
  EXPECT_LT(live.time, v.dock.time() + 30.0);
  const double injected_at = v.dock.time();
  ASSERT_TRUE(v.dock.inject_ahead(120.0));  // a 15 m sphere on the path, beyond the 60 m sensor range

  ASSERT_TRUE(test::wait_until([&] { return v.dock.worker()->finished() && !v.dock.playing(); }, 120'000));
  const FlightSnapshot& done = *v.dock.snapshot();
  EXPECT_EQ(done.status, FlightStatus::ok) << done.reason;
  ASSERT_EQ(done.injected.size(), 1u);
  EXPECT_TRUE(done.injected[0].sensed);
  EXPECT_TRUE(std::any_of(done.flown.events.begin(), done.flown.events.end(), [&](const PlanEvent& e) {
    return e.t >= injected_at && e.success &&
           (e.kind == PlanEvent::Kind::local_detour || e.kind == PlanEvent::Kind::global_replan);
  }));
  EXPECT_GT(min_distance(done, done.injected[0].shape), 1.0);
  // The timeline marks the detour; playback stopped at the end of the flight.
  EXPECT_GE(v.dock.timeline().markers().size(), 2u);
  ASSERT_EQ(v.dock.timeline().sensing_times().size(), 1u);
  EXPECT_GE(v.dock.timeline().sensing_times()[0], injected_at);
  EXPECT_DOUBLE_EQ(v.dock.time(), done.flown.trajectory.back().t);
  EXPECT_TRUE(v.dock.status_text().contains("injected 1 (1 sensed)"));
}

TEST(PlaybackDock, TheInjectToolDropsAnObstacleWhereTheUserClicks) {
  View v;
  v.dock.start();
  ASSERT_TRUE(test::wait_until([&] { return v.dock.snapshot().has_value(); }, 60'000));
  v.dock.set_inject_tool(true);
  v.viewport.set_view(ViewPreset::top);
  QCoreApplication::processEvents();
  const Eigen::Vector3d target(300, 150, 60);  // at the aircraft's height: the tool drops it there
  // Unless the flight path passes within a few pixels: then it lands on the path (PlaybackDock::injection_point).
  const auto expected = v.dock.injection_point(v.viewport, *v.viewport.project(target));
  ASSERT_TRUE(expected.has_value());
  ASSERT_TRUE(test::press_at(v.viewport, target));
  v.dock.set_speed(5);
  v.dock.set_playing(true);
  ASSERT_TRUE(test::wait_until([&] { return v.dock.snapshot() && v.dock.snapshot()->injected.size() == 1; }, 60'000));
  const auto* sphere = std::get_if<scene::SphereShape>(&v.dock.snapshot()->injected[0].shape);
  ASSERT_TRUE(sphere);
  EXPECT_LT((sphere->center - *expected).norm(), 1e-6);
  const auto drawn_at = v.viewport.project(sphere->center);
  ASSERT_TRUE(drawn_at.has_value());
  const auto clicked = *v.viewport.project(target);
  EXPECT_LT(std::hypot(drawn_at->x() - clicked.x(), drawn_at->y() - clicked.y()), 25.0) << "under the cursor";
  EXPECT_DOUBLE_EQ(sphere->radius, 15.0);
  v.dock.set_inject_tool(false);
}

TEST(PlaybackDock, PausesSeeksAndChasesTheAircraft) {
  View v;
  v.dock.start();
  v.dock.set_speed(50);
  v.dock.set_playing(true);
  ASSERT_TRUE(test::wait_until([&] { return v.dock.time() >= 20.0; }, 60'000));
  v.dock.set_playing(false);
  const double paused = v.dock.time();
  test::wait_until([] { return false; }, 100);
  EXPECT_DOUBLE_EQ(v.dock.time(), paused);
  v.dock.seek(5.0);
  EXPECT_DOUBLE_EQ(v.dock.time(), 5.0);
  v.dock.seek(1e9);  // clamped to what is flown
  EXPECT_LE(v.dock.time(), v.dock.snapshot()->time);
  v.dock.set_chase(true);
  v.dock.seek(5.0);
  const auto sample = Playback(v.dock.snapshot()->flown, 60).sample_at(5.0);
  EXPECT_TRUE(v.viewport.camera().target.isApprox(sample.position));
  EXPECT_LT((v.viewport.camera().eye() - sample.position).dot(sample.position - Eigen::Vector3d(40, 120, 60)), 0.0 + 1e-6)
      << "the eye is behind the aircraft";
}

// How long this thread has waited, runnable, for a CPU (Linux schedstat, in ms): time the scheduler gave to
// other processes, which a loaded machine adds to every gap and no code of ours can remove.
double ms_queued_for_a_cpu() {
  std::ifstream in("/proc/thread-self/schedstat");
  double on_cpu_ns = 0.0, queued_ns = 0.0;
  in >> on_cpu_ns >> queued_ns;
  return queued_ns / 1e6;
}

// Planning happens on the worker: the GUI thread's timers keep firing while the first global route and
// every replan are computed. A 10 ms timer records its largest gap over a whole flight at 100x, from the
// first frame on (making the GL context and its shaders is not planning). A gap counts what the GUI thread
// spent running or blocked, not the time it waited in the run queue behind other processes (CI runs the
// flying suites beside this one on 2 cores); planning on this thread, or waiting for the worker, still counts.
TEST(PlaybackDock, TheEventLoopNeverStallsWhilePlanning) {
  View v;
  bool painted = false;
  QObject::connect(&v.viewport, &Viewport::frame_rendered, [&] { painted = true; });
  ASSERT_TRUE(test::wait_until([&] { return painted; }));
  QTimer probe;
  probe.setInterval(10);
  auto last = std::chrono::steady_clock::now();
  double last_queued_ms = ms_queued_for_a_cpu();
  double max_gap_ms = 0.0, max_wall_gap_ms = 0.0;
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const auto now = std::chrono::steady_clock::now();
    const double queued_ms = ms_queued_for_a_cpu();
    const double wall_ms = std::chrono::duration<double, std::milli>(now - last).count();
    max_wall_gap_ms = std::max(max_wall_gap_ms, wall_ms);
    max_gap_ms = std::max(max_gap_ms, wall_ms - (queued_ms - last_queued_ms));
    last = now;
    last_queued_ms = queued_ms;
  });
  probe.start();
  last = std::chrono::steady_clock::now();
  last_queued_ms = ms_queued_for_a_cpu();
  v.dock.start();
  v.dock.set_speed(100);
  v.dock.set_playing(true);
  ASSERT_TRUE(test::wait_until([&] { return v.dock.time() > 5.0; }, 60'000));
  v.dock.inject_ahead(120.0);
  ASSERT_TRUE(test::wait_until([&] { return v.dock.worker()->finished() && !v.dock.playing(); }, 120'000));
  probe.stop();
  RecordProperty("max_event_loop_gap_ms", std::to_string(max_gap_ms));
  std::printf("largest event-loop gap while flying: %.1f ms (%.1f ms of wall time with the run-queue waits)\n", max_gap_ms,
              max_wall_gap_ms);
  EXPECT_LT(max_gap_ms, 100.0);
}

}  // namespace
}  // namespace slalom::ui
