#include "args.hpp"
#include "command.hpp"
#include "course_job.hpp"

#include "slalom/scene/course_validation.hpp"

#include <iostream>

namespace slalom::app {

namespace {

int run_validate(std::span<const std::string_view> raw) {
  auto flags = input_flags();
  flags.insert({"--resolution", "--vertical-policy"});
  const Args args(raw, flags);
  const std::string path = args.positional_at(0, "COURSE");
  if (args.positional().size() > 1) throw UsageError{"unexpected argument '" + args.positional()[1] + "'"};
  // The same checks plan and export make before flying: what fails here fails there.
  const scene::FlightOptions options = flight_options(args);
  const auto course = load_course_or_report(path, std::cerr, file_limits(args));
  if (!course) return kExitBadInput;
  const auto cost = scene::check_map_cost(*course, {options.environment.resolution, options.global.policy});
  for (const scene::Problem& p : cost) std::cerr << scene::format_problem(p, path) << "\n";
  if (scene::has_errors(cost)) return kExitBadInput;
  std::cout << path << ": ok (" << course->gates.size() << " gates, " << course->obstacles.size() << " obstacles)\n";
  return kExitOk;
}

const bool registered = register_command({
    "validate",
    "check a course file and list its problems",
    "usage: slalom validate COURSE [--resolution R] [--vertical-policy P] [input limits]\n\n"
    "Reads COURSE (*.course.json, format v1) and prints every problem found as FILE: FIELD: MESSAGE:\n"
    "the checks `slalom plan` and `export` make before flying, with the meshes and the map it names and\n"
    "the size of the map and the lattice at the given resolution and vertical policy.\n\n"
    + std::string(kInputOptionsHelp) +
    "\nExits 0 when the course has no errors (warnings are printed but allowed), 2 otherwise.\n",
    run_validate,
});

}  // namespace

}  // namespace slalom::app
