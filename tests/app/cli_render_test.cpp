#include "../support/png_image.hpp"
#include "../support/run_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using slalom::test::RunResult;

// Runs `slalom ARGS` with DISPLAY removed from its environment: rendering must not need an X server.
RunResult run_without_display(const std::string& args) {
  return slalom::test::run_command("env -u DISPLAY " + std::string(SLALOM_CLI) + " " + args);
}

class CliRender : public ::testing::Test {
 protected:
  void SetUp() override {
    // The sanitizer build has no ui/ and so no render command.
    if (run_without_display("--help").output.find("  render") == std::string::npos) GTEST_SKIP() << "built without ui/";
    dir_ = fs::temp_directory_path() / ("slalom_cli_render_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string render_default() const { return "render " + std::string(SLALOM_SOURCE_DIR) + "/assets/courses/default.course.json"; }
  fs::path dir_;
};

TEST_F(CliRender, WritesAPngOfTheRequestedSizeWithoutDisplay) {
  const fs::path out = dir_ / "top.png";
  const auto r = run_without_display(render_default() + " --out " + out.string() + " --size 320x200 --view top");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto png = slalom::test::read_png(out);
  ASSERT_TRUE(png) << out << " is not an 8-bit PNG";
  EXPECT_EQ(png->width, 320);
  EXPECT_EQ(png->height, 200);
  // Real content: many distinct colours, not a cleared frame.
  EXPECT_GT(slalom::test::distinct_colours(*png), 50u);
}

TEST_F(CliRender, BadSizeIsAUsageError) {
  for (const char* size : {"0x100", "100", "100x", "axb", "100x-3", "99999x10"}) {
    const auto r = run_without_display(render_default() + " --out " + (dir_ / "x.png").string() + " --size " + size);
    EXPECT_EQ(r.exit_code, 2) << size;
    EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(CliRender, BadViewAndMissingOutAreUsageErrors) {
  EXPECT_EQ(run_without_display(render_default() + " --out " + (dir_ / "x.png").string() + " --view front").exit_code, 2);
  EXPECT_EQ(run_without_display(render_default()).exit_code, 2);
}

TEST_F(CliRender, BadCourseExitsTwoNamingTheFile) {
  const fs::path bad = dir_ / "broken.course.json";
  std::ofstream(bad) << "{ \"format\": \"slalom-course\", \"version\": 1, ";
  const auto r = run_without_display("render " + bad.string() + " --out " + (dir_ / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("broken.course.json"), std::string::npos) << r.output;
  const auto missing = run_without_display("render " + (dir_ / "nope.course.json").string() + " --out " + (dir_ / "x.png").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

// A course with one 30 m sphere that moves 200 m east in 100 s, written with or without its motion.
void write_mover(const fs::path& file, double centre_x, bool moving) {
  std::ofstream(file) << R"({ "format": "slalom-course", "version": 1,
    "world": { "min": [0, 0, 0], "max": [600, 400, 200] },
    "start": { "position": [40, 200, 60] },
    "gates": [ { "id": "G1", "position": [560, 200, 60] } ],
    "obstacles": [ { "type": "sphere", "center": [)" << centre_x << R"(, 200, 60], "radius": 30)"
                      << (moving ? R"(, "motion": { "waypoints": [[400, 200, 60]], "speed": 2 })" : "") << " } ] }";
}

TEST_F(CliRender, AtDrawsEveryMovingObstacleWhereItIsAtThatTime) {
  write_mover(dir_ / "moving.course.json", 200, true);
  write_mover(dir_ / "there.course.json", 300, false);  // where the mover is at t = 50 s
  const auto render = [&](const std::string& course, const std::string& at, const std::string& png) {
    const auto r = run_without_display("render " + (dir_ / course).string() + " --no-path --view top --size 300x200 --out " +
                                       (dir_ / png).string() + at);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return slalom::test::read_png(dir_ / png);
  };
  const auto start = render("moving.course.json", "", "start.png");
  const auto at50 = render("moving.course.json", " --at 50", "at50.png");
  const auto there = render("there.course.json", "", "there.png");
  ASSERT_TRUE(start && at50 && there);
  EXPECT_NE(start->pixels, at50->pixels);   // it moved
  EXPECT_EQ(at50->pixels, there->pixels);   // to exactly where the format says it is
  const auto bad = run_without_display("render " + (dir_ / "moving.course.json").string() + " --no-path --at -1 --out " +
                                       (dir_ / "x.png").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--at"), std::string::npos) << bad.output;
}

}  // namespace
