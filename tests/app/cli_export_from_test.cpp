// `slalom export --from DIR`: the plan `slalom plan --out DIR` made, exported without planning again, and
// refused when DIR was made from another course.
#include "../support/read_text.hpp"
#include "../support/run_command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using slalom::test::read_text;
using slalom::test::run_command;

std::vector<std::vector<std::string>> csv_rows(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

class CliExportFrom : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("cli_export_from-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(fs::path(SLALOM_SOURCE_DIR) / "assets/courses/two-gates.course.json", course_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static slalom::test::RunResult cli(const std::string& args) { return run_command(std::string(SLALOM_CLI) + " " + args); }

  fs::path dir_;
  fs::path course_ = fs::path(testing::TempDir()) / ("cli_export_from-" + std::to_string(::getpid())) / "two.course.json";
};

TEST_F(CliExportFrom, ExportsThePlannedFlightWithoutPlanningAgain) {
  const fs::path plan = dir_ / "plan";
  ASSERT_EQ(cli("plan " + course_.string() + " --out " + plan.string()).exit_code, 0);
  const auto from = cli("export " + course_.string() + " --from " + plan.string() + " --format csv --out " + (dir_ / "from.csv").string());
  ASSERT_EQ(from.exit_code, 0) << from.output;
  ASSERT_EQ(cli("export " + course_.string() + " --format csv --out " + (dir_ / "fresh.csv").string()).exit_code, 0);

  // The same mission as planning afresh, up to the precision trajectory.csv keeps (1e-4 m, 1e-3 s).
  const auto a = csv_rows(dir_ / "from.csv");
  const auto b = csv_rows(dir_ / "fresh.csv");
  ASSERT_GT(a.size(), 3u);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0], b[0]);
  for (std::size_t i = 1; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size()) << i;
    for (std::size_t j = 0; j < a[i].size(); ++j) {
      char* end_a = nullptr;
      char* end_b = nullptr;
      const double x = std::strtod(a[i][j].c_str(), &end_a);
      const double y = std::strtod(b[i][j].c_str(), &end_b);
      if (*end_a == '\0' && *end_b == '\0' && !a[i][j].empty()) EXPECT_NEAR(x, y, 2e-3) << "row " << i << " column " << a[0][j];
      else EXPECT_EQ(a[i][j], b[i][j]) << "row " << i;
    }
  }

  // Without planning: a plan folder whose trajectory was replaced is exported as it stands.
  std::ofstream(plan / "trajectory.csv") << "t,x,y,z,yaw_deg,pitch_deg,roll_deg\n0,40,40,60,0,0,0\n10,60,40,60,0,0,0\n";
  ASSERT_EQ(cli("export " + course_.string() + " --from " + plan.string() + " --format csv --out " + (dir_ / "edited.csv").string()).exit_code, 0);
  EXPECT_LT(csv_rows(dir_ / "edited.csv").size(), a.size());
}

TEST_F(CliExportFrom, RefusesAFolderMadeFromAnotherCourseNamingTheFile) {
  const fs::path plan = dir_ / "plan";
  ASSERT_EQ(cli("plan " + course_.string() + " --out " + plan.string()).exit_code, 0);
  auto course = nlohmann::json::parse(read_text(course_));
  course["gates"][1]["position"][2] = 100;
  const fs::path moved = dir_ / "moved.course.json";
  std::ofstream(moved) << course.dump(2);
  const fs::path out = dir_ / "m.kml";
  const auto r = cli("export " + moved.string() + " --from " + plan.string() + " --format kml --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find((plan / "report.json").string() + ": the plan was made from another course"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));

  // Reformatting the same course is the same course.
  const fs::path same = dir_ / "same.course.json";
  std::ofstream(same) << nlohmann::json::parse(read_text(course_)).dump();
  EXPECT_EQ(cli("export " + same.string() + " --from " + plan.string() + " --format kml --out " + out.string()).exit_code, 0);
}

TEST_F(CliExportFrom, AFolderThatIsNotAPlanIsBadInputNamingTheFile) {
  const auto missing = cli("export " + course_.string() + " --from " + (dir_ / "nothing").string() + " --format csv --out " + (dir_ / "x.csv").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find((dir_ / "nothing" / "report.json").string()), std::string::npos) << missing.output;

  const fs::path plan = dir_ / "plan";
  ASSERT_EQ(cli("plan " + course_.string() + " --out " + plan.string()).exit_code, 0);
  std::ofstream(plan / "trajectory.csv") << "t,x,y,z,yaw_deg,pitch_deg,roll_deg\n0,40,forty,60,0,0,0\n";
  const auto bad = cli("export " + course_.string() + " --from " + plan.string() + " --format csv --out " + (dir_ / "x.csv").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find((plan / "trajectory.csv").string() + ": line 2: "), std::string::npos) << bad.output;

  const auto options = cli("export " + course_.string() + " --from " + plan.string() + " --region 11 --format csv --out " + (dir_ / "x.csv").string());
  EXPECT_EQ(options.exit_code, 2) << "planner options do not apply to a plan already made";
}

}  // namespace
