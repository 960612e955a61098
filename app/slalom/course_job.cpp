#include "course_job.hpp"

#include "budget.hpp"

#include "slalom/scene/course_files.hpp"
#include "slalom/scene/course_io.hpp"
#include "slalom/scene/mesh_import.hpp"
#include "slalom/scene/octomap_io.hpp"

#include <filesystem>
#include <iostream>

namespace slalom::app {

const std::set<std::string, std::less<>>& flight_flags() {
  static const std::set<std::string, std::less<>> flags{"--global-heuristic", "--region", "--vertical-policy",
                                                        "--aircraft-model", "--resolution"};
  return flags;
}

const std::set<std::string, std::less<>>& input_flags() {
  static const std::set<std::string, std::less<>> flags{"--max-course-mb", "--max-mesh-mb", "--max-map-mb"};
  return flags;
}

const char* const kInputOptionsHelp =
    "input limits (files larger are refused before they are read):\n"
    "  --max-course-mb N      the course file (default 64)\n"
    "  --max-mesh-mb N        each mesh file (default 2048)\n"
    "  --max-map-mb N         the octomap file (default 2048)\n";

scene::FileLimits file_limits(const Args& args) {
  scene::FileLimits limits;
  const auto read = [&](std::string_view flag, std::uint64_t& bytes) {
    const double mb = args.number(flag, static_cast<double>(bytes >> 20));
    if (!(mb >= 1.0 && mb <= 1e7)) throw UsageError{std::string(flag) + ": expected a number of megabytes from 1 to 10000000"};
    bytes = static_cast<std::uint64_t>(mb * 1024.0 * 1024.0);
  };
  read("--max-course-mb", limits.course_bytes);
  read("--max-mesh-mb", limits.mesh_bytes);
  read("--max-map-mb", limits.map_bytes);
  return limits;
}

const char* const kFlightOptionsHelp =
    "planner options:\n"
    "  --global-heuristic H   euclidean | precomputed (the paper's h*) | precomputed-admissible |\n"
    "                         obstacle-aware (admissible, sees the known obstacles; fastest in clutter) |\n"
    "                         per-leg (default: obstacle-aware on long legs, precomputed-admissible on short)\n"
    "  --region N             edge of the precomputed cost-to-go cube in cells, odd (default 9)\n"
    "  --vertical-policy P    looping | successive (default) | alternating\n"
    "  --aircraft-model M     point-mass | f16 (default: the course's aircraft.model)\n"
    "  --resolution R         voxel size of the aircraft's map in metres (default 1)\n";

scene::FlightOptions flight_options(const Args& args) {
  scene::FlightOptions options;
  if (auto h = args.value("--global-heuristic")) {
    const auto kind = planning::parse_global_heuristic(*h);
    if (!kind) throw UsageError{"--global-heuristic: expected euclidean, precomputed, precomputed-admissible, obstacle-aware or per-leg, got '" + *h + "'"};
    options.global.heuristic = *kind;
  }
  if (auto p = args.value("--vertical-policy")) {
    const auto policy = planning::parse_vertical_policy(*p);
    if (!policy) throw UsageError{"--vertical-policy: expected looping, successive or alternating, got '" + *p + "'"};
    options.global.policy = *policy;
  }
  const double region = args.number("--region", options.global.region);
  if (region < 3 || region > 61 || region != static_cast<int>(region) || static_cast<int>(region) % 2 == 0)
    throw UsageError{"--region: expected an odd whole number from 3 to 61"};
  options.global.region = static_cast<int>(region);
  if (auto m = args.value("--aircraft-model")) {
    if (*m != "point-mass" && *m != "f16") throw UsageError{"--aircraft-model: expected point-mass or f16, got '" + *m + "'"};
    options.aircraft_model = *m;
  }
  options.environment.resolution = args.number("--resolution", options.environment.resolution);
  if (!(options.environment.resolution >= 0.01 && options.environment.resolution <= 100))
    throw UsageError{"--resolution: expected a number of metres from 0.01 to 100"};
  return options;
}

std::optional<scene::Course> load_course_or_report(const std::string& path, std::ostream& err,
                                                   const scene::FileLimits& limits) {
  set_phase("reading the course");
  const scene::CourseLoad load = scene::load_course(path, limits.course_bytes);
  err << load.message();
  if (!load.ok()) return std::nullopt;
  set_phase("checking the mesh and map files");
  const auto problems = scene::check_course_files(*load.course, std::filesystem::path(path).parent_path(), limits);
  for (const scene::Problem& p : problems) err << scene::format_problem(p, path) << "\n";
  if (scene::has_errors(problems)) return std::nullopt;
  return load.course;
}

bool remove_earlier_outputs(std::string_view command, const std::vector<std::filesystem::path>& outputs) {
  const auto stuck = scene::remove_outputs(outputs);
  for (const auto& p : stuck) std::cerr << command << ": cannot remove the earlier " << p.string() << "\n";
  return stuck.empty();
}

std::optional<scene::CourseFlight> fly_or_report(const scene::Course& course, const std::string& course_path,
                                                 const scene::FlightOptions& options, std::ostream& err) {
  const auto cost = scene::check_map_cost(course, {options.environment.resolution, options.global.policy});
  for (const scene::Problem& p : cost) err << scene::format_problem(p, course_path) << "\n";
  if (scene::has_errors(cost)) return std::nullopt;
  try {
    scene::FlightOptions phased = options;
    phased.on_phase = [](const char* phase) { set_phase(phase); };
    auto flight = scene::fly_course(course, std::filesystem::path(course_path).parent_path(), phased);
    for (const std::string& w : flight.warnings) err << course_path << ": warning: " << w << "\n";
    return flight;
  } catch (const scene::MeshImportError& e) {
    err << course_path << ": " << e.what() << "\n";
  } catch (const scene::OctomapLoadError& e) {
    err << course_path << ": octomap.file: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    err << course_path << ": " << e.what() << "\n";
  }
  return std::nullopt;
}

}  // namespace slalom::app
