#include "slalom/planning/global_search.hpp"

#include "slalom/planning/lattice_helix.hpp"

#include "global_test_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <queue>
#include <random>

namespace slalom::planning {
namespace {

using testing::BoxWorld;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMargin = 1.0;

// One random world and lattice query, with everything a GlobalProblem borrows.
struct Scenario {
  VerticalPolicy policy = VerticalPolicy::successive;
  LatticeGeometry geometry;
  std::unique_ptr<BoxWorld> world;
  std::unique_ptr<LatticeOccupancy> occupancy;
  std::unique_ptr<SuccessorTable> successors;
  GlobalQuery query;
};

// `layers`: the range of the lattice's height in cells.
Scenario random_scenario(std::mt19937& rng, VerticalPolicy policy, const AircraftLimits& limits = {},
                         std::pair<int, int> layers = {4, 6}) {
  Scenario s;
  s.policy = policy;
  const Eigen::Vector3d cell = lattice_cell_size(limits, policy);
  std::uniform_int_distribution<int> size(6, 9);
  const Eigen::Vector3i counts(size(rng), size(rng), std::uniform_int_distribution<int>(layers.first, layers.second)(rng));
  const Eigen::Vector3d world_max = counts.cast<double>().cwiseProduct(cell);
  s.geometry = LatticeGeometry::fit(Eigen::Vector3d::Zero(), world_max, cell);
  s.world = std::make_unique<BoxWorld>(Eigen::Vector3d::Zero(), world_max,
                                       testing::random_boxes(rng, world_max, cell, std::uniform_int_distribution<int>(0, 4)(rng)));
  s.occupancy = std::make_unique<LatticeOccupancy>(s.geometry, *s.world, kMargin);
  s.successors = std::make_unique<SuccessorTable>(policy);
  const auto random_node = [&](auto allowed, bool gate) {
    for (;;) {
      const Eigen::Vector3i c(std::uniform_int_distribution<int>(0, counts.x() - 1)(rng),
                              std::uniform_int_distribution<int>(0, counts.y() - 1)(rng),
                              std::uniform_int_distribution<int>(0, counts.z() - 1)(rng));
      const Direction26 d = Direction26::from_index(std::uniform_int_distribution<int>(0, 25)(rng));
      if (!allowed(d) || !s.occupancy->cell_free(c)) continue;
      // A gate is usually passable: room before and after it along its direction.
      if (gate && !(s.geometry.contains(c + d.offset()) && s.geometry.contains(c - d.offset()))) continue;
      return LatticeNode{c, d};
    }
  };
  s.query.start = random_node([&](Direction26 d) { return can_start_with(d, policy); }, false);
  const int gates = std::uniform_int_distribution<int>(1, 2)(rng);
  for (int g = 0; g < gates; ++g)
    s.query.gates.push_back(random_node([&](Direction26 d) { return can_pass_gate_with(d, policy); }, true));
  return s;
}

// The helix of docs/global-planner.md checked independently of LatticeOccupancy: either side's chords
// sampled every centimetre, swept by the margin plus the chord's deviation, and the column between.
bool helix_free_sampled(const Scenario& s, const Eigen::Vector3i& cell, Direction26 parent, int sign, int layers) {
  const LatticeHelix helix = lattice_helix(s.policy, s.geometry.cell_size);
  const Eigen::Vector3d start = s.geometry.centre(cell);
  const double chord_error = helix.radius(layers) * (1 - std::cos(std::numbers::pi / kHelixSegments));
  if (!s.world->sampled_segment_free(start, start + Eigen::Vector3d(0, 0, sign * layers * s.geometry.cell_size.z()), kMargin))
    return false;
  for (const HelixSide side : {HelixSide::left, HelixSide::right}) {
    Eigen::Vector3d from = start;
    bool free = true;
    for (const Eigen::Vector3d& p : helix_points(helix, layers, start, parent, sign, side, s.geometry.cell_size.z())) {
      free = free && s.world->sampled_segment_free(from, p, kMargin + chord_error);
      from = p;
    }
    if (free) return true;
  }
  return false;
}

// Plain Dijkstra over (cell, direction, next gate), written from the spec: moves from
// lattice_successors(), the gate index advancing on the move that leaves a gate's cell along its
// direction after arriving with it; with `helix`, also the helix moves where the spec offers them
// (towards the next gate's layer, of min_layers up to the layers left over by the straight climb).
double dijkstra_cost(const Scenario& s, bool helix = true) {
  const LatticeHelix turn = lattice_helix(s.policy, s.geometry.cell_size);
  const std::size_t cells = s.geometry.cell_count(), gates = s.query.gates.size();
  const auto index = [&](const Eigen::Vector3i& c, Direction26 d, std::size_t g) {
    return (g * cells + s.geometry.index(c)) * 26 + static_cast<std::size_t>(d.index());
  };
  if (!s.occupancy->cell_free(s.query.start.cell)) return kInf;
  std::vector<double> dist(cells * 26 * (gates + 1), kInf);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  const std::size_t root = index(s.query.start.cell, s.query.start.direction, 0);
  dist[root] = 0;
  q.push({0.0, root});
  while (!q.empty()) {
    const auto [d, st] = q.top();
    q.pop();
    if (d > dist[st]) continue;
    const std::size_t g = st / (cells * 26);
    const Direction26 dir = Direction26::from_index(static_cast<int>(st % 26));
    const Eigen::Vector3i cell = s.geometry.cell(static_cast<std::uint32_t>((st / 26) % cells));
    if (g == gates) return d;
    const bool at_gate = s.query.gates[g] == LatticeNode{cell, dir};
    for (const Direction26 m : lattice_successors(dir, s.policy)) {
      if (!s.occupancy->move_free(cell, m)) continue;
      const std::size_t ng = g + (at_gate && m == dir ? 1 : 0);
      const std::size_t n = index(cell + m.offset(), m, ng);
      const double nd = d + s.geometry.move_length(m);
      if (nd < dist[n]) {
        dist[n] = nd;
        q.push({nd, n});
      }
    }
    const Eigen::Vector3i to_gate = s.query.gates[g].cell - cell;
    const int per_layer = s.policy == VerticalPolicy::alternating ? 2 : 1;
    const int arrival_climbs = s.query.gates[g].direction.dz() * to_gate.z() > 0 ? 1 : 0;
    const int moves = std::max(std::abs(to_gate.x()), std::abs(to_gate.y())) - 1 + arrival_climbs;
    const int spare = std::abs(to_gate.z()) - std::max(moves, 0) / per_layer;
    if (!helix || !turn.enabled() || to_gate.z() == 0) continue;
    const int sign = to_gate.z() > 0 ? 1 : -1;
    if (!helix_allowed(dir, sign, s.policy)) continue;
    for (int layers = turn.min_layers; layers <= std::min(spare, turn.max_layers()); ++layers) {
      const Eigen::Vector3i end = cell + Eigen::Vector3i(0, 0, sign * layers);
      if (!s.geometry.contains(end) || !helix_free_sampled(s, cell, dir, sign, layers)) continue;
      const std::size_t n = index(end, helix_arrival(dir, sign), g);
      if (d + turn.length(layers) < dist[n]) {
        dist[n] = d + turn.length(layers);
        q.push({dist[n], n});
      }
    }
  }
  return kInf;
}

bool is_helix_step(const LatticeNode& a, const LatticeNode& b) {
  return a.cell.x() == b.cell.x() && a.cell.y() == b.cell.y() && !b.direction.is_vertical();
}

// Every move a legal successor of the last, collision-free by an independent check, gates in order.
void expect_valid_path(const Scenario& s, const std::vector<GlobalState>& path) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front().node(), s.query.start);
  std::size_t next_gate = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const LatticeNode a = path[k - 1].node(), b = path[k].node();
    if (is_helix_step(a, b)) {
      const LatticeHelix helix = lattice_helix(s.policy, s.geometry.cell_size);
      const int sign = b.cell.z() > a.cell.z() ? 1 : -1;
      const int layers = std::abs(b.cell.z() - a.cell.z());
      ASSERT_TRUE(helix.enabled());
      ASSERT_GE(layers, helix.min_layers);
      ASSERT_LE(layers, helix.max_layers());
      ASSERT_TRUE(helix_allowed(a.direction, sign, s.policy));
      ASSERT_EQ(b.direction, helix_arrival(a.direction, sign));
      ASSERT_TRUE(helix_free_sampled(s, a.cell, a.direction, sign, layers));
      ASSERT_EQ(path[k].next_gate, next_gate);
      continue;
    }
    const auto legal = lattice_successors(a.direction, s.policy);
    ASSERT_NE(std::find(legal.begin(), legal.end(), b.direction), legal.end());
    ASSERT_EQ(b.cell, a.cell + b.direction.offset());
    ASSERT_TRUE(s.geometry.contains(b.cell));
    ASSERT_TRUE(s.world->sampled_segment_free(s.geometry.centre(a.cell), s.geometry.centre(b.cell), kMargin));
    if (next_gate < s.query.gates.size() && a == s.query.gates[next_gate] && b.direction == a.direction) ++next_gate;
    ASSERT_EQ(path[k].next_gate, next_gate);
  }
  EXPECT_EQ(next_gate, s.query.gates.size());
}

