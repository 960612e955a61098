#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QElapsedTimer>
#include <QWidget>

#include "slalom/scene/course.hpp"
#include "slalom/ui/playback/flight_worker.hpp"
#include "slalom/ui/editor/click_tool.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTimer;

namespace slalom::ui {

class PlaybackTimeline;
class Viewport;

// Flies the course on a worker thread and plays it back in the viewport as it flies: play/pause, a
// speed of 1x to 100x, a timeline with the planning calls marked, a chase camera, and the inject tool
// (click to drop a sphere or box as an unknown obstacle; the runtime senses it and replans; with Moving
// on, a first click where it starts and a second where it heads, at the speed beside it). The view
// draws the course at the playback's time: its moving obstacles move with the timeline. The worker
// runs the simulated flight a little ahead of the playback time, never to the end, so an obstacle
// dropped ahead of the aircraft is met. The view shows the trail, the aircraft (assets/meshes/aircraft.obj),
// its sensor range, the latest global route, local motion tree and path, and the emergency plan.
class PlaybackDock : public QWidget {
  Q_OBJECT

 public:
  // `restore_tool` is called when the inject tool is switched off (the editor puts its own back).
  explicit PlaybackDock(Viewport* viewport, std::function<void()> restore_tool = {}, QWidget* parent = nullptr);
  ~PlaybackDock() override;

  void set_course(const scene::Course& course, const std::string& course_dir);  // stops any flight
  const std::optional<scene::Course>& course() const { return course_; }  // what start() flies
  void start();  // flies the course from the start, paused at time 0 until set_playing(true)
  void stop();  // ends the flight: nothing of it is drawn any more
  void set_playing(bool playing);
  bool playing() const { return playing_; }
  void set_speed(double times_real_time);  // one of kPlaybackSpeeds
  double speed() const;
  void seek(double t);  // clamped to what is flown so far
  double time() const { return time_; }
  void set_chase(bool chase);
  void set_inject_tool(bool on);

  // The obstacle of the dock's shape and size (sphere radius, box half side) centred here, drawn at once
  // (also while paused). False: the same obstacle is already placed (a second click queues no duplicate).
  bool inject_at(const Eigen::Vector3d& centre);
  // Where a click of the inject tool drops it: onto the flown or planned path under the cursor (within
  // a few pixels), else at the aircraft's height. nullopt: no flight yet, or the ray misses.
  std::optional<Eigen::Vector3d> injection_point(const Viewport& view, const QPointF& at) const;
  // A moving obstacle of the dock's shape and size appearing at `from` now (the playback's time) and
  // heading for `to` at the dock's speed. False: no flight.
  bool inject_moving(const Eigen::Vector3d& from, const Eigen::Vector3d& to);
  void set_moving(bool moving);  // the inject tool drops moving obstacles (two clicks) or fixed ones
  void set_moving_speed(double speed_mps);
  // The moving obstacles injected so far (taken in by the flight or not), with their motions.
  std::vector<InjectedTraffic> injected_traffic() const;
  std::size_t injected_count() const;  // placed so far, whether the flight has taken them in or not
  // The same, `distance` metres ahead of the shown aircraft along the path it follows.
  bool inject_ahead(double distance);

  const FlightWorker* worker() const { return worker_.get(); }
  const std::optional<FlightSnapshot>& snapshot() const { return snapshot_; }  // as last drawn
  PlaybackTimeline& timeline() { return *timeline_; }
  QString status_text() const;

  void tick();  // the frame timer's work: advance the clock, read the worker, draw

 signals:
  // Once per flight, when the simulated flight has ended (passed every gate or not): snapshot() holds
  // the whole flight of course().
  void flight_ended();

 private:
  void draw();
  InjectedShape shape_at(const Eigen::Vector3d& centre) const;
  bool click(Viewport& view, const QPointF& at);               // the inject tool's click
  void preview(Viewport& view, const QPointF& at) const;        // and what it shows under the cursor

  Viewport* viewport_;
  std::function<void()> restore_tool_;
  std::optional<scene::Course> course_;
  std::string course_dir_;
  std::unique_ptr<FlightWorker> worker_;
  std::optional<FlightSnapshot> snapshot_;
  std::vector<InjectedShape> placed_;  // injected, not in a snapshot yet: drawn from the click on
  std::vector<InjectedTraffic> placed_traffic_;  // the same for moving ones
  std::optional<Eigen::Vector3d> moving_from_;   // the first click of a moving obstacle
  ClickTool tool_;  // the inject tool: drops at the aircraft's height
  double time_ = 0.0;
  bool playing_ = false;
  bool chase_ = false;
  bool ended_ = false;  // flight_ended() was emitted for this flight
  QElapsedTimer clock_;
  QString notice_;  // a short message in the status line (a refused second click)
  QElapsedTimer notice_clock_;

  QPushButton* play_button_;
  QComboBox* speed_box_;
  QCheckBox* chase_box_;
  QPushButton* inject_button_;
  QComboBox* shape_box_;
  QDoubleSpinBox* size_box_;
  QCheckBox* moving_box_;
  QDoubleSpinBox* moving_speed_;
  PlaybackTimeline* timeline_;
  QLabel* status_;
  QTimer* timer_;
};

}  // namespace slalom::ui
