#include "slalom/ui/debugger/trace_player.hpp"
#include "slalom/ui/debugger/trace_player_overlays.hpp"

#include "debugger_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace slalom::ui {
namespace {

using planning::SearchEvent;

// A 4-connected grid with random walls and a random admissible but inconsistent heuristic, so that
// closed nodes get re-opened (the trace's hardest case to undo).
struct GridProblem {
  struct State {
    int x = 0, y = 0;
  };
  int size = 24;
  std::vector<char> wall;
  std::vector<double> h_scale;

  explicit GridProblem(unsigned seed) : wall(static_cast<std::size_t>(size * size)), h_scale(wall.size()) {
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < wall.size(); ++i) {
      wall[i] = std::uniform_int_distribution<int>(0, 99)(rng) < 22;
      h_scale[i] = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    }
    wall[0] = wall.back() = 0;
  }
  State start() const { return {0, 0}; }
  bool is_goal(const State& s) const { return s.x == size - 1 && s.y == size - 1; }
  double heuristic(const State& s) const {
    return h_scale[key(s)] * static_cast<double>((size - 1 - s.x) + (size - 1 - s.y));
  }
  std::uint64_t key(const State& s) const { return static_cast<std::uint64_t>(s.y * size + s.x); }
  template <class Sink>
  void for_each_successor(const State& s, Sink&& sink) const {
    const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
    for (int d = 0; d < 4; ++d) {
      const State n{s.x + dx[d], s.y + dy[d]};
      if (n.x < 0 || n.y < 0 || n.x >= size || n.y >= size || wall[key(n)]) continue;
      sink(n, 1.0);
    }
  }
};
static_assert(planning::SearchProblem<GridProblem>);

struct Snapshot {
  std::vector<TraceNodeState> nodes;
  TraceCounts counts;
  std::vector<std::uint32_t> path;
  std::uint32_t current;
  friend bool operator==(const Snapshot&, const Snapshot&) = default;
};

Snapshot snapshot(const TracePlayer& p) {
  return {{p.nodes().begin(), p.nodes().end()}, p.counts(), {p.path().begin(), p.path().end()}, p.current_node()};
}

// A finished grid search with re-opened nodes, and its trace.
struct GridRun {
  GridProblem problem;
  planning::BestFirstSearch<GridProblem> search;
  planning::SearchTrace trace;
  explicit GridRun(unsigned seed) : problem(seed) {
    search.set_trace(&trace);
    search.reset(problem);
    search.run();
  }
};

unsigned seed_with_reopens() {
  for (unsigned seed = 1;; ++seed) {
    const GridRun run(seed);
    if (run.search.status() == planning::SearchStatus::found && run.search.stats().reopened > 0) return seed;
  }
}

template <class Search>
void expect_matches_search(const TracePlayer& player, const Search& search) {
  EXPECT_EQ(player.open_nodes(), search.open_nodes());
  EXPECT_EQ(player.closed_nodes(), search.closed_nodes());
  EXPECT_EQ(player.counts().open, search.open_size());
  EXPECT_EQ(player.counts().closed, search.closed_size());
  EXPECT_EQ(player.counts().expanded, search.stats().expanded);
  EXPECT_EQ(player.counts().revisited, search.stats().revisited);
  EXPECT_EQ(player.counts().generated, search.stats().generated);
  EXPECT_EQ(player.counts().reopened, search.stats().reopened);
  ASSERT_EQ(player.nodes().size(), search.nodes().size());
  for (std::uint32_t i = 0; i < search.nodes().size(); ++i) {
    EXPECT_EQ(player.node(i).parent, search.node(i).parent) << "node " << i;
    EXPECT_FLOAT_EQ(player.node(i).g, static_cast<float>(search.node(i).g)) << "node " << i;
    EXPECT_EQ(player.node(i).expansions, search.node(i).expansions) << "node " << i;
  }
  // The trace holds the path once it is found (a running search's path() is a partial one).
  const auto path = search.status() == planning::SearchStatus::found ? search.path() : std::vector<std::uint32_t>{};
  EXPECT_EQ(std::vector<std::uint32_t>(player.path().begin(), player.path().end()), path);
}

TEST(DebuggerTracePlayer, SeekingToTheEndReproducesTheFinishedSearch) {
  const GridRun run(seed_with_reopens());
  TracePlayer player(run.trace, 64);
  EXPECT_EQ(player.cursor(), 0u);
  EXPECT_EQ(player.counts(), TraceCounts{});
  player.seek(player.size());
  EXPECT_GT(player.counts().reopened, 0u);
  expect_matches_search(player, run.search);
  EXPECT_EQ(player.current_node(), run.search.goal_node());
}

