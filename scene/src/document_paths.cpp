#include "slalom/scene/document_paths.hpp"

#include <memory>
#include <variant>

namespace slalom::scene {

std::string rebased_path(const std::string& file, const std::filesystem::path& from_dir,
                         const std::filesystem::path& to_dir) {
  const std::filesystem::path path(file);
  if (file.empty() || path.is_absolute()) return file;
  const std::filesystem::path absolute = (from_dir / path).lexically_normal();
  const std::filesystem::path relative = absolute.lexically_relative(to_dir.lexically_normal());
  return relative.empty() ? absolute.string() : relative.generic_string();
}

bool rebase_relative_paths(CourseDocument& document, const std::filesystem::path& from_dir,
                           const std::filesystem::path& to_dir, const std::string& step_name) {
  const Course& c = document.course();
  document.begin_transaction(step_name);
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const auto* mesh = std::get_if<MeshShape>(&c.obstacles[i].shape);
    if (mesh == nullptr) continue;
    Obstacle moved = c.obstacles[i];
    std::get<MeshShape>(moved.shape).file = rebased_path(mesh->file, from_dir, to_dir);
    if (moved == c.obstacles[i]) continue;
    document.execute(std::make_unique<ReplaceItem>(step_name, ItemRef{ItemRef::Kind::obstacle, static_cast<int>(i)}, moved));
  }
  if (c.octomap) {
    auto settings = settings_of(c);
    settings.octomap->file = rebased_path(c.octomap->file, from_dir, to_dir);
    if (settings != settings_of(c)) document.execute(std::make_unique<ReplaceSettings>(step_name, settings));
  }
  return document.commit_transaction();
}

}  // namespace slalom::scene
