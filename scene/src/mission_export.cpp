#include "slalom/scene/mission_export.hpp"
#include "slalom/scene/xml_text.hpp"

#include "gltf_export.hpp"
#include "slalom/scene/course_validation.hpp"
#include "slalom/scene/geo.hpp"
#include "slalom/scene/safe_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>

namespace slalom::scene {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::array<std::pair<ExportFormat, std::string_view>, 5> kFormatNames{{
    {ExportFormat::qgc_plan, "qgc-plan"},
    {ExportFormat::wpl, "wpl"},
    {ExportFormat::kml, "kml"},
    {ExportFormat::csv, "csv"},
    {ExportFormat::gltf, "gltf"},
}};

// MAVLink: MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL (AMSL), MAV_FRAME_GLOBAL_RELATIVE_ALT, MAV_TYPE_FIXED_WING.
constexpr int kCmdNavWaypoint = 16;
constexpr int kFrameGlobal = 0;
constexpr int kFrameGlobalRelativeAlt = 3;
constexpr int kVehicleFixedWing = 1;

double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

void douglas_peucker_range(std::span<const Eigen::Vector3d> points, std::size_t first, std::size_t last,
                           double tolerance, std::vector<std::size_t>& kept) {
  // Iterative, so that long flights cannot overflow the stack.
  std::vector<std::pair<std::size_t, std::size_t>> todo{{first, last}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    double worst = -1;
    std::size_t worst_k = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d = point_segment_distance(points[k], points[i], points[j]);
      if (d > worst) {
        worst = d;
        worst_k = k;
      }
    }
    if (worst > tolerance) {
      kept.push_back(worst_k);
      todo.push_back({i, worst_k});
      todo.push_back({worst_k, j});
    }
  }
}

// Index of the sample where the flight passes `gate`, searching from `from`: the first closest approach
// within twice the gate radius, else the nearest sample overall.
std::size_t gate_sample(std::span<const planning::AircraftState> flown, const Gate& gate, std::size_t from) {
  const auto dist = [&](std::size_t i) { return (flown[i].position - gate.position).norm(); };
  for (std::size_t i = from; i < flown.size(); ++i) {
    if (dist(i) > 2.0 * gate.radius) continue;
    while (i + 1 < flown.size() && dist(i + 1) < dist(i)) ++i;
    return i;
  }
  std::size_t best = from;
  for (std::size_t i = from; i < flown.size(); ++i) best = dist(i) < dist(best) ? i : best;
  return best;
}

std::string num(double v) { return format_number(v); }

std::string qgc_plan(const Course& course, const std::vector<MissionWaypoint>& waypoints) {
  const GeoHome home = home_or_default(course);
  const FlatEarth earth(home);
  Json items = Json::array();
  int id = 1;
  for (const MissionWaypoint& w : waypoints) {
    const GeoPoint g = earth.to_geo(w.position);
    // params: hold s, acceptance radius m, pass radius m, yaw (null: unchanged), lat, lon, altitude.
    items.push_back({{"AMSLAltAboveTerrain", nullptr},
                     {"Altitude", w.position.z()},
                     {"AltitudeMode", 1},
                     {"autoContinue", true},
                     {"command", kCmdNavWaypoint},
                     {"doJumpId", id++},
                     {"frame", kFrameGlobalRelativeAlt},
                     {"params", Json::array({0, w.acceptance_radius, 0, nullptr, g.lat, g.lon, w.position.z()})},
                     {"type", "SimpleItem"}});
  }
  const Json plan = {
      {"fileType", "Plan"},
      {"geoFence", {{"circles", Json::array()}, {"polygons", Json::array()}, {"version", 2}}},
      {"groundStation", "Slalom Studio"},
      {"mission",
       {{"cruiseSpeed", course.aircraft.speed},
        {"firmwareType", 0},
        {"globalPlanAltitudeMode", 1},
        {"hoverSpeed", course.aircraft.speed},
        {"items", items},
        {"plannedHomePosition", Json::array({home.lat, home.lon, home.alt})},
        {"vehicleType", kVehicleFixedWing},
        {"version", 2}}},
      {"rallyPoints", {{"points", Json::array()}, {"version", 2}}},
      {"version", 1},
  };
  return plan.dump(2) + "\n";
}

std::string wpl(const Course& course, const std::vector<MissionWaypoint>& waypoints) {
  const GeoHome home = home_or_default(course);
  const FlatEarth earth(home);
  // INDEX CURRENT FRAME COMMAND P1..P4 LAT LON ALT AUTOCONTINUE; row 0 is home, absolute altitude.
  const auto row = [](std::size_t i, int current, int frame, double acceptance, double lat, double lon, double alt) {
    return std::to_string(i) + "\t" + std::to_string(current) + "\t" + std::to_string(frame) + "\t" +
           std::to_string(kCmdNavWaypoint) + "\t0\t" + num(acceptance) + "\t0\t0\t" + num(lat) + "\t" + num(lon) +
           "\t" + num(alt) + "\t1\n";
  };
  std::string out = "QGC WPL 110\n" + row(0, 1, kFrameGlobal, 0, home.lat, home.lon, home.alt);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const GeoPoint g = earth.to_geo(waypoints[i].position);
    out += row(i + 1, 0, kFrameGlobalRelativeAlt, waypoints[i].acceptance_radius, g.lat, g.lon, waypoints[i].position.z());
  }
  return out;
}

