#pragma once

#include "slalom/scene/course.hpp"

#include "slalom/planning/aircraft_state.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace slalom::scene {

// What leaves the program after a flight (docs/file-formats.md): missions for ground stations and
// autopilots, the flown path for Google Earth, and the scene for 3D tools. The flown path is a plain,
// time-ordered list of states (ENU metres, radians) as the runtime records them.

enum class ExportFormat { qgc_plan, wpl, kml, csv, gltf };

std::optional<ExportFormat> parse_export_format(std::string_view name);  // "qgc-plan", "wpl", ...
std::string_view export_format_name(ExportFormat format);

// A waypoint an autopilot flies to.
struct MissionWaypoint {
  enum class Kind { start, gate, turn, end };
  Kind kind = Kind::turn;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // local ENU metres
  std::string name;                 // the gate id for gates, else empty
  double acceptance_radius = 0.0;   // the gate radius for gates; 0 = the autopilot's default
};

// The flown path thinned to what a fixed-wing autopilot needs: the first and last sample, each gate's
// centre (at the sample nearest to it, in gate order), and between them the turn points that
// Douglas-Peucker keeps at a tolerance of a quarter of the minimum turn radius.
std::vector<MissionWaypoint> mission_waypoints(const Course& course, std::span<const planning::AircraftState> flown);

// Douglas-Peucker on a polyline: indices of the points kept, first and last included, so that no
// point is farther than `tolerance` from the kept polyline.
std::vector<std::size_t> douglas_peucker(std::span<const Eigen::Vector3d> points, double tolerance);

struct MissionExportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The file contents of the text formats (not gltf).
std::string mission_text(const Course& course, std::span<const planning::AircraftState> flown, ExportFormat format);

// Writes the export to `path`. gltf: a `.glb` path gives one binary file, any other a `.gltf` JSON
// file with its buffer beside it (same name, `.bin`). Atomic: written to a temporary file beside `path`
// and renamed (a .gltf's .bin first), so a reader never sees part of an export and a failed one leaves
// nothing. Throws MissionExportError naming the file.
void export_mission(const Course& course, std::span<const planning::AircraftState> flown, ExportFormat format,
                    const std::filesystem::path& path);

}  // namespace slalom::scene
