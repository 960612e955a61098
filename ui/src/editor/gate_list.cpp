#include "slalom/ui/editor/gate_list.hpp"

#include <QSignalBlocker>

namespace slalom::ui {

GateList::GateList(scene::CourseDocument& document, QWidget* parent) : QListWidget(parent), document_(document) {
  setObjectName("gate_list");
  setDragDropMode(QAbstractItemView::InternalMove);
  setDefaultDropAction(Qt::MoveAction);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);

  connect(model(), &QAbstractItemModel::rowsMoved, this,
          [this](const QModelIndex&, int start, int, const QModelIndex&, int row) { on_rows_moved(start, row); });
  connect(this, &QListWidget::itemChanged, this, &GateList::on_renamed);
  connect(this, &QListWidget::currentRowChanged, this, [this](int row) {
    if (refreshing_ || row < 0 || row >= static_cast<int>(document_.course().gates.size())) return;
    document_.set_selection(scene::ItemRef{scene::ItemRef::Kind::gate, row});
  });
  on_change_ = document_.changed().subscribe([this](const scene::Change& change) {
    if (change.kind == scene::Change::Kind::settings_changed) return;
    if (change.item && change.item->kind != scene::ItemRef::Kind::gate) return;
    refresh();
  });
  on_selection_ = document_.selection_changed().subscribe([this](const auto&) { show_selection(); });
  refresh();
}

GateList::~GateList() = default;

// Rewrites only rows that differ: after a drag the list already shows the new order.
void GateList::refresh() {
  refreshing_ = true;
  const QSignalBlocker block(this);
  const auto& gates = document_.course().gates;
  while (count() > static_cast<int>(gates.size())) delete takeItem(count() - 1);
  for (std::size_t i = 0; i < gates.size(); ++i) {
    const QString text = QString::fromStdString(gates[i].id);
    if (static_cast<int>(i) >= count()) {
      auto* row = new QListWidgetItem(text);
      row->setFlags(row->flags() | Qt::ItemIsEditable | Qt::ItemIsDragEnabled);
      addItem(row);
    } else if (item(static_cast<int>(i))->text() != text) {
      item(static_cast<int>(i))->setText(text);
    }
  }
  refreshing_ = false;
  show_selection();
}

void GateList::show_selection() {
  refreshing_ = true;
  const auto selection = document_.selection();
  if (selection && selection->kind == scene::ItemRef::Kind::gate) {
    setCurrentRow(selection->index);
  } else {
    clearSelection();
    setCurrentRow(-1);
  }
  refreshing_ = false;
}

void GateList::on_rows_moved(int from, int destination_row) {
  if (refreshing_) return;
  // Qt's destination is the row before which the moved row went, counted before the removal.
  const int to = destination_row > from ? destination_row - 1 : destination_row;
  if (to == from) return;
  document_.execute(std::make_unique<scene::ReorderGate>(from, to));
}

void GateList::on_renamed(QListWidgetItem* changed) {
  if (refreshing_) return;
  const int index = row(changed);
  const auto& gates = document_.course().gates;
  if (index < 0 || index >= static_cast<int>(gates.size())) return;
  const std::string id = changed->text().trimmed().toStdString();
  if (id.empty() || id == gates[static_cast<std::size_t>(index)].id) {
    refresh();
    return;
  }
  scene::Gate gate = gates[static_cast<std::size_t>(index)];
  gate.id = id;
  document_.execute(std::make_unique<scene::ReplaceItem>(
      "Rename gate", scene::ItemRef{scene::ItemRef::Kind::gate, index}, gate));
}

}  // namespace slalom::ui