std::string kml(const Course& course, std::span<const planning::AircraftState> flown) {
  const FlatEarth earth(home_or_default(course));
  const auto coordinates = [&](const Eigen::Vector3d& p) {
    const GeoPoint g = earth.to_geo(p);
    return num(g.lon) + "," + num(g.lat) + "," + num(g.alt);
  };
  const auto point = [&](const std::string& name, const std::string& description, const Eigen::Vector3d& p) {
    return "    <Placemark>\n      <name>" + xml_escape(name) + "</name>\n      <description>" + xml_escape(description) +
           "</description>\n      <Point><altitudeMode>absolute</altitudeMode><coordinates>" + coordinates(p) +
           "</coordinates></Point>\n    </Placemark>\n";
  };
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n  <Document>\n"
      "    <name>" + xml_escape(course.name) + "</name>\n";
  out += "    <Placemark>\n      <name>flown path</name>\n      <LineString>\n        <altitudeMode>absolute</altitudeMode>\n"
         "        <coordinates>\n";
  for (const auto& s : flown) out += "          " + coordinates(s.position) + "\n";
  out += "        </coordinates>\n      </LineString>\n    </Placemark>\n";
  out += point("start", "heading " + num(course.start.yaw_deg) + " deg", course.start.position);
  for (const Gate& g : course.gates)
    out += point(g.id, "gate, radius " + num(g.radius) + " m, heading " + num(g.yaw_deg) + " deg, pitch " + num(g.pitch_deg) + " deg", g.position);
  return out + "  </Document>\n</kml>\n";
}

// A CSV field per RFC 4180: quoted, with quotes doubled, when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string csv(const Course& course, const std::vector<MissionWaypoint>& waypoints) {
  const FlatEarth earth(home_or_default(course));
  constexpr std::array<const char*, 4> kKinds{"start", "gate", "turn", "end"};
  std::string out = "i,kind,name,x,y,z,lat,lon,alt\n";
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const MissionWaypoint& w = waypoints[i];
    const GeoPoint g = earth.to_geo(w.position);
    out += std::to_string(i) + "," + kKinds[static_cast<std::size_t>(w.kind)] + "," + csv_field(w.name) + "," + num(w.position.x()) +
           "," + num(w.position.y()) + "," + num(w.position.z()) + "," + num(g.lat) + "," + num(g.lon) + "," + num(g.alt) + "\n";
  }
  return out;
}

}  // namespace

std::optional<ExportFormat> parse_export_format(std::string_view name) {
  for (const auto& [format, format_name] : kFormatNames)
    if (name == format_name) return format;
  return std::nullopt;
}

std::string_view export_format_name(ExportFormat format) {
  return std::find_if(kFormatNames.begin(), kFormatNames.end(), [&](const auto& f) { return f.first == format; })->second;
}

std::vector<std::size_t> douglas_peucker(std::span<const Eigen::Vector3d> points, double tolerance) {
  if (points.empty()) return {};
  std::vector<std::size_t> kept{0, points.size() - 1};
  if (points.size() > 2) douglas_peucker_range(points, 0, points.size() - 1, tolerance, kept);
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

std::vector<MissionWaypoint> mission_waypoints(const Course& course, std::span<const planning::AircraftState> flown) {
  if (flown.empty()) return {};
  std::vector<Eigen::Vector3d> points;
  points.reserve(flown.size());
  for (const auto& s : flown) points.push_back(s.position);
  const double tolerance = 0.25 * course.aircraft.min_turn_radius;

  // Forced waypoints split the path; Douglas-Peucker thins each piece.
  std::vector<std::pair<std::size_t, std::optional<std::size_t>>> forced{{0, std::nullopt}};  // sample, gate
  for (std::size_t g = 0; g < course.gates.size(); ++g) forced.push_back({gate_sample(flown, course.gates[g], forced.back().first), g});
  forced.push_back({flown.size() - 1, std::nullopt});

  std::vector<MissionWaypoint> out;
  for (std::size_t k = 0; k < forced.size(); ++k) {
    const auto [sample, gate] = forced[k];
    if (k > 0) {
      const std::size_t first = forced[k - 1].first;
      if (sample > first + 1) {
        const auto kept = douglas_peucker(std::span(points).subspan(first, sample - first + 1), tolerance);
        for (std::size_t i = 1; i + 1 < kept.size(); ++i)
          out.push_back({MissionWaypoint::Kind::turn, points[first + kept[i]], "", 0.0});
      }
    }
    if (gate) {
      const Gate& g = course.gates[*gate];
      out.push_back({MissionWaypoint::Kind::gate, g.position, g.id, g.radius});
    } else if (k == 0) {
      out.push_back({MissionWaypoint::Kind::start, points[sample], "", 0.0});
    } else if (sample != forced[k - 1].first) {  // a flight that ends in its last gate needs no end waypoint
      out.push_back({MissionWaypoint::Kind::end, points[sample], "", 0.0});
    }
  }
  return out;
}

std::string mission_text(const Course& course, std::span<const planning::AircraftState> flown, ExportFormat format) {
  switch (format) {
    case ExportFormat::qgc_plan: return qgc_plan(course, mission_waypoints(course, flown));
    case ExportFormat::wpl: return wpl(course, mission_waypoints(course, flown));
    case ExportFormat::kml: return kml(course, flown);
    case ExportFormat::csv: return csv(course, mission_waypoints(course, flown));
    case ExportFormat::gltf: break;
  }
  assert(!"mission_text: gltf is not a text format");
  return {};
}

void export_mission(const Course& course, std::span<const planning::AircraftState> flown, ExportFormat format,
                    const std::filesystem::path& path) {
  try {
    if (format == ExportFormat::gltf) write_gltf(course, flown, path);
    else write_file_atomically(path, mission_text(course, flown, format));
  } catch (const FileWriteError& e) {
    throw MissionExportError(e.what());
  }
}

}  // namespace slalom::scene
