#include "slalom/scene/course_files.hpp"

#include "octree_io.hpp"
#include "slalom/scene/mesh_import.hpp"
#include "slalom/scene/octomap_io.hpp"


namespace slalom::scene {

namespace {

std::filesystem::path resolve(const std::filesystem::path& dir, const std::string& file) {
  const std::filesystem::path path(file);
  return path.is_absolute() ? path : dir / path;
}

}  // namespace

std::vector<Problem> check_course_files(const Course& course, const std::filesystem::path& course_dir,
                                        const FileLimits& limits) {
  std::vector<Problem> problems;
  for (std::size_t i = 0; i < course.obstacles.size(); ++i) {
    const auto* mesh = std::get_if<MeshShape>(&course.obstacles[i].shape);
    if (mesh == nullptr) continue;
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    const ItemRef ref{ItemRef::Kind::obstacle, static_cast<int>(i)};
    try {
      const TriangleMesh placed_mesh = placed(load_mesh(resolve(course_dir, mesh->file), limits.mesh_bytes), *mesh);
      if (const auto why = placement_problem(placed_mesh, course.world))
        problems.push_back({Problem::Severity::error, f + ".scale", *why, ref});
    } catch (const MeshImportError& e) {
      problems.push_back({Problem::Severity::error, f + ".file", e.what(), ref});
    }
  }
  if (course.octomap) {
    const std::filesystem::path file = resolve(course_dir, course.octomap->file);
    try {
      detail::check_octomap_file(file, limits.map_bytes);
    } catch (const OctomapLoadError& e) {
      problems.push_back({Problem::Severity::error, "octomap.file", e.what(), std::nullopt});
    }
  }
  return problems;
}

}  // namespace slalom::scene
