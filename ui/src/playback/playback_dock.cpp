#include "slalom/ui/playback/playback_dock.hpp"

#include "slalom/scene/asset_dir.hpp"
#include "slalom/scene/mesh_import.hpp"
#include "slalom/ui/editor/tools.hpp"
#include "slalom/ui/playback/flight_overlays.hpp"
#include "slalom/ui/playback/playback.hpp"
#include "slalom/ui/playback/playback_timeline.hpp"
#include "slalom/ui/render/motion_marks.hpp"
#include "slalom/ui/render/viewport.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <QtDebug>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace slalom::ui {

namespace {

constexpr int kFrameMs = 33;
constexpr qint64 kNoticeMs = 3000;
const Eigen::Vector4f kPreviewRgba(0.55f, 0.9f, 1.0f, 1.0f);  // the editor's ghost colour
// How far the simulated flight may run ahead of the playback: enough to hide a replan's latency, short
// enough that an obstacle dropped ahead of the shown aircraft is still ahead of the simulated one.
double lookahead(double speed) { return std::max(1.0, 0.2 * speed); }

double flown_until(const FlightSnapshot& s) { return s.flown.trajectory.empty() ? 0.0 : s.flown.trajectory.back().t; }

}  // namespace

PlaybackDock::PlaybackDock(Viewport* viewport, std::function<void()> restore_tool, QWidget* parent)
    : QWidget(parent),
      viewport_(viewport),
      restore_tool_(std::move(restore_tool)),
      tool_([this](Viewport& view, const QPointF& at) { return click(view, at); },
            [this](Viewport& view, const QPointF& at) { preview(view, at); }) {
  play_button_ = new QPushButton(tr("Play"));
  play_button_->setCheckable(true);
  speed_box_ = new QComboBox;
  for (double s : kPlaybackSpeeds) speed_box_->addItem(QStringLiteral("%1x").arg(s), s);
  chase_box_ = new QCheckBox(tr("Chase camera"));
  inject_button_ = new QPushButton(tr("Inject"));
  inject_button_->setCheckable(true);
  inject_button_->setToolTip(tr("Click in the view to drop an unknown obstacle at the aircraft's height"));
  shape_box_ = new QComboBox;
  shape_box_->addItems({tr("sphere"), tr("box")});
  size_box_ = new QDoubleSpinBox;
  size_box_->setRange(1.0, 500.0);
  size_box_->setValue(15.0);
  size_box_->setSuffix(tr(" m"));
  size_box_->setToolTip(tr("Sphere radius or half the box side"));
  moving_box_ = new QCheckBox(tr("Moving"));
  moving_box_->setToolTip(tr("Inject a moving obstacle: click where it starts, then where it heads"));
  moving_speed_ = new QDoubleSpinBox;
  moving_speed_->setObjectName("inject_speed");
  moving_speed_->setRange(0.1, 50.0);
  moving_speed_->setDecimals(1);
  moving_speed_->setValue(1.5);
  moving_speed_->setSuffix(tr(" m/s"));
  moving_speed_->setToolTip(tr("Speed of an injected moving obstacle"));
  auto* restart = new QPushButton(tr("Fly Again"));
  timeline_ = new PlaybackTimeline;
  status_ = new QLabel;
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* controls = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{restart, play_button_, speed_box_, chase_box_, inject_button_, shape_box_, size_box_,
                                                    moving_box_, moving_speed_})
    controls->addWidget(w);
  controls->addStretch();
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addWidget(timeline_);
  layout->addWidget(status_);

  connect(restart, &QPushButton::clicked, this, [this] { start(); set_playing(true); });
  connect(play_button_, &QPushButton::toggled, this, [this](bool on) { set_playing(on); });
  connect(chase_box_, &QCheckBox::toggled, this, [this](bool on) { set_chase(on); });
  connect(inject_button_, &QPushButton::toggled, this, [this](bool on) { set_inject_tool(on); });
  connect(moving_box_, &QCheckBox::toggled, this, [this](bool on) { set_moving(on); });
  connect(timeline_, &PlaybackTimeline::seek_requested, this, [this](double t) { seek(t); });

  timer_ = new QTimer(this);
  timer_->setInterval(kFrameMs);
  connect(timer_, &QTimer::timeout, this, &PlaybackDock::tick);

  if (viewport_ != nullptr) {
    const std::string mesh = (scene::asset_dir(SLALOM_ASSET_DIR) / "meshes/aircraft.obj").string();
    try {
      viewport_->set_aircraft_mesh(scene::load_mesh(mesh));
    } catch (const std::exception& e) {
      qWarning("Playback: %s (the aircraft is drawn as a glyph)", e.what());
    }
  }
}

