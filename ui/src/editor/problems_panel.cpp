#include "slalom/ui/editor/problems_panel.hpp"

#include "slalom/scene/commands.hpp"

#include <QStyle>

#include <algorithm>
#include <utility>

namespace slalom::ui {

ProblemsPanel::ProblemsPanel(scene::CourseDocument& document, QWidget* parent)
    : QListWidget(parent), document_(document) {
  setObjectName("problems");
  setWordWrap(true);
  connect(this, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    const int index = row(item) - static_cast<int>(file_problems_.size());
    if (index < 0) return;  // a file problem names no item
    const auto& problem = problems_[static_cast<std::size_t>(index)];
    if (problem.item && scene::item_exists(document_.course(), *problem.item)) document_.set_selection(problem.item);
  });
  connect(this, &QListWidget::itemClicked, this, &QListWidget::itemActivated);
  on_change_ = document_.changed().subscribe([this](const scene::Change&) { refresh(); });
  refresh();
}

ProblemsPanel::~ProblemsPanel() = default;

void ProblemsPanel::set_file_problems(std::vector<std::string> messages) {
  if (messages == file_problems_) return;
  file_problems_ = std::move(messages);
  refresh(true);
}

void ProblemsPanel::refresh(bool force) {
  auto problems = scene::live_problems(document_.course());
  if (!force && problems == problems_ && count() == static_cast<int>(problems.size() + file_problems_.size())) return;
  problems_ = std::move(problems);
  clear();
  for (const std::string& message : file_problems_)
    addItem(new QListWidgetItem(style()->standardIcon(QStyle::SP_MessageBoxCritical), QString::fromStdString(message)));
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
