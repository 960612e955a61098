#pragma once

#include <filesystem>

namespace slalom::scene {

// Where the shipped assets (courses/, meshes/, maps/) are. An installed program finds them in
// PREFIX/share/slalom-studio beside its own PREFIX/bin, from the path of the executable, so that a
// package unpacked into any prefix (DESTDIR, dpkg -x) finds its own; a program run from the build tree
// finds none there and gets `fallback` (the source tree's assets/).
std::filesystem::path asset_dir(const std::filesystem::path& fallback);
// The same for an executable at `executable`.
std::filesystem::path asset_dir_for(const std::filesystem::path& executable, const std::filesystem::path& fallback);

}  // namespace slalom::scene
