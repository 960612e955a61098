#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace slalom::planning {

// The event log of a search, for replay forwards and backwards (PathFinding.js style): the GUI moves a
// cursor over it and never runs the search itself. `node` and `parent` index the search's node store,
// which is stable for the life of the search; `kNoNode` marks the root.
enum class SearchEventKind : std::uint8_t { opened, closed, reopened, path };

struct SearchEvent {
  static constexpr std::uint32_t kNoNode = 0xffffffffu;
  SearchEventKind kind;
  std::uint32_t node;
  std::uint32_t parent;
  float g;
  float h;
};

using SearchTrace = std::vector<SearchEvent>;

// The outcome of a search, OMPL style: a status, never an exception.
enum class SearchStatus : std::uint8_t {
  running,      // step() may be called again
  found,        // a goal was reached; the path is available
  unreachable,  // the open set ran empty: no path exists in this graph
  stopped,      // the stop condition (limit, deadline, cancel) ended it
  invalid_start // the start is in collision or outside the world
};

// The identifiers the benchmarks' JSON and the debuggers' status lines use.
constexpr std::string_view to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::running: return "running";
    case SearchStatus::found: return "found";
    case SearchStatus::unreachable: return "unreachable";
    case SearchStatus::stopped: return "stopped";
    case SearchStatus::invalid_start: return "invalid_start";
  }
  return "?";
}

}  // namespace slalom::planning
