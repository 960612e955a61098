#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QObject>
#include <QUndoStack>

#include "slalom/scene/document.hpp"

namespace slalom::ui {

// Mirrors the document's undo history in a QUndoStack (for its undo/redo texts and a QUndoView). The
// document stays the truth: stepping the stack steps the document, and the document's own undo/redo
// steps the stack.
class UndoAdapter : public QObject {
  Q_OBJECT
 public:
  explicit UndoAdapter(scene::CourseDocument& document, QObject* parent = nullptr);
  ~UndoAdapter() override;

  QUndoStack& stack() { return stack_; }

 private:
  class Step;
  void on_history(const scene::HistoryEvent& event);

  scene::CourseDocument& document_;
  QUndoStack stack_;
  bool replaying_ = false;  // a step the other side started: do not echo it back
  scene::Notifier<scene::HistoryEvent>::Subscription subscription_;
};

}  // namespace slalom::ui
