#include "export_test_support.hpp"

#include "slalom/scene/geo.hpp"
#include "slalom/scene/mission_export.hpp"

#include "../support/run_command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace slalom::scene {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;
using nlohmann::json;

Course course_with_home() {
  Course c;
  c.name = "export <test> & co";
  c.world = {{0, 0, 0}, {600, 600, 200}};
  c.start = {{40, 200, 40}, 0, 0};
  c.home = GeoHome{47.3769, 8.5417, 408.0};
  c.obstacles = {{BoxShape{{100, 250, 0}, {140, 300, 80}}, true}, {SphereShape{{300, 150, 60}, 12}, false},
                 {MeshShape{"tower.obj", {0, 0, 0}, {0, 0, 0}, 1}, true}};
  return c;
}

struct Mission {
  Course course;
  std::vector<planning::AircraftState> flown;
};

Mission mission() {
  test::SyntheticFlight f({40, 200, 40}, 0.0);
  f.straight(200).arc(std::numbers::pi, 30).straight(150, 0.15);
  Mission m{course_with_home(), f.samples()};
  m.course.gates = {{"A", m.flown[150].position, 0, 0, 8}, {"B", m.flown[400].position, 180, 8.6, 6}};
  return m;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

TEST(ExportQgcPlan, StructureAndCoordinates) {
  const Mission m = mission();
  const json plan = json::parse(mission_text(m.course, m.flown, ExportFormat::qgc_plan));
  EXPECT_EQ(plan["fileType"], "Plan");
  EXPECT_EQ(plan["version"], 1);
  const json& mission = plan["mission"];
  EXPECT_EQ(mission["version"], 2);
  EXPECT_EQ(mission["vehicleType"], 1);
  EXPECT_EQ(mission["plannedHomePosition"], json::array({47.3769, 8.5417, 408.0}));
  const auto waypoints = mission_waypoints(m.course, m.flown);
  ASSERT_EQ(mission["items"].size(), waypoints.size());
  const FlatEarth earth(*m.course.home);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const json& item = mission["items"][i];
    EXPECT_EQ(item["type"], "SimpleItem");
    EXPECT_EQ(item["command"], 16);
    EXPECT_EQ(item["frame"], 3);
    EXPECT_EQ(item["doJumpId"], i + 1);
    ASSERT_EQ(item["params"].size(), 7u);
    const GeoPoint g = earth.to_geo(waypoints[i].position);
    EXPECT_DOUBLE_EQ(item["params"][4].get<double>(), g.lat);
    EXPECT_DOUBLE_EQ(item["params"][5].get<double>(), g.lon);
    EXPECT_DOUBLE_EQ(item["params"][6].get<double>(), waypoints[i].position.z()) << "relative to home";
    EXPECT_DOUBLE_EQ(item["params"][1].get<double>(), waypoints[i].acceptance_radius);
  }
  EXPECT_EQ(mission["items"][0]["params"][4].get<double>(), earth.to_geo(m.flown.front().position).lat);
}

TEST(ExportQgcPlan, DefaultHomeWithoutCourseHome) {
  Mission m = mission();
  m.course.home.reset();
  const json plan = json::parse(mission_text(m.course, m.flown, ExportFormat::qgc_plan));
  EXPECT_EQ(plan["mission"]["plannedHomePosition"], json::array({kDefaultHome.lat, kDefaultHome.lon, kDefaultHome.alt}));
}

TEST(ExportWpl, TabSeparatedRowsWithHomeFirst) {
  const Mission m = mission();
  const auto lines = split(mission_text(m.course, m.flown, ExportFormat::wpl), '\n');
  const auto waypoints = mission_waypoints(m.course, m.flown);
  ASSERT_EQ(lines.size(), waypoints.size() + 2);
  EXPECT_EQ(lines[0], "QGC WPL 110");
  EXPECT_EQ(lines[1], "0\t1\t0\t16\t0\t0\t0\t0\t47.3769\t8.5417\t408\t1");
  const FlatEarth earth(*m.course.home);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const auto cols = split(lines[i + 2], '\t');
    ASSERT_EQ(cols.size(), 12u) << lines[i + 2];
    EXPECT_EQ(cols[0], std::to_string(i + 1));
    EXPECT_EQ(cols[1], "0");
    EXPECT_EQ(cols[2], "3");
    EXPECT_EQ(cols[3], "16");
    const GeoPoint g = earth.to_geo(waypoints[i].position);
    EXPECT_EQ(std::stod(cols[8]), g.lat);
    EXPECT_EQ(std::stod(cols[9]), g.lon);
    EXPECT_EQ(std::stod(cols[10]), waypoints[i].position.z());
    EXPECT_EQ(cols[11], "1");
  }
}