PlaybackDock::~PlaybackDock() {
  if (inject_button_->isChecked() && viewport_ != nullptr) viewport_->set_tool(nullptr);
}

void PlaybackDock::set_course(const scene::Course& course, const std::string& course_dir) {
  stop();
  course_ = course;
  course_dir_ = course_dir;
}

void PlaybackDock::start() {
  if (!course_) return;
  worker_.reset();
  snapshot_.reset();
  time_ = 0.0;
  ended_ = false;
  worker_ = std::make_unique<FlightWorker>(
      [course = *course_, dir = course_dir_] { return std::make_unique<FlightSession>(course, dir); });
  worker_->set_target_time(lookahead(speed()));
  clock_.start();
  timer_->start();
  status_->setText(tr("Planning the first route..."));
}

void PlaybackDock::stop() {
  worker_.reset();
  snapshot_.reset();
  placed_.clear();
  placed_traffic_.clear();
  moving_from_.reset();
  if (viewport_ != nullptr) viewport_->set_scene_time(std::nullopt);  // the course as the file puts it
  time_ = 0.0;
  set_playing(false);
  timer_->stop();
  status_->setText(tr("Not flying"));
}

void PlaybackDock::set_playing(bool playing) {
  playing_ = playing;
  const QSignalBlocker block(play_button_);
  play_button_->setChecked(playing);
  play_button_->setText(playing ? tr("Pause") : tr("Play"));
}

void PlaybackDock::set_speed(double times_real_time) {
  const int i = speed_box_->findData(times_real_time);
  if (i >= 0) speed_box_->setCurrentIndex(i);
}

double PlaybackDock::speed() const { return speed_box_->currentData().toDouble(); }

void PlaybackDock::seek(double t) {
  time_ = std::clamp(t, 0.0, snapshot_ ? flown_until(*snapshot_) : 0.0);
  draw();
}

void PlaybackDock::set_chase(bool chase) {
  chase_ = chase;
  const QSignalBlocker block(chase_box_);
  chase_box_->setChecked(chase);
  if (chase && viewport_ != nullptr && course_) {
    Camera c = viewport_->camera();
    c.distance = 2.5 * course_->aircraft.sensor_range;
    c.elevation = 0.35;
    viewport_->set_camera(c);
  }
  draw();
}

void PlaybackDock::set_inject_tool(bool on) {
  const QSignalBlocker block(inject_button_);
  inject_button_->setChecked(on);
  moving_from_.reset();
  if (viewport_ == nullptr) return;
  if (on) {
    viewport_->set_tool(&tool_);
    return;
  }
  viewport_->set_ghost({});
  if (restore_tool_) {
    restore_tool_();
  } else {
    viewport_->set_tool(nullptr);
  }
}

InjectedShape PlaybackDock::shape_at(const Eigen::Vector3d& centre) const {
  const double size = size_box_->value();
  if (shape_box_->currentIndex() == 0) return scene::SphereShape{centre, size};
  return scene::BoxShape{centre - Eigen::Vector3d::Constant(size), centre + Eigen::Vector3d::Constant(size)};
}

void PlaybackDock::set_moving(bool moving) {
  const QSignalBlocker block(moving_box_);
  moving_box_->setChecked(moving);
  moving_from_.reset();
  if (viewport_ != nullptr) viewport_->set_ghost({});
}

void PlaybackDock::set_moving_speed(double speed_mps) { moving_speed_->setValue(speed_mps); }

bool PlaybackDock::click(Viewport& view, const QPointF& at) {
  const auto point = injection_point(view, at);
  if (!point) return false;
  notice_.clear();
  if (moving_box_->isChecked() && !moving_from_) {
    moving_from_ = point;
    notice_ = tr("click where it heads");
  } else if (moving_box_->isChecked()) {
    inject_moving(*std::exchange(moving_from_, std::nullopt), *point);
    view.set_ghost({});
  } else if (!inject_at(*point)) {
    notice_ = tr("an obstacle is already placed there");
  }
  notice_clock_.start();
  status_->setText(status_text());
  return true;
}

