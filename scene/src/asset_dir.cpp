#include "slalom/scene/asset_dir.hpp"

namespace slalom::scene {

std::filesystem::path asset_dir_for(const std::filesystem::path& executable, const std::filesystem::path& fallback) {
  const std::filesystem::path installed = executable.parent_path().parent_path() / "share" / "slalom-studio";
  std::error_code ec;
  return std::filesystem::is_directory(installed / "courses", ec) ? installed : fallback;
}

std::filesystem::path asset_dir(const std::filesystem::path& fallback) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? fallback : asset_dir_for(self, fallback);
}

}  // namespace slalom::scene
