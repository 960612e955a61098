#include "slalom/ui/debugger/global_search_recording.hpp"

#include <chrono>

namespace slalom::ui {

RecordedGlobalSearch record_global_search(planning::GlobalSearch& search, const planning::GlobalPlanContext& context) {
  RecordedGlobalSearch r;
  search.set_trace(&r.trace);
  const auto t0 = std::chrono::steady_clock::now();
  search.reset(context.problem());
  search.run();
  r.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  search.set_trace(nullptr);
  r.positions.reserve(search.nodes().size());
  for (const auto& n : search.nodes()) r.positions.push_back(context.geometry().centre(n.state.cell()).cast<float>());
  return r;
}

}  // namespace slalom::ui
