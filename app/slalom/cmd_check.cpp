// `slalom check`: the course repository's CI job. Validates and flies every course, in parallel, and
// reports the way CI systems read it: a line per course, a table, JUnit XML and a Markdown summary.
#include "command.hpp"
#include "course_job.hpp"
#include "plan_dir.hpp"
#include "progress.hpp"

#include "slalom/scene/course_validation.hpp"
#include "slalom/scene/xml_text.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace slalom::app {

namespace {

namespace fs = std::filesystem;

struct CourseCheck {
  enum class Verdict { passed, failed, bad_input };
  std::string path;
  std::string name;  // the file name without .course.json
  Verdict verdict = Verdict::bad_input;
  std::string message;  // why it failed: the reason and the gate, or the unmet expectations
  std::string log;      // what loading and flying printed (problems, warnings)
  std::size_t gates_total = 0, gates_passed = 0, replans = 0;
  double flight_time_s = 0.0;
  double length_ratio = 0.0;  // flown length / straight line from the start through every gate
  double plan_time_ms = 0.0;  // global + local search time
  double wall_s = 0.0;
  std::vector<fs::path> files;
};

std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string course_name(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  for (const std::string_view suffix : {".course.json", ".json"}) {
    if (name.size() > suffix.size() && name.ends_with(suffix)) return name.substr(0, name.size() - suffix.size());
  }
  return name;
}

double flown_length(const planning::runtime::RuntimeResult& r) {
  double length = 0.0;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) length += (r.trajectory[i].position - r.trajectory[i - 1].position).norm();
  return length;
}

double straight_length(const scene::Course& course) {
  double length = 0.0;
  Eigen::Vector3d at = course.start.position;
  for (const scene::Gate& g : course.gates) {
    length += (g.position - at).norm();
    at = g.position;
  }
  return length;
}

// The expectations of the course's `expect` block that the flight does not meet.
std::vector<std::string> unmet_expectations(const scene::FlightExpectations& expect, const CourseCheck& c) {
  std::vector<std::string> unmet;
  if (expect.max_replans && static_cast<double>(c.replans) > *expect.max_replans)
    unmet.push_back("expect.max_replans: " + std::to_string(c.replans) + " replans, at most " +
                    scene::format_number(*expect.max_replans) + " expected");
  if (expect.max_flight_time_s && c.flight_time_s > *expect.max_flight_time_s)
    unmet.push_back("expect.max_flight_time_s: flew " + fixed(c.flight_time_s, 1) + " s, at most " +
                    scene::format_number(*expect.max_flight_time_s) + " s expected");
  return unmet;
}

CourseCheck check_course(const std::string& path, const scene::FlightOptions& options, const std::optional<fs::path>& out_dir,
                         ProgressLine& progress, const std::string& label) {
  const auto started = std::chrono::steady_clock::now();
  CourseCheck c;
  c.path = path;
  c.name = course_name(path);
  std::ostringstream log;
  const auto finish = [&] {
    c.log = log.str();
    // A course that cannot be read or flown: the first message names the file and the field.
    if (c.verdict == CourseCheck::Verdict::bad_input && !c.log.empty()) c.message = c.log.substr(0, c.log.find('\n'));
    c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return c;
  };
  const auto course = load_course_or_report(path, log);
  if (!course) {
    c.message = "bad input: the course has errors";
    return finish();
  }
  c.gates_total = course->gates.size();
  const auto flight = fly_showing_progress(*course, path, options, progress, label, log);
  if (!flight) {
    c.message = "bad input: the course cannot be flown as written";
    return finish();
  }
  const auto& r = flight->result;
  c.gates_passed = r.gates_passed.size();
  c.replans = r.replans;
  c.flight_time_s = r.trajectory.empty() ? 0.0 : r.trajectory.back().t;
  c.plan_time_ms = r.global_time_ms + r.local_time_ms;
  const double straight = straight_length(*course);
  c.length_ratio = straight > 0.0 ? flown_length(r) / straight : 0.0;

  std::vector<std::string> problems;
  if (r.status != planning::runtime::FlightStatus::ok) {
    const std::string gate = c.gates_passed < course->gates.size() ? course->gates[c.gates_passed].id : "?";
    problems.push_back(std::string("not flown (") + planning::runtime::to_string(r.status) + ") at gate " + gate + ", " +
                       std::to_string(c.gates_passed) + "/" + std::to_string(c.gates_total) + " passed" +
                       (r.reason.empty() ? "" : ": " + r.reason));
  }
  for (auto& unmet : unmet_expectations(course->expect, c)) problems.push_back(std::move(unmet));
  for (std::size_t i = 0; i < problems.size(); ++i) c.message += (i ? "; " : "") + problems[i];
  c.verdict = problems.empty() ? CourseCheck::Verdict::passed : CourseCheck::Verdict::failed;
  if (out_dir) {
    try {
      c.files = write_plan_dir(*out_dir, *course, *flight, options);
    } catch (const std::runtime_error& e) {
      log << path << ": " << e.what() << "\n";
      c.verdict = CourseCheck::Verdict::bad_input;
      c.message = e.what();
    }
  }
  return finish();
}

