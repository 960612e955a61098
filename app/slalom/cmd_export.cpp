#include "budget.hpp"
#include "command.hpp"
#include "course_job.hpp"
#include "plan_dir.hpp"
#include "progress.hpp"

#include "slalom/scene/mission_export.hpp"
#include "slalom/scene/safe_file.hpp"

#include <filesystem>

#include <iostream>

namespace slalom::app {

namespace {

// --from DIR: the plan `slalom plan --out DIR` made, when it was made from this course.
std::optional<SavedPlan> read_saved_plan_or_report(const std::string& dir, const scene::Course& course, const Args& args) {
  for (const auto& flag : flight_flags())
    if (args.has(flag)) throw UsageError{flag + " plans; --from exports a plan already made"};
  try {
    return read_plan_dir(dir, course);
  } catch (const PlanDirError& e) {
    std::cerr << "slalom export: " << e.what() << "\n";
    return std::nullopt;
  }
}

int run_export(std::span<const std::string_view> raw) {
  auto flags = flight_flags();
  flags.insert(input_flags().begin(), input_flags().end());
  flags.insert(budget_flags().begin(), budget_flags().end());
  flags.insert({"--format", "--out", "--from"});
  const Args args(raw, flags, progress_switches());
  const std::string path = args.positional_at(0, "COURSE");
  if (args.positional().size() > 1) throw UsageError{"unexpected argument '" + args.positional()[1] + "'"};
  const std::string format_name = args.required("--format");
  const auto format = scene::parse_export_format(format_name);
  if (!format) throw UsageError{"--format: unknown format '" + format_name + "' (qgc-plan, wpl, kml, csv or gltf)"};
  const std::string out = args.required("--out");

  scene::FlightOptions options = flight_options(args);
  const scene::FileLimits limits = file_limits(args);
  const ResourceBudget budget = budget_from(args);

  // A failed export leaves no file that could pass for its own (a .gltf also has its .bin).
  std::vector<std::filesystem::path> outputs{out};
  if (*format == scene::ExportFormat::gltf && std::filesystem::path(out).extension() != ".glb")
    outputs.push_back(std::filesystem::path(out).replace_extension(".bin"));
  if (!remove_earlier_outputs("slalom export", outputs)) return kExitBadInput;
  const BudgetGuard guard(budget, "slalom export", outputs);
  options.cancel = guard.cancel();

  const auto course = load_course_or_report(path, std::cerr, limits);
  if (!course) return kExitBadInput;
  std::optional<SavedPlan> plan;
  if (const auto from = args.value("--from")) {
    plan = read_saved_plan_or_report(*from, *course, args);
  } else {
    ProgressLine progress(args);
    const auto flight = fly_showing_progress(*course, path, options, progress);
    progress.clear();
    if (flight) plan = SavedPlan{scene::flown_states(*flight), flight->result.status == planning::runtime::FlightStatus::ok, flight->result.reason};
  }
  if (!plan) return kExitBadInput;
  if (guard.expired()) {
    std::cerr << "slalom export: " << path << ": " << guard.expiry_message() << "; nothing written\n";
    return kExitOutOfBudget;
  }
  set_phase("writing the export");
  try {
    scene::export_mission(*course, plan->states, *format, out);
  } catch (const scene::MissionExportError& e) {
    std::cerr << "slalom export: " << e.what() << "\n";
    return kExitBadInput;
  }
  const bool flown = plan->flown;
  std::cout << "wrote " << out << (flown ? "" : " (the course was not flown: " + plan->reason + ")") << "\n";
  return flown ? kExitOk : kExitNotFlown;
}

const bool registered = register_command({
    "export",
    "plan the course and export the mission",
    "usage: slalom export COURSE --format qgc-plan|wpl|kml|csv|gltf --out FILE [--from DIR] [options]\n\n"
    "  qgc-plan  QGroundControl .plan (fixed-wing mission of MAV_CMD_NAV_WAYPOINT, relative altitude)\n"
    "  wpl       QGC WPL 110 waypoint list, row 0 home\n"
    "  kml       the flown path and the gates for Google Earth, absolute altitude\n"
    "  csv       the mission waypoints, local and geographic\n"
    "  gltf      the course and the flown path as meshes (FILE.glb: binary; else .gltf + .bin)\n\n"
    "The course is planned and flown first (as `slalom plan`); the mission follows the flown path, thinned\n"
    "to gates and turn points. Geographic coordinates are taken around the course's `home` (default in\n"
    "docs/file-formats.md).\n\n"
    "The file is written whole or not at all (a temporary file beside it, renamed); a run that fails\n"
    "removes FILE (and its .bin).\n\n"
    "  --from DIR   export the plan `slalom plan COURSE --out DIR` made instead of planning again; refused\n"
    "               (exit 2) when DIR was made from another course or the course changed since\n\n"
    + std::string(kFlightOptionsHelp) + kInputOptionsHelp + kBudgetHelp + kProgressHelp +
    "\nExit status: 0 written, 1 written but the course could not be flown, or out of time or memory\n"
    "(nothing written), 2 bad input or usage, or the file cannot be written.\n",
    run_export,
});

}  // namespace

}  // namespace slalom::app
