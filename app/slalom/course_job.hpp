#pragma once

#include "args.hpp"

#include "slalom/scene/course.hpp"
#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/safe_file.hpp"

#include <filesystem>
#include <iostream>
#include <optional>
#include <string_view>
#include <vector>
#include <set>
#include <string>

namespace slalom::app {

// What plan, export and render share: loading a course with its problems printed, the planner options,
// and flying it with broken meshes or maps reported as bad input.

// The value flags flight_options() reads, and their help text.
const std::set<std::string, std::less<>>& flight_flags();
extern const char* const kFlightOptionsHelp;

scene::FlightOptions flight_options(const Args& args);  // UsageError on a bad value

// --max-course-mb, --max-mesh-mb, --max-map-mb: the size limits of the files a course names.
const std::set<std::string, std::less<>>& input_flags();
extern const char* const kInputOptionsHelp;
scene::FileLimits file_limits(const Args& args);  // UsageError on a bad value

// Reads and validates the course, then checks the files it names (check_course_files); prints every
// problem to `err`; nullopt when there is an error.
std::optional<scene::Course> load_course_or_report(const std::string& path, std::ostream& err = std::cerr,
                                                   const scene::FileLimits& limits = {});

// Removes what an earlier run wrote to `outputs` (report.json first, when listed first), so that a run
// that fails leaves none of them; false (message printed) when one cannot be removed.
bool remove_earlier_outputs(std::string_view command, const std::vector<std::filesystem::path>& outputs);

// Flies the course after checking what it costs at the options' scale (check_map_cost); nullopt
// (message printed to `err`, naming the course file) when a mesh, map or option is bad. Sets the phase
// (budget.hpp) as it goes.
std::optional<scene::CourseFlight> fly_or_report(const scene::Course& course, const std::string& course_path,
                                                 const scene::FlightOptions& options, std::ostream& err = std::cerr);

}  // namespace slalom::app
