#pragma once

#include "slalom/scene/change_notifier.hpp"
#include "slalom/scene/commands.hpp"
#include "slalom/scene/course.hpp"
#include "slalom/scene/item_ref.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slalom::scene {

// What happened to the undo history; the ui/ QUndoStack adapter mirrors it.
struct HistoryEvent {
  enum class Kind { pushed, merged, undone, redone, cleared, saved };
  Kind kind = Kind::cleared;
  std::string name;  // the step's name (pushed, merged, undone, redone)
};

// The course being edited: every change goes through a Command, so each is undoable and observed.
// Consecutive mergeable commands become one step; so do all commands between begin_transaction() and
// commit_transaction() (a drag). Selection is not part of the history but follows inserts and removals.
class CourseDocument {
 public:
  explicit CourseDocument(Course course = {});

  const Course& course() const { return course_; }
  // A different course (New, Open, restore): a fresh history. `saved` false: a course that differs from
  // its file (a restored recovery), modified until saved.
  void reset(Course course, bool saved = true);
  // Counts reset()s: what was derived from the document (a plan) names the generation it came from.
  std::uint64_t generation() const { return generation_; }

  void execute(std::unique_ptr<Command> command);

  void begin_transaction(std::string name);
  bool commit_transaction();  // false: the transaction was empty and left no step
  void cancel_transaction();  // reverts what the transaction applied
  bool in_transaction() const { return transaction_ != nullptr; }

  bool can_undo() const { return index_ > 0; }
  bool can_redo() const { return index_ < steps_.size(); }
  void undo();
  void redo();
  std::string undo_name() const;
  std::string redo_name() const;
  std::size_t step_count() const { return steps_.size(); }
  // No more merging into the current step: the next command starts a step of its own.
  void seal() { mergeable_top_ = false; }

  bool modified() const { return !saved_index_ || *saved_index_ != index_; }
  void mark_saved();

  std::optional<ItemRef> selection() const { return selection_; }
  void set_selection(std::optional<ItemRef> item);

  Notifier<Change>& changed() { return changed_; }
  Notifier<HistoryEvent>& history() { return history_; }
  Notifier<std::optional<ItemRef>>& selection_changed() { return selection_changed_; }

 private:
  void publish(const std::vector<Change>& changes);
  void follow_selection(const Change& change);

  Course course_;
  std::uint64_t generation_ = 0;
  std::vector<std::unique_ptr<Command>> steps_;
  std::size_t index_ = 0;                   // steps_[0, index_) are applied
  std::optional<std::size_t> saved_index_ = 0;  // nullopt: the saved state is no longer in the history
  bool mergeable_top_ = false;
  std::unique_ptr<CommandGroup> transaction_;
  std::optional<ItemRef> selection_;
  Notifier<Change> changed_;
  Notifier<HistoryEvent> history_;
  Notifier<std::optional<ItemRef>> selection_changed_;
};

}  // namespace slalom::scene