TEST(DebuggerTracePlayer, StepsForwardThenBackReturnTheSameState) {
  const GridRun run(seed_with_reopens());
  TracePlayer player(run.trace, 50);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    player.seek(std::uniform_int_distribution<std::size_t>(0, player.size())(rng));
    const Snapshot before = snapshot(player);
    const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 400)(rng);
    std::size_t moved = 0;
    while (moved < n && player.step_forward()) ++moved;
    for (std::size_t i = 0; i < moved; ++i) ASSERT_TRUE(player.step_back());
    EXPECT_EQ(snapshot(player), before) << "trial " << trial;
  }
  player.seek(0);
  EXPECT_FALSE(player.step_back());
  EXPECT_EQ(player.counts(), TraceCounts{});
}

TEST(DebuggerTracePlayer, SeekEqualsSteppingFromTheStart) {
  const GridRun run(seed_with_reopens());
  TracePlayer seeker(run.trace, 37);
  TracePlayer stepper(run.trace, 37);
  std::mt19937 rng(3);
  std::vector<std::size_t> targets;
  for (int i = 0; i < 15; ++i) targets.push_back(std::uniform_int_distribution<std::size_t>(0, run.trace.size())(rng));
  targets.push_back(run.trace.size());
  targets.push_back(0);
  for (const std::size_t t : targets) {
    seeker.seek(t);
    stepper.seek(0);
    while (stepper.cursor() < t) stepper.step_forward();
    EXPECT_EQ(seeker.cursor(), t);
    EXPECT_EQ(snapshot(seeker), snapshot(stepper)) << "cursor " << t;
  }
}

TEST(DebuggerTracePlayer, ReplaysTheGlobalLatticeSearch) {
  const testing::GlobalScenario scenario({16, 12, 4});
  planning::GlobalSearch search;
  planning::SearchTrace trace;
  search.set_trace(&trace);
  search.reset(*scenario.problem);
  // Halfway first: the replay matches the search at a running state too.
  search.run(planning::StopCondition::after_expansions(200));
  TracePlayer partial(trace);
  partial.seek(partial.size());
  expect_matches_search(partial, search);
  search.run();
  ASSERT_EQ(search.status(), planning::SearchStatus::found);
  TracePlayer player(trace, 100);
  player.seek(player.size());
  expect_matches_search(player, search);
}

TEST(DebuggerTracePlayer, OverlaysDrawEverySeenNodeAndThePath) {
  const testing::GlobalScenario scenario({16, 12, 4});
  planning::GlobalSearch search;
  planning::SearchTrace trace;
  search.set_trace(&trace);
  search.reset(*scenario.problem);
  search.run();
  const std::vector<Eigen::Vector3f> positions = scenario.positions(search);
  TracePlayer player(trace);
  player.seek(player.size() / 2);
  Overlays mid = trace_overlays(player, positions, {});
  EXPECT_EQ(mid.points.size(), player.counts().open + player.counts().closed);
  EXPECT_EQ(mid.point_rgba.size(), mid.points.size());
  EXPECT_TRUE(mid.polylines.empty());
  ASSERT_EQ(mid.labels.size(), 1u);  // the current node
  player.seek(player.size());
  const Overlays end = trace_overlays(player, positions, {TraceColourBy::depth, true, true});
  ASSERT_EQ(end.polylines.size(), 1u);
  EXPECT_EQ(end.polylines[0].points.size(), search.path().size());
  EXPECT_EQ(end.segment_rgba.size() * 2, end.segments.size());
  // A tree: every seen node but the root has a segment to its parent; re-opened nodes have a tick more.
  const auto ticks = std::count_if(player.nodes().begin(), player.nodes().end(), [](const TraceNodeState& s) { return s.reopened; });
  EXPECT_EQ(end.segment_rgba.size(), player.counts().open + player.counts().closed - 1 + static_cast<std::size_t>(ticks));
}

TEST(DebuggerTracePlayer, HeatColourRunsFromBlueToRed) {
  EXPECT_TRUE(heat_colour(0.0f).isApprox(Eigen::Vector4f(0, 0, 1, 1)));
  EXPECT_TRUE(heat_colour(1.0f).isApprox(Eigen::Vector4f(1, 0, 0, 1)));
  EXPECT_TRUE(heat_colour(2.0f).isApprox(heat_colour(1.0f)));
}

}  // namespace
}  // namespace slalom::ui
