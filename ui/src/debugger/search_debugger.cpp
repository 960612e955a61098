#include "slalom/ui/search_debugger.hpp"

#include "slalom/ui/global_search_recording.hpp"
#include "slalom/ui/table_one_chart.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace slalom::ui {

using planning::GlobalHeuristicKind;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr GlobalHeuristicKind kHeuristics[] = {GlobalHeuristicKind::euclidean, GlobalHeuristicKind::precomputed,
                                                GlobalHeuristicKind::precomputed_admissible,
                                                GlobalHeuristicKind::obstacle_aware};
constexpr TraceColourBy kColours[] = {TraceColourBy::f, TraceColourBy::g, TraceColourBy::h};

QString status_name(planning::SearchStatus s) {
  switch (s) {
    case planning::SearchStatus::running: return "running";
    case planning::SearchStatus::found: return "found";
    case planning::SearchStatus::unreachable: return "unreachable";
    case planning::SearchStatus::stopped: return "stopped";
    case planning::SearchStatus::invalid_start: return "invalid start";
  }
  return "?";
}

}  // namespace

planning::GlobalPlanRequest global_request(const scene::Course& course, const planning::SpaceQuery& space,
                                           GlobalHeuristicKind heuristic) {
  planning::GlobalPlanRequest r;
  r.world_min = course.world.min;
  r.world_max = course.world.max;
  r.start = {course.start.position, course.start.yaw_deg * kDeg, course.start.pitch_deg * kDeg};
  for (const scene::Gate& g : course.gates)
    r.gates.push_back({g.position, planning::Pose{g.position, g.yaw_deg * kDeg, g.pitch_deg * kDeg}.direction()});
  r.space = &space;
  r.settings.heuristic = heuristic;
  return r;
}

SearchDebugger::SearchDebugger(ShowOverlays show, QWidget* parent)
    : QWidget(parent), show_(std::move(show)), timer_(new QTimer(this)) {
  heuristic_box_ = new QComboBox;
  for (const GlobalHeuristicKind k : kHeuristics) heuristic_box_->addItem(QString::fromUtf8(to_string(k).data()));
  colour_box_ = new QComboBox;
  for (const TraceColourBy c : kColours) colour_box_->addItem(QString("colour by ") + to_string(c).data());
  auto* search_button = new QPushButton(tr("Search"));
  auto* compare_button = new QPushButton(tr("Compare"));
  auto* reset_button = new QPushButton(tr("Reset"));
  auto* back_button = new QPushButton(tr("Step Back"));
  auto* step_button = new QPushButton(tr("Step"));
  auto* step_n_button = new QPushButton(tr("Step xN"));
  run_button_ = new QPushButton(tr("Run"));
  run_button_->setCheckable(true);
  step_count_ = new QSpinBox;
  step_count_->setRange(1, 1000000);
  step_count_->setValue(100);
  speed_ = new QSpinBox;
  speed_->setRange(1, 100000);
  speed_->setValue(200);
  speed_->setSuffix(tr(" exp/s"));
  timeline_ = new QSlider(Qt::Horizontal);
  timeline_->setRange(0, 0);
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
  auto* controls = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{reset_button, back_button, step_button, step_n_button, step_count_, run_button_, speed_})
    controls->addWidget(w);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(controls);
  layout->addWidget(timeline_);
  layout->addWidget(colour_box_);
  layout->addWidget(legend_);
  layout->addWidget(status_);
  layout->addWidget(node_);
  layout->addWidget(table_);
  layout->addWidget(chart_);

  connect(search_button, &QPushButton::clicked, this, [this] { search(); });
  connect(compare_button, &QPushButton::clicked, this, &SearchDebugger::compare);
  connect(reset_button, &QPushButton::clicked, this, &SearchDebugger::reset);
  connect(back_button, &QPushButton::clicked, this, [this] { step_back(1); });
  connect(step_button, &QPushButton::clicked, this, [this] { step(1); });
  connect(step_n_button, &QPushButton::clicked, this, [this] { step(step_count_->value()); });
  connect(run_button_, &QPushButton::toggled, this, &SearchDebugger::set_running);
  connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
    if (player_ && static_cast<std::size_t>(v) != player_->cursor()) seek(static_cast<std::size_t>(v));
  });
  connect(colour_box_, &QComboBox::currentIndexChanged, this, [this] { refresh(); });
  // The timer ticks at up to 50 Hz and advances as many expansions as the speed asks for.
  timer_->setInterval(20);
  connect(timer_, &QTimer::timeout, this, [this] {
    step(std::max(1, static_cast<int>(std::lround(speed_->value() * timer_->interval() / 1000.0))));
    if (!player_ || player_->at_end()) run_button_->setChecked(false);
  });
  refresh();
}

SearchDebugger::~SearchDebugger() = default;

void SearchDebugger::set_course(const scene::Course& course, const std::string& course_dir) {
  set_running(false);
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
  set_running(false);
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
  player_.emplace(std::move(recorded.trace));
  timeline_->setRange(0, static_cast<int>(player_->size()));
  refresh();
  return true;
}

void SearchDebugger::step(int expansions) {
  if (!player_) return;
  step_expansions(*player_, expansions);
  refresh();
}

void SearchDebugger::step_back(int expansions) {
  if (!player_) return;
  step_back_expansions(*player_, expansions);
  refresh();
}

void SearchDebugger::reset() {
  set_running(false);
  seek(0);
}

void SearchDebugger::seek(std::size_t cursor) {
  if (!player_) return;
  player_->seek(cursor);
  refresh();
}

void SearchDebugger::set_running(bool running) {
  if (running && player_ && !player_->at_end())
    timer_->start();
  else
    timer_->stop();
  if (run_button_->isChecked() != timer_->isActive()) run_button_->setChecked(timer_->isActive());
  run_button_->setText(timer_->isActive() ? tr("Pause") : tr("Run"));
}

void SearchDebugger::set_speed(int expansions_per_second) { speed_->setValue(expansions_per_second); }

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
                            r.status == planning::SearchStatus::found ? QString::number(r.cost, 'f', 1) : status_name(r.status),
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
                      "yellow = path; * = current node.")
                       .arg(to_string(by).data()));
  if (!player_) {
    node_->clear();
    if (show_) show_({});
    return;
  }
  {
    const QSignalBlocker block(timeline_);
    timeline_->setValue(static_cast<int>(player_->cursor()));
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
                       .arg(status_name(search_.status()))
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
  if (show_) show_(trace_overlays(*player_, positions_, {by, true, false}));
}

}  // namespace slalom::ui
