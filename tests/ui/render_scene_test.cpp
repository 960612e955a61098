#include "render_fixtures.hpp"

#include "slalom/ui/render/offscreen_context.hpp"
#include "slalom/ui/render/picking.hpp"
#include "slalom/ui/render/render_scene.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace slalom::ui {
namespace {

using Kind = scene::ItemRef::Kind;

const std::string kAssets = std::string(SLALOM_SOURCE_DIR) + "/assets";

scene::Course course_with_tower() {
  scene::Course c = testing::sample_course();
  c.obstacles = {{scene::MeshShape{"meshes/tower.obj", {400, 300, 0}, {0, 0, 90}, 2.0}, true}};
  return c;
}

TEST(RenderScene, MeshTrianglesAreReadOncePerFile) {
  scene::Course c = course_with_tower();
  c.obstacles.push_back(c.obstacles.front());
  const RenderScene scene = make_render_scene(c, kAssets);
  EXPECT_TRUE(scene.problems.empty());
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_GT(scene.meshes.at("meshes/tower.obj").triangles.size(), 8u);
}

TEST(RenderScene, MissingMeshIsAProblemNamingTheFile) {
  scene::Course c = course_with_tower();
  std::get<scene::MeshShape>(c.obstacles[0].shape).file = "meshes/absent.obj";
  const RenderScene scene = make_render_scene(c, kAssets);
  ASSERT_EQ(scene.problems.size(), 1u);
  EXPECT_NE(scene.problems[0].find("absent.obj"), std::string::npos) << scene.problems[0];
  EXPECT_TRUE(scene.meshes.empty());
}

// The tower is 10 m wide and 70 m tall in its file, scaled by 2 at (400, 300): picked by its triangles.
TEST(RenderScene, MeshIsPickedByItsPlacedTriangles) {
  const RenderScene scene = make_render_scene(course_with_tower(), kAssets);
  const auto hit = pick(scene, Ray{{0, 300, 50}, {1, 0, 0}});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->item, (scene::ItemRef{Kind::obstacle, 0}));
  EXPECT_NEAR(hit->distance, 390.0, 1e-6);                    // the west face at x = 400 - 2 * 5
  EXPECT_FALSE(pick(scene, Ray{{0, 300, 150}, {1, 0, 0}}));  // above the 140 m top
}

TEST(RenderScene, OctomapLeavesBecomeVoxels) {
  scene::Course c;
  c.world = {{-9, -9, -1}, {32, 9, 4}};
  c.start = {{0, 0, 1}, 0, 0};
  c.octomap = scene::OctomapRef{"maps/geb079.bt"};
  const RenderScene scene = make_render_scene(c, kAssets);
  ASSERT_TRUE(scene.problems.empty()) << scene.problems[0];
  ASSERT_GT(scene.voxels.size(), 1000u);
  for (const Voxel& v : scene.voxels) {
    EXPECT_NEAR(v.size, 0.08f, 1e-4f);
    EXPECT_TRUE(c.world.contains(v.center.cast<double>()));
  }
}

TEST(RenderScene, MeshIsDrawnHeadless) {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  scene::Course c = course_with_tower();
  c.gates.clear();
  const QImage with_mesh = render_image(make_render_scene(c, kAssets), {}, ViewPreset::side, {240, 160});
  const QImage placeholder = render_image(make_render_scene(c, "/nonexistent"), {}, ViewPreset::side, {240, 160});
  c.obstacles.clear();
  const QImage empty = render_image(make_render_scene(c, kAssets), {}, ViewPreset::side, {240, 160});
  if (display) setenv("DISPLAY", saved.c_str(), 1);
  // The 140 m tower covers far more of the side view than the 20 m placeholder box.
  const auto covered = [&](const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) n += image.pixel(x, y) != empty.pixel(x, y);
    }
    return n;
  };
  EXPECT_GT(covered(placeholder), 20);
  EXPECT_GT(covered(with_mesh), 3 * covered(placeholder));
}

}  // namespace
}  // namespace slalom::ui
