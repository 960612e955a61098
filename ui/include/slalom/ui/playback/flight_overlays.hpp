#pragma once

// What the playback dock draws over the course at a time of the flight: the trail, the aircraft and its
// sensor range (Playback), the latest global route, the local planner's motion tree and chosen path, the
// emergency plan, and the unknown obstacles: ghosted until sensed, outlined red once the runtime knows them.

#include "slalom/scene/course.hpp"
#include "slalom/ui/playback/flight_session.hpp"
#include "slalom/ui/render/render_scene.hpp"

namespace slalom::ui {

// Colours, so tests and docs name the same ones.
inline const Eigen::Vector4f kGlobalRouteRgba{0.35f, 0.55f, 1.0f, 0.9f};
inline const Eigen::Vector4f kLocalPathRgba{0.2f, 1.0f, 1.0f, 1.0f};
inline const Eigen::Vector4f kLocalTreeRgba{0.55f, 0.75f, 0.8f, 0.6f};
inline const Eigen::Vector4f kEmergencyRgba{1.0f, 0.2f, 0.2f, 0.9f};
inline const Eigen::Vector4f kGhostRgba{0.75f, 0.45f, 0.95f, 0.45f};
inline const Eigen::Vector4f kSensedRgba{1.0f, 0.3f, 0.25f, 1.0f};

Overlays flight_overlays(const FlightSnapshot& snapshot, const scene::Course& course, double t);

// An outline for overlays: a sphere as three great circles, a box as its twelve edges.
std::vector<Polyline> outline(const InjectedShape& shape, const Eigen::Vector4f& rgba);

}  // namespace slalom::ui
