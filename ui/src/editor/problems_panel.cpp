#include "slalom/ui/editor/problems_panel.hpp"

#include "slalom/scene/commands.hpp"

#include <QStyle>

#include <algorithm>

namespace slalom::ui {

ProblemsPanel::ProblemsPanel(scene::CourseDocument& document, QWidget* parent)
    : QListWidget(parent), document_(document) {
  setObjectName("problems");
  setWordWrap(true);
  connect(this, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    const auto& problem = problems_[static_cast<std::size_t>(row(item))];
    if (problem.item && scene::item_exists(document_.course(), *problem.item)) document_.set_selection(problem.item);
  });
  connect(this, &QListWidget::itemClicked, this, &QListWidget::itemActivated);
  on_change_ = document_.changed().subscribe([this](const scene::Change&) { refresh(); });
  refresh();
}

ProblemsPanel::~ProblemsPanel() = default;

void ProblemsPanel::refresh() {
  auto problems = scene::live_problems(document_.course());
  if (problems == problems_ && count() == static_cast<int>(problems.size())) return;
  problems_ = std::move(problems);
  clear();
  std::vector<scene::ItemRef> items;
  for (const auto& p : problems_) {
    const bool error = p.severity == scene::Problem::Severity::error;
    const auto icon = style()->standardIcon(error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning);
    const std::string text = p.field.empty() ? p.message : p.field + ": " + p.message;
    addItem(new QListWidgetItem(icon, QString::fromStdString(text)));
    if (p.item) items.push_back(*p.item);
  }
  std::sort(items.begin(), items.end());
  items.erase(std::unique(items.begin(), items.end()), items.end());
  emit highlighted(items);
}

}  // namespace slalom::ui
