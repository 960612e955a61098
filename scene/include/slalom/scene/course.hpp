#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace slalom::scene {

// The course model: an in-memory image of a v1 `*.course.json` (course-format.md). Units as in the file:
// metres, degrees where the name says so. Plain values; the editor's document wraps it with commands.

struct WorldBounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  friend bool operator==(const WorldBounds&, const WorldBounds&) = default;
};

struct AircraftSpec {
  std::string model = "point-mass";  // "point-mass" | "f16"
  double speed = 2.0;
  double min_turn_radius = 20.0;
  double min_vertical_turn_radius = 20.0;
  double max_climb_deg = 45.0;
  double sensor_range = 60.0;
  friend bool operator==(const AircraftSpec&, const AircraftSpec&) = default;
};

struct StartPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  friend bool operator==(const StartPose&, const StartPose&) = default;
};

struct Gate {
  std::string id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double radius = 8.0;
  friend bool operator==(const Gate&, const Gate&) = default;
};

struct BoxShape {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  friend bool operator==(const BoxShape&, const BoxShape&) = default;
};

struct SphereShape {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 1.0;
  friend bool operator==(const SphereShape&, const SphereShape&) = default;
};

struct MeshShape {
  std::string file;  // as written in the course file: relative to the course file's folder
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotate_deg = Eigen::Vector3d::Zero();  // applied as rotations about x, then y, then z
  double scale = 1.0;
  friend bool operator==(const MeshShape&, const MeshShape&) = default;
};

using ObstacleShape = std::variant<BoxShape, SphereShape, MeshShape>;

// A box or sphere that moves (course-format.md, "motion"): from where the file puts it, in straight lines
// at `speed` through the waypoints (the positions of a sphere's centre, of a box's centre); with `loop`
// back to the start and round again, else it stops at the last waypoint.
struct ObstacleMotion {
  std::vector<Eigen::Vector3d> waypoints;
  double speed = 1.0;  // m/s
  bool loop = false;
  friend bool operator==(const ObstacleMotion&, const ObstacleMotion&) = default;
};

struct Obstacle {
  ObstacleShape shape;
  bool known = true;
  std::optional<ObstacleMotion> motion = std::nullopt;  // none: a fixed obstacle
  friend bool operator==(const Obstacle&, const Obstacle&) = default;
};

struct OctomapRef {
  std::string file;  // relative to the course file's folder
  // Placed in the world like a mesh: rotated about the vertical by yaw_deg, then moved by translate.
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  double yaw_deg = 0.0;
  friend bool operator==(const OctomapRef&, const OctomapRef&) = default;
};

struct GeoHome {
  double lat = 0.0;
  double lon = 0.0;
  double alt = 0.0;  // metres above mean sea level
  friend bool operator==(const GeoHome&, const GeoHome&) = default;
};

// What `slalom check` demands of a flight besides passing every gate; unset means no limit.
struct FlightExpectations {
  std::optional<double> max_replans;
  std::optional<double> max_flight_time_s;
  bool empty() const { return !max_replans && !max_flight_time_s; }
  friend bool operator==(const FlightExpectations&, const FlightExpectations&) = default;
};

struct Course {
  std::string name;
  WorldBounds world;
  AircraftSpec aircraft;
  StartPose start;
  std::vector<Gate> gates;
  double align_tolerance_deg = 20.0;
  std::vector<Obstacle> obstacles;
  std::optional<OctomapRef> octomap;
  std::optional<GeoHome> home;
  FlightExpectations expect;
  friend bool operator==(const Course&, const Course&) = default;
};

// Unit direction from yaw and pitch in degrees: (cos p cos y, cos p sin y, sin p).
Eigen::Vector3d direction_from_deg(double yaw_deg, double pitch_deg);

}  // namespace slalom::scene
