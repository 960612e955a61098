#include "slalom/ui/debugger/local_search_debugger.hpp"

#include "slalom/ui/debugger/search_controls.hpp"

#include "slalom/scene/course_flight.hpp"

#include "slalom/planning/dubins_airplane.hpp"
#include "slalom/planning/primitive_generator.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <numbers>

namespace slalom::ui {

using planning::LocalHeuristic;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr LocalHeuristic kHeuristics[] = {LocalHeuristic::h2, LocalHeuristic::h1, LocalHeuristic::euclidean};
constexpr LocalColourBy kColours[] = {LocalColourBy::depth, LocalColourBy::h, LocalColourBy::reference};

}  // namespace

LocalSearchDebugger::LocalSearchDebugger(ShowOverlays show, QWidget* parent)
    : QWidget(parent),
      show_(std::move(show)),
      pick_tool_([this](Viewport& view, const QPointF& at) {
        if (!recording_) return false;
        const Ray ray = view.pick_ray(at);
        pick(ray.origin, ray.direction);
        return true;
      }) {
  heuristic_box_ = new QComboBox;
  for (const LocalHeuristic h : kHeuristics) heuristic_box_->addItem(QString::fromUtf8(to_string(h).data()));
  colour_box_ = new QComboBox;
  for (const LocalColourBy c : kColours) colour_box_->addItem(QString("colour by ") + to_string(c).data());
  auto* search_button = new QPushButton(tr("Search"));
  controls_ = new SearchControls(10, 20);
  node_box_ = new QSpinBox;
  node_box_->setRange(-1, 0);
  node_box_->setValue(-1);
  node_box_->setPrefix(tr("node "));
  node_box_->setSpecialValueText(tr("no node picked"));
  status_ = new QLabel(tr("No search yet."));
  node_ = new QLabel;
  legend_ = new QLabel;
  legend_->setWordWrap(true);
  for (QLabel* l : {status_, node_}) l->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* top = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{heuristic_box_, search_button, colour_box_, node_box_}) top->addWidget(w);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(controls_);
  layout->addWidget(legend_);
  layout->addWidget(status_);
  layout->addWidget(node_);

  connect(search_button, &QPushButton::clicked, this, [this] { search(); });
  connect(controls_, &SearchControls::moved, this, [this] { refresh(); });
  connect(colour_box_, &QComboBox::currentIndexChanged, this, [this] { refresh(); });
  connect(node_box_, &QSpinBox::valueChanged, this, [this](int v) {
    select_node(v < 0 ? TracePlayer::kNoNode : static_cast<std::uint32_t>(v));
  });
  refresh();
}

LocalSearchDebugger::~LocalSearchDebugger() = default;

void LocalSearchDebugger::set_course(const scene::Course& course, const std::string& course_dir) {
  controls_->set_player(nullptr);
  recording_.reset();
  selected_ = TracePlayer::kNoNode;
  environment_ = std::make_unique<scene::Environment>(course, course_dir);
  model_ = scene::make_aircraft_model(course.aircraft.model, course.aircraft);
  table_.emplace(planning::generate_primitives(*model_));
  course_ = course;
  refresh();
}

LocalHeuristic LocalSearchDebugger::heuristic() const { return kHeuristics[std::max(0, heuristic_box_->currentIndex())]; }
LocalColourBy LocalSearchDebugger::colour_by() const { return kColours[std::max(0, colour_box_->currentIndex())]; }

void LocalSearchDebugger::set_heuristic(LocalHeuristic h) {
  heuristic_box_->setCurrentIndex(static_cast<int>(std::find(std::begin(kHeuristics), std::end(kHeuristics), h) - std::begin(kHeuristics)));
}

void LocalSearchDebugger::set_colour_by(LocalColourBy by) {
  colour_box_->setCurrentIndex(static_cast<int>(std::find(std::begin(kColours), std::end(kColours), by) - std::begin(kColours)));
}

bool LocalSearchDebugger::search() {
  const auto query = course_ ? course_local_query(*course_, heuristic()) : std::nullopt;
  if (!query || !environment_) {
    status_->setText(course_ ? tr("The course has no gate to search to.") : tr("No course to search."));
    return false;
  }
  controls_->set_player(nullptr);
  recording_ = std::make_unique<LocalSearchRecording>(*table_, *environment_, *model_, *query);
  controls_->set_player(&recording_->player());
  selected_ = TracePlayer::kNoNode;
  {
    const QSignalBlocker block(node_box_);
    node_box_->setRange(-1, static_cast<int>(recording_->positions().size()) - 1);
    node_box_->setValue(-1);
  }
  refresh();
  return true;
}

void LocalSearchDebugger::select_node(std::uint32_t node) {
  selected_ = recording_ && node < recording_->positions().size() ? node : TracePlayer::kNoNode;
  const QSignalBlocker block(node_box_);
  node_box_->setValue(selected_ == TracePlayer::kNoNode ? -1 : static_cast<int>(selected_));
  refresh();
}

