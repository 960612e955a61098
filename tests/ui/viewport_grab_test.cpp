#include "render_fixtures.hpp"

#include "slalom/ui/render/viewport.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <gtest/gtest.h>

namespace slalom::ui {
namespace {

using Kind = scene::ItemRef::Kind;

// One QApplication for the whole test executable, shared with other GUI tests that use the same idiom.
QApplication& application() {
  if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance())) return *app;
  static int argc = 1;
  static char name[] = "slalom_ui_tests";
  static char* argv[] = {name, nullptr};
  return *new QApplication(argc, argv);  // never destroyed: widgets of other tests may outlive any scope
}

// Shows the viewport and waits for its first frame.
bool show_and_render(Viewport& view) {
  bool rendered = false;
  const auto connection = QObject::connect(&view, &Viewport::frame_rendered, [&] { rendered = true; });
  view.show();
  QElapsedTimer timer;
  timer.start();
  while (!rendered && timer.elapsed() < 10000) application().processEvents(QEventLoop::AllEvents, 50);
  QObject::disconnect(connection);  // `rendered` dies with this frame
  return rendered;
}

class ViewportGrab : public ::testing::Test {
 protected:
  void SetUp() override { application(); }
  scene::Course course = testing::sample_course();
};

TEST_F(ViewportGrab, GrabShowsTheCourse) {
  Viewport view;
  view.resize(480, 360);
  view.set_course(&course);
  ASSERT_TRUE(show_and_render(view));
  const QImage image = view.grabFramebuffer();
  ASSERT_FALSE(image.isNull());
  const auto s = testing::image_stats(image);
  EXPECT_GT(s.non_background_fraction, 0.05);
  EXPECT_GT(s.distinct_colours, 50u);
  EXPECT_GT(s.gate_coloured_pixels, 30u);
}

TEST_F(ViewportGrab, SelectionAndOverlaysChangeTheFrame) {
  Viewport view;
  view.resize(320, 240);
  view.set_course(&course);
  ASSERT_TRUE(show_and_render(view));
  const QImage plain = view.grabFramebuffer();
  view.set_selection(scene::ItemRef{Kind::gate, 0});
  Overlays o;
  o.polylines.push_back({{{40, 40, 60}, {300, 100, 60}, {300, 400, 90}}, {0, 1, 0, 1}});
  view.set_overlays(o);
  const QImage decorated = view.grabFramebuffer();
  EXPECT_NE(plain, decorated);
  EXPECT_LT(testing::image_stats(decorated).gate_coloured_pixels, testing::image_stats(plain).gate_coloured_pixels);
}

TEST_F(ViewportGrab, PickingFollowsTheCamera) {
  Viewport view;
  view.resize(400, 300);
  view.set_course(&course);
  view.set_view(ViewPreset::top);
  const Eigen::Vector3d sphere = std::get<scene::SphereShape>(course.obstacles[2].shape).center;
  const auto at = view.project(sphere);
  ASSERT_TRUE(at);
  EXPECT_EQ(view.pick_item(*at), (scene::ItemRef{Kind::obstacle, 2}));
  const auto ground = view.pick_on_plane(*at, 0.0);
  ASSERT_TRUE(ground);
  // Straight down in the top view only at the centre; elsewhere the ray is oblique, so compare the ray.
  const Ray ray = view.pick_ray(*at);
  EXPECT_NEAR(ground->z(), 0.0, 1e-9);
  EXPECT_LT((ray.origin + (ground->z() - ray.origin.z()) / ray.direction.z() * ray.direction - *ground).norm(), 1e-6);
  EXPECT_LT(ray.direction.cross((sphere - ray.origin).normalized()).norm(), 1e-9);
  EXPECT_FALSE(view.pick_item(QPointF(1, 1)));
}

// A course set on a hidden widget is framed again at the size it is shown with, until the user moves.
TEST_F(ViewportGrab, FramingFollowsResizeUntilTheCameraMoves) {
  Viewport view;
  view.set_course(&course);
  view.resize(600, 200);
  ASSERT_TRUE(show_and_render(view));
  const Camera wide = fit_camera(course_extent(course), ViewPreset::iso, 600.0 / 200.0);
  EXPECT_NEAR(view.camera().distance, wide.distance, 1e-6);
  Camera moved = view.camera();
  moved.orbit(0.3, 0.0);
  view.set_camera(moved);
  view.resize(300, 300);
  application().processEvents();
  EXPECT_DOUBLE_EQ(view.camera().azimuth, moved.azimuth);
  EXPECT_DOUBLE_EQ(view.camera().distance, moved.distance);
}

// A tool sees the press first; a declined drag orbits the camera.
TEST_F(ViewportGrab, ToolsComeBeforeNavigation) {
  struct CountingTool : ViewportTool {
    int presses = 0;
    bool accept = true;
    bool mouse_press(Viewport&, QMouseEvent*) override {
      ++presses;
      return accept;
    }
  } tool;
  Viewport view;
  view.resize(400, 300);
  view.set_course(&course);
  view.set_tool(&tool);
  const auto send = [&](QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
    QMouseEvent e(type, pos, view.mapToGlobal(pos), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(&view, &e);
  };
  const double azimuth = view.camera().azimuth;
  send(QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton);
  send(QEvent::MouseMove, {150, 100}, Qt::LeftButton);
  EXPECT_EQ(tool.presses, 1);
  EXPECT_DOUBLE_EQ(view.camera().azimuth, azimuth);
  send(QEvent::MouseButtonRelease, {150, 100}, Qt::NoButton);
  tool.accept = false;
  send(QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton);
  send(QEvent::MouseMove, {150, 100}, Qt::LeftButton);
  EXPECT_EQ(tool.presses, 2);
  EXPECT_NE(view.camera().azimuth, azimuth);
}

}  // namespace
}  // namespace slalom::ui
