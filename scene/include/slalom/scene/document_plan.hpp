#pragma once

// The plan that belongs to a course document (Export Mission writes it, the view draws it). A plan is
// made from one document and one course revision: opening another course drops it, an edit after it
// makes it out of date, and an undo back to the planned course makes it current again.

#include "slalom/planning/aircraft_state.hpp"
#include "slalom/scene/change_notifier.hpp"
#include "slalom/scene/course.hpp"
#include "slalom/scene/document.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace slalom::scene {

// A flight of the course: the flown states and the course as it was when it was planned.
struct PlannedFlight {
  Course course;
  std::vector<planning::AircraftState> flown;
  bool complete = false;  // it passed every gate
  std::string origin;     // what made it ("Plan", "Fly and Play Back"), for messages
};

enum class PlanState { none, current, out_of_date };

class DocumentPlan {
 public:
  explicit DocumentPlan(CourseDocument& document);
  DocumentPlan(const DocumentPlan&) = delete;
  DocumentPlan& operator=(const DocumentPlan&) = delete;

  // Keeps `flight` when it was planned from the document's current generation (the course open when
  // planning started). False: another course was opened meanwhile and the flight is dropped.
  bool record(PlannedFlight flight, std::uint64_t planned_generation);
  void drop();

  PlanState state() const;
  const PlannedFlight* flight() const { return flight_ ? &*flight_ : nullptr; }  // nullptr: none

  // Told whenever state() changes (a plan recorded or dropped, an edit, an undo).
  Notifier<PlanState>& state_changed() { return state_changed_; }

 private:
  void publish();

  CourseDocument& document_;
  std::optional<PlannedFlight> flight_;
  PlanState published_ = PlanState::none;
  Notifier<PlanState> state_changed_;
  Notifier<Change>::Subscription on_change_;
};

// What Export Mission says about a plan in `state` (empty for a current plan).
std::string plan_state_text(PlanState state);

}  // namespace slalom::scene
