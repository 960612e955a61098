#pragma once

#include "slalom/planning/aircraft_limits.hpp"
#include "slalom/planning/dubins.hpp"
#include "slalom/planning/pose.hpp"

#include <cstdint>
#include <vector>

namespace slalom::planning {

// The altitude cases of the Dubins airplane (Chitsaz & LaValle 2007; Owen, Beard & McLain 2015), with L
// the horizontal Dubins length at Rh,min and gamma = mu_max:
//   low     |dz| <= L tan(gamma): climb evenly along the Dubins path,      length sqrt(L^2 + dz^2)
//   medium  L tan(gamma) < |dz| < (L + 2 pi Rh,min) tan(gamma): lengthen the horizontal path with an
//           extra arc to |dz| / tan(gamma) and climb at gamma,              length |dz| / sin(gamma)
//   high    otherwise: add `helix_turns` full turns of a helix at Rh,min and the medium case's extra
//           arc for the rest, climb at gamma,                               length |dz| / sin(gamma)
enum class AltitudeCase : std::uint8_t { low, medium, high };

struct DubinsAirplaneLength {
  double length = 0.0;             // metres
  double horizontal_length = 0.0;  // L, the 2D Dubins length at Rh,min
  AltitudeCase altitude_case = AltitudeCase::low;
  int helix_turns = 0;  // high case only
};

// The shortest 3D length between two poses for an airplane whose horizontal turns are bounded by Rh,min
// and whose flight-path angle is bounded by mu_max. The Dubins airplane changes its flight-path angle
// instantly and ends with any pitch: Rv,min and the poses' pitches are not constraints of it. Every
// path our aircraft can fly is a Dubins-airplane path, so this is a lower bound of the true shortest
// length and the reference the heuristics are measured against.
DubinsAirplaneLength dubins_airplane_length(const Pose& from, const Pose& to, const AircraftLimits& limits);

// How the path climbs along its horizontal projection.
enum class VerticalProfile : std::uint8_t {
  // At the constant flight-path angle dz / (horizontal length): the Dubins airplane itself, whose length
  // is dubins_airplane_length(). The poses' pitches are ignored.
  even_climb,
  // Starting and ending at the poses' pitches: the shortest Dubins path of radius Rv,min in the plane
  // (horizontal arc length, z) when its flight-path angle stays within +-mu_max; else turns at Rv,min to a
  // held flight-path angle within +-mu_max and back (climbing to a descending pose above the start),
  // with the horizontal path stretched when even mu_max needs more run for the turns (the medium and
  // high cases); else, when the turns do not fit at all, the even climb.
  match_pitch,
};

// A Dubins-airplane path, sampled by arc length. Horizontally: `lead`, an arc on one of the start's
// circles of radius Rh,min, then `horizontal`, the shortest Dubins path at Rh,min between the arcs,
// then `trail`, an arc on one of the goal's circles. One of the arcs holds the extra arc of the medium
// case and the helix turns of the high case; both are empty in the low case. Vertically: `vertical`, a
// Dubins path in the plane (s, z) whose x is the horizontal arc length s and whose heading is the
// flight-path angle.
struct DubinsAirplanePath {
  DubinsPath lead;        // one arc (word LSL or RSR, the first segment only), possibly several turns
  DubinsPath horizontal;  // from the end of the lead to the start of the trail
  DubinsPath trail;       // as the lead, ending at the goal
  DubinsPath vertical;    // (0, z0, pitch0) to (horizontal_length(), z1, pitch1)
  AltitudeCase altitude_case = AltitudeCase::low;
  int helix_turns = 0;

  double horizontal_length() const;
  double length() const { return vertical.length(); }  // 3D arc length
  // The pose `s` metres along the path (clamped to [0, length()]); yaw wrapped to (-pi, pi].
  Pose at(double s) const;
  // Poses every `step` metres from start to end, both included (at least two).
  std::vector<Pose> sample(double step) const;
};

// The Dubins-airplane path from `from` to `to` (see AltitudeCase). With even_climb its length equals
// dubins_airplane_length(); its horizontal turns have radius Rh,min and |flight-path angle| <= mu_max.
DubinsAirplanePath dubins_airplane_path(const Pose& from, const Pose& to, const AircraftLimits& limits,
                                        VerticalProfile profile = VerticalProfile::even_climb);

}  // namespace slalom::planning
