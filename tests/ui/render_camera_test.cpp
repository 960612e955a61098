#include "render_fixtures.hpp"

#include "slalom/ui/render/camera.hpp"
#include "slalom/ui/render/picking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace slalom::ui {
namespace {

using Kind = scene::ItemRef::Kind;

const ViewSize kSize{640, 480};

Eigen::Vector3d centre_of(const scene::Course& c, const scene::ItemRef& item) {
  if (item.kind == Kind::gate) return c.gates[item.index].position;
  if (item.kind == Kind::start) return c.start.position;
  const auto& shape = c.obstacles[item.index].shape;
  if (const auto* b = std::get_if<scene::BoxShape>(&shape)) return (b->min + b->max) / 2;
  if (const auto* s = std::get_if<scene::SphereShape>(&shape)) return s->center;
  return std::get<scene::MeshShape>(shape).translate;
}

TEST(RenderCamera, CentrePixelLooksAtTheTarget) {
  Camera c;
  c.target = {10, 20, 30};
  c.distance = 50;
  c.azimuth = 0.3;
  c.elevation = 0.4;
  const Ray r = c.ray(kSize.width_px / 2.0, kSize.height_px / 2.0, kSize);
  EXPECT_LT((r.origin - c.eye()).norm(), 1e-9);
  EXPECT_LT((r.direction - c.forward()).norm(), 1e-9);
  const auto p = c.project(c.target, kSize);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 320.0, 1e-6);
  EXPECT_NEAR(p->y(), 240.0, 1e-6);
}

TEST(RenderCamera, ProjectAndRayAreInverse) {
  Camera c = fit_camera(world_box(testing::sample_course()), ViewPreset::iso, kSize.aspect());
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(100, 50, 10), Eigen::Vector3d(600, 600, 250), Eigen::Vector3d(330, 20, 200)}) {
    const auto p = c.project(w, kSize);
    ASSERT_TRUE(p);
    const Ray r = c.ray(p->x(), p->y(), kSize);
    const Eigen::Vector3d to_w = (w - r.origin).normalized();
    EXPECT_LT((to_w - r.direction).norm(), 1e-9);
  }
}

TEST(RenderCamera, PresetsFrameEveryCornerOfTheBox) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(660, 400, 300));
  for (const ViewPreset preset : {ViewPreset::iso, ViewPreset::top, ViewPreset::side}) {
    const Camera c = fit_camera(box, preset, kSize.aspect());
    double max_extent = 0.0;
    for (int i = 0; i < 8; ++i) {
      const auto p = c.project(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)), kSize);
      ASSERT_TRUE(p);
      EXPECT_GE(p->x(), 0.0);
      EXPECT_LE(p->x(), kSize.width_px);
      EXPECT_GE(p->y(), 0.0);
      EXPECT_LE(p->y(), kSize.height_px);
      max_extent = std::max({max_extent, std::abs(p->x() - 320.0) / 320.0, std::abs(p->y() - 240.0) / 240.0});
    }
    EXPECT_GT(max_extent, 0.85) << "the box should fill the view, preset " << static_cast<int>(preset);
  }
}

TEST(RenderCamera, TopViewHasNorthUpAndEastRight) {
  const Camera c = fit_camera(world_box(testing::sample_course()), ViewPreset::top, kSize.aspect());
  const auto centre = c.project({330, 330, 0}, kSize), east = c.project({430, 330, 0}, kSize),
             north = c.project({330, 430, 0}, kSize);
  ASSERT_TRUE(centre && east && north);
  EXPECT_GT(east->x(), centre->x() + 10);
  EXPECT_NEAR(east->y(), centre->y(), 1e-6);
  EXPECT_LT(north->y(), centre->y() - 10);
}