double path_cost(const Scenario& s, const std::vector<GlobalState>& path) {
  double c = 0;
  const LatticeHelix helix = lattice_helix(s.policy, s.geometry.cell_size);
  for (std::size_t k = 1; k < path.size(); ++k)
    c += is_helix_step(path[k - 1].node(), path[k].node()) ? helix.length(std::abs(path[k].k - path[k - 1].k))
                                                            : s.geometry.move_length(path[k].dir());
  return c;
}

struct RandomWorldTotals {
  int found = 0, unreachable = 0, runs = 0;
  int helix_cheaper = 0;  // worlds where the helix beat the plain lattice's optimum
  std::uint64_t expanded_euclid = 0, expanded_table = 0, expanded_obstacle = 0;
};

// Every heuristic on random worlds of an aircraft against plain Dijkstra: the admissible ones find its
// optimal cost, the paper's a valid path no cheaper.
RandomWorldTotals match_dijkstra_on_random_worlds(std::uint32_t seed, const AircraftLimits& limits,
                                                  std::pair<int, int> layers, int worlds_per_policy) {
  std::mt19937 rng(seed);
  RandomWorldTotals t;
  for (const VerticalPolicy policy : {VerticalPolicy::successive, VerticalPolicy::alternating, VerticalPolicy::looping}) {
    const Eigen::Vector3d cell = lattice_cell_size(limits, policy);
    const auto table = std::make_shared<const CostToGoTable>(5, policy, cell);
    const GlobalHeuristic euclid(GlobalHeuristicKind::euclidean, cell, nullptr);
    const GlobalHeuristic admissible(GlobalHeuristicKind::precomputed_admissible, cell, table);
    const GlobalHeuristic paper(GlobalHeuristicKind::precomputed, cell, table);
    const GlobalHeuristic obstacle(GlobalHeuristicKind::obstacle_aware, cell, table);
    const GlobalHeuristic per_leg(GlobalHeuristicKind::per_leg, cell, table);
    const int worlds = policy == VerticalPolicy::successive ? 2 * worlds_per_policy : worlds_per_policy;
    for (int w = 0; w < worlds; ++w) {
      const Scenario s = random_scenario(rng, policy, limits, layers);
      const double truth = dijkstra_cost(s);
      const double plain = dijkstra_cost(s, false);
      EXPECT_LE(truth, plain + 1e-6);  // the helix only adds moves: never worse than the plain lattice
      if (truth < plain - 1e-6) ++t.helix_cheaper;
      ++t.runs;
      for (const GlobalHeuristic* h : {&euclid, &admissible, &paper, &obstacle, &per_leg}) {
        const GlobalProblem problem(*s.occupancy, *s.successors, *h, s.query);
        GlobalSearch search;
        search.reset(problem);
        const SearchStatus status = search.run();
        if (std::isinf(truth)) {
          EXPECT_EQ(status, SearchStatus::unreachable);
          continue;
        }
        EXPECT_EQ(status, SearchStatus::found);
        if (status != SearchStatus::found) return t;
        const auto path = search.path_states();
        expect_valid_path(s, path);
        EXPECT_NEAR(path_cost(s, path), search.node(search.goal_node()).g, 1e-6);
        if (h == &paper) {
          EXPECT_GE(path_cost(s, path), truth - 1e-6);  // not admissible: no optimality promise
        } else {
          EXPECT_NEAR(path_cost(s, path), truth, 1e-6) << to_string(h->kind()) << " world " << w;
        }
        if (h == &euclid) t.expanded_euclid += search.stats().expanded;
        if (h == &admissible) t.expanded_table += search.stats().expanded;
        if (h == &obstacle) t.expanded_obstacle += search.stats().expanded;
      }
      std::isinf(truth) ? ++t.unreachable : ++t.found;
    }
  }
  return t;
}

