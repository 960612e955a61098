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
// (click to drop a sphere or box as an unknown obstacle; the runtime senses it and replans). The worker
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
  void start();  // flies the course from the start, paused at time 0 until set_playing(true)
  void set_playing(bool playing);
  bool playing() const { return playing_; }
  void set_speed(double times_real_time);  // one of kPlaybackSpeeds
  double speed() const;
  void seek(double t);  // clamped to what is flown so far
  double time() const { return time_; }
  void set_chase(bool chase);
  void set_inject_tool(bool on);

  // The obstacle of the dock's shape and size (sphere radius, box half side) centred here.
  void inject_at(const Eigen::Vector3d& centre);
  // The same, `distance` metres ahead of the shown aircraft along the path it follows.
  bool inject_ahead(double distance);

  const FlightWorker* worker() const { return worker_.get(); }
  const std::optional<FlightSnapshot>& snapshot() const { return snapshot_; }  // as last drawn
  PlaybackTimeline& timeline() { return *timeline_; }
  QString status_text() const;

  void tick();  // the frame timer's work: advance the clock, read the worker, draw

 private:
  void draw();

  Viewport* viewport_;
  std::function<void()> restore_tool_;
  std::optional<scene::Course> course_;
  std::string course_dir_;
  std::unique_ptr<FlightWorker> worker_;
  std::optional<FlightSnapshot> snapshot_;
  ClickTool tool_;  // the inject tool: drops at the aircraft's height
  double time_ = 0.0;
  bool playing_ = false;
  bool chase_ = false;
  QElapsedTimer clock_;

  QPushButton* play_button_;
  QComboBox* speed_box_;
  QCheckBox* chase_box_;
  QPushButton* inject_button_;
  QComboBox* shape_box_;
  QDoubleSpinBox* size_box_;
  PlaybackTimeline* timeline_;
  QLabel* status_;
  QTimer* timer_;
};

}  // namespace slalom::ui
