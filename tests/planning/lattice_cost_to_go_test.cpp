#include "slalom/planning/cost_to_go_table.hpp"
#include "slalom/planning/lattice_geometry.hpp"
#include "slalom/planning/lattice_successors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <queue>

namespace slalom::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Plain Dijkstra on the obstacle-free lattice in the box [-h, h]^3 from (origin, start direction).
class FreeLatticeDijkstra {
 public:
  FreeLatticeDijkstra(int h, VerticalPolicy policy, const Eigen::Vector3d& cell, Direction26 start) : h_(h) {
    const int w = 2 * h + 1;
    dist_.assign(static_cast<std::size_t>(w * w * w * 26), kInf);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
    dist_[index({0, 0, 0}, start)] = 0;
    q.push({0.0, index({0, 0, 0}, start)});
    std::array<std::vector<Direction26>, 26> moves;
    for (const Direction26 d : Direction26::all()) moves[d.index()] = lattice_successors(d, policy);
    while (!q.empty()) {
      const auto [d, s] = q.top();
      q.pop();
      if (d > dist_[s]) continue;
      const Direction26 dir = Direction26::from_index(static_cast<int>(s % 26));
      const int c = static_cast<int>(s / 26);
      const Eigen::Vector3i o(c % w - h, (c / w) % w - h, c / (w * w) - h);
      for (const Direction26 m : moves[dir.index()]) {
        const Eigen::Vector3i n = o + m.offset();
        if (n.cwiseAbs().maxCoeff() > h) continue;
        const double nd = d + m.offset().cast<double>().cwiseProduct(cell).norm();
        if (nd < dist_[index(n, m)]) {
          dist_[index(n, m)] = nd;
          q.push({nd, index(n, m)});
        }
      }
    }
  }
  double at(const Eigen::Vector3i& o, Direction26 d) const { return dist_[index(o, d)]; }

 private:
  std::size_t index(const Eigen::Vector3i& o, Direction26 d) const {
    const int w = 2 * h_ + 1;
    return static_cast<std::size_t>((((o.z() + h_) * w + (o.y() + h_)) * w + (o.x() + h_)) * 26 + d.index());
  }
  int h_;
  std::vector<double> dist_;
};

// `margin`: how far the reference Dijkstra's box reaches beyond the region, in cells.
void expect_table_equals_dijkstra(int region, VerticalPolicy policy, const std::vector<Direction26>& starts,
                                  const AircraftLimits& limits = {}, int margin = 5) {
  const Eigen::Vector3d cell = lattice_cell_size(limits, policy);
  const CostToGoTable table(region, policy, cell);
  const int r = table.radius();
  for (const Direction26 start : starts) {
    if (!can_start_with(start, policy)) continue;
    const FreeLatticeDijkstra truth(r + margin, policy, cell, start);
    for (int z = -r; z <= r; ++z)
      for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
          for (const Direction26 e : Direction26::all()) {
            const Eigen::Vector3i o(x, y, z);
            const double expected = truth.at(o, e), got = table.cost(start, o, e);
            if (std::isinf(expected)) {
              ASSERT_TRUE(std::isinf(got));
            } else {
              ASSERT_NEAR(got, expected, 1e-9) << to_string(policy) << " start " << start.index() << " offset "
                                               << o.transpose() << " arrival " << e.index();
            }
          }
  }
}

TEST(CostToGoTable, EqualsDijkstraInsideTheRegionForEveryStartDirection) {
  // Successive (the paper's lattice) for every start direction: this also checks the octant symmetry.
  const auto every = Direction26::all();
  const std::vector<Direction26> all(every.begin(), every.end());
  expect_table_equals_dijkstra(5, VerticalPolicy::successive, all);
  const std::vector<Direction26> some = {Direction26(1, 0, 0),  Direction26(0, -1, 0), Direction26(-1, 1, 0),
                                         Direction26(1, 0, -1), Direction26(-1, -1, 1), Direction26(0, 0, -1)};
  expect_table_equals_dijkstra(5, VerticalPolicy::alternating, some);
  expect_table_equals_dijkstra(5, VerticalPolicy::looping, some);
}

