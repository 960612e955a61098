#include "render_fixtures.hpp"

#include "slalom/ui/render/offscreen_context.hpp"
#include "slalom/ui/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

namespace slalom::ui {
namespace {

using testing::image_stats;
using testing::sample_course;

// The headless path must not depend on an X server: hide DISPLAY for the test's duration (the whole suite
// runs under xvfb-run, which sets it).
class WithoutDisplay : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* d = std::getenv("DISPLAY")) saved_ = d;
    unsetenv("DISPLAY");
  }
  void TearDown() override {
    if (saved_) setenv("DISPLAY", saved_->c_str(), 1);
  }

 private:
  std::optional<std::string> saved_;
};

using RenderHeadless = WithoutDisplay;

TEST_F(RenderHeadless, CourseImageHasContentAndGates) {
  const QImage image = render_image(make_render_scene(sample_course(), {}), {}, ViewPreset::iso, {320, 240});
  ASSERT_EQ(image.width(), 320);
  ASSERT_EQ(image.height(), 240);
  const auto s = image_stats(image);
  EXPECT_GT(s.non_background_fraction, 0.05);
  EXPECT_LT(s.non_background_fraction, 0.9);
  EXPECT_GT(s.distinct_colours, 50u);
  EXPECT_GT(s.gate_coloured_pixels, 30u);
}

TEST_F(RenderHeadless, EveryPresetShowsTheGates) {
  for (const ViewPreset p : {ViewPreset::iso, ViewPreset::top, ViewPreset::side}) {
    const auto s = image_stats(render_image(make_render_scene(sample_course(), {}), {}, p, {400, 300}));
    EXPECT_GT(s.gate_coloured_pixels, 5u) << static_cast<int>(p);
  }
}

TEST_F(RenderHeadless, OverlaysAndVoxelsAreDrawn) {
  RenderScene scene = make_render_scene(sample_course(), {});
  const QImage bare = render_image(scene, {}, ViewPreset::top, {200, 200});
  Overlays o;
  o.polylines.push_back({{{40, 40, 60}, {600, 600, 60}}, {0.0f, 1.0f, 0.0f, 1.0f}});
  o.segments = {{40, 600, 10}, {600, 40, 10}};
  o.segment_rgba = {{0.0f, 0.0f, 1.0f, 1.0f}};
  o.points = {{330, 330, 150}};
  scene.voxels = {{{100, 600, 5}, 10.0f}, {{110, 600, 5}, 10.0f}};
  const QImage drawn = render_image(scene, o, ViewPreset::top, {200, 200});
  int green = 0, blue = 0;
  for (int y = 0; y < drawn.height(); ++y) {
    for (int x = 0; x < drawn.width(); ++x) {
      const QRgb p = drawn.pixel(x, y);
      if (qGreen(p) > 200 && qRed(p) < 60 && qBlue(p) < 60) ++green;
      if (qBlue(p) > 200 && qRed(p) < 60 && qGreen(p) < 60) ++blue;
    }
  }
  EXPECT_GT(green, 100);
  EXPECT_GT(blue, 50);
  EXPECT_NE(bare, drawn);
}

TEST_F(RenderHeadless, SelectionChangesTheGateColour) {
  OffscreenContext context({320, 240}, 1);
  Renderer renderer;
  renderer.set_course(sample_course());
  const Camera camera = fit_camera(course_extent(sample_course()), ViewPreset::iso, 320.0 / 240.0);
  renderer.render(camera, context.size());
  const auto plain = image_stats(context.read_image());
  renderer.set_highlighted({{scene::ItemRef::Kind::gate, 0}, {scene::ItemRef::Kind::gate, 1}, {scene::ItemRef::Kind::gate, 2}});
  renderer.render(camera, context.size());
  const auto highlighted = image_stats(context.read_image());
  EXPECT_GT(plain.gate_coloured_pixels, 20u);
  EXPECT_LT(highlighted.gate_coloured_pixels, plain.gate_coloured_pixels / 3);
}

// Contexts share the process's EGL display: closing one leaves the other drawing.
TEST_F(RenderHeadless, TwoContextsLiveTogether) {
  auto first = std::make_unique<OffscreenContext>(ViewSize{64, 48}, 1);
  OffscreenContext second({64, 48}, 1);
  first.reset();
  second.make_current();
  Renderer renderer;
  renderer.set_course(sample_course());
  renderer.render(fit_camera(course_extent(sample_course()), ViewPreset::top, 64.0 / 48.0), second.size());
  EXPECT_GT(image_stats(second.read_image()).distinct_colours, 5u);
}

}  // namespace
}  // namespace slalom::ui
