#include "slalom/scene/octomap_leaves.hpp"

#include "octree_io.hpp"

namespace slalom::scene {

OctomapLeaves load_occupied_leaves(const std::filesystem::path& file, std::size_t max_leaves) {
  const auto tree = detail::load_octree(file);
  tree->updateInnerOccupancy();  // an inner node is as occupied as its most occupied child
  OctomapLeaves out;
  for (int depth = static_cast<int>(tree->getTreeDepth()); depth > 0; --depth) {
    out.occupied.clear();
    out.depth = depth;
    bool too_many = false;
    for (auto it = tree->begin_leafs(static_cast<unsigned>(depth)), end = tree->end_leafs(); it != end; ++it) {
      if (!tree->isNodeOccupied(*it)) continue;
      if (out.occupied.size() == max_leaves) {
        too_many = true;
        break;
      }
      const octomap::point3d c = it.getCoordinate();
      out.occupied.push_back({{c.x(), c.y(), c.z()}, it.getSize()});
    }
    if (!too_many) break;
  }
  return out;
}

}  // namespace slalom::scene