// The F-16's mu_max of 10 degrees: layers 2.2 m high in 12.7 m cells. The table's box is grown
// vertically in step with the metres (CostToGoTable's constructor); a large cubic reference box agrees.
TEST(CostToGoTable, EqualsDijkstraWithThinLayers) {
  AircraftLimits shallow;
  shallow.max_climb = 10.0 * std::numbers::pi / 180.0;
  const std::vector<Direction26> some = {Direction26(1, 0, 0), Direction26(1, 1, 1), Direction26(0, -1, -1)};
  expect_table_equals_dijkstra(5, VerticalPolicy::successive, some, shallow, 14);
  expect_table_equals_dijkstra(5, VerticalPolicy::alternating, some, shallow, 14);
  const CostToGoTable table(5, VerticalPolicy::successive, lattice_cell_size(shallow, VerticalPolicy::successive));
  EXPECT_GT(table.search_half_widths().z(), 4 * table.search_half_widths().x());
}

TEST(CostToGoTable, KnownValues) {
  const Eigen::Vector3d cell = lattice_cell_size(AircraftLimits{}, VerticalPolicy::successive);
  const CostToGoTable table(9, VerticalPolicy::successive, cell);
  const double s = cell.x();
  const Direction26 east(1, 0, 0);
  EXPECT_DOUBLE_EQ(table.cost(east, {0, 0, 0}, east), 0.0);
  EXPECT_NEAR(table.cost(east, {4, 0, 0}, east), 4 * s, 1e-9);
  EXPECT_NEAR(table.cost(east, {3, 3, 3}, Direction26(1, 1, 1)), 3 * std::sqrt(3.0) * s, 1e-9);
  // Straight up is no move of the successive lattice, so it is never an arrival direction.
  EXPECT_TRUE(std::isinf(table.cost(east, {0, 0, 4}, Direction26(0, 0, 1))));
  // A U-turn needs room: arriving back at the origin facing west costs more than a half circle.
  EXPECT_GT(table.cost(east, {0, 0, 0}, east.opposite()), std::numbers::pi * 1.5 * s);
  // Octant symmetry: mirrored queries cost the same.
  EXPECT_DOUBLE_EQ(table.cost(Direction26(0, -1, 0), {-2, -3, 1}, Direction26(1, -1, 0)),
                   table.cost(east, {3, -2, 1}, Direction26(1, 1, 0)));  // rotated by +90 degrees
  EXPECT_DOUBLE_EQ(table.cost(east, {3, -2, 1}, Direction26(1, -1, 0)),
                   table.cost(east, {3, 2, 1}, Direction26(1, 1, 0)));
  EXPECT_DOUBLE_EQ(table.cost(east, {3, 2, 1}, Direction26(1, 1, 1)),
                   table.cost(east, {3, 2, -1}, Direction26(1, 1, -1)));
}

TEST(CostToGoTable, PaperRuleOverestimatesOutsideTheRegionTheAdmissibleRuleNever) {
  const VerticalPolicy policy = VerticalPolicy::successive;
  const Eigen::Vector3d cell = lattice_cell_size(AircraftLimits{}, policy);
  const CostToGoTable small(5, policy, cell);
  const CostToGoTable truth(13, policy, cell);  // exact on the free lattice up to offset 6
  double worst_paper = 0.0;
  for (const Direction26 start : {Direction26(1, 0, 0), Direction26(1, 1, 0), Direction26(1, 0, 1)})
    for (int z = -6; z <= 6; ++z)
      for (int y = -6; y <= 6; ++y)
        for (int x = -6; x <= 6; ++x) {
          const Eigen::Vector3i o(x, y, z);
          if (small.in_region(o)) continue;
          for (const Direction26 e : Direction26::all()) {
            const double t = truth.cost(start, o, e);
            if (std::isinf(t)) continue;
            ASSERT_LE(small.admissible_estimate(start, o, e), t + 1e-9);
            ASSERT_GE(small.admissible_estimate(start, o, e), o.cast<double>().cwiseProduct(cell).norm() - 1e-9);
            worst_paper = std::max(worst_paper, small.paper_estimate(start, o, e) - t);
          }
        }
  EXPECT_GT(worst_paper, cell.x());  // overestimates by more than a cell somewhere
}

}  // namespace
}  // namespace slalom::planning