// The obstacle a click would drop; between the two clicks of a moving one, it where it starts and the
// line to where it would head.
void PlaybackDock::preview(Viewport& view, const QPointF& at) const {
  const auto point = injection_point(view, at);
  if (!point) {
    view.set_ghost({});
    return;
  }
  const auto ghost_at = [&](const Eigen::Vector3d& centre) {
    return outline_of(scene::Obstacle{std::visit([](const auto& s) -> scene::ObstacleShape { return s; }, shape_at(centre)), false},
                      kPreviewRgba);
  };
  std::vector<Polyline> ghost = ghost_at(moving_from_.value_or(*point));
  if (moving_from_) ghost.push_back({{moving_from_->cast<float>(), point->cast<float>()}, kMotionPathRgba});
  view.set_ghost(std::move(ghost));
}

bool PlaybackDock::inject_moving(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  if (!worker_) return false;
  const InjectedTraffic traffic{shape_at(from), to, moving_speed_->value(), time_};
  worker_->inject(traffic);
  placed_traffic_.push_back(traffic);
  draw();
  return true;
}

std::vector<InjectedTraffic> PlaybackDock::injected_traffic() const {
  std::vector<InjectedTraffic> all = snapshot_ ? snapshot_->traffic : std::vector<InjectedTraffic>{};
  all.insert(all.end(), placed_traffic_.begin(), placed_traffic_.end());
  return all;
}

bool PlaybackDock::inject_at(const Eigen::Vector3d& centre) {
  if (!worker_) return false;
  const InjectedShape shape = shape_at(centre);
  const bool placed = std::find(placed_.begin(), placed_.end(), shape) != placed_.end() ||
                      (snapshot_ && std::any_of(snapshot_->injected.begin(), snapshot_->injected.end(),
                                                [&](const InjectedObstacle& o) { return o.shape == shape; }));
  if (placed) return false;
  worker_->inject(shape);
  placed_.push_back(shape);
  draw();
  return true;
}

std::size_t PlaybackDock::injected_count() const {
  return placed_.size() + injected_traffic().size() + (snapshot_ ? snapshot_->injected.size() : 0);
}

std::optional<Eigen::Vector3d> PlaybackDock::injection_point(const Viewport& view, const QPointF& at) const {
  if (!snapshot_ || snapshot_->flown.trajectory.empty()) return std::nullopt;
  constexpr double kSnapPx = 24.0;
  std::optional<Eigen::Vector3d> best;
  double best_px = kSnapPx;
  const auto consider = [&](const std::vector<Eigen::Vector3d>& line) {
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const auto a = view.project(line[i]), b = view.project(line[i + 1]);
      if (!a || !b) continue;
      const QPointF ab = *b - *a;
      const double len2 = QPointF::dotProduct(ab, ab);
      const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(at - *a, ab) / len2, 0.0, 1.0) : 0.0;
      const QPointF on = *a + t * ab;
      const double px = std::hypot(on.x() - at.x(), on.y() - at.y());
      if (px < best_px) {
        best_px = px;
        best = line[i] + t * (line[i + 1] - line[i]);
      }
    }
  };
  consider(snapshot_->path);
  consider(snapshot_->global_route);
  if (best) return best;
  const double height = Playback(snapshot_->flown, 0.0).sample_at(time_).position.z();
  return view.pick_on_plane(at, height);
}

bool PlaybackDock::inject_ahead(double distance) {
  if (!snapshot_ || snapshot_->path.empty() || snapshot_->flown.trajectory.empty()) return false;
  const Eigen::Vector3d here = Playback(snapshot_->flown, 0.0).sample_at(time_).position;
  inject_at(point_ahead(snapshot_->path, here, distance));
  return true;
}

