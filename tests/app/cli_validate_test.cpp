#include "../scene/course_error_cases.hpp"
#include "../support/run_command.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

using slalom::test::RunResult;

RunResult run_cli(const std::string& args) { return slalom::test::run_command(std::string(SLALOM_CLI) + " " + args); }

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(testing::TempDir()) / ("cli_validate-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(CliValidate, ShippedCoursesAreFine) {
  for (const char* name : {"default", "two-gates", "ten-gates"}) {
    const auto v = run_cli("validate " + std::string(SLALOM_SOURCE_DIR) + "/assets/courses/" + name + ".course.json");
    EXPECT_EQ(v.exit_code, 0) << v.output;
    EXPECT_NE(v.output.find(": ok"), std::string::npos) << v.output;
  }
}

TEST(CliValidate, EveryErrorCaseExitsTwoNamingFileAndField) {
  int n = 0;
  for (const auto& error_case : slalom::test::course_error_cases()) {
    auto json = slalom::test::valid_course_json();
    error_case.edit(json);
    const fs::path path = write_file("case" + std::to_string(n++) + ".course.json", json.dump(2));
    const auto r = run_cli("validate " + path.string());
    EXPECT_EQ(r.exit_code, 2) << error_case.name << "\n" << r.output;
    EXPECT_NE(r.output.find(path.string() + ": " + error_case.field + ": "), std::string::npos)
        << error_case.name << "\n" << r.output;
  }
}

// The column is where the parser stopped: the end of the unexpected token.
TEST(CliValidate, SyntaxErrorNamesLineAndColumn) {
  const fs::path path = write_file("syntax.course.json", "{\n  \"format\": \"slalom-course\"\n  \"version\": 1\n}\n");
  const auto r = run_cli("validate " + path.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(path.string() + ": line 3, column 11: JSON syntax error"), std::string::npos) << r.output;
}

TEST(CliValidate, MissingFileAndUsage) {
  const auto missing = run_cli("validate /nonexistent/none.course.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/nonexistent/none.course.json: file not found"), std::string::npos) << missing.output;
  EXPECT_EQ(run_cli("validate").exit_code, 2);
  EXPECT_EQ(run_cli("validate a b").exit_code, 2);
  EXPECT_EQ(run_cli("validate --help").exit_code, 0);
}

TEST(CliValidate, WarningsArePrintedButAllowed) {
  auto json = slalom::test::valid_course_json();
  json["obstacles"].erase(2);  // its mesh file is not written here; validate reads the files a course names
  json["gates"][0]["raduis"] = 3;
  const fs::path path = write_file("warning.course.json", json.dump(2));
  const auto r = run_cli("validate " + path.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(path.string() + ": gates[0].raduis: warning: unknown field"), std::string::npos) << r.output;
}

}  // namespace