void LocalSearchDebugger::pick(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  if (recording_) select_node(recording_->nearest_node(origin, direction));
}

QString LocalSearchDebugger::status_text() const { return status_->text(); }
QString LocalSearchDebugger::node_text() const { return node_->text(); }

void LocalSearchDebugger::refresh() {
  legend_->setText(tr("Motion tree: blue = low %1 ... red = high %1; open opaque (points: the queue), closed faded; "
                      "green = goal region and heading; yellow = path; white = picked node; * = current node.")
                       .arg(to_string(colour_by()).data()));
  if (!recording_) {
    node_->clear();
    if (show_) show_({});
    return;
  }
  const TracePlayer& player = recording_->player();
  const TraceCounts& c = player.counts();
  const planning::LocalPlanner& planner = recording_->planner();
  const std::uint32_t root = 0;
  status_->setText(tr("event %1 / %2 | expanded %3, generated %4 | queue %5, closed %6 | %7 search %8: %9 ms | "
                      "reference length start to goal %10 m")
                       .arg(player.cursor())
                       .arg(player.size())
                       .arg(c.expanded)
                       .arg(c.generated)
                       .arg(c.open)
                       .arg(c.closed)
                       .arg(to_string(recording_->query().settings.heuristic).data())
                       // The recording's search stops only at its expansion bound: say so.
                       .arg(planner.status() == planning::SearchStatus::stopped ? tr("stopped (expansion bound)")
                                                                                 : to_string(planner.status()).data())
                       .arg(recording_->time_ms(), 0, 'f', 1)
                       .arg(static_cast<double>(recording_->reference_length(root)), 0, 'f', 1));
  const std::uint32_t shown = selected_ != TracePlayer::kNoNode ? selected_ : player.current_node();
  if (shown == TracePlayer::kNoNode || player.node(shown).status == TraceNodeStatus::unseen) {
    node_->setText(shown == TracePlayer::kNoNode ? tr("No node expanded yet.") : tr("node %1 is not seen yet at this event").arg(shown));
  } else {
    const TraceNodeState& s = player.node(shown);
    const planning::LocalState& st = planner.nodes()[shown].state;
    const planning::AircraftState& a = st.aircraft;
    const planning::Pose& goal = recording_->query().goal.pose;
    QString primitive = tr("root");
    if (st.primitive != nullptr) {
      const planning::MotionPrimitive& m = *st.primitive;
      primitive = tr("primitive: length %1 m, %2 s, from roll %3 / pitch %4 deg, turns %5 deg, ends at roll %6 / pitch %7 deg")
                      .arg(m.length, 0, 'f', 1)
                      .arg(m.duration, 0, 'f', 1)
                      .arg(m.start.roll * kRadToDeg, 0, 'f', 0)
                      .arg(m.start.pitch * kRadToDeg, 0, 'f', 0)
                      .arg(m.end.yaw * kRadToDeg, 0, 'f', 1)
                      .arg(m.end.roll * kRadToDeg, 0, 'f', 0)
                      .arg(m.end.pitch * kRadToDeg, 0, 'f', 0);
    } else if (st.shot != nullptr) {
      primitive = tr("analytic shot: Dubins-airplane path of %1 m, flown %2 m to the goal region")
                      .arg(st.shot->path.length(), 0, 'f', 1)
                      .arg(st.shot->flown_length(), 0, 'f', 1);
    }
    node_->setText(tr("node %1 (%2): (%3, %4, %5) yaw %6 pitch %7 roll %8 deg, t %9 s | g %10 h %11 (h1 %12, h2 %13, "
                      "euclidean %14, reference %15) | parent %16\n%17")
                       .arg(shown)
                       .arg(s.status == TraceNodeStatus::open ? tr("open") : tr("closed"))
                       .arg(a.position.x(), 0, 'f', 1)
                       .arg(a.position.y(), 0, 'f', 1)
                       .arg(a.position.z(), 0, 'f', 1)
                       .arg(a.yaw * kRadToDeg, 0, 'f', 1)
                       .arg(a.pitch * kRadToDeg, 0, 'f', 1)
                       .arg(a.roll * kRadToDeg, 0, 'f', 1)
                       .arg(a.time, 0, 'f', 1)
                       .arg(static_cast<double>(s.g), 0, 'f', 1)
                       .arg(static_cast<double>(s.h), 0, 'f', 1)
                       .arg(planning::h1_heuristic(st.pose(), goal, model_->limits()), 0, 'f', 1)
                       .arg(planning::h2_heuristic(st.pose(), goal, model_->limits()), 0, 'f', 1)
                       .arg(planning::euclidean_heuristic(st.pose(), goal), 0, 'f', 1)
                       .arg(static_cast<double>(recording_->reference_length(shown)), 0, 'f', 1)
                       .arg(s.parent == TracePlayer::kNoNode ? tr("none") : QString::number(s.parent))
                       .arg(primitive));
  }
  if (show_) show_(local_search_overlays(*recording_, colour_by(), selected_));
}

}  // namespace slalom::ui
