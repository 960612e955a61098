#pragma once

// What the renderer draws, as plain data: the course, the triangle data of its meshes, the OctoMap voxels,
// and the overlays the planners produce. No GL here, so the data is built and tested without a context.

#include "slalom/scene/course.hpp"
#include "slalom/scene/mesh_import.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slalom::ui {

// Triangles in the mesh file's own frame (scene/'s importer); a MeshShape's translate/rotate/scale places them.
using scene::TriangleMesh;

// An occupied OctoMap leaf: an axis-aligned cube. Floats in the layout of the GPU's instance buffer.
struct Voxel {
  Eigen::Vector3f center;
  float size = 1.0f;
};

struct RenderScene {
  scene::Course course;
  std::map<std::string, TriangleMesh> meshes;  // by MeshShape::file; a mesh obstacle without one is a placeholder box
  std::vector<Voxel> voxels;                   // the course's `.bt` map
  std::vector<std::string> problems;           // files that could not be read, each message naming the file
};

// What is drawn over the course: paths, trees and markers from the planners and the inspectors. Plain data.
struct Polyline {
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector4f rgba{1, 1, 1, 1};
};

// Text at a world point, drawn on top facing the screen: digits, letters (as capitals, but for m), . , - + = : / ( ) % < > _ # *.
struct Label {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  std::string text;
  Eigen::Vector4f rgba{1, 1, 1, 1};
};

struct Overlays {
  std::vector<Polyline> polylines;  // global path, flown trajectory, emergency plan ...
  std::vector<Eigen::Vector3f> segments;     // pairs of endpoints (search trees): a, b, a, b ...
  std::vector<Eigen::Vector4f> segment_rgba; // one per segment, or empty for white
  std::vector<Eigen::Vector3f> points;       // markers (open/closed nodes ...)
  std::vector<Eigen::Vector4f> point_rgba;   // one per point, or empty for white
  float point_size_px = 6.0f;
  std::vector<Label> labels;
  std::optional<Eigen::Vector3d> aircraft_position;  // drawn as the aircraft marker, with its heading
  Eigen::Vector3d aircraft_direction{1, 0, 0};
};

// The world bounds as a box.
Eigen::AlignedBox3d world_box(const scene::Course& course);
// The box to frame in "fit to course": the world and the grid's scale bar, grown to include every gate,
// obstacle and the start.
Eigen::AlignedBox3d course_extent(const scene::Course& course);
// Length of the start-pose and aircraft markers: readable at the course's scale.
double marker_length(const scene::Course& course);
// Side of the box drawn for a mesh obstacle whose triangles are not loaded.
double placeholder_mesh_size(const scene::MeshShape& mesh);
// Mesh frame to world: scale, then rotations about x, y, z, then translate (course-format.md).
Eigen::Affine3d mesh_transform(const scene::MeshShape& mesh);
// Ground-grid spacing: 1, 2 or 5 times a power of ten, giving about ten to twenty cells across the world.
double grid_spacing(const scene::WorldBounds& world);

// The course with the meshes and the map its files reference, resolved against `course_dir`. A file that
// cannot be read is listed in `problems` and left out (meshes then draw as placeholder boxes).
RenderScene make_render_scene(const scene::Course& course, const std::string& course_dir);

}  // namespace slalom::ui
