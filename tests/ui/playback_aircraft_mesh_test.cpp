#include "slalom/scene/mesh_import.hpp"
#include "slalom/ui/render/offscreen_context.hpp"
#include "slalom/ui/render/renderer.hpp"

#include <QImage>

#include <gtest/gtest.h>

namespace slalom::ui {
namespace {

TEST(PlaybackAircraftMesh, TheAssetIsUnitLengthAlongXAndCentred) {
  const TriangleMesh mesh = scene::load_mesh(SLALOM_SOURCE_DIR "/assets/meshes/aircraft.obj");
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  EXPECT_NEAR(box.sizes().x(), 1.0, 0.05);
  EXPECT_GT(box.sizes().x(), box.sizes().y());  // nose to tail longer than the wing span
  EXPECT_GT(box.sizes().y(), box.sizes().z());
  EXPECT_NEAR(box.center().x(), 0.0, 0.05);
  EXPECT_NEAR(box.center().y(), 0.0, 1e-9);  // symmetric wings
}

TEST(PlaybackAircraftMesh, TheRendererDrawsTheAircraftWithTheMesh) {
  OffscreenContext context({200, 150}, 1);
  Renderer renderer;
  scene::Course course;
  course.world = {{0, 0, 0}, {100, 100, 50}};
  renderer.set_course(course);
  Overlays o;
  o.aircraft_position = Eigen::Vector3d(50, 50, 25);
  renderer.set_overlays(o);
  Camera camera;
  camera.target = *o.aircraft_position;
  camera.distance = 25;
  camera.azimuth = 2.0;
  camera.elevation = 0.6;
  const auto bright = [&] {
    renderer.render(camera, context.size());
    const QImage image = context.read_image();
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) n += qGray(image.pixel(x, y)) > 150;
    return n;
  };
  const int glyph = bright();
  renderer.set_aircraft_mesh(scene::load_mesh(SLALOM_SOURCE_DIR "/assets/meshes/aircraft.obj"));
  const int mesh = bright();
  EXPECT_GT(glyph, 50);
  EXPECT_GT(mesh, 50);
  EXPECT_NE(mesh, glyph);
}

}  // namespace
}  // namespace slalom::ui
