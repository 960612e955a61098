#include "progress.hpp"

#include "course_job.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string_view>
#include <unistd.h>

namespace slalom::app {

namespace {

bool automatic_progress() {
  const char* ci = std::getenv("CI");
  const char* term = std::getenv("TERM");
  const bool in_ci = ci != nullptr && *ci != '\0' && std::string_view(ci) != "false";
  return ::isatty(STDERR_FILENO) == 1 && !in_ci && !(term != nullptr && std::string_view(term) == "dumb");
}

}  // namespace

const std::set<std::string, std::less<>>& progress_switches() {
  static const std::set<std::string, std::less<>> switches{"--quiet", "--progress"};
  return switches;
}

const char* const kProgressHelp =
    "progress:\n"
    "  --progress             show the progress line (phase, gates passed, flight time) even in a pipe\n"
    "  --quiet                never show it (default: shown on a terminal, not in pipes or when CI is set)\n";

ProgressLine::ProgressLine(const Args& args) {
  if (args.has("--quiet") && args.has("--progress")) throw UsageError{"--quiet and --progress exclude each other"};
  enabled_ = args.has("--progress") || (!args.has("--quiet") && automatic_progress());
}

void ProgressLine::draw(const std::string& text) {
  // Pad over what the last draw left, then come back: no terminal escape sequences needed.
  std::string line = "\r" + text;
  if (text.size() < drawn_) line += std::string(drawn_ - text.size(), ' ') + "\r" + text;
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  drawn_ = text.size();
}

void ProgressLine::show(const std::string& text, bool now) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  text_ = text;
  const auto t = std::chrono::steady_clock::now();
  if (!now && t - last_ < std::chrono::milliseconds(100)) return;
  last_ = t;
  draw(text);
}

void ProgressLine::clear() {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  if (drawn_ == 0) return;
  std::fputs(("\r" + std::string(drawn_, ' ') + "\r").c_str(), stderr);
  std::fflush(stderr);
  drawn_ = 0;
}

void ProgressLine::print_above(const std::string& text) {
  const std::lock_guard lock(mutex_);
  if (enabled_ && drawn_ > 0) {
    std::fputs(("\r" + std::string(drawn_, ' ') + "\r").c_str(), stderr);
    drawn_ = 0;
  }
  std::cout << text << std::flush;
  if (enabled_ && !text_.empty()) draw(text_);
}

std::optional<scene::CourseFlight> fly_showing_progress(const scene::Course& course, const std::string& course_path,
                                                        scene::FlightOptions options, ProgressLine& progress,
                                                        const std::string& label, std::ostream& err) {
  if (progress.enabled()) {
    progress.show(label + "planning the global route", true);
    const std::size_t gates = course.gates.size();
    options.on_step = [&progress, &label, gates](const planning::runtime::FlightRuntime& runtime) {
      const auto& r = runtime.result();
      const double t = r.trajectory.empty() ? 0.0 : r.trajectory.back().t;
      progress.show(label + "flying: gate " + std::to_string(std::min(r.gates_passed.size() + 1, gates)) + "/" +
                    std::to_string(gates) + ", " + std::to_string(r.gates_passed.size()) + " passed, " +
                    std::to_string(static_cast<long>(t)) + " s flown, " + std::to_string(r.replans) + " replans");
    };
  }
  return fly_or_report(course, course_path, options, err);
}

}  // namespace slalom::app