const char* verdict_word(CourseCheck::Verdict v) {
  switch (v) {
    case CourseCheck::Verdict::passed: return "passed";
    case CourseCheck::Verdict::failed: return "FAILED";
    case CourseCheck::Verdict::bad_input: return "BAD INPUT";
  }
  return "";
}

std::string course_line(const CourseCheck& c) {
  std::string line = c.path + ": " + verdict_word(c.verdict);
  if (c.verdict != CourseCheck::Verdict::bad_input)
    line += ", " + std::to_string(c.gates_passed) + "/" + std::to_string(c.gates_total) + " gates, " +
            std::to_string(c.replans) + " replans, " + fixed(c.flight_time_s, 1) + " s flown";
  if (!c.message.empty()) line += " (" + c.message + ")";
  return line + "\n";
}

struct Column {
  std::string title;
  std::string (*cell)(const CourseCheck&);
};

bool has_numbers(const CourseCheck& c) { return c.verdict != CourseCheck::Verdict::bad_input; }

const std::vector<Column>& columns() {
  static const std::vector<Column> all{
      {"course", [](const CourseCheck& c) { return c.path; }},
      {"result", [](const CourseCheck& c) { return std::string(verdict_word(c.verdict)); }},
      {"gates", [](const CourseCheck& c) { return has_numbers(c) ? std::to_string(c.gates_passed) + "/" + std::to_string(c.gates_total) : "-"; }},
      {"replans", [](const CourseCheck& c) { return has_numbers(c) ? std::to_string(c.replans) : "-"; }},
      {"flight time s", [](const CourseCheck& c) { return has_numbers(c) ? fixed(c.flight_time_s, 1) : "-"; }},
      {"length ratio", [](const CourseCheck& c) { return has_numbers(c) && c.length_ratio > 0 ? fixed(c.length_ratio, 3) : "-"; }},
      {"plan time ms", [](const CourseCheck& c) { return has_numbers(c) ? fixed(c.plan_time_ms, 0) : "-"; }},
  };
  return all;
}

std::string summary_title(const std::vector<CourseCheck>& checks) {
  const auto passed = std::count_if(checks.begin(), checks.end(), [](const CourseCheck& c) { return c.verdict == CourseCheck::Verdict::passed; });
  return "slalom check: " + std::to_string(passed) + " of " + std::to_string(checks.size()) + " courses passed";
}

std::string text_table(const std::vector<CourseCheck>& checks) {
  std::vector<std::size_t> width;
  for (const Column& col : columns()) {
    std::size_t w = col.title.size();
    for (const CourseCheck& c : checks) w = std::max(w, col.cell(c).size());
    width.push_back(w);
  }
  const auto row = [&](auto cell) {
    std::string line;
    for (std::size_t i = 0; i < columns().size(); ++i) {
      const std::string text = cell(i);
      const std::string pad(width[i] - text.size(), ' ');
      line += (i ? "  " : "") + (i < 2 ? text + pad : pad + text);  // names left, numbers right
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    return line + "\n";
  };
  std::string out = "\n" + row([](std::size_t i) { return columns()[i].title; });
  for (const CourseCheck& c : checks) out += row([&](std::size_t i) { return columns()[i].cell(c); });
  return out + summary_title(checks) + "\n";
}

std::string markdown_cell(std::string text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '|') out += "\\|";
    else if (ch == '\n') out += "<br>";
    else out += ch;
  }
  return out;
}

