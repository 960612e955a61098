#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QListWidget>

#include "slalom/scene/document.hpp"

namespace slalom::ui {

// The gates in flying order (a dock's content): drag a row to reorder, edit a row to rename, click to
// select. Each of these is one undoable step.
class GateList : public QListWidget {
  Q_OBJECT
 public:
  explicit GateList(scene::CourseDocument& document, QWidget* parent = nullptr);
  ~GateList() override;

 private:
  void refresh();
  void show_selection();
  void on_rows_moved(int from, int destination_row);
  void on_renamed(QListWidgetItem* item);

  scene::CourseDocument& document_;
  bool refreshing_ = false;
  scene::Notifier<scene::Change>::Subscription on_change_;
  scene::Notifier<std::optional<scene::ItemRef>>::Subscription on_selection_;
};

}  // namespace slalom::ui
