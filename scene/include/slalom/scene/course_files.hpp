#pragma once

#include "slalom/scene/course.hpp"
#include "slalom/scene/course_validation.hpp"
#include "slalom/scene/safe_file.hpp"

#include <filesystem>
#include <vector>

namespace slalom::scene {

// The files a course references, checked before anything plans with them: each mesh is a regular file
// within limits.mesh_bytes that assimp reads, and placed (scale, rotation) fits in the world; the map is
// a regular file within limits.map_bytes with an OctoMap header. Each problem names the field
// (obstacles[i].file, obstacles[i].scale, octomap.file). Reads every mesh: call it on load or on demand,
// not on every edit. `slalom validate`, `plan` and `export` call it after validate().
std::vector<Problem> check_course_files(const Course& course, const std::filesystem::path& course_dir,
                                        const FileLimits& limits = {});

}  // namespace slalom::scene
