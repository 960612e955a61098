#pragma once

#include "slalom/scene/course.hpp"

#include "slalom/planning/aircraft_state.hpp"

#include <filesystem>
#include <span>

namespace slalom::scene {

// The course (ground, boxes, spheres, gate hoops, start) and the flown path (a tube) as glTF 2.0 (a
// `.glb`, else `.gltf` + `.bin`), a named node each, under a root node that turns ENU z-up into glTF's
// y-up. Mesh obstacles and the octomap are not included. Atomic; throws MissionExportError.
void write_gltf(const Course& course, std::span<const planning::AircraftState> flown, const std::filesystem::path& path);

}  // namespace slalom::scene
