#pragma once

// Flying a finished flight back: the aircraft's pose at any time of the runtime's recorded trajectory,
// the timeline markers of its planning calls, and the overlays of the moment. No Qt, no GL.

#include "slalom/planning/runtime/flight_runtime.hpp"
#include "slalom/ui/render/render_scene.hpp"

#include <vector>

namespace slalom::ui {

// A planning call on the timeline, coloured by kind (sensing-triggered detours, replans, emergencies).
struct PlaybackMarker {
  double t = 0.0;
  planning::runtime::PlanEvent::Kind kind = planning::runtime::PlanEvent::Kind::global_initial;
  Eigen::Vector4f rgba{1, 1, 1, 1};
};

class Playback {
 public:
  // `result` is copied; its trajectory must be in time order (the runtime records it so).
  Playback(planning::runtime::RuntimeResult result, double sensor_range);

  double start_time() const;
  double end_time() const;
  // The recorded sample before t and the next blended linearly (angles by their shortest difference);
  // t is clamped to the flight.
  planning::runtime::TrajectorySample sample_at(double t) const;
  const std::vector<PlaybackMarker>& markers() const { return markers_; }
  const planning::runtime::RuntimeResult& result() const { return result_; }

  // What is drawn at time t: the flown part of the trajectory, the rest faded, the aircraft with its
  // heading and its sensor range as a horizontal circle.
  Overlays overlays_at(double t) const;

 private:
  planning::runtime::RuntimeResult result_;
  double sensor_range_;
  std::vector<PlaybackMarker> markers_;
};

// Playback speeds offered by the dock, times real time.
inline constexpr double kPlaybackSpeeds[] = {1, 2, 5, 10, 20, 50, 100};

}  // namespace slalom::ui