void PlaybackDock::tick() {
  const double dt = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  clock_.restart();
  if (!worker_) return;
  if (auto s = worker_->snapshot()) {
    snapshot_ = std::move(s);
    // What the flight has taken in is drawn from the snapshot now.
    std::erase_if(placed_, [&](const InjectedShape& shape) {
      return std::any_of(snapshot_->injected.begin(), snapshot_->injected.end(),
                         [&](const InjectedObstacle& o) { return o.shape == shape; });
    });
    std::erase_if(placed_traffic_, [&](const InjectedTraffic& traffic) {
      return std::find(snapshot_->traffic.begin(), snapshot_->traffic.end(), traffic) != snapshot_->traffic.end();
    });
  }
  if (!worker_->error().empty()) {
    status_->setText(tr("Cannot fly: %1").arg(QString::fromStdString(worker_->error())));
    timer_->stop();
    return;
  }
  if (!snapshot_) return;
  if (!ended_ && worker_->finished() && snapshot_->status != planning::runtime::FlightStatus::running) {
    ended_ = true;
    emit flight_ended();
    if (!worker_) return;  // a receiver stopped the flight
  }
  const double available = flown_until(*snapshot_);
  if (playing_) time_ = std::min(time_ + speed() * dt, available);
  if (playing_ && worker_->finished() && time_ >= available) set_playing(false);
  worker_->set_target_time(time_ + lookahead(speed()));
  draw();
}

void PlaybackDock::draw() {
  if (!snapshot_ || !course_) return;
  const FlightSnapshot& s = *snapshot_;
  Playback playback(s.flown, course_->aircraft.sensor_range);
  timeline_->set_span(0.0, std::max(flown_until(s), 1e-3), flown_until(s));
  timeline_->set_markers(playback.markers());
  timeline_->set_sensing_times(s.sensed_at);
  timeline_->set_time(time_);
  status_->setText(status_text());
  if (viewport_ == nullptr) return;
  viewport_->set_scene_time(time_);
  if (placed_.empty() && placed_traffic_.empty()) {
    viewport_->set_overlays(flight_overlays(s, *course_, time_));
  } else {
    FlightSnapshot with_placed = s;
    for (const InjectedShape& shape : placed_) with_placed.injected.push_back({shape, false});
    with_placed.traffic.insert(with_placed.traffic.end(), placed_traffic_.begin(), placed_traffic_.end());
    viewport_->set_overlays(flight_overlays(with_placed, *course_, time_));
  }
  if (chase_ && !s.flown.trajectory.empty()) {
    const auto now = playback.sample_at(time_);
    Camera c = viewport_->camera();
    c.target = now.position;
    c.azimuth = now.yaw + std::numbers::pi;  // the eye behind the aircraft
    viewport_->set_camera(c);
  }
}

QString PlaybackDock::status_text() const {
  if (!snapshot_) return tr("Not flying");
  const FlightSnapshot& s = *snapshot_;
  auto sensed = std::count_if(s.injected.begin(), s.injected.end(), [](const InjectedObstacle& o) { return o.sensed; });
  // A moving one is sensed once the flight has had it in range.
  sensed += std::count_if(s.traffic.begin(), s.traffic.end(), [&](const InjectedTraffic& traffic) {
    return std::any_of(s.flown.trajectory.begin(), s.flown.trajectory.end(), [&](const planning::runtime::TrajectorySample& p) {
      return p.t >= traffic.appears_at_s && distance(traffic.shape_at(p.t), p.position) <= course_->aircraft.sensor_range;
    });
  });
  // What the flight has taken in of the moving ones: its closest approach to each (runtime order: the
  // course's moving obstacles first).
  QString traffic;
  const std::size_t course_moving = s.flown.traffic.size() - std::min(s.flown.traffic.size(), s.traffic.size());
  for (std::size_t i = course_moving; i < s.flown.traffic.size(); ++i) {
    const double closest = s.flown.traffic[i].closest;
    if (std::isfinite(closest)) traffic += tr(" | moving %1: closest %2 m").arg(i - course_moving + 1).arg(closest, 0, 'f', 1);
  }
  QString text = tr("t %1 s of %2 s flown | %3 | replans %4 | emergencies %5 | injected %6 (%7 sensed)")
                     .arg(time_, 0, 'f', 1)
                     .arg(flown_until(s), 0, 'f', 1)
                     .arg(QString::fromLatin1(planning::runtime::to_string(s.status)))
                     .arg(s.flown.replans)
                     .arg(s.flown.emergencies)
                     .arg(injected_count())
                     .arg(sensed);
  text += traffic;
  if (!s.reason.empty()) text += tr(" | %1").arg(QString::fromStdString(s.reason));
  if (!notice_.isEmpty() && notice_clock_.isValid() && notice_clock_.elapsed() < kNoticeMs) text += " | " + notice_;
  return text;
}

}  // namespace slalom::ui
