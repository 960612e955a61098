#include "slalom/planning/primitive_generator.hpp"

#include "slalom/planning/waypoint_guidance.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace slalom::planning {
namespace {

// The waypoint grid lies two primitive lengths ahead, so the L1 arc towards a waypoint at bearing a
// turns the heading by about a within the primitive (it would saturate near a waypoint it reaches). The
// bearings span +-0.9 of the heading change of a minimum-radius arc of one primitive length: after the
// roll lag the outer column is the tightest turn and the end headings come out evenly spaced. Likewise
// vertically with Rv,min.
constexpr double kTargetDistance = 2.0;
constexpr double kGridSpread = 0.9;

double spread(int count, int k, double half_width) {
  return count == 1 ? 0.0 : half_width * (2.0 * k / (count - 1) - 1.0);
}

// Two primitives are the same motion when their ends agree this closely (they do when the guidance
// saturates, e.g. climbing targets from the pitch limit): keeping both would only widen the search.
bool same_motion(const MotionPrimitive& a, const MotionPrimitive& b) {
  constexpr double kAngle = 0.5 * std::numbers::pi / 180;
  return (a.end.position - b.end.position).norm() < 0.01 * a.length &&
         std::abs(std::remainder(a.end.yaw - b.end.yaw, 2 * std::numbers::pi)) < kAngle &&
         std::abs(a.end.pitch - b.end.pitch) < kAngle;
}

MotionPrimitive fly(const AircraftModel& prototype, const AircraftState& start, const Eigen::Vector3d& target,
                    const PrimitiveSettings& settings) {
  const auto model = prototype.clone();
  model->reset(start);
  const WaypointGuidance guidance(model->limits());
  const int steps = static_cast<int>(std::lround(settings.duration / settings.control_step));
  const int every = std::max(1, steps / (settings.middle_points + 1));
  MotionPrimitive p;
  p.start = model->state();
  p.target = target;
  for (int i = 1; i <= steps; ++i) {
    model->advance(guidance.toward(model->state(), target), settings.control_step);
    if (i < steps && i % every == 0 && static_cast<int>(p.middle.size()) < settings.middle_points)
      p.middle.push_back(model->state().position);
  }
  p.end = model->state();
  p.duration = p.end.time;
  p.length = model->limits().speed * p.duration;
  return p;
}

}  // namespace

PrimitiveTable generate_primitives(const AircraftModel& model, const PrimitiveSettings& settings) {
  assert(settings.duration > 0 && settings.control_step > 0 && settings.lateral_targets >= 1 &&
         settings.vertical_targets >= 1 && settings.middle_points >= 0);
  const AircraftLimits limits = model.limits();
  const AngleBins roll_bins(model.max_roll(), settings.roll_bins);
  const AngleBins pitch_bins(limits.max_climb, settings.pitch_bins);
  const double length = limits.speed * settings.duration;
  const double half_bearing = kGridSpread * length / limits.min_turn_radius;
  const double half_elevation = kGridSpread * length / limits.min_vertical_turn_radius;

  std::vector<std::vector<MotionPrimitive>> entries;
  entries.reserve(static_cast<std::size_t>(roll_bins.count() * pitch_bins.count()));
  for (int r = 0; r < roll_bins.count(); ++r) {
    for (int q = 0; q < pitch_bins.count(); ++q) {
      AircraftState start;
      start.speed = limits.speed;
      start.pitch = pitch_bins.centre(q);
      start.roll = roll_bins.centre(r);
      // The rows are centred on the start pitch but kept within +-mu_max: rows beyond the limit would all
      // fly the limit and merge, leaving the entries near it a third fewer primitives.
      const double row_centre =
          std::clamp(start.pitch, -limits.max_climb + half_elevation, limits.max_climb - half_elevation);
      std::vector<MotionPrimitive> entry;
      for (int j = 0; j < settings.vertical_targets; ++j) {
        const double elevation = row_centre + spread(settings.vertical_targets, j, half_elevation);
        for (int i = 0; i < settings.lateral_targets; ++i) {
          const double bearing = spread(settings.lateral_targets, i, half_bearing);
          const Eigen::Vector3d target = kTargetDistance * length * Eigen::Vector3d(std::cos(elevation) * std::cos(bearing),
                                                                  std::cos(elevation) * std::sin(bearing), std::sin(elevation));
          MotionPrimitive p = fly(model, start, target, settings);
          if (std::none_of(entry.begin(), entry.end(), [&](const MotionPrimitive& e) { return same_motion(e, p); }))
            entry.push_back(std::move(p));
        }
      }
      entries.push_back(std::move(entry));
    }
  }
  return PrimitiveTable(roll_bins, pitch_bins, std::move(entries));
}

}  // namespace slalom::planning
