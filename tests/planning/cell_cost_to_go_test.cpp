#include "global_test_world.hpp"
#include "slalom/planning/cell_cost_to_go.hpp"
#include "slalom/planning/lattice_geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <queue>
#include <random>

namespace slalom::planning {
namespace {

using testing::BoxWorld;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Plain Dijkstra from the target over the same 26-connected moves, every cell at once.
std::vector<double> dijkstra_from(const LatticeOccupancy& occupancy, const Eigen::Vector3i& target) {
  const LatticeGeometry& g = occupancy.geometry();
  std::vector<double> dist(g.cell_count(), kInf);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[g.index(target)] = 0;
  q.push({0.0, g.index(target)});
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    const Eigen::Vector3i c = g.cell(i);
    for (const Direction26 m : Direction26::all()) {
      if (!occupancy.move_free(c, m)) continue;
      const std::uint32_t n = g.index(c + m.offset());
      if (d + g.move_length(m) < dist[n]) {
        dist[n] = d + g.move_length(m);
        q.push({dist[n], n});
      }
    }
  }
  return dist;
}

TEST(CellCostToGo, EqualsDijkstraOverCellsInAnyQueryOrder) {
  std::mt19937 rng(7);
  int unreachable = 0;
  for (int w = 0; w < 40; ++w) {
    const Eigen::Vector3d cell = lattice_cell_size(AircraftLimits{}, VerticalPolicy::successive);
    const Eigen::Vector3i counts(std::uniform_int_distribution<int>(4, 12)(rng), std::uniform_int_distribution<int>(4, 12)(rng),
                                 std::uniform_int_distribution<int>(3, 6)(rng));
    const Eigen::Vector3d world_max = counts.cast<double>().cwiseProduct(cell);
    const LatticeGeometry geometry = LatticeGeometry::fit(Eigen::Vector3d::Zero(), world_max, cell);
    const BoxWorld world(Eigen::Vector3d::Zero(), world_max,
                         testing::random_boxes(rng, world_max, cell, std::uniform_int_distribution<int>(0, 12)(rng)));
    const LatticeOccupancy occupancy(geometry, world, 1.0);
    const auto random_cell = [&] {
      return Eigen::Vector3i(std::uniform_int_distribution<int>(0, counts.x() - 1)(rng),
                             std::uniform_int_distribution<int>(0, counts.y() - 1)(rng),
                             std::uniform_int_distribution<int>(0, counts.z() - 1)(rng));
    };
    const Eigen::Vector3i target = random_cell(), focus = random_cell();
    const std::vector<double> truth = dijkstra_from(occupancy, target);
    const CellCostToGo lazy(occupancy, target, focus);
    std::vector<std::uint32_t> order(geometry.cell_count());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (const std::uint32_t i : order) {
      const double got = lazy.cost_from(geometry.cell(i));
      if (std::isinf(truth[i])) {
        EXPECT_TRUE(std::isinf(got));
        ++unreachable;
      } else {
        // Stored as floats rounded down: never above the truth, and within float precision of it.
        EXPECT_LE(got, truth[i]) << "world " << w << " cell " << i;
        EXPECT_NEAR(got, truth[i], 1e-5 * (1.0 + truth[i])) << "world " << w << " cell " << i;
      }
    }
  }
  EXPECT_GT(unreachable, 0);  // blocked cells and walled-off pockets
}

TEST(CellCostToGo, SettlesOnlyWhatTheQueriesNeed) {
  // An empty 40 x 40 x 10 lattice, target at one end, focus and the only query next to it at the other:
  // the search towards the focus settles the straight corridor, not the lattice.
  const Eigen::Vector3d cell = lattice_cell_size(AircraftLimits{}, VerticalPolicy::successive);
  const Eigen::Vector3d world_max = Eigen::Vector3d(40, 40, 10).cwiseProduct(cell);
  const LatticeGeometry geometry = LatticeGeometry::fit(Eigen::Vector3d::Zero(), world_max, cell);
  const BoxWorld world(Eigen::Vector3d::Zero(), world_max);
  const LatticeOccupancy occupancy(geometry, world, 1.0);
  const CellCostToGo lazy(occupancy, {1, 20, 5}, {38, 20, 5});
  EXPECT_NEAR(lazy.cost_from({38, 20, 5}), 37 * cell.x(), 1e-3);
  EXPECT_LT(lazy.settled(), geometry.cell_count() / 20);
}

}  // namespace
}  // namespace slalom::planning
