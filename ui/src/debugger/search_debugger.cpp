#include "slalom/ui/debugger/search_debugger.hpp"

#include "slalom/ui/debugger/global_search_recording.hpp"
#include "slalom/ui/debugger/search_controls.hpp"
#include "slalom/ui/debugger/table_one_chart.hpp"

#include "slalom/planning/angle_constants.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace slalom::ui {

using planning::GlobalHeuristicKind;

namespace {

constexpr GlobalHeuristicKind kHeuristics[] = {GlobalHeuristicKind::euclidean, GlobalHeuristicKind::precomputed,
                                                GlobalHeuristicKind::precomputed_admissible,
                                                GlobalHeuristicKind::obstacle_aware};
constexpr TraceColourBy kColours[] = {TraceColourBy::f, TraceColourBy::g, TraceColourBy::h};

}  // namespace

planning::GlobalPlanRequest global_request(const scene::Course& course, const planning::SpaceQuery& space,
                                           GlobalHeuristicKind heuristic) {
  planning::GlobalPlanRequest r;
  r.world_min = course.world.min;
  r.world_max = course.world.max;
  r.start = {course.start.position, course.start.yaw_deg * planning::kDegToRad, course.start.pitch_deg * planning::kDegToRad};
  for (const scene::Gate& g : course.gates)
    r.gates.push_back({g.position, planning::Pose{g.position, g.yaw_deg * planning::kDegToRad, g.pitch_deg * planning::kDegToRad}.direction()});
  r.space = &space;
  r.settings.heuristic = heuristic;
  return r;
}

