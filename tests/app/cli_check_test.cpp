// `slalom check` as a CI job runs it: courses that fly, miss an expectation, cannot be flown or cannot be
// read; the JUnit XML read back with a JUnit reader checked against the JUnit schema
// (tests/tools/node/read-junit.mjs); --jobs 2 giving what one job gives.
#include "../support/flight_checker.hpp"
#include "../support/read_text.hpp"
#include "../support/run_command.hpp"

#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using slalom::test::read_text;
using slalom::test::run_command;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// report.json without its wall-clock fields, which differ from run to run.
json without_times(json j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) it = it.key().ends_with("time_ms") ? j.erase(it) : std::next(it);
    for (auto& v : j) v = without_times(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_times(v);
  }
  return j;
}

class CliCheck : public testing::Test {
 protected:
  // Four courses, each a different verdict, flown once with one job and once with two for every test.
  static void SetUpTestSuite() {
    dir_ = fs::path(testing::TempDir()) / ("cli_check-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const json base = json::parse(read_text(fs::path(SLALOM_SOURCE_DIR) / "assets/courses/two-gates.course.json"));
    std::ofstream(dir_ / "flies.course.json") << base.dump(2);
    json slow = base;
    slow["expect"] = {{"max_replans", 50}, {"max_flight_time_s", 10}};
    std::ofstream(dir_ / "too-slow.course.json") << slow.dump(2);
    // A known wall across the whole world between the start and G1: no global route exists, and the
    // aircraft falls back to its emergency plan.
    json walled = base;
    walled["obstacles"].push_back({{"type", "box"}, {"min", {100, 0, 0}}, {"max", {120, 660, 300}}, {"known", true}});
    std::ofstream(dir_ / "walled.course.json") << walled.dump(2);
    std::ofstream(dir_ / "broken.course.json") << R"({"format": "slalom-course", "version": 1, "world": )";
    for (const std::string name : {"flies", "too-slow", "walled", "broken"}) courses_.push_back((dir_ / (name + ".course.json")).string());

    for (const int jobs : {1, 2}) {
      const std::string tag = "jobs" + std::to_string(jobs);
      std::string command = std::string(SLALOM_CLI) + " check";
      for (const auto& c : courses_) command += " " + c;
      command += " --jobs " + std::to_string(jobs) + " --junit " + (dir_ / (tag + ".xml")).string() + " --summary " +
                 (dir_ / (tag + ".md")).string() + " --out " + (dir_ / tag).string();
      // stdout in the result, stderr in a file.
      runs_.push_back(run_command("{ " + command + " 2>" + (dir_ / (tag + ".err")).string() + "; }"));
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static json read_junit(const fs::path& file) {
    const auto r = run_command("{ node " + std::string(SLALOM_SOURCE_DIR) + "/tests/tools/node/read-junit.mjs " + file.string() +
                               " 2>" + (dir_ / "reader.err").string() + "; }");
    EXPECT_EQ(r.exit_code, 0) << read_text(dir_ / "reader.err");
    return r.exit_code == 0 ? json::parse(r.output) : json();
  }

  void SetUp() override {
    if (std::system("command -v node >/dev/null 2>&1") != 0) GTEST_SKIP() << "node is not installed";
    ASSERT_TRUE(fs::exists(fs::path(SLALOM_SOURCE_DIR) / "tests/tools/node/node_modules")) << "run scripts/deps.sh (npm ci in tests/tools/node)";
  }

  static inline fs::path dir_;
  static inline std::vector<std::string> courses_;
  static inline std::vector<slalom::test::RunResult> runs_;
};

TEST_F(CliCheck, ALineAndARowPerCourseAndExitTwoWhenACourseIsBadInput) {
  const auto& r = runs_[1];
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const auto lines = lines_of(r.output);
  ASSERT_GE(lines.size(), 4u) << r.output;
  EXPECT_EQ(lines[0].rfind(courses_[0] + ": passed, 2/2 gates, ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind(courses_[1] + ": FAILED, 2/2 gates, ", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find("expect.max_flight_time_s: flew "), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2].rfind(courses_[2] + ": FAILED, 0/2 gates, ", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind(courses_[3] + ": BAD INPUT", 0), 0u) << lines[3];
  EXPECT_NE(r.output.find("course  "), std::string::npos) << r.output;
  for (const char* column : {"result", "gates", "replans", "flight time s", "length ratio", "plan time ms"})
    EXPECT_NE(r.output.find(column), std::string::npos) << column;
  EXPECT_NE(r.output.find("slalom check: 1 of 4 courses passed"), std::string::npos) << r.output;
  // The loader's message names the broken file (stderr).
  EXPECT_NE(read_text(dir_ / "jobs2.err").find(courses_[3] + ": "), std::string::npos);
}

TEST_F(CliCheck, ExitZeroOnlyWhenEveryCoursePassesAndOneWhenOneFails) {
  const std::string cli = std::string(SLALOM_CLI) + " check --quiet ";
  EXPECT_EQ(run_command(cli + courses_[0]).exit_code, 0);
  EXPECT_EQ(run_command(cli + courses_[0] + " " + courses_[1]).exit_code, 1);
  EXPECT_EQ(run_command(cli).exit_code, 2) << "no course";
  EXPECT_EQ(run_command(cli + courses_[0] + " --jobs 0").exit_code, 2);
}

TEST_F(CliCheck, JUnitHasATestcasePerCourseWithTheReasonTheGateAndTheFilesAttached) {
  const json report = read_junit(dir_ / "jobs2.xml");
  ASSERT_EQ(report["testsuite"].size(), 1u) << report.dump(2);
  const json& suite = report["testsuite"][0];
  EXPECT_EQ(suite["tests"], 4);
  EXPECT_EQ(suite["failures"], 2);
  EXPECT_EQ(suite["errors"], 1);
  const json& cases = suite["testcase"];
  ASSERT_EQ(cases.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(cases[i]["name"], courses_[i]);

  EXPECT_FALSE(cases[0].contains("failure") || cases[0].contains("error")) << cases[0].dump(2);
  const std::string out0 = cases[0]["system-out"][0];
  for (const char* file : {"trajectory.csv", "global_path.csv", "report.json"}) {
    const fs::path attached = dir_ / "jobs2" / "flies" / file;
    EXPECT_NE(out0.find("[[ATTACHMENT|" + attached.string() + "]]"), std::string::npos) << out0;
    EXPECT_TRUE(fs::exists(attached)) << attached;
  }
  const std::string slow = cases[1]["failure"][0]["message"];
  EXPECT_EQ(slow.rfind("expect.max_flight_time_s: flew ", 0), 0u) << slow;
  EXPECT_EQ(slow.find("max_replans"), std::string::npos) << "50 replans are allowed: " << slow;
  const std::string walled = cases[2]["failure"][0]["message"];
  EXPECT_EQ(walled.rfind("not flown (", 0), 0u) << walled;
  EXPECT_NE(walled.find(") at gate G1, 0/2 passed: "), std::string::npos) << walled;
  EXPECT_TRUE(cases[3].contains("error")) << cases[3].dump(2);
  EXPECT_NE(std::string(cases[3]["error"][0]["inner"]).find(courses_[3] + ": "), std::string::npos) << cases[3].dump(2);

  const std::string summary = read_text(dir_ / "jobs2.md");
  EXPECT_EQ(summary.rfind("## slalom check: 1 of 4 courses passed\n", 0), 0u) << summary;
  EXPECT_NE(summary.find("| " + courses_[0] + " | passed | 2/2 |"), std::string::npos) << summary;
  EXPECT_NE(summary.find("### Failures"), std::string::npos) << summary;
}

TEST_F(CliCheck, TheFlownCourseIsFlownAsTheIndependentCheckerSeesIt) {
  const auto course = slalom::scene::load_course(courses_[0]);
  ASSERT_TRUE(course.ok());
  const auto samples = slalom::test::read_trajectory(dir_ / "jobs2" / "flies" / "trajectory.csv");
  const auto check = slalom::test::check_flight(*course.course, samples, slalom::test::FlightLimits::of(course.course->aircraft));
  EXPECT_EQ(check.gates_passed, 2u);
  for (const auto& v : check.violations) ADD_FAILURE() << v;
}

TEST_F(CliCheck, TwoJobsGiveTheResultsOfOne) {
  ASSERT_EQ(runs_[0].exit_code, runs_[1].exit_code);
  const auto one = lines_of(runs_[0].output);
  const auto two = lines_of(runs_[1].output);
  ASSERT_GE(one.size(), 4u);
  ASSERT_GE(two.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(one[i], two[i]);
  for (const std::string name : {"flies", "too-slow", "walled"}) {
    EXPECT_EQ(read_text(dir_ / "jobs1" / name / "trajectory.csv"), read_text(dir_ / "jobs2" / name / "trajectory.csv")) << name;
    EXPECT_EQ(read_text(dir_ / "jobs1" / name / "global_path.csv"), read_text(dir_ / "jobs2" / name / "global_path.csv")) << name;
    EXPECT_EQ(without_times(json::parse(read_text(dir_ / "jobs1" / name / "report.json"))),
              without_times(json::parse(read_text(dir_ / "jobs2" / name / "report.json"))))
        << name;
  }
  const json a = read_junit(dir_ / "jobs1.xml");
  const json b = read_junit(dir_ / "jobs2.xml");
  ASSERT_EQ(a["testsuite"][0]["testcase"].size(), b["testsuite"][0]["testcase"].size());
  for (std::size_t i = 0; i < a["testsuite"][0]["testcase"].size(); ++i) {
    const json& x = a["testsuite"][0]["testcase"][i];
    const json& y = b["testsuite"][0]["testcase"][i];
    EXPECT_EQ(x.value("failure", json()), y.value("failure", json())) << i;
    EXPECT_EQ(x.value("error", json()), y.value("error", json())) << i;
  }
}

TEST_F(CliCheck, TheJUnitReaderRejectsAReportOutsideTheSchema) {
  const fs::path bad = dir_ / "bad.xml";
  std::ofstream(bad) << "<testsuites><testsuite name=\"s\" tests=\"1\" failures=\"0\" errors=\"0\"><testcase classname=\"c\"/>"
                        "</testsuite></testsuites>";
  const auto r = run_command("node " + std::string(SLALOM_SOURCE_DIR) + "/tests/tools/node/read-junit.mjs " + bad.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("lacks the required attribute name"), std::string::npos) << r.output;
}

}  // namespace
