#pragma once

#include "slalom/planning/search/node_index.hpp"
#include "slalom/planning/search_trace.hpp"
#include "slalom/planning/stop_condition.hpp"

#include <algorithm>
#include <cassert>
#include <concepts>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace slalom::planning {

// Priority = g * w_g + h * w_h: A* (1, 1), weighted A* (1, w), greedy best-first (0, 1).
struct SearchWeights {
  double g = 1.0;
  double h = 1.0;
};

struct SearchStats {
  std::uint64_t expanded = 0;   // expansions, re-expansions included (Table I's "visited")
  std::uint64_t revisited = 0;  // expansions of a node expanded before (Table I's "revisited")
  std::uint64_t generated = 0;  // distinct states created in the node store
  std::uint64_t reopened = 0;   // closed nodes put back on the open set by a cheaper path

  friend bool operator==(const SearchStats&, const SearchStats&) = default;
};

namespace detail {
template <class State>
struct SuccessorSinkArchetype {
  void operator()(const State&, double /*edge cost*/) const {}
};
}  // namespace detail

// What a graph must offer BestFirstSearch. States are values created on the fly by for_each_successor;
// key() identifies duplicates (a lattice index, or a discretisation of a continuous state).
template <class P>
concept SearchProblem = requires(const P& p, const typename P::State& s,
                                 detail::SuccessorSinkArchetype<typename P::State> sink) {
  { p.start() } -> std::convertible_to<typename P::State>;
  { p.is_goal(s) } -> std::convertible_to<bool>;
  { p.heuristic(s) } -> std::convertible_to<double>;
  { p.key(s) } -> std::convertible_to<std::uint64_t>;
  p.for_each_successor(s, sink);  // calls sink(next_state, edge_cost) for each valid move
};

// Optional: keys are dense in [0, dense_key_count()) and an array index is affordable (0 = hash them).
template <class P>
concept DenselyKeyed = requires(const P& p) {
  { p.dense_key_count() } -> std::convertible_to<std::uint64_t>;
};

// Optional: the problem can tell that its start is in collision or outside the world.
template <class P>
concept ChecksStart = requires(const P& p) {
  { p.start_valid() } -> std::convertible_to<bool>;
};

enum class NodeStatus : std::uint8_t { open, closed };

template <class State>
struct SearchNode {
  State state;
  std::uint32_t parent;  // SearchEvent::kNoNode for the root
  double g;
  double h;
  NodeStatus status;
  std::uint32_t expansions;
};

// What one step() did.
struct SearchStep {
  SearchStatus status = SearchStatus::running;
  std::uint32_t expanded = SearchEvent::kNoNode;  // the node expanded by this step, if any
  bool revisit = false;                            // it had been expanded before
};

// Best-first search written once (Nav2 Smac style) for every graph of the project: the global lattice
// A* and the local motion-primitive planner. The goal test is applied when a node is expanded, so A*
// with an admissible heuristic is optimal; a closed node reached by a cheaper path is re-opened, so an
// inconsistent (but admissible) heuristic keeps optimality. Under greedy weights (w_g == 0) g does not
// order the queue, so a state seen before is never added again (paper §V-B).
//
// Node indices are stable for the life of a query: the trace and the views refer to them. The problem
// is borrowed and must outlive the search's use of it.
template <SearchProblem P>
class BestFirstSearch {
 public:
  using State = typename P::State;
  using Node = SearchNode<State>;

  void reset(const P& problem, SearchWeights weights = {}) {
    problem_ = &problem;
    weights_ = weights;
    nodes_.clear();
    open_.clear();
    stats_ = {};
    open_count_ = 0;
    goal_ = best_ = SearchEvent::kNoNode;
    std::uint64_t dense = 0;
    if constexpr (DenselyKeyed<P>) dense = problem.dense_key_count();
    index_.reset(dense);
    status_ = SearchStatus::running;
    if constexpr (ChecksStart<P>) {
      if (!problem.start_valid()) {
        status_ = SearchStatus::invalid_start;
        return;
      }
    }
    const State s = problem.start();
    add_node(s, problem.key(s), SearchEvent::kNoNode, 0.0);
  }

  // One expansion (stale queue entries are skipped inside the same step).
  SearchStep step() {
    if (status_ != SearchStatus::running) return {status_};
    for (;;) {
      if (open_.empty()) {
        status_ = SearchStatus::unreachable;
        return {status_};
      }
      std::pop_heap(open_.begin(), open_.end(), later);
      const OpenEntry top = open_.back();
      open_.pop_back();
      Node& n = nodes_[top.node];
      if (n.status == NodeStatus::closed || top.g > n.g) continue;  // superseded entry
      return expand(top.node);
    }
  }

  // Repeated step() until the search ends or `stop` fires. A stopped search stays resumable: status()
  // remains `running` and the return value is `stopped`.
  SearchStatus run(const StopCondition& stop = StopCondition::never()) {
    while (status_ == SearchStatus::running) {
      if (stop.should_stop(stats_.expanded)) return SearchStatus::stopped;
      step();
    }
    return status_;
  }

  SearchStatus status() const { return status_; }
  const SearchStats& stats() const { return stats_; }
  std::span<const Node> nodes() const { return nodes_; }
  const Node& node(std::uint32_t i) const { return nodes_[i]; }
  std::size_t open_size() const { return open_count_; }
  std::size_t closed_size() const { return nodes_.size() - open_count_; }
  std::vector<std::uint32_t> open_nodes() const { return nodes_with(NodeStatus::open); }
  std::vector<std::uint32_t> closed_nodes() const { return nodes_with(NodeStatus::closed); }
  bool index_is_dense() const { return index_.dense(); }

