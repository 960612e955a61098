#pragma once

// Replays a search's event log (planning/search_trace.hpp) at any cursor position without running the
// search: the debugger docks scrub it forwards and backwards. No Qt, no GL.

#include "slalom/planning/search_trace.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace slalom::ui {

enum class TraceNodeStatus : std::uint8_t { unseen, open, closed };

// A node as the search saw it after the events before the cursor.
struct TraceNodeState {
  float g = 0.0f;
  float h = 0.0f;
  std::uint32_t parent = planning::SearchEvent::kNoNode;
  std::uint32_t expansions = 0;
  TraceNodeStatus status = TraceNodeStatus::unseen;
  bool reopened = false;  // a cheaper path put it back on the open set at least once
  bool on_path = false;

  friend bool operator==(const TraceNodeState&, const TraceNodeState&) = default;
};

// Counters of the replayed prefix, named as SearchStats.
struct TraceCounts {
  std::size_t open = 0;
  std::size_t closed = 0;
  std::uint64_t expanded = 0;
  std::uint64_t revisited = 0;
  std::uint64_t generated = 0;
  std::uint64_t reopened = 0;

  friend bool operator==(const TraceCounts&, const TraceCounts&) = default;
};

// Each event is applied and undone in O(1): the state every event overwrote is recorded once, in the
// constructor, so undo is exact. seek() jumps to a checkpoint (a copy of the node states every
// `checkpoint_every` events) and walks at most that many events from it.
class TracePlayer {
 public:
  static constexpr std::uint32_t kNoNode = planning::SearchEvent::kNoNode;

  explicit TracePlayer(planning::SearchTrace trace, std::size_t checkpoint_every = 8192);

  const planning::SearchTrace& trace() const { return trace_; }
  std::size_t size() const { return trace_.size(); }
  std::size_t cursor() const { return cursor_; }  // events applied
  bool at_end() const { return cursor_ == trace_.size(); }

  bool step_forward();  // false at the end
  bool step_back();     // false at the start
  void seek(std::size_t cursor);  // clamped to [0, size()]

  std::span<const TraceNodeState> nodes() const { return nodes_; }
  const TraceNodeState& node(std::uint32_t i) const { return nodes_[i]; }
  const TraceCounts& counts() const { return counts_; }
  std::vector<std::uint32_t> open_nodes() const { return nodes_with(TraceNodeStatus::open); }
  std::vector<std::uint32_t> closed_nodes() const { return nodes_with(TraceNodeStatus::closed); }
  // The node of the latest expansion before the cursor, or kNoNode.
  std::uint32_t current_node() const;
  // Root to goal once the search's path events are replayed, else empty.
  std::span<const std::uint32_t> path() const { return path_; }
  // Ranges over the whole trace, for stable colour scales while scrubbing.
  float max_g() const { return max_g_; }
  float max_h() const { return max_h_; }
  float max_f() const { return max_f_; }

 private:
  struct Checkpoint {
    std::vector<TraceNodeState> nodes;
    TraceCounts counts;
    std::vector<std::uint32_t> path;
  };

  void apply(std::size_t event);
  void undo(std::size_t event);
  std::vector<std::uint32_t> nodes_with(TraceNodeStatus s) const;

  planning::SearchTrace trace_;
  std::size_t checkpoint_every_;
  std::vector<TraceNodeState> before_;      // per event: the state of its node before it
  std::vector<std::uint32_t> last_closed_;  // per cursor: the latest closed event before it, or kNoNode
  std::vector<Checkpoint> checkpoints_;     // checkpoint k is the state at cursor k * checkpoint_every_
  std::vector<TraceNodeState> nodes_;
  TraceCounts counts_;
  std::vector<std::uint32_t> path_;
  std::size_t cursor_ = 0;
  float max_g_ = 0.0f, max_h_ = 0.0f, max_f_ = 0.0f;
};

// Whole expansions, as the debugger docks step: an expansion is a `closed` event and the `opened` /
// `reopened` events it caused, so stepping forwards stops before the next `closed` event and stepping
// back lands just before the undone one. Both return the expansions actually stepped.
int step_expansions(TracePlayer& player, int expansions);
int step_back_expansions(TracePlayer& player, int expansions);

}  // namespace slalom::ui