TEST(GlobalSearch, AStarMatchesDijkstraOnRandomWorlds) {
  const RandomWorldTotals t = match_dijkstra_on_random_worlds(2024, AircraftLimits{}, {4, 6}, 50);
  EXPECT_GE(t.runs, 200);
  EXPECT_GT(t.found, 100);
  EXPECT_GT(t.unreachable, 0);
  EXPECT_LT(t.expanded_table, t.expanded_euclid);  // the table informs the search
  EXPECT_LT(t.expanded_obstacle, t.expanded_table);  // and seeing the obstacles more so
}

// The F-16's mu_max of 10 degrees: layers a sixth of a cell's width, so legs many layers high leave the
// table's region vertically and the climb bound decides (global_heuristic.hpp).
TEST(GlobalSearch, AStarMatchesDijkstraWithAShallowClimbLimit) {
  AircraftLimits shallow;
  shallow.max_climb = 10.0 * std::numbers::pi / 180.0;
  const RandomWorldTotals t = match_dijkstra_on_random_worlds(2026, shallow, {8, 16}, 20);
  EXPECT_GE(t.runs, 80);
  EXPECT_GT(t.found, 40);
  EXPECT_LT(t.expanded_table, t.expanded_euclid);
  EXPECT_GT(t.helix_cheaper, 0) << "no world used the helix: the test would not see it";
}

