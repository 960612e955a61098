#pragma once

#include "args.hpp"

#include "slalom/scene/course.hpp"
#include "slalom/scene/course_flight.hpp"

#include <iostream>
#include <optional>
#include <set>
#include <string>

namespace slalom::app {

// What plan, export and render share: loading a course with its problems printed, the planner options,
// and flying it with broken meshes or maps reported as bad input.

// The value flags flight_options() reads, and their help text.
const std::set<std::string, std::less<>>& flight_flags();
extern const char* const kFlightOptionsHelp;

scene::FlightOptions flight_options(const Args& args);  // UsageError on a bad value

// Prints the loader's problems to `err`; nullopt when the course has errors.
std::optional<scene::Course> load_course_or_report(const std::string& path, std::ostream& err = std::cerr);

// Flies the course; nullopt (message printed to `err`, naming the course file) when a mesh, map or option
// is bad.
std::optional<scene::CourseFlight> fly_or_report(const scene::Course& course, const std::string& course_path,
                                                 const scene::FlightOptions& options, std::ostream& err = std::cerr);

}  // namespace slalom::app
