#pragma once

#include "slalom/scene/course.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace slalom::scene {

// A mesh file that cannot be used: the message names the file and the reason.
class MeshImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Triangles in the file's own coordinates (no axis conversion: a Y-up glTF needs rotate_deg [90, 0, 0]).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Reads OBJ, STL, PLY, glTF/GLB (anything assimp reads), every node's transform applied. Throws
// MeshImportError saying which: not found, not a regular file, unreadable, larger than `max_bytes`,
// malformed, or holding no triangle.
TriangleMesh load_mesh(const std::filesystem::path& file, std::uint64_t max_bytes = std::uint64_t{2} << 30);

// The same from bytes; `extension_hint` is the format's file extension ("obj", "glb"), `name` is what
// messages call the data.
TriangleMesh load_mesh_from_memory(std::span<const std::byte> data, const std::string& extension_hint,
                                   const std::string& name);

// The course's placement: scale, then rotate about x, then y, then z (degrees), then translate.
Eigen::Matrix3d mesh_rotation(const Eigen::Vector3d& rotate_deg);
TriangleMesh placed(const TriangleMesh& mesh, const MeshShape& shape);

// Why a placed mesh cannot be an obstacle of the world (larger than the world on some axis: a scale
// meant for other units), or nullopt.
std::optional<std::string> placement_problem(const TriangleMesh& placed_mesh, const WorldBounds& world);

}  // namespace slalom::scene
