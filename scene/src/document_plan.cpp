#include "slalom/scene/document_plan.hpp"

#include <utility>

namespace slalom::scene {

DocumentPlan::DocumentPlan(CourseDocument& document) : document_(document) {
  on_change_ = document_.changed().subscribe([this](const Change& change) {
    if (change.kind == Change::Kind::reset) flight_.reset();
    publish();
  });
}

bool DocumentPlan::record(PlannedFlight flight, std::uint64_t planned_generation) {
  if (planned_generation != document_.generation()) return false;
  flight_ = std::move(flight);
  publish();
  return true;
}

void DocumentPlan::drop() {
  flight_.reset();
  publish();
}

PlanState DocumentPlan::state() const {
  if (!flight_) return PlanState::none;
  return flight_->course == document_.course() ? PlanState::current : PlanState::out_of_date;
}

void DocumentPlan::publish() {
  const PlanState now = state();
  if (now == published_) return;
  published_ = now;
  state_changed_.notify(now);
}

std::string plan_state_text(PlanState state) {
  switch (state) {
    case PlanState::none: return "not planned";
    case PlanState::current: return "";
    case PlanState::out_of_date: return "out of date: the course changed after it was planned";
  }
  return "";
}

}  // namespace slalom::scene
