#include "slalom/scene/document.hpp"

#include <cassert>

namespace slalom::scene {

CourseDocument::CourseDocument(Course course) : course_(std::move(course)) {}

void CourseDocument::reset(Course course, bool saved) {
  assert(!in_transaction());
  course_ = std::move(course);
  ++generation_;
  steps_.clear();
  index_ = 0;
  saved_index_ = saved ? std::optional<std::size_t>(0) : std::nullopt;
  mergeable_top_ = false;
  publish({{Change::Kind::reset, std::nullopt}});
  history_.notify({HistoryEvent::Kind::cleared, {}});
}

void CourseDocument::execute(std::unique_ptr<Command> command) {
  const auto changes = command->apply(course_);
  if (transaction_) {
    transaction_->add_applied(std::move(command));
    publish(changes);
    return;
  }
  if (index_ < steps_.size()) {
    steps_.resize(index_);
    if (saved_index_ && *saved_index_ > index_) saved_index_.reset();
  }
  if (mergeable_top_ && index_ > 0 && steps_[index_ - 1]->merge(*command)) {
    if (saved_index_ == index_) saved_index_.reset();
    publish(changes);
    history_.notify({HistoryEvent::Kind::merged, steps_[index_ - 1]->name()});
    return;
  }
  const std::string name = command->name();
  steps_.push_back(std::move(command));
  index_ = steps_.size();
  mergeable_top_ = true;
  publish(changes);
  history_.notify({HistoryEvent::Kind::pushed, name});
}

void CourseDocument::begin_transaction(std::string name) {
  assert(!in_transaction());
  transaction_ = std::make_unique<CommandGroup>(std::move(name));
}

bool CourseDocument::commit_transaction() {
  assert(in_transaction());
  auto group = std::move(transaction_);
  if (group->empty()) return false;
  if (index_ < steps_.size()) {
    steps_.resize(index_);
    if (saved_index_ && *saved_index_ > index_) saved_index_.reset();
  }
  const std::string name = group->name();
  steps_.push_back(std::move(group));
  index_ = steps_.size();
  mergeable_top_ = false;
  history_.notify({HistoryEvent::Kind::pushed, name});
  return true;
}

void CourseDocument::cancel_transaction() {
  assert(in_transaction());
  auto group = std::move(transaction_);
  publish(group->revert(course_));
}

void CourseDocument::undo() {
  assert(!in_transaction());
  if (!can_undo()) return;
  --index_;
  mergeable_top_ = false;
  publish(steps_[index_]->revert(course_));
  history_.notify({HistoryEvent::Kind::undone, steps_[index_]->name()});
}

void CourseDocument::redo() {
  assert(!in_transaction());
  if (!can_redo()) return;
  mergeable_top_ = false;
  publish(steps_[index_]->apply(course_));
  ++index_;
  history_.notify({HistoryEvent::Kind::redone, steps_[index_ - 1]->name()});
}

std::string CourseDocument::undo_name() const { return can_undo() ? steps_[index_ - 1]->name() : std::string{}; }

std::string CourseDocument::redo_name() const { return can_redo() ? steps_[index_]->name() : std::string{}; }

void CourseDocument::mark_saved() {
  saved_index_ = index_;
  mergeable_top_ = false;
  history_.notify({HistoryEvent::Kind::saved, {}});
}

void CourseDocument::set_selection(std::optional<ItemRef> item) {
  assert(!item || item_exists(course_, *item));
  if (item == selection_) return;
  selection_ = item;
  selection_changed_.notify(selection_);
}

void CourseDocument::publish(const std::vector<Change>& changes) {
  for (const auto& change : changes) {
    follow_selection(change);
    changed_.notify(change);
  }
}

// Keeps the selection on the same item when others are inserted or removed before it.
void CourseDocument::follow_selection(const Change& change) {
  if (!selection_) return;
  std::optional<ItemRef> next = selection_;
  switch (change.kind) {
    case Change::Kind::reset: next.reset(); break;
    case Change::Kind::item_added:
      if (change.item->kind == next->kind && change.item->index <= next->index) ++next->index;
      break;
    case Change::Kind::item_removed:
      if (*change.item == *next) {
        next.reset();
      } else if (change.item->kind == next->kind && change.item->index < next->index) {
        --next->index;
      }
      break;
    case Change::Kind::gates_reordered:
      // The user acted on the moved gate (a drag in the gate list): it stays selected where it went.
      if (next->kind == ItemRef::Kind::gate) next = change.item;
      break;
    case Change::Kind::item_changed:
    case Change::Kind::settings_changed: break;
  }
  if (next != selection_) {
    selection_ = next;
    selection_changed_.notify(selection_);
  }
}

}  // namespace slalom::scene