// Outside the region a steep leg costs at least one diagonal climb per layer, far more than the table's
// shell bound or the lattice metric see; inside it the table is exact and nothing is raised.
TEST(GlobalHeuristic, SteepLegsAreRaisedToTheClimbBoundOutsideTheRegionOnly) {
  AircraftLimits shallow;
  shallow.max_climb = 10.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d cell = lattice_cell_size(shallow, VerticalPolicy::successive);
  const auto table = std::make_shared<const CostToGoTable>(5, VerticalPolicy::successive, cell);
  const Direction26 east(1, 0, 0);
  const Eigen::Vector3i steep(3, 0, 20);
  // 20 climbing moves and the level arrival, on the cost grid.
  const double climb = 20 * on_cost_grid(std::hypot(cell.x(), cell.z())) + on_cost_grid(cell.x());
  for (const GlobalHeuristicKind kind : {GlobalHeuristicKind::precomputed, GlobalHeuristicKind::precomputed_admissible,
                                         GlobalHeuristicKind::obstacle_aware}) {
    const GlobalHeuristic h(kind, cell, table);
    EXPECT_DOUBLE_EQ(h.leg({0, 0, 0}, east, steep, east), climb) << to_string(kind);
    EXPECT_GT(climb, 1.5 * table->admissible_estimate(east, steep, east));
    const Eigen::Vector3i near(2, 1, 2);
    EXPECT_DOUBLE_EQ(h.leg({0, 0, 0}, east, near, east), table->cost(east, near, east)) << to_string(kind);
  }
  // Looping has vertical moves: no climb bound.
  EXPECT_DOUBLE_EQ(climb_metres(20, lattice_cell_size(shallow, VerticalPolicy::looping), VerticalPolicy::looping), 0.0);
}

