// Moving obstacles in the studio (issue 17), through the real widgets: the motion in the Properties
// panel, the waypoint handles in the view, the playback that moves them with its timeline, and the
// inject tool dropping a moving obstacle that the aircraft then flies around.
#include "editor_test_support.hpp"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QPushButton>

#include "slalom/scene/course_io.hpp"
#include "slalom/ui/editor/property_panel.hpp"
#include "slalom/ui/playback/flight_session.hpp"
#include "slalom/ui/playback/playback.hpp"
#include "slalom/ui/playback/playback_dock.hpp"
#include "slalom/ui/render/motion_marks.hpp"

#include "slalom/planning/moving_obstacle.hpp"

#include "playback_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace slalom::ui {
namespace {

using planning::runtime::FlightStatus;
using planning::runtime::PlanEvent;
using scene::ItemRef;

constexpr int kFlightTimeoutMs = 180'000;  // a hang guard
const ItemRef kSphere{ItemRef::Kind::obstacle, 0};

// The straight course with one unknown sphere beside the line, which the tests give a motion.
scene::Course sphere_course() {
  scene::Course c = testing::straight_course();
  c.obstacles = {{scene::SphereShape{{300, 200, 60}, 8}, false}};
  return c;
}

class MotionTest : public test::EditorWindowTest {
 protected:
  void open(const scene::Course& course) {
    const QString file = path("motion.course.json");
    scene::save_course(course, file.toStdString());
    ASSERT_TRUE(window_->open_file(file));
    QCoreApplication::processEvents();
  }
  // A field of the Properties panel by name, after the panel's rebuilt rows have really gone.
  template <class W>
  W& field(const QString& name) {
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    auto* w = window_->property_panel().findChild<W*>(name);
    EXPECT_NE(w, nullptr) << name.toStdString();
    return *w;
  }
  void edit(const QString& name, double value) {
    auto& box = field<QDoubleSpinBox>(name);
    box.setValue(value);
    emit box.editingFinished();
  }
  const scene::Obstacle& sphere() const { return window_->document().course().obstacles.at(0); }
  QAction* action(const char* name) const { return window_->findChild<QAction*>(name); }
};

TEST_F(MotionTest, TheMotionIsEditedInThePropertiesPanelAndEachEditUndoes) {
  open(sphere_course());
  window_->document().set_selection(kSphere);
  EXPECT_EQ(window_->property_panel().findChild<QDoubleSpinBox*>("sphere.motion.speed"), nullptr) << "fixed: no motion fields";

  field<QCheckBox>("sphere.moving").setChecked(true);
  ASSERT_TRUE(sphere().motion);
  EXPECT_EQ(sphere().motion->waypoints.size(), 1u);
  EXPECT_TRUE(window_->document().course().world.contains(sphere().motion->waypoints[0]));
  EXPECT_EQ(window_->document().undo_name(), "Set Moves");

  edit("sphere.motion.speed", 2.5);
  edit("sphere.motion.waypoints[0].y", 40.0);
  field<QCheckBox>("sphere.motion.loop").setChecked(true);
  field<QPushButton>("sphere.motion.add_waypoint").click();
  ASSERT_EQ(sphere().motion->waypoints.size(), 2u);
  edit("sphere.motion.waypoints[1].z", 90.0);  // a field of the row the added waypoint brought
  const scene::ObstacleMotion edited = *sphere().motion;
  EXPECT_EQ(edited.speed, 2.5);
  EXPECT_EQ(edited.waypoints[0].y(), 40.0);
  EXPECT_TRUE(edited.loop);
  EXPECT_EQ(edited.waypoints[1].z(), 90.0);
  EXPECT_DOUBLE_EQ(field<QDoubleSpinBox>("sphere.motion.speed").value(), 2.5) << "the panel shows the course";

  // Each field one step, in reverse; the panel follows.
  action("undo")->trigger();
  EXPECT_EQ(sphere().motion->waypoints[1].z(), edited.waypoints[0].z());
  action("undo")->trigger();
  EXPECT_EQ(sphere().motion->waypoints.size(), 1u);
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  EXPECT_EQ(window_->property_panel().findChild<QDoubleSpinBox*>("sphere.motion.waypoints[1].x"), nullptr)
      << "the removed waypoint's row went with it";
  action("undo")->trigger();
  EXPECT_FALSE(sphere().motion->loop);
  EXPECT_FALSE(field<QCheckBox>("sphere.motion.loop").isChecked());
  action("undo")->trigger();
  action("undo")->trigger();
  EXPECT_DOUBLE_EQ(sphere().motion->speed, 1.5);
  action("undo")->trigger();
  EXPECT_FALSE(sphere().motion) << "back to a fixed sphere";
  EXPECT_EQ(window_->document().course(), sphere_course());
  for (int i = 0; i < 6; ++i) action("redo")->trigger();
  EXPECT_EQ(*sphere().motion, edited);
}

TEST_F(MotionTest, AWaypointHandleIsDraggedInTheViewAsOneUndoableStep) {
  scene::Course c = sphere_course();
  c.obstacles[0].motion = scene::ObstacleMotion{{{300, 60, 60}, {450, 60, 60}}, 1.5, true};
  open(c);
  window_->document().set_selection(kSphere);
  Viewport& view = window_->viewport();
  view.set_view(ViewPreset::top);
  QCoreApplication::processEvents();
  // The view draws the path and the handles of the selected obstacle.
  const MotionMarks marks = motion_marks(window_->document().course(), kSphere);
  ASSERT_EQ(marks.paths.size(), 1u);
  EXPECT_EQ(marks.paths[0].points.size(), 4u) << "start, two waypoints, back to the start";
  ASSERT_EQ(marks.handles.size(), 2u);

  const Eigen::Vector3d target(380, 100, 60);
  const auto from = view.project(c.obstacles[0].motion->waypoints[1]);
  const auto to = test::screen_point_of(view, target);
  ASSERT_TRUE(from && to);
  test::drag(view, *from, *to);
  ASSERT_TRUE(sphere().motion);
  EXPECT_LT((sphere().motion->waypoints[1] - target).norm(), 0.02) << "to the centimetre, at the waypoint's height";
  EXPECT_EQ(sphere().motion->waypoints[0], c.obstacles[0].motion->waypoints[0]);
  EXPECT_EQ(std::get<scene::SphereShape>(sphere().shape).center, Eigen::Vector3d(300, 200, 60)) << "the sphere stays";
  EXPECT_EQ(window_->document().undo_name(), "Move waypoint");
  EXPECT_EQ(window_->document().selection(), kSphere);
  EXPECT_DOUBLE_EQ(field<QDoubleSpinBox>("sphere.motion.waypoints[1].y").value(), sphere().motion->waypoints[1].y());

  action("undo")->trigger();
  EXPECT_EQ(window_->document().course(), c) << "the whole drag was one step";

  // Dragging the sphere itself takes its path along.
  const auto body = view.project(Eigen::Vector3d(300, 200, 60));
  const auto moved = test::screen_point_of(view, Eigen::Vector3d(320, 210, 60));
  ASSERT_TRUE(body && moved);
  test::drag(view, *body, *moved);
  const Eigen::Vector3d shift = std::get<scene::SphereShape>(sphere().shape).center - Eigen::Vector3d(300, 200, 60);
  EXPECT_GT(shift.norm(), 10.0);
  EXPECT_LT((sphere().motion->waypoints[0] - (c.obstacles[0].motion->waypoints[0] + shift)).norm(), 1e-9);
}

TEST_F(MotionTest, ThePlaybackDrawsMovingObstaclesWhereTheyAreAtItsTime) {
  scene::Course c = sphere_course();
  c.obstacles[0].motion = scene::ObstacleMotion{{{300, 40, 60}}, 1.5, true};
  open(c);
  const planning::ObstacleMotion model({300, 200, 60}, {{300, 40, 60}}, 1.5, true);  // the planner's own
  action("fly_and_play_back")->trigger();
  PlaybackDock& playback = window_->playback();
  playback.set_speed(20);
  ASSERT_TRUE(test::wait_until([&] { return playback.snapshot() && playback.time() > 40.0; }, kFlightTimeoutMs));
  playback.set_playing(false);
  Viewport& view = window_->viewport();
  for (const double t : {37.0, 12.5, 0.0}) {
    playback.seek(t);
    QCoreApplication::processEvents();
    SCOPED_TRACE(t);
    ASSERT_EQ(view.scene_time(), t);
    const Eigen::Vector3d drawn = std::get<scene::SphereShape>(view.drawn_course().obstacles.at(0).shape).center;
    EXPECT_LT((drawn - model.position_at(t)).norm(), 1e-9);
    // What the view draws there is what it picks there.
    view.set_view(ViewPreset::top);
    const auto at = view.project(model.position_at(t));
    ASSERT_TRUE(at);
    EXPECT_EQ(view.pick_item(*at), kSphere);
  }
  EXPECT_EQ(window_->document().course(), c) << "playing back edits nothing";
  // Closed, the view shows the course as the file puts it.
  window_->findChild<QDockWidget*>("playback_dock")->close();
  QCoreApplication::processEvents();
  EXPECT_FALSE(view.scene_time());
  EXPECT_EQ(view.drawn_course(), c);
}

// The acceptance test: during playback a moving obstacle is dropped by two clicks, starting beside the
// path ahead and heading across it so that it crosses as the aircraft gets there. The aircraft senses it,
// replans, and no flown sample (nor any point between samples, at its own time) touches it where it is
// at that time; the same flight without it would have.
TEST_F(MotionTest, AMovingObstacleInjectedDuringPlaybackIsFlownAroundWithoutContact) {
  open(testing::straight_course());
  action("fly_and_play_back")->trigger();
  PlaybackDock& playback = window_->playback();
  playback.set_speed(10);
  ASSERT_TRUE(test::wait_until([&] { return playback.snapshot() && playback.time() > 8.0; }, kFlightTimeoutMs));
  playback.set_playing(false);
  QCoreApplication::processEvents();
  const double injected_at = playback.time();
  const Eigen::Vector3d here = Playback(playback.snapshot()->flown, 0.0).sample_at(injected_at).position;

  // It crosses the line 120 m ahead when the aircraft (2 m/s) gets there: 60 s, 90 m from the side at 1.5 m/s.
  const double speed = 1.5, lead_s = 60.0;
  const Eigen::Vector3d crossing(here.x() + 2.0 * lead_s, here.y(), here.z());
  const Eigen::Vector3d from = crossing + Eigen::Vector3d(0, speed * lead_s, 0);
  const Eigen::Vector3d to = crossing - Eigen::Vector3d(0, speed * lead_s, 0);
  Viewport& view = window_->viewport();
  view.set_view(ViewPreset::top);
  QCoreApplication::processEvents();
  const auto from_px = test::screen_point_of(view, from), to_px = test::screen_point_of(view, to);
  ASSERT_TRUE(from_px && to_px);
  playback.set_inject_tool(true);
  playback.set_moving(true);
  playback.set_moving_speed(speed);
  test::click(view, *from_px);
  EXPECT_EQ(playback.injected_count(), 0u) << "the first click only says where it starts";
  test::send_mouse(view, QEvent::MouseMove, (*from_px + *to_px) / 2, Qt::NoButton, Qt::NoButton);
  EXPECT_GE(view.ghost().size(), 4u) << "a preview: the sphere where it starts and the line to the cursor";
  test::click(view, *to_px);
  playback.set_inject_tool(false);
  const std::vector<InjectedTraffic> injected = playback.injected_traffic();
  ASSERT_EQ(injected.size(), 1u);
  const InjectedTraffic& traffic = injected[0];
  EXPECT_LT((traffic.from() - from).norm(), 0.5);
  EXPECT_LT((traffic.to - to).norm(), 0.5);
  EXPECT_DOUBLE_EQ(traffic.speed_mps, speed);
  EXPECT_DOUBLE_EQ(traffic.appears_at_s, injected_at);
  EXPECT_LT((traffic.motion().position_at(injected_at) - traffic.from()).norm(), 1e-9);
  EXPECT_LT((traffic.motion().position_at(injected_at + 10) - (traffic.from() + 10 * speed * (to - from).normalized())).norm(), 1e-6);

  playback.set_speed(100);
  playback.set_playing(true);
  ASSERT_TRUE(test::wait_until([&] { return playback.worker() && playback.worker()->finished() && !playback.playing(); },
                               kFlightTimeoutMs));
  const FlightSnapshot& done = *playback.snapshot();
  EXPECT_EQ(done.status, FlightStatus::ok) << done.reason;
  ASSERT_EQ(done.traffic.size(), 1u);
  EXPECT_EQ(done.traffic[0], traffic);
  EXPECT_TRUE(std::any_of(done.flown.events.begin(), done.flown.events.end(), [&](const PlanEvent& e) {
    return e.t >= injected_at && e.success &&
           (e.kind == PlanEvent::Kind::local_detour || e.kind == PlanEvent::Kind::global_replan);
  })) << "the aircraft replanned after the injection";

  // Every 0.1 s of the flight after the injection, each point where it is then.
  const auto closest = [&](const planning::runtime::RuntimeResult& flown) {
    const Playback p(flown, 0.0);
    double best = 1e9;
    for (double t = injected_at; t <= p.end_time(); t += 0.1) best = std::min(best, distance(traffic.shape_at(t), p.sample_at(t).position));
    return best;
  };
  const double flown_closest = closest(done.flown);
  EXPECT_GT(flown_closest, 0.5) << "no contact";
  ASSERT_EQ(done.flown.traffic.size(), 1u);
  EXPECT_GT(done.flown.traffic[0].closest, 0.5);
  EXPECT_GE(done.flown.traffic[0].detours, 1u);
  EXPECT_TRUE(playback.status_text().contains("injected 1 (1 sensed)")) << playback.status_text().toStdString();
  EXPECT_TRUE(playback.status_text().contains("moving 1: closest")) << playback.status_text().toStdString();

  FlightSession plain(testing::straight_course(), {});
  plain.advance_to(1e9);
  EXPECT_EQ(closest(plain.snapshot().flown), 0.0) << "without avoiding it the aircraft would have hit it";
  std::printf("injected at %.1f s: closest approach %.2f m (runtime %.2f m at %.1f s), %zu detours, %zu replans\n", injected_at,
              flown_closest, done.flown.traffic[0].closest, done.flown.traffic[0].closest_t, done.flown.traffic[0].detours,
              done.flown.replans);
}

}  // namespace
}  // namespace slalom::ui
