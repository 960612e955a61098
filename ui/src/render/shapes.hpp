#pragma once

// Unit shapes the renderer places with a model matrix, as flat triangle lists with normals.

#include "slalom/ui/render/render_scene.hpp"

#include <Eigen/Core>

#include <vector>

namespace slalom::ui::render {

struct LitVertex {
  Eigen::Vector3f position;
  Eigen::Vector3f normal;
};

std::vector<LitVertex> unit_cube();    // centred at the origin, side 1
std::vector<LitVertex> unit_sphere();  // centred at the origin, radius 1
// A hoop around the x axis (the gate normal): centre-line radius 1, tube radius `tube`.
std::vector<LitVertex> hoop(float tube);
// An arrow along +x from 0 to 1.
std::vector<LitVertex> arrow();
// A small dart-shaped aircraft pointing along +x, length 1, wings in the x-y plane.
std::vector<LitVertex> aircraft_glyph();
// The mesh's triangles with face normals (flat shading).
std::vector<LitVertex> flat_triangles(const TriangleMesh& mesh);

}  // namespace slalom::ui::render
