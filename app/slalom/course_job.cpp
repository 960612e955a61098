#include "course_job.hpp"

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

const char* const kFlightOptionsHelp =
    "planner options:\n"
    "  --global-heuristic H   euclidean | precomputed (default; the paper's h*) | precomputed-admissible |\n"
    "                         obstacle-aware (admissible, sees the known obstacles; fastest in clutter)\n"
    "  --region N             edge of the precomputed cost-to-go cube in cells, odd (default 9)\n"
    "  --vertical-policy P    looping | successive (default) | alternating\n"
    "  --aircraft-model M     point-mass | f16 (default: the course's aircraft.model)\n"
    "  --resolution R         voxel size of the aircraft's map in metres (default 1)\n";

scene::FlightOptions flight_options(const Args& args) {
  scene::FlightOptions options;
  if (auto h = args.value("--global-heuristic")) {
    const auto kind = planning::parse_global_heuristic(*h);
    if (!kind) throw UsageError{"--global-heuristic: expected euclidean, precomputed, precomputed-admissible or obstacle-aware, got '" + *h + "'"};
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
  if (options.environment.resolution <= 0) throw UsageError{"--resolution: expected a positive number of metres"};
  return options;
}

std::optional<scene::Course> load_course_or_report(const std::string& path, std::ostream& err) {
  const scene::CourseLoad load = scene::load_course(path);
  err << load.message();
  return load.course;
}

std::optional<scene::CourseFlight> fly_or_report(const scene::Course& course, const std::string& course_path,
                                                 const scene::FlightOptions& options, std::ostream& err) {
  try {
    return scene::fly_course(course, std::filesystem::path(course_path).parent_path(), options);
  } catch (const scene::MeshImportError& e) {
    err << course_path << ": " << e.what() << "\n";
  } catch (const scene::OctomapLoadError& e) {
    err << course_path << ": " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    err << course_path << ": " << e.what() << "\n";
  }
  return std::nullopt;
}

}  // namespace slalom::app