  std::uint32_t goal_node() const { return goal_; }
  // The node with the lowest h seen so far (ties: lowest g): the end of the best partial path.
  std::uint32_t best_node() const { return best_; }

  // Node indices from the root to the goal when found, else to best_node().
  std::vector<std::uint32_t> path() const {
    return path_to(status_ == SearchStatus::found ? goal_ : best_);
  }
  std::vector<std::uint32_t> path_to(std::uint32_t last) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = last; i != SearchEvent::kNoNode; i = nodes_[i].parent) out.push_back(i);
    std::reverse(out.begin(), out.end());
    return out;
  }
  std::vector<State> path_states() const {
    std::vector<State> out;
    for (const std::uint32_t i : path()) out.push_back(nodes_[i].state);
    return out;
  }

  // Record events into `trace` (nullptr: no recording). Set it before reset() to see the root opened.
  void set_trace(SearchTrace* trace) { trace_ = trace; }

 private:
  struct OpenEntry {
    double f;
    double h;
    double g;
    std::uint32_t node;
  };
  // Heap order: lowest f first, then lowest h (deeper towards the goal), then the older node, so that
  // runs are deterministic.
  static bool later(const OpenEntry& a, const OpenEntry& b) {
    if (a.f != b.f) return a.f > b.f;
    if (a.h != b.h) return a.h > b.h;
    return a.node > b.node;
  }

  double priority(double g, double h) const { return weights_.g * g + weights_.h * h; }

  void record(SearchEventKind kind, std::uint32_t i) {
    if (trace_ == nullptr) return;
    const Node& n = nodes_[i];
    trace_->push_back({kind, i, n.parent, static_cast<float>(n.g), static_cast<float>(n.h)});
  }

  void push_open(std::uint32_t i) {
    const Node& n = nodes_[i];
    open_.push_back({priority(n.g, n.h), n.h, n.g, i});
    std::push_heap(open_.begin(), open_.end(), later);
  }

  void note_best(std::uint32_t i) {
    if (best_ == SearchEvent::kNoNode) {
      best_ = i;
      return;
    }
    const Node& n = nodes_[i];
    const Node& b = nodes_[best_];
    if (n.h < b.h || (n.h == b.h && n.g < b.g)) best_ = i;
  }

  void add_node(const State& s, std::uint64_t key, std::uint32_t parent, double g) {
    const double h = problem_->heuristic(s);
    // An infinite estimate is a proof that the goal cannot be reached from s (an obstacle-aware bound
    // found no way through): never queued, so an unreachable goal ends without exhausting the graph.
    if (h == std::numeric_limits<double>::infinity()) return;
    const auto i = static_cast<std::uint32_t>(nodes_.size());
    assert(i != SearchEvent::kNoNode);
    nodes_.push_back({s, parent, g, h, NodeStatus::open, 0});
    index_.insert(key, i);
    ++open_count_;
    ++stats_.generated;
    push_open(i);
    note_best(i);
    record(SearchEventKind::opened, i);
  }

  void relax(const State& s, double g, std::uint32_t parent) {
    const std::uint64_t key = problem_->key(s);
    const std::uint32_t i = index_.find(key);
    if (i == NodeIndex::kNone) {
      add_node(s, key, parent, g);
      return;
    }
    if (weights_.g == 0.0) return;
    Node& n = nodes_[i];
    // The tolerance keeps rounding noise in sums of edge lengths from re-opening nodes needlessly.
    if (!(g + 1e-9 < n.g)) return;
    const bool was_closed = n.status == NodeStatus::closed;
    n.state = s;
    n.g = g;
    n.h = problem_->heuristic(s);
    n.parent = parent;
    n.status = NodeStatus::open;
    if (was_closed) {
      ++open_count_;
      ++stats_.reopened;
    }
    push_open(i);
    note_best(i);
    record(was_closed ? SearchEventKind::reopened : SearchEventKind::opened, i);
  }

  SearchStep expand(std::uint32_t i) {
    Node& n = nodes_[i];
    n.status = NodeStatus::closed;
    --open_count_;
    const bool revisit = n.expansions > 0;
    ++n.expansions;
    ++stats_.expanded;
    if (revisit) ++stats_.revisited;
    record(SearchEventKind::closed, i);
    if (problem_->is_goal(n.state)) {
      status_ = SearchStatus::found;
      goal_ = i;
      if (trace_ != nullptr)
        for (const std::uint32_t k : path_to(i)) record(SearchEventKind::path, k);
      return {status_, i, revisit};
    }
    // Copies: relax() may grow nodes_ and invalidate `n`.
    const State s = n.state;
    const double g = n.g;
    problem_->for_each_successor(s, [&](const State& next, double cost) { relax(next, g + cost, i); });
    return {status_, i, revisit};
  }

  std::vector<std::uint32_t> nodes_with(NodeStatus st) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].status == st) out.push_back(i);
    return out;
  }

  const P* problem_ = nullptr;
  SearchWeights weights_;
  std::vector<Node> nodes_;
  std::vector<OpenEntry> open_;
  NodeIndex index_;
  SearchStats stats_;
  std::size_t open_count_ = 0;
  std::uint32_t goal_ = SearchEvent::kNoNode;
  std::uint32_t best_ = SearchEvent::kNoNode;
  SearchStatus status_ = SearchStatus::unreachable;
  SearchTrace* trace_ = nullptr;
};

}  // namespace slalom::planning
