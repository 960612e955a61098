#pragma once

// scene-private: OctoMap types stay inside scene/src.

#include <octomap/OcTree.h>

#include "slalom/scene/safe_file.hpp"

#include <cstdint>
#include <filesystem>
#include <istream>
#include <memory>
#include <string>

namespace slalom::scene::detail {

// OctomapLoadError unless the stream starts with a `.bt` header (the magic line, an OcTree `id`, a
// `res` greater than 0, then `data`); reads past it.
void check_octomap_header(std::istream& in, const std::string& name);

// The tree of a `.bt` stream or file; throws OctomapLoadError naming `name` or the file.
std::unique_ptr<octomap::OcTree> read_octree(std::istream& in, const std::string& name);
// The file checks of load_octree() and its header line, without reading the tree.
void check_octomap_file(const std::filesystem::path& file, std::uint64_t max_bytes);

// A regular file of at most `max_bytes`: else OctomapLoadError saying not found / not a regular file /
// unreadable / too large / malformed.
std::unique_ptr<octomap::OcTree> load_octree(const std::filesystem::path& file,
                                             std::uint64_t max_bytes = FileLimits{}.map_bytes);

}  // namespace slalom::scene::detail
