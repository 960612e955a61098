#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QListWidget>

#include "slalom/scene/course_checks.hpp"
#include "slalom/scene/document.hpp"

#include <vector>

namespace slalom::ui {

// Live validation (a dock's content): validate() and the flyability checks, re-run after every edit.
// Clicking a problem selects its item; `highlighted` lists every item some problem names, for the view.
class ProblemsPanel : public QListWidget {
  Q_OBJECT
 public:
  explicit ProblemsPanel(scene::CourseDocument& document, QWidget* parent = nullptr);
  ~ProblemsPanel() override;

  const std::vector<scene::Problem>& problems() const { return problems_; }

 signals:
  void highlighted(const std::vector<scene::ItemRef>& items);

 private:
  void refresh();

  scene::CourseDocument& document_;
  std::vector<scene::Problem> problems_;
  scene::Notifier<scene::Change>::Subscription on_change_;
};

}  // namespace slalom::ui
