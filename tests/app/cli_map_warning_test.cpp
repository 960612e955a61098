// An octomap that reaches past the world: `slalom plan` flies the course and says what was clipped, on
// stderr and in report.json, instead of dropping the map's edge without a word.
#include "../scene/course_error_cases.hpp"
#include "../support/run_command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// The base course (two gates) with the real map placed in its far corner; `translate_x` moves the map east.
fs::path course_with_map(const fs::path& dir, double translate_x) {
  auto j = slalom::test::valid_course_json();
  j["obstacles"].erase(2);  // the mesh the base course names is not beside this file
  const std::string map = std::string(SLALOM_SOURCE_DIR) + "/assets/maps/geb079.bt";
  j["octomap"] = {{"file", map}, {"translate", {translate_x, 600, 1}}, {"yaw_deg", 0}};
  const fs::path p = dir / ("map" + std::to_string(static_cast<int>(translate_x)) + ".course.json");
  std::ofstream(p) << j.dump(1);
  return p;
}

TEST(CliMapWarning, AMapReachingPastTheWorldIsFlownAndTheClippingNamed) {
  const fs::path dir = fs::path(testing::TempDir()) / ("cli_map_warning-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // x from about 642 to 681 with the world ending at 660; then well inside (about 592 to 631).
  for (const double x : {650.0, 600.0}) {
    SCOPED_TRACE("translate x " + std::to_string(x));
    const fs::path course = course_with_map(dir, x);
    const fs::path out = dir / ("out" + std::to_string(static_cast<int>(x)));
    const auto r = slalom::test::run_command(std::string(SLALOM_CLI) + " plan " + course.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto report = nlohmann::json::parse(std::ifstream(out / "report.json"));
    const bool clipped = x == 650.0;
    EXPECT_EQ(report.at("warnings").size(), clipped ? 1u : 0u) << report.at("warnings");
    EXPECT_EQ(r.output.find(course.string() + ": warning: map '") != std::string::npos, clipped) << r.output;
    if (clipped) {
      EXPECT_NE(r.output.find("occupied leaves lie outside the world and were clipped"), std::string::npos) << r.output;
      EXPECT_NE(report.at("warnings")[0].get<std::string>().find("geb079.bt"), std::string::npos);
    }
  }
  fs::remove_all(dir);
}

}  // namespace
