#include "slalom/ui/playback/flight_overlays.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/ui/playback/playback.hpp"
#include "slalom/ui/render/motion_marks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slalom::ui {

namespace {

Polyline polyline(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4f& rgba) {
  Polyline p{{}, rgba};
  p.points.reserve(points.size());
  for (const auto& q : points) p.points.push_back(q.cast<float>());
  return p;
}

}  // namespace

std::vector<Polyline> outline(const InjectedShape& shape, const Eigen::Vector4f& rgba) {
  std::vector<Polyline> out;
  if (const auto* s = std::get_if<scene::SphereShape>(&shape)) {
    constexpr int kSides = 32;
    for (int axis = 0; axis < 3; ++axis) {
      Polyline circle{{}, rgba};
      for (int i = 0; i <= kSides; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kSides;
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[(axis + 1) % 3] = std::cos(a);
        d[(axis + 2) % 3] = std::sin(a);
        circle.points.push_back((s->center + s->radius * d).cast<float>());
      }
      out.push_back(std::move(circle));
    }
  } else if (const auto* b = std::get_if<scene::BoxShape>(&shape)) {
    const auto corner = [&](int x, int y, int z) {
      return Eigen::Vector3f(static_cast<float>(x ? b->max.x() : b->min.x()), static_cast<float>(y ? b->max.y() : b->min.y()),
                             static_cast<float>(z ? b->max.z() : b->min.z()));
    };
    for (int z = 0; z < 2; ++z)
      out.push_back({{corner(0, 0, z), corner(1, 0, z), corner(1, 1, z), corner(0, 1, z), corner(0, 0, z)}, rgba});
    for (int x = 0; x < 2; ++x)
      for (int y = 0; y < 2; ++y) out.push_back({{corner(x, y, 0), corner(x, y, 1)}, rgba});
  }
  return out;
}

Overlays flight_overlays(const FlightSnapshot& snapshot, const scene::Course& course, double t) {
  Overlays o = Playback(snapshot.flown, course.aircraft.sensor_range).overlays_at(t);
  const auto add = [&](std::vector<Polyline> lines) {
    for (auto& l : lines) o.polylines.push_back(std::move(l));
  };
  if (snapshot.global_route.size() > 1) o.polylines.push_back(polyline(snapshot.global_route, kGlobalRouteRgba));
  if (snapshot.local) {
    for (const auto& [a, b] : snapshot.local->tree) {
      o.segments.push_back(a.cast<float>());
      o.segments.push_back(b.cast<float>());
      o.segment_rgba.push_back(kLocalTreeRgba);
    }
    if (snapshot.local->found && snapshot.local->points.size() > 1)
      o.polylines.push_back(polyline(snapshot.local->points, kLocalPathRgba));
  }
  if (snapshot.emergency.path.size() > 1) {
    Eigen::Vector4f rgba = kEmergencyRgba;
    if (snapshot.status != planning::runtime::FlightStatus::emergency) rgba.w() = 0.35f;  // standing by
    o.polylines.push_back(polyline(snapshot.emergency.path, rgba));
  }
  for (const InjectedObstacle& i : snapshot.injected) add(outline(i.shape, i.sensed ? kSensedRgba : kGhostRgba));
  // A moving obstacle is sensed afresh at every step: outlined while the aircraft has it in range.
  const auto in_range = [&](const InjectedShape& shape) {
    return o.aircraft_position && distance(shape, *o.aircraft_position) <= course.aircraft.sensor_range;
  };
  for (const InjectedTraffic& traffic : snapshot.traffic) {
    if (t < traffic.appears_at_s) continue;  // not in the world yet
    const InjectedShape now = traffic.shape_at(t);
    add(outline(now, in_range(now) ? kSensedRgba : kGhostRgba));
    const Eigen::Vector3d at = traffic.motion().position_at(t);
    if ((traffic.to - at).norm() > 1e-6) o.polylines.push_back({{at.cast<float>(), traffic.to.cast<float>()}, kMotionPathRgba});
  }
  // The course's own unknown obstacles are ghosted by the renderer (moving ones where they are at t);
  // once sensed they are outlined.
  const scene::Course now = scene::course_at(course, t);
  for (std::size_t i = 0; i < now.obstacles.size(); ++i) {
    const scene::Obstacle& ob = now.obstacles[i];
    if (ob.known) continue;
    InjectedShape shape;
    if (const auto* b = std::get_if<scene::BoxShape>(&ob.shape)) shape = *b;
    else if (const auto* s = std::get_if<scene::SphereShape>(&ob.shape)) shape = *s;
    else continue;
    const bool sensed = ob.motion ? in_range(shape)
                                  : std::find(snapshot.unsensed.begin(), snapshot.unsensed.end(), i) == snapshot.unsensed.end();
    if (sensed) add(outline(shape, kSensedRgba));
  }
  return o;
}

}  // namespace slalom::ui
