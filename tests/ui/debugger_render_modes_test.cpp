#include "../support/run_command.hpp"

#include <QImage>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// `slalom render --mode ...`: the debugger's views drawn headless (DISPLAY removed).
class DebuggerRenderModes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slalom_render_modes_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  slalom::test::RunResult render(const std::string& name, const std::string& options) const {
    return slalom::test::run_command("env -u DISPLAY " + std::string(SLALOM_CLI) + " render " + SLALOM_SOURCE_DIR +
                                     "/assets/courses/two-gates.course.json --size 320x200 --view top --out " +
                                     (dir_ / (name + ".png")).string() + " " + options);
  }
  QImage image(const std::string& name) const { return QImage(QString::fromStdString((dir_ / (name + ".png")).string())); }

  fs::path dir_;
};

TEST_F(DebuggerRenderModes, EachModeDrawsOverTheBareCourse) {
  ASSERT_EQ(render("bare", "--no-path").exit_code, 0);
  for (const std::string mode : {"search-global", "search-local", "inspector"}) {
    const auto r = render(mode, "--mode " + mode);
    ASSERT_EQ(r.exit_code, 0) << mode << ": " << r.output;
    ASSERT_EQ(image(mode).size(), QSize(320, 200)) << mode;
    EXPECT_NE(image(mode), image("bare")) << mode;
  }
}

TEST_F(DebuggerRenderModes, AtReplaysPartOfTheSearch) {
  const auto start = render("start", "--mode search-global --at 0");
  ASSERT_EQ(start.exit_code, 0) << start.output;
  EXPECT_NE(start.output.find("global search: 0 of "), std::string::npos) << start.output;
  const auto half = render("half", "--mode search-global --at 0.5");
  ASSERT_EQ(half.exit_code, 0) << half.output;
  EXPECT_NE(image("start"), image("half"));
}

TEST_F(DebuggerRenderModes, BadModeOrFractionIsAUsageError) {
  EXPECT_EQ(render("x", "--mode nonsense").exit_code, 2);
  EXPECT_EQ(render("x", "--mode search-global --at 1.5").exit_code, 2);
}

}  // namespace
