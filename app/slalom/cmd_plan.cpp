#include "command.hpp"
#include "course_job.hpp"
#include "progress.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

namespace slalom::app {

namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

int run_plan(std::span<const std::string_view> raw) {
  auto flags = flight_flags();
  flags.insert("--out");
  const Args args(raw, flags, progress_switches());
  const std::string course_path = args.positional_at(0, "COURSE");
  const std::filesystem::path out_dir = args.required("--out");
  const scene::FlightOptions options = flight_options(args);

  const auto course = load_course_or_report(course_path);
  if (!course) return kExitBadInput;

  ProgressLine progress(args);
  const auto flown = fly_showing_progress(*course, course_path, options, progress);
  progress.clear();
  if (!flown) return kExitBadInput;
  const scene::CourseFlight& flight = *flown;

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "slalom plan: cannot create " << out_dir.string() << ": " << ec.message() << "\n";
    return kExitBadInput;
  }
  write_file(out_dir / "trajectory.csv", scene::trajectory_csv(flight.result));
  write_file(out_dir / "global_path.csv",
             flight.initial_global ? planning::global_path_csv(*flight.initial_global) : "i,j,k,dir,x,y,z\n");
  write_file(out_dir / "report.json", scene::flight_report_json(*course, flight, options));

  const auto& r = flight.result;
  std::cout << course_path << ": " << planning::runtime::to_string(r.status) << ", " << r.gates_passed.size() << "/"
            << course->gates.size() << " gates, " << r.replans << " replans, " << r.emergencies << " emergencies"
            << (r.reason.empty() ? "" : " (" + r.reason + ")") << "; wrote " << out_dir.string() << "/\n";
  return r.status == planning::runtime::FlightStatus::ok ? kExitOk : kExitNotFlown;
}

const bool registered = register_command({
    "plan",
    "plan and fly a course in simulation; write trajectory, global path and report",
    "usage: slalom plan COURSE --out DIR [options]\n\n"
    "Plans the global lattice path over the known obstacles, flies it with the aircraft model, senses\n"
    "unknown obstacles and replans around them (local planner, then global replan, then the emergency\n"
    "plan), and writes DIR/trajectory.csv, DIR/global_path.csv and DIR/report.json (docs/course-format.md).\n\n"
    + std::string(kFlightOptionsHelp) + kProgressHelp +
    "\n"
    "exit status: 0 all gates passed, 1 not flown (no plan, or the emergency plan took over), 2 bad input.\n",
    run_plan,
});

}  // namespace

}  // namespace slalom::app
