#include "slalom/planning/traffic_prediction.hpp"

#include <algorithm>

namespace slalom::planning {

void TrafficPrediction::observe(const TrafficTrack& track) {
  const auto it = std::find_if(tracks_.begin(), tracks_.end(), [&](const TrafficTrack& t) { return t.id == track.id; });
  if (it == tracks_.end()) tracks_.push_back(track);
  else *it = track;
}

void TrafficPrediction::forget(std::size_t id) {
  std::erase_if(tracks_, [&](const TrafficTrack& t) { return t.id == id; });
}

double TrafficPrediction::clearance(const Eigen::Vector3d& p, double t) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const TrafficTrack& track : tracks_)
    nearest = std::min(nearest, track.shape.distance(p, track.predicted_at(t)) - uncertainty(track, t));
  return nearest;
}

std::optional<std::size_t> TrafficPrediction::nearest_id(const Eigen::Vector3d& p, double t) const {
  std::optional<std::size_t> id;
  double nearest = std::numeric_limits<double>::infinity();
  for (const TrafficTrack& track : tracks_) {
    const double d = track.shape.distance(p, track.predicted_at(t)) - uncertainty(track, t);
    if (d < nearest) nearest = d, id = track.id;
  }
  return id;
}

void sense_traffic(std::span<const MovingObstacle> world, const Eigen::Vector3d& aircraft, double range, double t,
                   TrafficPrediction& prediction) {
  for (const MovingObstacle& o : world) {
    const Eigen::Vector3d at = o.motion.position_at(t);
    if (o.known || o.shape.distance(aircraft, at) <= range) {
      prediction.observe({o.id, o.shape, at, o.motion.velocity_at(t), t});
      continue;
    }
    const auto& tracks = prediction.tracks();
    const auto it = std::find_if(tracks.begin(), tracks.end(), [&](const TrafficTrack& k) { return k.id == o.id; });
    // All of the predicted shape in range, yet nothing sensed: the prediction is wrong.
    if (it != tracks.end() && (it->predicted_at(t) - aircraft).norm() + o.shape.bounding_radius() < range)
      prediction.forget(o.id);
  }
}

}  // namespace slalom::planning