TEST(RenderCamera, OrbitClampsElevationAndPanFollowsTheCursor) {
  Camera c;
  c.orbit(0.0, 10.0);
  EXPECT_NEAR(c.elevation, std::numbers::pi / 2, 1e-12);
  c.orbit(0.0, -0.7);
  const auto before = c.project(c.target, kSize);
  const Eigen::Vector3d old_target = c.target;
  c.pan(25.0, -10.0, kSize);
  const auto after = c.project(old_target, kSize);
  ASSERT_TRUE(before && after);
  EXPECT_NEAR(after->x() - before->x(), 25.0, 1e-6);
  EXPECT_NEAR(after->y() - before->y(), -10.0, 1e-6);
  const double d = c.distance;
  c.zoom(0.5);
  EXPECT_DOUBLE_EQ(c.distance, d * 0.5);
}

// Each item alone in the course: the ray through its projected centre picks it, from every preset.
TEST(RenderCamera, PickRayThroughProjectedCentreReturnsTheItem) {
  const scene::Course full = testing::sample_course();
  std::vector<scene::ItemRef> items{{Kind::start, 0}};
  for (int i = 0; i < static_cast<int>(full.gates.size()); ++i) items.push_back({Kind::gate, i});
  for (int i = 0; i < static_cast<int>(full.obstacles.size()); ++i) items.push_back({Kind::obstacle, i});
  for (const auto& item : items) {
    scene::Course alone = full;
    alone.gates.clear();
    alone.obstacles.clear();
    scene::ItemRef expected = item;
    if (item.kind == Kind::gate) {
      alone.gates.push_back(full.gates[item.index]);
      expected.index = 0;
    } else if (item.kind == Kind::obstacle) {
      alone.obstacles.push_back(full.obstacles[item.index]);
      expected.index = 0;
    }
    if (item.kind != Kind::start) alone.start.position = {5, 650, 290};  // out of the way
    for (const ViewPreset preset : {ViewPreset::iso, ViewPreset::side}) {
      const Camera c = fit_camera(course_extent(alone), preset, kSize.aspect());
      const auto p = c.project(centre_of(full, item), kSize);
      ASSERT_TRUE(p);
      const auto hit = pick(make_render_scene(alone, {}), c.ray(p->x(), p->y(), kSize));
      ASSERT_TRUE(hit) << "kind " << static_cast<int>(item.kind) << " index " << item.index;
      EXPECT_EQ(hit->item, expected);
    }
  }
}

TEST(RenderCamera, PickReturnsTheNearestItem) {
  scene::Course c = testing::sample_course();
  c.obstacles = {{scene::SphereShape{{100, 300, 50}, 10}, true}, {scene::SphereShape{{200, 300, 50}, 10}, true}};
  const Ray from_west{{0, 300, 50}, {1, 0, 0}};
  const auto hit = pick(make_render_scene(c, {}), from_west);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->item, (scene::ItemRef{Kind::obstacle, 0}));
  EXPECT_NEAR(hit->distance, 90.0, 1e-9);
  const Ray from_east{{400, 300, 50}, {-1, 0, 0}};
  EXPECT_EQ(pick(make_render_scene(c, {}), from_east)->item, (scene::ItemRef{Kind::obstacle, 1}));
  EXPECT_FALSE(pick(make_render_scene(c, {}), Ray{{0, 300, 50}, {0, 0, 1}}));
}

TEST(RenderCamera, GateDiscIsPickedFromTheFrontOnly) {
  const Ray along{{0, 0, 0}, {1, 0, 0}};
  EXPECT_NEAR(*intersect_disc(along, {10, 0, 0}, {1, 0, 0}, 2.0), 10.0, 1e-12);
  EXPECT_FALSE(intersect_disc(along, {10, 3, 0}, {1, 0, 0}, 2.0));   // beside the disc
  EXPECT_FALSE(intersect_disc(along, {10, 0, 0}, {0, 1, 0}, 2.0));   // edge-on
  EXPECT_FALSE(intersect_disc(along, {-10, 0, 0}, {1, 0, 0}, 2.0));  // behind the eye
  EXPECT_NEAR(*intersect_plane_z({{0, 0, 10}, Eigen::Vector3d(1, 0, -1).normalized()}, 0.0), std::sqrt(200.0), 1e-9);
}

}  // namespace
}  // namespace slalom::ui