TEST(ExportCsv, OneRowPerWaypoint) {
  const Mission m = mission();
  const auto lines = split(mission_text(m.course, m.flown, ExportFormat::csv), '\n');
  const auto waypoints = mission_waypoints(m.course, m.flown);
  ASSERT_EQ(lines.size(), waypoints.size() + 1);
  EXPECT_EQ(lines[0], "i,kind,name,x,y,z,lat,lon,alt");
  EXPECT_EQ(split(lines[1], ',')[1], "start");
  int gates = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto cols = split(lines[i], ',');
    ASSERT_EQ(cols.size(), 9u);
    gates += cols[1] == "gate";
    EXPECT_DOUBLE_EQ(std::stod(cols[8]), 408.0 + std::stod(cols[5])) << "absolute altitude";
  }
  EXPECT_EQ(gates, 2);
}

// Standard third-party readers run through node (tests/tools/node); skipped only when node is absent.
slalom::test::RunResult run_node(const std::string& script, const fs::path& file) {
  return slalom::test::run_command("node " + std::string(SLALOM_SOURCE_DIR) + "/tests/tools/node/" + script + " '" + file.string() + "'");
}

class NodeReaders : public testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v node >/dev/null 2>&1") != 0) GTEST_SKIP() << "node is not installed";
    ASSERT_TRUE(fs::exists(fs::path(SLALOM_SOURCE_DIR) / "tests/tools/node/node_modules"))
        << "run scripts/deps.sh (npm ci in tests/tools/node)";
    dir_ = fs::path(testing::TempDir()) / ("export-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  fs::path dir_;
};

TEST_F(NodeReaders, KmlReadsAsLineStringAndGatePoints) {
  const Mission m = mission();
  const fs::path file = dir_ / "mission.kml";
  export_mission(m.course, m.flown, ExportFormat::kml, file);
  const slalom::test::RunResult r = run_node("parse-kml.mjs", file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json geo = json::parse(r.output);
  ASSERT_EQ(geo["type"], "FeatureCollection");
  const json& features = geo["features"];
  ASSERT_EQ(features.size(), 1 + 1 + m.course.gates.size());  // path, start, gates
  const json& path = features[0];
  EXPECT_EQ(path["geometry"]["type"], "LineString");
  const json& coords = path["geometry"]["coordinates"];
  ASSERT_EQ(coords.size(), m.flown.size());
  const FlatEarth earth(*m.course.home);
  for (std::size_t i = 0; i < m.flown.size(); i += 37) {
    const GeoPoint g = earth.to_geo(m.flown[i].position);
    EXPECT_DOUBLE_EQ(coords[i][0].get<double>(), g.lon);
    EXPECT_DOUBLE_EQ(coords[i][1].get<double>(), g.lat);
    EXPECT_DOUBLE_EQ(coords[i][2].get<double>(), 408.0 + m.flown[i].position.z()) << "absolute altitude";
  }
  EXPECT_EQ(features[1]["properties"]["name"], "start");
  EXPECT_EQ(features[2]["properties"]["name"], "A");
  EXPECT_EQ(features[3]["properties"]["name"], "B");
  EXPECT_EQ(features[3]["geometry"]["type"], "Point");
}

TEST_F(NodeReaders, KmlReaderRejectsBrokenXml) {
  const fs::path file = dir_ / "broken.kml";
  std::ofstream(file) << "<kml><Document>";
  EXPECT_NE(run_node("parse-kml.mjs", file).exit_code, 0) << "the check can fail";
}

TEST_F(NodeReaders, GltfPassesTheKhronosValidator) {
  const Mission m = mission();
  for (const char* name : {"mission.gltf", "mission.glb"}) {
    const fs::path file = dir_ / name;
    export_mission(m.course, m.flown, ExportFormat::gltf, file);
    const slalom::test::RunResult r = run_node("validate-gltf.mjs", file);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("errors 0,"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(fs::exists(dir_ / "mission.bin")) << "the .gltf's buffer sits beside it";
  const json gltf = json::parse(std::ifstream(dir_ / "mission.gltf"));
  // Ground, known box, unknown sphere (the mesh obstacle is not exported), a hoop for each of the two
  // gate radii, start, flown path.
  EXPECT_EQ(gltf["meshes"].size(), 7u);
}

TEST_F(NodeReaders, GltfValidatorCatchesABrokenFile) {
  const fs::path file = dir_ / "broken.gltf";
  std::ofstream(file) << R"({"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 7}}]}]})";
  EXPECT_NE(run_node("validate-gltf.mjs", file).exit_code, 0) << "the check can fail";
}

TEST(ExportMission, UnwritablePathNamesTheFile) {
  const Mission m = mission();
  for (const auto format : {ExportFormat::kml, ExportFormat::gltf}) {
    try {
      export_mission(m.course, m.flown, format, "/nonexistent/dir/out.file");
      FAIL() << "expected MissionExportError";
    } catch (const MissionExportError& e) {
      EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/out.file"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace slalom::scene
