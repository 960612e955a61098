// The progress line of plan, export and check: on a terminal outside CI, never in a pipe or CI unless
// asked (--progress), never when --quiet.
#include "../support/run_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using slalom::test::run_command;

// One gate straight ahead: a short flight, long enough for a few progress lines.
const std::string course = [] {
  const fs::path file = fs::path(testing::TempDir()) / "slalom-progress.course.json";
  std::ofstream(file) << R"({"format": "slalom-course", "version": 1, "world": {"min": [0, 0, 0], "max": [400, 200, 120]},
      "start": {"position": [40, 100, 60]}, "gates": [{"id": "G1", "position": [240, 100, 60]}]})";
  return file.string();
}();

std::string plan(const std::string& prefix, const std::string& flags) {
  const fs::path out = fs::path(testing::TempDir()) / "slalom-progress";
  return prefix + std::string(SLALOM_CLI) + " plan " + course + " --out " + out.string() + flags;
}

// `script` gives the command a terminal (util-linux, Essential in Debian).
std::string on_a_terminal(const std::string& command) { return "script -qec '" + command + "' /dev/null"; }

TEST(CliProgress, ShownOnATerminalOutsideCi) {
  const auto r = run_command(on_a_terminal(plan("env -u CI TERM=xterm ", "")));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\rflying: gate "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("planning the global route"), std::string::npos) << r.output;
}

TEST(CliProgress, QuietInPipesInCiAndWhenAsked) {
  const auto pipe = run_command(plan("env -u CI ", ""));
  EXPECT_EQ(pipe.exit_code, 0);
  EXPECT_EQ(pipe.output.find('\r'), std::string::npos) << pipe.output;
  const auto ci = run_command(on_a_terminal(plan("env CI=true TERM=xterm ", "")));
  EXPECT_EQ(ci.output.find("flying: gate"), std::string::npos) << ci.output;
  const auto quiet = run_command(on_a_terminal(plan("env -u CI TERM=xterm ", " --quiet")));
  EXPECT_EQ(quiet.output.find("flying: gate"), std::string::npos) << quiet.output;
}

TEST(CliProgress, ProgressForcesItInAPipe) {
  const auto r = run_command(plan("env CI=true ", " --progress"));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("\rflying: gate "), std::string::npos) << r.output;
  EXPECT_EQ(run_command(plan("", " --progress --quiet")).exit_code, 2);
}

TEST(CliProgress, ExportAndCheckShowItToo) {
  const fs::path out = fs::path(testing::TempDir()) / "slalom-progress.csv";
  const auto exported = run_command("env CI=true " + std::string(SLALOM_CLI) + " export " + course + " --format csv --out " +
                                    out.string() + " --progress");
  EXPECT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_NE(exported.output.find("\rflying: gate "), std::string::npos) << exported.output;
  const auto checked = run_command("env CI=true " + std::string(SLALOM_CLI) + " check " + course + " --progress");
  EXPECT_EQ(checked.exit_code, 0) << checked.output;
  EXPECT_NE(checked.output.find("\r[1/1] " + course + ": flying: gate "), std::string::npos) << checked.output;
  const auto quiet = run_command(on_a_terminal("env -u CI TERM=xterm " + std::string(SLALOM_CLI) + " check " + course));
  EXPECT_NE(quiet.output.find("flying: gate"), std::string::npos) << "a terminal shows it: " << quiet.output;
}

}  // namespace
