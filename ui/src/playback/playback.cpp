#include "slalom/ui/playback/playback.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace slalom::ui {

using planning::runtime::PlanEvent;
using planning::runtime::TrajectorySample;

namespace {

Eigen::Vector4f marker_colour(PlanEvent::Kind k) {
  switch (k) {
    case PlanEvent::Kind::global_initial: return {0.6f, 0.6f, 0.6f, 1.0f};
    case PlanEvent::Kind::local_detour: return {1.0f, 0.6f, 0.0f, 1.0f};  // an obstacle was sensed
    case PlanEvent::Kind::local_gate: return {0.3f, 0.8f, 1.0f, 1.0f};
    case PlanEvent::Kind::gate_shot: return {0.3f, 1.0f, 0.7f, 1.0f};  // the approach as one shot, no search
    case PlanEvent::Kind::come_around: return {0.8f, 0.4f, 1.0f, 1.0f};  // a gate the refinement did not reach
    case PlanEvent::Kind::global_replan: return {1.0f, 1.0f, 0.0f, 1.0f};
    case PlanEvent::Kind::emergency: return {1.0f, 0.1f, 0.1f, 1.0f};
  }
  return {1, 1, 1, 1};
}

double blend_angle(double a, double b, double s) {
  const double d = std::remainder(b - a, 2.0 * std::numbers::pi);
  return a + s * d;
}

}  // namespace

Playback::Playback(planning::runtime::RuntimeResult result, double sensor_range)
    : result_(std::move(result)), sensor_range_(sensor_range) {
  for (const PlanEvent& e : result_.events) markers_.push_back({e.t, e.kind, marker_colour(e.kind)});
}

double Playback::start_time() const { return result_.trajectory.empty() ? 0.0 : result_.trajectory.front().t; }
double Playback::end_time() const { return result_.trajectory.empty() ? 0.0 : result_.trajectory.back().t; }

TrajectorySample Playback::sample_at(double t) const {
  const auto& tr = result_.trajectory;
  assert(!tr.empty());
  if (t <= tr.front().t) return tr.front();
  if (t >= tr.back().t) return tr.back();
  const auto next = std::upper_bound(tr.begin(), tr.end(), t, [](double v, const TrajectorySample& s) { return v < s.t; });
  const TrajectorySample& a = *(next - 1);
  const TrajectorySample& b = *next;
  const double s = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  return {t, a.position + s * (b.position - a.position), blend_angle(a.yaw, b.yaw, s), blend_angle(a.pitch, b.pitch, s),
          blend_angle(a.roll, b.roll, s)};
}

Overlays Playback::overlays_at(double t) const {
  Overlays o;
  if (result_.trajectory.empty()) return o;
  const TrajectorySample now = sample_at(t);
  Polyline flown{{}, {0.2f, 1.0f, 0.4f, 1.0f}};
  Polyline ahead{{}, {0.2f, 1.0f, 0.4f, 0.3f}};
  for (const TrajectorySample& s : result_.trajectory) (s.t <= now.t ? flown : ahead).points.push_back(s.position.cast<float>());
  flown.points.push_back(now.position.cast<float>());
  ahead.points.insert(ahead.points.begin(), now.position.cast<float>());
  o.polylines.push_back(std::move(flown));
  if (ahead.points.size() > 1) o.polylines.push_back(std::move(ahead));
  Polyline range{{}, {0.5f, 0.8f, 1.0f, 0.6f}};
  constexpr int kSides = 48;
  for (int i = 0; i <= kSides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSides;
    range.points.push_back((now.position + sensor_range_ * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0)).cast<float>());
  }
  o.polylines.push_back(std::move(range));
  o.aircraft_position = now.position;
  o.aircraft_direction = planning::Pose{now.position, now.yaw, now.pitch}.direction();
  return o;
}

}  // namespace slalom::ui