SearchDebugger::SearchDebugger(ShowOverlays show, QWidget* parent)
    : QWidget(parent), show_(std::move(show)) {
  heuristic_box_ = new QComboBox;
  for (const GlobalHeuristicKind k : kHeuristics) heuristic_box_->addItem(QString::fromUtf8(to_string(k).data()));
  colour_box_ = new QComboBox;
  for (const TraceColourBy c : kColours) colour_box_->addItem(QString("colour by ") + to_string(c).data());
  tree_box_ = new QCheckBox(tr("Tree"));
  tree_box_->setObjectName("global_tree");
  tree_box_->setToolTip(tr("Draw the search tree: a segment from every seen node to its parent"));
  chart_fold_ = new QToolButton;
  chart_fold_->setObjectName("fold_chart");
  chart_fold_->setText(tr("Table I chart"));
  chart_fold_->setCheckable(true);
  chart_fold_->setChecked(true);
  chart_fold_->setArrowType(Qt::DownArrow);
  chart_fold_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  chart_fold_->setAutoRaise(true);
  auto* search_button = new QPushButton(tr("Search"));
  auto* compare_button = new QPushButton(tr("Compare"));
  controls_ = new SearchControls(100, 200);
  status_ = new QLabel(tr("No search yet."));
  node_ = new QLabel;
  legend_ = new QLabel;
  legend_->setWordWrap(true);
  for (QLabel* l : {status_, node_}) l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  table_ = new QTableWidget(0, 6);
  table_->setHorizontalHeaderLabels({tr("heuristic"), tr("expanded"), tr("revisited"), tr("generated"), tr("cost m"), tr("time ms")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  chart_ = new TableOneChart;

  auto* top = new QHBoxLayout;
  top->addWidget(heuristic_box_);
  top->addWidget(search_button);
  top->addWidget(compare_button);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(controls_);
  auto* drawing = new QHBoxLayout;
  drawing->addWidget(colour_box_, 1);
  drawing->addWidget(tree_box_);
  layout->addLayout(drawing);
  layout->addWidget(legend_);
  layout->addWidget(status_);
  layout->addWidget(node_);
  layout->addWidget(table_);
  layout->addWidget(chart_fold_);
  layout->addWidget(chart_);

  connect(search_button, &QPushButton::clicked, this, [this] { search(); });
  connect(compare_button, &QPushButton::clicked, this, &SearchDebugger::compare);
  connect(controls_, &SearchControls::moved, this, [this] { refresh(); });
  connect(colour_box_, &QComboBox::currentIndexChanged, this, [this] { refresh(); });
  connect(tree_box_, &QCheckBox::toggled, this, [this] { refresh(); });
  // The chart folds away so a small screen keeps room for the table and the view.
  connect(chart_fold_, &QToolButton::toggled, this, [this](bool open) {
    chart_->setVisible(open);
    chart_fold_->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
  });
  refresh();
}

SearchDebugger::~SearchDebugger() = default;

void SearchDebugger::set_course(const scene::Course& course, const std::string& course_dir) {
  controls_->set_player(nullptr);
  player_.reset();
  search_.set_trace(nullptr);
  context_.reset();
  environment_ = std::make_unique<scene::Environment>(course, course_dir);
  course_ = course;
  refresh();
}

GlobalHeuristicKind SearchDebugger::heuristic() const {
  return kHeuristics[std::max(0, heuristic_box_->currentIndex())];
}

bool SearchDebugger::search() {
  if (!course_ || !environment_) {
    status_->setText(tr("No course to search."));
    return false;
  }
  controls_->set_running(false);
  try {
    const planning::GlobalPlanRequest request = global_request(*course_, *environment_, heuristic());
    context_ = std::make_unique<planning::GlobalPlanContext>(request, planner_.table_for(request));
  } catch (const std::exception& e) {
    status_->setText(tr("Cannot search: %1").arg(e.what()));
    return false;
  }
  RecordedGlobalSearch recorded = record_global_search(search_, *context_);
  search_ms_ = recorded.time_ms;
  positions_ = std::move(recorded.positions);
  controls_->set_player(nullptr);
  player_.emplace(std::move(recorded.trace));
  controls_->set_player(&*player_);
  refresh();
  return true;
}

void SearchDebugger::compare() {
  if (!course_ || !environment_) {
    status_->setText(tr("No course to compare on."));
    return;
  }
  table_->setRowCount(0);
  std::vector<TableOneRow> rows;
  for (const GlobalHeuristicKind k : kHeuristics) {
    const planning::GlobalPlanResult r = planner_.plan(global_request(*course_, *environment_, k));
    const int row = table_->rowCount();
    table_->insertRow(row);
    const QStringList cells{QString::fromUtf8(to_string(k).data()), QString::number(r.stats.expanded),
                            QString::number(r.stats.revisited), QString::number(r.stats.generated),
                            r.status == planning::SearchStatus::found ? QString::number(r.cost, 'f', 1) : to_string(r.status).data(),
                            QString::number(r.time_ms, 'f', 1)};
    for (int c = 0; c < cells.size(); ++c) table_->setItem(row, c, new QTableWidgetItem(cells[c]));
    rows.push_back({cells[0], r.stats.expanded, r.stats.revisited, r.time_ms});
    chart_->set_rows(rows);
  }
}

QString SearchDebugger::status_text() const { return status_->text(); }
QString SearchDebugger::node_text() const { return node_->text(); }

void SearchDebugger::refresh() {
  const TraceColourBy by = kColours[std::max(0, colour_box_->currentIndex())];
  legend_->setText(tr("Points: blue = low %1 ... red = high %1; open opaque, closed faded; magenta tick = re-opened; "
                      "white line = path; * = current node.")
                       .arg(to_string(by).data()));
  if (!player_) {
    node_->clear();
    if (show_) show_({});
    return;
  }
  const TraceCounts& c = player_->counts();
  status_->setText(tr("event %1 / %2 | expanded %3, revisited %4, generated %5, re-opened %6 | open %7, closed %8 | "
                      "search %9: %10 ms")
                       .arg(player_->cursor())
                       .arg(player_->size())
                       .arg(c.expanded)
                       .arg(c.revisited)
                       .arg(c.generated)
                       .arg(c.reopened)
                       .arg(c.open)
                       .arg(c.closed)
                       .arg(to_string(search_.status()).data())
                       .arg(search_ms_, 0, 'f', 1));
  const std::uint32_t current = player_->current_node();
  if (current == TracePlayer::kNoNode) {
    node_->setText(tr("No node expanded yet."));
  } else {
    const TraceNodeState& s = player_->node(current);
    const planning::GlobalState& st = search_.node(current).state;
    const planning::Direction26 d = st.dir();
    node_->setText(tr("node %1: cell (%2, %3, %4) dir (%5, %6, %7), next gate %8 | g %9, h %10, f %11 | parent %12")
                       .arg(current)
                       .arg(st.i)
                       .arg(st.j)
                       .arg(st.k)
                       .arg(d.dx())
                       .arg(d.dy())
                       .arg(d.dz())
                       .arg(st.next_gate)
                       .arg(static_cast<double>(s.g), 0, 'f', 1)
                       .arg(static_cast<double>(s.h), 0, 'f', 1)
                       .arg(static_cast<double>(s.g + s.h), 0, 'f', 1)
                       .arg(s.parent == TracePlayer::kNoNode ? tr("none") : QString::number(s.parent)));
  }
  if (show_) show_(trace_overlays(*player_, positions_, {by, true, tree_box_->isChecked()}));
}

}  // namespace slalom::ui