std::string markdown_summary(const std::vector<CourseCheck>& checks) {
  std::string out = "## " + summary_title(checks) + "\n\n|";
  for (const Column& col : columns()) out += " " + col.title + " |";
  out += "\n|";
  for (std::size_t i = 0; i < columns().size(); ++i) out += i < 2 ? "---|" : "---:|";
  out += "\n";
  for (const CourseCheck& c : checks) {
    out += "|";
    for (const Column& col : columns()) out += " " + markdown_cell(col.cell(c)) + " |";
    out += "\n";
  }
  bool any = false;
  for (const CourseCheck& c : checks) {
    if (c.verdict == CourseCheck::Verdict::passed) continue;
    if (!any) out += "\n### Failures\n\n";
    any = true;
    out += "- `" + markdown_cell(c.path) + "`: " + markdown_cell(c.message) + "\n";
  }
  return out;
}

std::string iso_timestamp(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

// JUnit XML as Jenkins, GitLab and GitHub's reporters read it: one testsuite, one testcase per course.
// A course not flown or missing an expectation is a <failure>, a course that cannot be read or flown as
// written an <error>; the files written are attached the way the reporters pick them up
// ([[ATTACHMENT|path]] in system-out).
std::string junit_xml(const std::vector<CourseCheck>& checks, double wall_s, std::chrono::system_clock::time_point started) {
  const auto count = [&](CourseCheck::Verdict v) {
    return std::to_string(std::count_if(checks.begin(), checks.end(), [v](const CourseCheck& c) { return c.verdict == v; }));
  };
  const std::string counts = "tests=\"" + std::to_string(checks.size()) + "\" failures=\"" + count(CourseCheck::Verdict::failed) +
                             "\" errors=\"" + count(CourseCheck::Verdict::bad_input) + "\"";
  char host[256] = "localhost";
  ::gethostname(host, sizeof host - 1);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"slalom check\" " + counts + " time=\"" +
                    fixed(wall_s, 3) + "\">\n";
  out += "  <testsuite name=\"slalom check\" " + counts + " skipped=\"0\" time=\"" + fixed(wall_s, 3) + "\" timestamp=\"" +
         iso_timestamp(started) + "\" hostname=\"" + scene::xml_escape(host) + "\">\n";
  for (const CourseCheck& c : checks) {
    out += "    <testcase name=\"" + scene::xml_escape(c.path) + "\" classname=\"slalom.check." + scene::xml_escape(c.name) + "\" time=\"" + fixed(c.wall_s, 3) + "\">\n";
    if (c.verdict != CourseCheck::Verdict::passed) {
      const char* tag = c.verdict == CourseCheck::Verdict::failed ? "failure" : "error";
      const char* type = c.verdict == CourseCheck::Verdict::failed ? "not-flown" : "bad-input";
      out += std::string("      <") + tag + " type=\"" + type + "\" message=\"" + scene::xml_escape(c.message) + "\">" +
             scene::xml_escape(c.log.starts_with(c.message) ? c.log : c.message + "\n" + c.log) + "</" + tag + ">\n";
    }
    std::string system_out = course_line(c);
    if (c.verdict != CourseCheck::Verdict::bad_input)
      system_out += "length ratio " + fixed(c.length_ratio, 3) + ", plan time " + fixed(c.plan_time_ms, 0) + " ms\n";
    for (const fs::path& f : c.files) system_out += "[[ATTACHMENT|" + f.string() + "]]\n";
    out += "      <system-out>" + scene::xml_escape(system_out) + "</system-out>\n";
    if (!c.log.empty()) out += "      <system-err>" + scene::xml_escape(c.log) + "</system-err>\n";
    out += "    </testcase>\n";
  }
  return out + "  </testsuite>\n</testsuites>\n";
}

void write_report(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

// Output folders, one per course, named after the file; a second course of the same name gets "-2".
std::vector<std::optional<fs::path>> output_dirs(const std::vector<std::string>& courses, const std::optional<std::string>& out) {
  std::vector<std::optional<fs::path>> dirs(courses.size());
  if (!out) return dirs;
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < courses.size(); ++i) {
    const std::string name = course_name(courses[i]);
    const int n = ++seen[name];
    dirs[i] = fs::path(*out) / (n == 1 ? name : name + "-" + std::to_string(n));
  }
  return dirs;
}

int run_check(std::span<const std::string_view> raw) {
  auto flags = flight_flags();
  flags.insert({"--jobs", "--junit", "--summary", "--out"});
  const Args args(raw, flags, progress_switches());
  const std::vector<std::string>& courses = args.positional();
  if (courses.empty()) throw UsageError{"missing COURSE (one or more course files)"};
  const double jobs_arg = args.number("--jobs", std::max(1u, std::thread::hardware_concurrency()));
  if (jobs_arg < 1 || jobs_arg != static_cast<int>(jobs_arg)) throw UsageError{"--jobs: expected a whole number, 1 or more"};
  const std::size_t jobs = std::min<std::size_t>(static_cast<std::size_t>(jobs_arg), courses.size());
  const scene::FlightOptions options = flight_options(args);
  const auto dirs = output_dirs(courses, args.value("--out"));

  ProgressLine progress(args);
  const auto started_at = std::chrono::system_clock::now();
  const auto started = std::chrono::steady_clock::now();
  std::vector<std::optional<CourseCheck>> results(courses.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::size_t printed = 0, done = 0;
  // Lines are printed in the order the courses were named, as soon as every earlier one is done, so the
  // output does not depend on --jobs.
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < courses.size();) {
      const std::string label = "[" + std::to_string(i + 1) + "/" + std::to_string(courses.size()) + "] " + courses[i] + ": ";
      CourseCheck c = check_course(courses[i], options, dirs[i], progress, label);
      const std::lock_guard lock(mutex);
      results[i] = std::move(c);
      ++done;
      for (; printed < results.size() && results[printed]; ++printed) {
        if (!results[printed]->log.empty()) {
          progress.clear();
          std::cerr << results[printed]->log;
        }
        progress.print_above(course_line(*results[printed]));
      }
      progress.show(std::to_string(done) + "/" + std::to_string(courses.size()) + " courses checked", true);
    }
  };
  std::vector<std::jthread> threads;
  for (std::size_t t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  threads.clear();
  progress.clear();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  std::vector<CourseCheck> checks;
  for (auto& r : results) checks.push_back(std::move(*r));
  std::cout << text_table(checks);
  int status = kExitOk;
  try {
    if (const auto junit = args.value("--junit")) write_report(*junit, junit_xml(checks, wall_s, started_at));
    if (const auto summary = args.value("--summary")) write_report(*summary, markdown_summary(checks));
  } catch (const std::runtime_error& e) {
    std::cerr << "slalom check: " << e.what() << "\n";
    status = kExitBadInput;
  }
  for (const CourseCheck& c : checks) {
    if (c.verdict == CourseCheck::Verdict::bad_input) status = kExitBadInput;
    if (c.verdict == CourseCheck::Verdict::failed && status == kExitOk) status = kExitNotFlown;
  }
  return status;
}

const bool registered = register_command({
    "check",
    "validate and fly many courses, as a CI job: a table, JUnit XML, a Markdown summary",
    "usage: slalom check COURSE... [--jobs N] [--junit FILE] [--summary FILE.md] [--out DIR] [options]\n\n"
    "Validates and flies each course (as `slalom plan`), N at a time (default: one per core). Prints a line\n"
    "per course in the order given, then a table: gates passed, replans, flight time, length ratio (flown\n"
    "length over the straight line from the start through every gate) and plan time (global + local search).\n"
    "A course passes when every gate is passed and its `expect` block (max_replans, max_flight_time_s) holds.\n\n"
    "  --jobs N        courses flown at once (default: the number of cores)\n"
    "  --junit FILE    JUnit XML: one testcase per course; a failure says why and at which gate; the files\n"
    "                  written are attached ([[ATTACHMENT|path]]) for Jenkins and GitLab\n"
    "  --summary FILE  the table and the failures as Markdown (e.g. $GITHUB_STEP_SUMMARY)\n"
    "  --out DIR       write DIR/NAME/{trajectory.csv,global_path.csv,report.json} for each course NAME\n\n"
    + std::string(kFlightOptionsHelp) + kProgressHelp +
    "\nexit status: 0 every course passed, 1 some course not flown or an expectation not met, 2 bad input\n"
    "(a course with errors, an unreadable mesh or map, bad usage, or a report that cannot be written).\n",
    run_check,
});

}  // namespace

}  // namespace slalom::app