// A table of a larger region is the exact free-lattice cost: no estimate over the smallest table (whose
// region steep legs leave at once, so the climb bound decides them) exceeds it, and where a leg climbs
// straight up a diagonal the bound is exact.
TEST(GlobalHeuristic, StaysBelowTheExactFreeLatticeCostWithAShallowClimbLimit) {
  AircraftLimits shallow;
  shallow.max_climb = 10.0 * std::numbers::pi / 180.0;
  for (const VerticalPolicy policy : {VerticalPolicy::successive, VerticalPolicy::alternating}) {
    const Eigen::Vector3d cell = lattice_cell_size(shallow, policy);
    const auto small = std::make_shared<const CostToGoTable>(3, policy, cell);
    const CostToGoTable exact(13, policy, cell);
    const Direction26 east(1, 0, 0), north_up(0, 1, 1), east_down(1, 0, -1);
    double tightest = 0.0;
    for (const GlobalHeuristicKind kind : {GlobalHeuristicKind::precomputed_admissible, GlobalHeuristicKind::obstacle_aware}) {
      const GlobalHeuristic h(kind, cell, small);
      for (int x = -4; x <= 6; ++x)
        for (int z = -6; z <= 6; ++z)
          for (const Direction26 parent : {east, north_up, east_down})
            for (const Direction26 arrival : {east, north_up, east_down}) {
              const Eigen::Vector3i offset(x, x / 3, z);
              const double truth = exact.cost(parent, offset, arrival);
              if (std::isinf(truth)) continue;
              const double estimate = h.leg({0, 0, 0}, parent, offset, arrival);
              ASSERT_LE(estimate, truth + 1e-9) << to_string(policy) << " " << to_string(kind) << " " << offset.transpose();
              tightest = std::max(tightest, estimate / truth);
            }
    }
    EXPECT_GT(tightest, 0.999) << to_string(policy);  // somewhere the bound is exact
  }
}

// A fixed course: 30 x 30 x 10 cells, two walls, three gates.
struct FixedCourse {
  Eigen::Vector3d cell = lattice_cell_size(AircraftLimits{}, VerticalPolicy::successive);
  Eigen::Vector3d world_max = Eigen::Vector3d(30, 30, 10).cwiseProduct(cell);
  LatticeGeometry geometry = LatticeGeometry::fit(Eigen::Vector3d::Zero(), world_max, cell);
  BoxWorld world{Eigen::Vector3d::Zero(), world_max,
                 {{Eigen::Vector3d(10, 0, 0).cwiseProduct(cell), Eigen::Vector3d(11, 22, 7).cwiseProduct(cell)},
                  {Eigen::Vector3d(19, 8, 0).cwiseProduct(cell), Eigen::Vector3d(20, 30, 10).cwiseProduct(cell)}}};
  LatticeOccupancy occupancy{geometry, world, kMargin};
  SuccessorTable successors{VerticalPolicy::successive};
  GlobalQuery query{{{2, 2, 2}, Direction26(1, 0, 0)},
                    {{{15, 25, 5}, Direction26(0, -1, 0)}, {{25, 5, 3}, Direction26(1, 1, 0)}, {{27, 27, 8}, Direction26(0, 1, 1)}}};
};

