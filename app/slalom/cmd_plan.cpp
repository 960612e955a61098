#include "budget.hpp"
#include "command.hpp"
#include "course_job.hpp"
#include "progress.hpp"

#include "slalom/scene/safe_file.hpp"

#include <filesystem>
#include <iostream>

namespace slalom::app {

namespace {

int run_plan(std::span<const std::string_view> raw) {
  auto flags = flight_flags();
  flags.insert(input_flags().begin(), input_flags().end());
  flags.insert(budget_flags().begin(), budget_flags().end());
  flags.insert("--out");
  const Args args(raw, flags, progress_switches());
  const std::string course_path = args.positional_at(0, "COURSE");
  if (args.positional().size() > 1) throw UsageError{"unexpected argument '" + args.positional()[1] + "'"};
  const std::filesystem::path out_dir = args.required("--out");
  scene::FlightOptions options = flight_options(args);
  const scene::FileLimits limits = file_limits(args);
  const ResourceBudget budget = budget_from(args);

  // report.json first: without it, nothing in DIR claims to be a complete run. A failed run leaves none
  // of the three, so no earlier run's files pass for its own.
  const std::vector<std::filesystem::path> outputs{out_dir / "report.json", out_dir / "trajectory.csv",
                                                   out_dir / "global_path.csv"};
  if (!remove_earlier_outputs("slalom plan", outputs)) return kExitBadInput;
  const BudgetGuard guard(budget, "slalom plan", outputs);
  options.cancel = guard.cancel();

  const auto course = load_course_or_report(course_path, std::cerr, limits);
  if (!course) return kExitBadInput;

  ProgressLine progress(args);
  const auto flown = fly_showing_progress(*course, course_path, options, progress);
  progress.clear();
  if (!flown) return kExitBadInput;
  if (guard.expired()) {
    std::cerr << "slalom plan: " << course_path << ": " << guard.expiry_message() << "; nothing written\n";
    return kExitOutOfBudget;
  }
  const scene::CourseFlight& flight = *flown;

  set_phase("writing the outputs");
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "slalom plan: cannot create " << out_dir.string() << ": " << ec.message() << "\n";
    return kExitBadInput;
  }
  try {
    scene::StagedOutputs staged;
    staged.stage(outputs[1], scene::trajectory_csv(flight.result));
    staged.stage(outputs[2], flight.initial_global ? planning::global_path_csv(*flight.initial_global) : "i,j,k,dir,x,y,z\n");
    staged.stage(outputs[0], scene::flight_report_json(*course, flight, options));
    staged.commit();
  } catch (const scene::FileWriteError& e) {
    scene::remove_outputs(outputs);
    std::cerr << "slalom plan: " << e.what() << "\n";
    return kExitBadInput;
  }

  const auto& r = flight.result;
  std::cout << course_path << ": " << planning::runtime::to_string(r.status) << ", " << r.gates_passed.size() << "/"
            << course->gates.size() << " gates, " << r.replans << " replans, " << r.emergencies << " emergencies"
            << (r.reason.empty() ? "" : " (" + r.reason + ")") << "; wrote " << out_dir.string() << "/\n";
  if (flight.initial_global && flight.initial_global->status != planning::SearchStatus::found)
    std::cerr << course_path << ": " << scene::global_search_failure(*course, *flight.initial_global) << "\n";
  return r.status == planning::runtime::FlightStatus::ok ? kExitOk : kExitNotFlown;
}

const bool registered = register_command({
    "plan",
    "plan and fly a course in simulation; write trajectory, global path and report",
    "usage: slalom plan COURSE --out DIR [options]\n\n"
    "Plans the global lattice path over the known obstacles, flies it with the aircraft model, senses\n"
    "unknown obstacles and replans around them (local planner, then global replan, then the emergency\n"
    "plan), and writes DIR/trajectory.csv, DIR/global_path.csv and DIR/report.json (docs/course-format.md).\n"
    "Each file is written whole or not at all, report.json last; a run that fails removes the three.\n\n"
    + std::string(kFlightOptionsHelp) + kInputOptionsHelp + kBudgetHelp + kProgressHelp +
    "\n"
    "exit status: 0 all gates passed, 1 not flown (no plan, or the emergency plan took over) or out of time\n"
    "or memory, 2 bad input.\n",
    run_plan,
});

}  // namespace

}  // namespace slalom::app
