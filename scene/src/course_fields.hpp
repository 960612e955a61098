#pragma once

// scene-private: the one table per course struct that drives the reader, the allowed-fields list and the
// writer (course_io.cpp) and the validator's static limits (course_validation.cpp). A field added here is
// read, written, allowed and range-checked.

#include "slalom/scene/course.hpp"

#include <array>
#include <limits>
#include <string_view>
#include <variant>

namespace slalom::scene::fields {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
// No coordinate of a course lies farther than this from the origin (1000 km): beyond, doubles and the
// map's integer cell indices stop being exact enough to plan in.
inline constexpr double kMaxCoordinate = 1e6;

// Accepted values of a number (each component of a vector): [min, max], or (min, max] when min_exclusive.
struct Limit {
  double min = -kMaxCoordinate;
  double max = kMaxCoordinate;
  bool min_exclusive = false;
};

inline constexpr Limit kPositive{0.0, kMaxCoordinate, true};
inline constexpr Limit kAngle{-1e6, 1e6};  // any heading; bounded so that degrees convert exactly enough

template <class T>
struct Field {
  std::string_view name;
  std::variant<std::string T::*, double T::*, bool T::*, Eigen::Vector3d T::*> member;
  bool required = false;
  Limit limit{};
};

inline const std::array<Field<Course>, 2> kCourse{{
    {"name", &Course::name},
    {"align_tolerance_deg", &Course::align_tolerance_deg, false, {0.0, 90.0, true}},
}};

inline const std::array<Field<WorldBounds>, 2> kWorld{{
    {"min", &WorldBounds::min, true},
    {"max", &WorldBounds::max, true},
}};

inline const std::array<Field<AircraftSpec>, 6> kAircraft{{
    {"model", &AircraftSpec::model},
    {"speed", &AircraftSpec::speed, false, {0.0, 1000.0, true}},
    {"min_turn_radius", &AircraftSpec::min_turn_radius, false, kPositive},
    {"min_vertical_turn_radius", &AircraftSpec::min_vertical_turn_radius, false, kPositive},
    {"max_climb_deg", &AircraftSpec::max_climb_deg, false, {1.0, 89.0}},
    {"sensor_range", &AircraftSpec::sensor_range, false, {0.0, kMaxCoordinate}},
}};

inline const std::array<Field<StartPose>, 3> kStart{{
    {"position", &StartPose::position, true},
    {"yaw_deg", &StartPose::yaw_deg, false, kAngle},
    {"pitch_deg", &StartPose::pitch_deg, false, {-90.0, 90.0}},
}};

inline const std::array<Field<Gate>, 5> kGate{{
    {"id", &Gate::id},
    {"position", &Gate::position, true},
    {"yaw_deg", &Gate::yaw_deg, false, kAngle},
    {"pitch_deg", &Gate::pitch_deg, false, {-90.0, 90.0}},
    {"radius", &Gate::radius, false, {0.1, kMaxCoordinate}},
}};

inline const std::array<Field<BoxShape>, 2> kBox{{
    {"min", &BoxShape::min, true},
    {"max", &BoxShape::max, true},
}};

inline const std::array<Field<SphereShape>, 2> kSphere{{
    {"center", &SphereShape::center, true},
    {"radius", &SphereShape::radius, true, kPositive},
}};

// The plain fields of a motion; its waypoints are an array of points, read and checked beside them.
inline const std::array<Field<ObstacleMotion>, 2> kMotion{{
    {"speed", &ObstacleMotion::speed, true, {0.0, 1000.0, true}},
    {"loop", &ObstacleMotion::loop},
}};
inline constexpr std::size_t kMaxWaypoints = 1000;

inline const std::array<Field<MeshShape>, 4> kMesh{{
    {"file", &MeshShape::file, true},
    {"translate", &MeshShape::translate},
    {"rotate_deg", &MeshShape::rotate_deg, false, kAngle},
    {"scale", &MeshShape::scale, false, {0.0, 1e6, true}},
}};

inline const std::array<Field<OctomapRef>, 3> kOctomap{{
    {"file", &OctomapRef::file, true},
    {"translate", &OctomapRef::translate},
    {"yaw_deg", &OctomapRef::yaw_deg, false, kAngle},
}};

inline const std::array<Field<GeoHome>, 3> kHome{{
    {"lat", &GeoHome::lat, true, {-90.0, 90.0}},
    {"lon", &GeoHome::lon, true, {-180.0, 180.0}},
    {"alt", &GeoHome::alt, false, {-1e5, 1e5}},
}};

// Counts the planner and the editor are sized for.
inline constexpr std::size_t kMaxGates = 10'000;
inline constexpr std::size_t kMaxObstacles = 10'000;
inline constexpr std::size_t kMaxTextBytes = 1024;  // a name, an id or a file name

}  // namespace slalom::scene::fields