TEST(GlobalSearch, RunEqualsRepeatedStep) {
  const FixedCourse c;
  const GlobalHeuristic h(GlobalHeuristicKind::precomputed, c.cell,
                          std::make_shared<const CostToGoTable>(9, VerticalPolicy::successive, c.cell));
  const GlobalProblem problem(c.occupancy, c.successors, h, c.query);
  SearchTrace run_trace, step_trace;
  GlobalSearch a, b;
  a.set_trace(&run_trace);
  b.set_trace(&step_trace);
  a.reset(problem);
  b.reset(problem);
  ASSERT_EQ(a.run(), SearchStatus::found);
  std::uint64_t steps = 0;
  while (b.step().status == SearchStatus::running) ++steps;
  EXPECT_EQ(steps + 1, b.stats().expanded);
  EXPECT_EQ(a.stats(), b.stats());
  EXPECT_EQ(a.path(), b.path());
  ASSERT_EQ(run_trace.size(), step_trace.size());
  for (std::size_t i = 0; i < run_trace.size(); ++i) {
    EXPECT_EQ(run_trace[i].kind, step_trace[i].kind);
    EXPECT_EQ(run_trace[i].node, step_trace[i].node);
  }
}

TEST(GlobalSearch, GoldenExpansionCounts) {
  // Pinned so that an accidental change to successors, costs, heuristics or tie-breaking shows up.
  const FixedCourse c;
  const auto table = std::make_shared<const CostToGoTable>(9, VerticalPolicy::successive, c.cell);
  struct Golden {
    GlobalHeuristicKind kind;
    std::uint64_t expanded, revisited, generated;
  };
  // Re-pinned when move costs went onto the 2^-32 m grid (lattice_geometry.hpp: on_cost_grid), which
  // reorders some exact ties: +4 / +2 expansions, revisited 43 -> 69 for the paper's rule.
  for (const Golden& golden : {Golden{GlobalHeuristicKind::euclidean, 115780, 0, 132101},
                               Golden{GlobalHeuristicKind::precomputed, 19113, 69, 33675},
                               Golden{GlobalHeuristicKind::precomputed_admissible, 25066, 0, 43483},
                               Golden{GlobalHeuristicKind::obstacle_aware, 11174, 0, 22199},
                               // No leg here crosses more than 32 cells: precomputed-admissible throughout.
                               Golden{GlobalHeuristicKind::per_leg, 25066, 0, 43483}}) {
    const GlobalHeuristic h(golden.kind, c.cell, table);
    const GlobalProblem problem(c.occupancy, c.successors, h, c.query);
    GlobalSearch search;
    search.reset(problem);
    ASSERT_EQ(search.run(), SearchStatus::found);
    EXPECT_EQ(search.stats().expanded, golden.expanded) << to_string(golden.kind);
    EXPECT_EQ(search.stats().revisited, golden.revisited) << to_string(golden.kind);
    EXPECT_EQ(search.stats().generated, golden.generated) << to_string(golden.kind);
  }
}

// The same graph keyed through a hash: wraps the problem and hides dense_key_count().
struct HashedGlobalProblem {
  using State = GlobalState;
  const GlobalProblem* p;
  State start() const { return p->start(); }
  bool is_goal(const State& s) const { return p->is_goal(s); }
  double heuristic(const State& s) const { return p->heuristic(s); }
  std::uint64_t key(const State& s) const { return p->key(s); }
  template <class F>
  void for_each_successor(const State& s, F&& f) const { p->for_each_successor(s, f); }
};

TEST(GlobalSearch, DenseAndHashedIndicesAgreeAndReuseNeedsNoClear) {
  const FixedCourse c;
  const GlobalHeuristic h(GlobalHeuristicKind::euclidean, c.cell, nullptr);
  const GlobalProblem problem(c.occupancy, c.successors, h, c.query);
  ASSERT_GT(problem.dense_key_count(), 0u);
  const HashedGlobalProblem hashed{&problem};
  GlobalSearch dense;
  BestFirstSearch<HashedGlobalProblem> hash;
  for (int round = 0; round < 2; ++round) {
    dense.reset(problem);
    hash.reset(hashed);
    ASSERT_EQ(dense.run(), SearchStatus::found);
    ASSERT_EQ(hash.run(), SearchStatus::found);
    EXPECT_TRUE(dense.index_is_dense());
    EXPECT_FALSE(hash.index_is_dense());
    EXPECT_EQ(dense.stats(), hash.stats());
    EXPECT_EQ(dense.path(), hash.path());
  }
}

}  // namespace
}  // namespace slalom::planning
