#include "slalom/ui/editor/undo_adapter.hpp"

#include <QUndoCommand>

namespace slalom::ui {

class UndoAdapter::Step : public QUndoCommand {
 public:
  Step(UndoAdapter& adapter, const std::string& name)
      : QUndoCommand(QString::fromStdString(name)), adapter_(adapter) {}

  void undo() override { replay([this] { adapter_.document_.undo(); }); }
  void redo() override {
    if (pushed_) {
      pushed_ = false;  // QUndoStack::push() redoes; the document has already applied it
      return;
    }
    replay([this] { adapter_.document_.redo(); });
  }

 private:
  template <class F>
  void replay(F step) {
    if (adapter_.replaying_) return;
    adapter_.replaying_ = true;
    step();
    adapter_.replaying_ = false;
  }

  UndoAdapter& adapter_;
  bool pushed_ = true;
};

UndoAdapter::UndoAdapter(scene::CourseDocument& document, QObject* parent)
    : QObject(parent), document_(document), stack_(this) {
  subscription_ = document_.history().subscribe([this](const scene::HistoryEvent& e) { on_history(e); });
}

UndoAdapter::~UndoAdapter() = default;

void UndoAdapter::on_history(const scene::HistoryEvent& event) {
  using K = scene::HistoryEvent::Kind;
  if (replaying_) return;
  replaying_ = true;
  switch (event.kind) {
    case K::pushed: stack_.push(new Step(*this, event.name)); break;
    case K::undone: stack_.undo(); break;
    case K::redone: stack_.redo(); break;
    case K::cleared: stack_.clear(); break;
    case K::merged:
    case K::saved: break;
  }
  replaying_ = false;
}

}  // namespace slalom::ui
