#pragma once

#include "args.hpp"

#include "slalom/scene/course_flight.hpp"

#include <chrono>
#include <iostream>
#include <optional>
#include <mutex>
#include <set>
#include <string>

namespace slalom::app {

// The switches that choose whether a long command shows a progress line, and their help text.
const std::set<std::string, std::less<>>& progress_switches();
extern const char* const kProgressHelp;

// A progress line on stderr, redrawn in place. By default shown only on a terminal outside CI (stderr a
// TTY, TERM not "dumb", CI unset): pipes and CI logs get no carriage returns. --quiet and --progress
// override. Safe to call from several threads.
class ProgressLine {
 public:
  explicit ProgressLine(const Args& args);
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  // Redraws the line, at most ten times a second unless `now`.
  void show(const std::string& text, bool now = false);
  // Erases the line, so that ordinary output that follows starts on a clean line.
  void clear();
  // Erases the line, prints `text` (ending in a newline) to stdout and redraws the line.
  void print_above(const std::string& text);

 private:
  void draw(const std::string& text);

  bool enabled_ = false;
  std::mutex mutex_;
  std::string text_;
  std::size_t drawn_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

// fly_or_report() with the line showing the phase, then "flying: gate 3/6, 2 passed, 124 s flown, ...",
// each after `label` (e.g. the course's name when several are flown).
std::optional<scene::CourseFlight> fly_showing_progress(const scene::Course& course, const std::string& course_path,
                                                        scene::FlightOptions options, ProgressLine& progress,
                                                        const std::string& label = "", std::ostream& err = std::cerr);

}  // namespace slalom::app
