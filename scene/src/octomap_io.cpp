#include "slalom/scene/octomap_io.hpp"

#include "octree_io.hpp"

#include "slalom/scene/safe_file.hpp"
#include "stderr_capture.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace slalom::scene {

namespace detail {

void check_octomap_header(std::istream& in, const std::string& name) {
  constexpr std::string_view kMagic = "# Octomap OcTree binary file";
  const auto malformed = [&](const std::string& why) { return OctomapLoadError("map '" + name + "': malformed: " + why); };
  std::string head(kMagic.size(), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (!in || head != kMagic) throw malformed("not an OctoMap binary (.bt) file");
  // The rest of the header as OctoMap reads it ("id", "size", "res", up to "data"), in short lines, so
  // that `validate` refuses what the map reader would without reading the tree.
  constexpr int kMaxLines = 64;
  constexpr std::streamsize kMaxLine = 1024;
  std::string id;
  double res = std::numeric_limits<double>::quiet_NaN();
  char line[kMaxLine];
  in.getline(line, kMaxLine);  // the magic line's end
  for (int n = 2; n <= kMaxLines; ++n) {
    if (!in.getline(line, kMaxLine)) throw malformed("header line " + std::to_string(n) + ": too long, or the file ends before 'data'");
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key.empty() || key.starts_with('#')) continue;
    if (key == "data") {
      if (id != "OcTree") throw malformed("header: the tree is '" + id + "', not an OcTree");
      if (!(res > 0.0) || !std::isfinite(res)) throw malformed("header: 'res' is missing, or not a resolution greater than 0");
      return;
    }
    if (key == "id") words >> id;
    else if (key == "res" && !(words >> res)) res = std::numeric_limits<double>::quiet_NaN();
  }
  throw malformed("header: no 'data' line in its first " + std::to_string(kMaxLines) + " lines");
}

std::unique_ptr<octomap::OcTree> read_octree(std::istream& in, const std::string& name) {
  // OctoMap reads the header with an unbounded getline: a large file without a newline would be read
  // whole into one string. Check the first line ourselves.
  const auto start = in.tellg();
  check_octomap_header(in, name);
  in.seekg(start);
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  // OctoMap prints its own "ERROR: ..." lines to stderr; they belong in our message.
  StderrCapture capture;
  const bool read = tree->readBinary(in);
  const std::string said = capture.finish();
  if (!read)
    throw OctomapLoadError("map '" + name + "': malformed: not an OctoMap binary (.bt) tree, or truncated" +
                           (said.empty() ? "" : " (OctoMap: " + said + ")"));
  if (tree->getResolution() <= 0.0 || !std::isfinite(tree->getResolution()))
    throw OctomapLoadError("map '" + name + "': invalid resolution");
  if (tree->size() == 0) throw OctomapLoadError("map '" + name + "': contains no nodes");
  return tree;
}

namespace {

std::ifstream open_map(const std::filesystem::path& file, std::uint64_t max_bytes) {
  try {
    check_input_file(file, max_bytes, "map");
  } catch (const FileReadError& e) {
    throw OctomapLoadError(e.what());
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw OctomapLoadError("map '" + file.string() + "': unreadable: cannot be opened");
  return in;
}

}  // namespace

void check_octomap_file(const std::filesystem::path& file, std::uint64_t max_bytes) {
  std::ifstream in = open_map(file, max_bytes);
  check_octomap_header(in, file.string());
}

std::unique_ptr<octomap::OcTree> load_octree(const std::filesystem::path& file, std::uint64_t max_bytes) {
  std::ifstream in = open_map(file, max_bytes);
  return read_octree(in, file.string());
}

}  // namespace detail

namespace {

OctomapSummary summarize(const octomap::OcTree& tree) {
  OctomapSummary s;
  s.resolution = tree.getResolution();
  s.leaves = tree.getNumLeafNodes();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it)) ++s.occupied_leaves;
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  s.min = {x0, y0, z0};
  s.max = {x1, y1, z1};
  return s;
}

}  // namespace

OctomapSummary read_octomap_summary(std::istream& in, const std::string& name) {
  return summarize(*detail::read_octree(in, name));
}

OctomapSummary load_octomap_summary(const std::filesystem::path& file, std::uint64_t max_bytes) {
  return summarize(*detail::load_octree(file, max_bytes));
}

}  // namespace slalom::scene
