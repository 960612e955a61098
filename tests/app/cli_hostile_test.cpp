// Hostile and careless input (issue 14): every file here is generated at test time (sparse files, FIFOs,
// deep nesting), and each case asserts the exit status, the field the message names, that the run ends
// well inside its time limit, and that no output file exists afterwards (stale outputs from an earlier
// run are planted first: a failed run must remove them).

#include "../scene/course_error_cases.hpp"
#include "../support/run_command.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/course_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using J = nlohmann::ordered_json;

constexpr double kTimeLimitS = 20.0;  // given to plan and export; refusals must come far sooner
const std::string kBudget = " --time-limit 20";
// What issue 14 asks of a glTF export of 10,000 gates (2 s), plus reading the course and its plan, with
// room for a sanitizer build: the bound `slalom export --time-limit` enforces (its watchdog ends the
// run at the limit, exit 1).
const std::string kGltfTimeLimit = "4";

struct Timed {
  slalom::test::RunResult result;
  double seconds;
};

// The CLI under `timeout`, so that a regression to hanging fails the test instead of stalling it.
Timed run_cli(const std::string& args) {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = slalom::test::run_command("timeout -s KILL 60 " + std::string(SLALOM_CLI) + " " + args);
  return {std::move(r), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

// A valid course with no mesh obstacle: every case below breaks one thing.
J base_course() {
  J j = slalom::test::valid_course_json();
  j["obstacles"].erase(2);
  return j;
}

class CliHostile : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("cli_hostile-" + std::to_string(::getpid()) + "-" + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path course(const J& j, const std::string& name = "c.course.json") const { return write(name, j.dump(1)); }

  // What an earlier run of `command` left: a failed run must remove it.
  void plant_stale_outputs(const std::string& command) const {
    remove_outputs();
    fs::create_directories(dir_ / "out");
    if (command.starts_with("plan"))
      for (const char* f : {"report.json", "trajectory.csv", "global_path.csv"}) write(std::string("out/") + f, "stale\n");
    if (command.starts_with("export")) write("mission.csv", "stale\n");
  }
  void remove_outputs() const {
    for (const char* f : {"out/report.json", "out/trajectory.csv", "out/global_path.csv", "mission.csv"}) fs::remove(dir_ / f);
  }
  void expect_no_outputs(const std::string& what) const {
    for (const char* f : {"out/report.json", "out/trajectory.csv", "out/global_path.csv", "mission.csv"})
      EXPECT_FALSE(fs::exists(dir_ / f)) << what << ": " << f << " left behind";
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_FALSE(e.path().filename().string().starts_with(".")) << what << ": temporary " << e.path() << " left behind";
  }

  // validate, plan and export of `path` each exit `code` naming `field` with `fragment`, in time, with
  // nothing written.
  void expect_refused(const std::string& path, const std::string& field, const std::string& fragment, int code = 2,
                      const std::string& name_in_message = "") const {
    const std::string source = name_in_message.empty() ? path : name_in_message;
    const std::vector<std::string> commands{
        "validate " + path,
        "plan " + path + " --out " + (dir_ / "out").string() + kBudget,
        "export " + path + " --format csv --out " + (dir_ / "mission.csv").string() + kBudget,
    };
    for (const std::string& command : commands) {
      plant_stale_outputs(command);
      const Timed t = run_cli(command);
      EXPECT_EQ(t.result.exit_code, code) << command << "\n" << t.result.output;
      // A field ending in '[' is a prefix ("payload[" for any element).
      const std::string named = source + ": " + field + (field.empty() || field.ends_with('[') ? "" : ": ");
      EXPECT_NE(t.result.output.find(named), std::string::npos) << command << ": expected '" << named << "'\n" << t.result.output;
      EXPECT_NE(t.result.output.find(fragment), std::string::npos) << command << ": expected '" << fragment << "'\n" << t.result.output;
      EXPECT_EQ(t.result.output.find("internal error"), std::string::npos) << command << "\n" << t.result.output;
      // A guard against a hang, not a benchmark: within the budget's 20 s (the sanitizer build of the
      // refusal of 100,000 obstacles took 7.8-8.5 s beside two other test processes on 2 cores).
      EXPECT_LT(t.seconds, 20.0) << command;
      expect_no_outputs(command);
    }
  }

  // Each case an edit of base_course(), refused as expect_refused() says.
  void expect_each_refused(const std::vector<slalom::test::CourseErrorCase>& cases) const {
    for (const auto& c : cases) {
      SCOPED_TRACE(c.name);
      J j = base_course();
      c.edit(j);
      expect_refused(course(j).string(), c.field, c.message);
    }
  }

  fs::path dir_;
};

// A cube of side 2 around the origin, as OBJ.
const char* const kCubeObj =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

// --- the table of issue 14, row by row -----------------------------------------------------------------

TEST_F(CliHostile, DeeplyNestedArraysAreRefusedBeforeTheParserRecurses) {
  for (const int depth : {300, 100'000}) {
    std::string text = base_course().dump();
    text.pop_back();  // the closing brace: a deep field, then more keys after it
    text += ", \"junk\": " + std::string(depth, '[') + std::string(depth, ']') + ", \"more\": 1}";
    expect_refused(write("deep.course.json", text).string(), "junk", "nested deeper than 256 levels");
  }
}

TEST_F(CliHostile, AFifoAsTheCourseIsRefusedNotWaitedOn) {
  const fs::path fifo = dir_ / "fifo.course.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(fifo.string(), "", "not a regular file (a FIFO)");
}

TEST_F(CliHostile, DevicesDirectoriesAndHugeFilesAsTheCourseAreRefusedBeforeReading) {
  expect_refused("/dev/zero", "", "not a regular file (a character device)");
  expect_refused(dir_.string(), "", "not a regular file (a directory)");
  const fs::path huge = dir_ / "huge.course.json";
  std::ofstream(huge) << base_course().dump();
  fs::resize_file(huge, std::uintmax_t{4} << 30);  // sparse: no disk used
  expect_refused(huge.string(), "", "too large: 4294967296 bytes, more than the limit of 64 MiB");
  // The limit can be raised; then the 4 GiB of zeros after the JSON is a syntax error, found without
  // holding the file more than once.
}

TEST_F(CliHostile, AHugeOctomapIsRefusedBeforeReading) {
  const fs::path map = dir_ / "huge.bt";
  std::ofstream(map) << "# Octomap OcTree binary file\n";
  fs::resize_file(map, std::uintmax_t{4} << 30);
  J j = base_course();
  j["octomap"] = {{"file", "huge.bt"}};
  expect_refused(course(j).string(), "octomap.file", "too large: 4294967296 bytes, more than the limit of 2048 MiB");
}

TEST_F(CliHostile, ALargeUnknownFieldCostsSecondsNotGigabytes) {
  // 2.5 million numbers (5 MB) in an unknown field: read, warned about, and the course is fine.
  std::string text = base_course().dump();
  text.pop_back();
  text += ", \"payload\": [0";
  for (int i = 0; i < 2'500'000; ++i) text += ",0";
  text += "]}";
  const fs::path path = write("big.course.json", text);
  const Timed t = run_cli("validate " + path.string());
  EXPECT_EQ(t.result.exit_code, 0) << t.result.output;
  EXPECT_NE(t.result.output.find("payload: warning: unknown field"), std::string::npos) << t.result.output;
  EXPECT_LT(t.seconds, 10.0);
  // Past the value limit the file is refused, naming where.
  std::string many = base_course().dump();
  many.pop_back();
  many += ", \"payload\": [0";
  for (int i = 0; i < 4'100'000; ++i) many += ",0";
  many += "]}";
  expect_refused(write("many.course.json", many).string(), "payload[", "more than 4000000 values");
}

TEST_F(CliHostile, NumbersThePlannerCannotAffordAreRefusedByValidateToo) {
  const std::vector<slalom::test::CourseErrorCase> cases{
      {"tiny gate", [](J& j) { j["gates"][0]["radius"] = 1e-300; }, "gates[0].radius", "at least 0.1"},
      {"sensor range", [](J& j) { j["aircraft"] = {{"sensor_range", 1e9}}; }, "aircraft.sensor_range", "at most 1e+06"},
      {"sensor range past the world", [](J& j) { j["aircraft"] = {{"sensor_range", 5000}}; }, "aircraft.sensor_range",
       "more than the world's diagonal"},
      {"huge turn radius", [](J& j) { j["aircraft"] = {{"min_turn_radius", 1e6}}; }, "aircraft.min_turn_radius",
       "more than half the world's width"},
      {"tiny turn radius", [](J& j) { j["aircraft"] = {{"min_turn_radius", 1e-6}}; }, "aircraft.min_turn_radius",
       "the planner's lattice would be"},
      {"flat climb", [](J& j) { j["aircraft"] = {{"max_climb_deg", 0.001}}; }, "aircraft.max_climb_deg", "between 1 and 89"},
      {"world max 1e308", [](J& j) { j["world"]["max"][0] = 1e308; }, "world.max[0]", "at most 1e+06"},
      {"world min -1e10", [](J& j) { j["world"]["min"][2] = -1e10; }, "world.min[2]", "at least -1e+06"},
      // The sparse map holds any world; the lattice over it is what runs out.
      {"world 100 km", [](J& j) { j["world"]["max"] = {100000, 100000, 300}; }, "aircraft.min_turn_radius", "the planner's lattice would be"},
      {"world 1000 km tall", [](J& j) { j["world"]["max"] = {660, 660, 1000000}; }, "aircraft.max_climb_deg", "the planner's lattice would be"},
      {"unknown box covering the world",
       [](J& j) { j["obstacles"].push_back({{"type", "box"}, {"min", {-1, -1, -1}}, {"max", {700, 700, 400}}, {"known", false}}); },
       "obstacles[2]", "the unknown obstacles together may cover at most"},
      {"sphere of radius 1e308",
       [](J& j) { j["obstacles"].push_back({{"type", "sphere"}, {"center", {500, 500, 200}}, {"radius", 1e308}, {"known", false}}); },
       "obstacles[2].radius", "at most 1e+06"},
      {"huge sphere", [](J& j) { j["obstacles"].push_back({{"type", "sphere"}, {"center", {600, 600, 250}}, {"radius", 1e5}, {"known", false}}); },
       "obstacles[2]", "the unknown obstacles together may cover at most"},
  };
  expect_each_refused(cases);
}

TEST_F(CliHostile, TooManyObstaclesOrGatesAreRefused) {
  J j = base_course();
  for (int i = 0; i < 99'994; ++i)
    j["obstacles"].push_back({{"type", "box"}, {"min", {600.0, 600.0, 1.0 + i * 0.002}}, {"max", {600.001, 600.001, 1.001 + i * 0.002}}});
  expect_refused(course(j).string(), "obstacles", "99996 obstacles, more than the 10000");
  J g = base_course();
  for (int i = 0; i < 10'001; ++i) g["gates"].push_back({{"id", "X" + std::to_string(i)}, {"position", {300, 300, 100}}});
  expect_refused(course(g).string(), "gates", "10003 gates, more than the 10000");
}

// The most gates a course may have, exported as glTF well inside the time limit (issue 14: the assimp
// writer took 28-39 s for this). The flight is a plan directory written here (a path through every gate
// in turn, as `slalom plan --out` records it), so that the limit bounds reading and exporting, not
// flying: the file a viewer reads, with a node per gate.
TEST_F(CliHostile, TenThousandGatesExportAsGltfWithinTheTimeLimit) {
  J j = base_course();
  j["world"]["max"] = {4040, 4040, 300};
  j["gates"] = J::array();
  for (int i = 0; i < 10'000; ++i)
    j["gates"].push_back({{"id", "G" + std::to_string(i)}, {"position", {40.0 + (i % 100) * 40.0, 40.0 + (i / 100) * 40.0, 150}}});
  const fs::path path = course(j);
  const auto loaded = slalom::scene::load_course(path);
  ASSERT_TRUE(loaded.course) << loaded.message();
  fs::create_directories(dir_ / "plan");
  std::ofstream(dir_ / "plan/report.json") << J{{"course_hash", slalom::scene::course_hash(*loaded.course)}, {"status", "ok"}}.dump();
  std::ofstream csv(dir_ / "plan/trajectory.csv");
  csv << "t,x,y,z,yaw_deg,pitch_deg,roll_deg\n";
  Eigen::Vector3d at = loaded.course->start.position;
  double t = 0;
  for (const auto& g : loaded.course->gates) {
    const Eigen::Vector3d step = g.position - at;
    const int samples = std::max(1, static_cast<int>(step.norm() / 10.0));
    for (int k = 0; k < samples; ++k, t += 0.5) {
      const Eigen::Vector3d p = at + step * (static_cast<double>(k) / samples);
      csv << t << ',' << p.x() << ',' << p.y() << ',' << p.z() << ",0,0,0\n";
    }
    at = g.position;
  }
  csv.close();

  const fs::path glb = dir_ / "mission.glb";
  const Timed t_run = run_cli("export " + path.string() + " --from " + (dir_ / "plan").string() + " --format gltf --out " +
                              glb.string() + " --time-limit " + kGltfTimeLimit);
  ASSERT_EQ(t_run.result.exit_code, 0) << t_run.result.output;
  const auto v = slalom::test::run_command("node " + std::string(SLALOM_SOURCE_DIR) + "/tests/tools/node/validate-gltf.mjs " + glb.string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("errors 0,"), std::string::npos) << v.output;
  // The JSON chunk (glTF 2.0 binary container: a 12-byte header, then its length and type) names every gate.
  std::ifstream in(glb, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 20u);
  std::uint32_t length = 0;
  for (int i = 3; i >= 0; --i) length = (length << 8) | static_cast<unsigned char>(bytes[12 + static_cast<std::size_t>(i)]);
  const J doc = J::parse(bytes.substr(20, length));
  std::size_t gate_nodes = 0;
  for (const auto& n : doc["nodes"]) gate_nodes += n["name"].get<std::string>().starts_with("G") && n.contains("mesh");
  EXPECT_EQ(gate_nodes, 10'000u);
}

TEST_F(CliHostile, AnOverflowingNumberNamesLineAndField) {
  std::string text = base_course().dump(2);
  text.replace(text.find("\"name\": \"base\""), 14, "\"aircraft\": {\"speed\": 1e400}");
  const std::string path = write("overflow.course.json", text).string();
  expect_refused(path, "aircraft.speed", "line 4, column");
  expect_refused(path, "aircraft.speed", "1e400 is too large for a number");
  std::string digits = base_course().dump();
  digits.replace(digits.find("\"radius\":8"), 10, "\"radius\":" + std::string(400, '9'));
  expect_refused(write("digits.course.json", digits).string(), "gates[0].radius", "too large for a number");
}

TEST_F(CliHostile, AMeshOrMapThatIsNotARegularFileSaysSo) {
  const fs::path fifo = dir_ / "fifo.obj";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(dir_ / "folder.obj");
  write("garbage.obj", std::string("\x01\x02\x03 not a mesh"));
  write("noread.obj", kCubeObj);
  fs::permissions(dir_ / "noread.obj", fs::perms::none);
  struct Target {
    std::string file, fragment;
  };
  std::vector<Target> targets{{"fifo.obj", "not a regular file (a FIFO)"},
                              {"folder.obj", "not a regular file (a directory)"},
                              {"/dev/zero", "not a regular file (a character device)"},
                              {"missing.obj", "file not found"},
                              {"../../../../../../nonexistent/x.obj", "file not found"},
                              {"garbage.obj", "malformed"}};
  if (::geteuid() != 0) targets.push_back({"noread.obj", "unreadable"});
  for (const Target& t : targets) {
    SCOPED_TRACE(t.file);
    J j = base_course();
    j["obstacles"].push_back({{"type", "mesh"}, {"file", t.file}, {"translate", {600, 600, 100}}});
    expect_refused(course(j).string(), "obstacles[2].file", t.fragment);
  }
  for (const Target& t : std::vector<Target>{{"fifo.obj", "not a regular file (a FIFO)"},
                                             {"folder.obj", "not a regular file (a directory)"},
                                             {"/dev/zero", "not a regular file (a character device)"},
                                             {"missing.bt", "file not found"},
                                             {"garbage.obj", "malformed: not an OctoMap binary (.bt) file"}}) {
    SCOPED_TRACE(t.file);
    J j = base_course();
    j["octomap"] = {{"file", t.file}};
    const Timed r = run_cli("plan " + course(j).string() + " --out " + (dir_ / "out").string() + kBudget);
    EXPECT_EQ(r.result.exit_code, 2) << r.result.output;
    EXPECT_NE(r.result.output.find("octomap.file: map '"), std::string::npos) << r.result.output;
    EXPECT_NE(r.result.output.find(t.fragment), std::string::npos) << r.result.output;
    EXPECT_EQ(r.result.output.find("\nERROR:"), std::string::npos) << r.result.output;
    EXPECT_NE(r.result.output.rfind("ERROR:", 0), 0u) << r.result.output;
  }
}

TEST_F(CliHostile, AMeshScaledPastTheWorldIsRefusedNamingTheScale) {
  write("cube.obj", kCubeObj);
  J j = base_course();
  j["obstacles"].push_back({{"type", "mesh"}, {"file", "cube.obj"}, {"translate", {600, 600, 100}}, {"scale", 1e6}});
  expect_refused(course(j).string(), "obstacles[2].scale", "the placed mesh is 2e+06 m along x");
}

TEST_F(CliHostile, ControlCharactersInNamesAreRefused) {
  J j = base_course();
  j["name"] = std::string("a\0b", 3);
  expect_refused(course(j).string(), "name", "contains the control character U+0000");
  J g = base_course();
  g["gates"][1]["id"] = "G\n2";
  expect_refused(course(g).string(), "gates[1].id", "contains the control character U+000A");
}

// --- the classes that behaved before: kept so ------------------------------------------------------------

TEST_F(CliHostile, SyntaxClassesNameTheLine) {
  const std::string valid = base_course().dump(2);
  struct Text {
    std::string name, text, fragment;
  };
  const std::vector<Text> texts{
      {"NaN", std::string(valid).replace(valid.find("\"radius\": 8"), 11, "\"radius\": NaN"), "JSON syntax error"},
      {"Infinity", std::string(valid).replace(valid.find("\"radius\": 8"), 11, "\"radius\": Infinity"), "JSON syntax error"},
      {"comment", "// a course\n" + valid, "line 1, column"},
      {"truncated", valid.substr(0, valid.size() / 2), "JSON syntax error"},
      {"invalid UTF-8", std::string(valid).replace(valid.find("base"), 4, "b\xff\xfe"), "JSON syntax error"},
      {"empty", "", "JSON syntax error"},
  };
  for (const Text& t : texts) {
    SCOPED_TRACE(t.name);
    expect_refused(write("s.course.json", t.text).string(), "", t.fragment);
  }
}

TEST_F(CliHostile, ValueClassesNameTheField) {
  const std::vector<slalom::test::CourseErrorCase> cases{
      {"world min > max", [](J& j) { j["world"]["min"][0] = 700; }, "world.max", "greater than min x"},
      {"box min > max", [](J& j) { j["obstacles"][0]["min"][2] = 130; }, "obstacles[0].max", "greater than min z"},
      {"wrong type", [](J& j) { j["gates"][1]["radius"] = "big"; }, "gates[1].radius", "expected a number, got a string"},
      {"wrong type array", [](J& j) { j["start"] = J::array(); }, "start", "expected an object"},
      {"duplicate ids", [](J& j) { j["gates"][1]["id"] = "G1"; }, "gates[1].id", "already the id of gates[0]"},
      {"missing file field", [](J& j) { j["obstacles"].push_back({{"type", "mesh"}}); }, "obstacles[2].file", "missing"},
      {"very long id", [](J& j) { j["gates"][1]["id"] = std::string(5000, 'x'); }, "gates[1].id", "more than 1024"},
  };
  expect_each_refused(cases);
}

TEST_F(CliHostile, ABomAndUnicodeAreReadAsText) {
  J j = base_course();
  j["name"] = "Ünïcödé ☃ course";
  const fs::path path = write("bom.course.json", "\xEF\xBB\xBF" + j.dump(2));
  const Timed t = run_cli("validate " + path.string());
  EXPECT_EQ(t.result.exit_code, 0) << t.result.output;
}

// --- exports that quote --------------------------------------------------------------------------------

TEST_F(CliHostile, CsvAndKmlQuoteWhatTheNamesHold) {
  J j = base_course();
  j["name"] = "<b>&'\"course\"'";
  j["gates"][0]["id"] = "G,1 \"north\"";
  const fs::path path = course(j);
  const Timed csv = run_cli("export " + path.string() + " --format csv --out " + (dir_ / "m.csv").string() + kBudget);
  ASSERT_LE(csv.result.exit_code, 1) << csv.result.output;  // written; 1 when not every gate was flown
  std::ifstream in(dir_ / "m.csv");
  std::string line;
  bool found = false;
  while (std::getline(in, line)) {
    if (line.find("north") == std::string::npos) continue;
    found = true;
    EXPECT_NE(line.find(",\"G,1 \"\"north\"\"\","), std::string::npos) << line;
    // Outside the quoted field every row has the header's 8 separators.
    std::size_t commas = 0;
    bool quoted = false;
    for (const char ch : line) {
      if (ch == '"') quoted = !quoted;
      else if (ch == ',' && !quoted) ++commas;
    }
    EXPECT_EQ(commas, 8u) << line;
  }
  EXPECT_TRUE(found);
  const Timed kml = run_cli("export " + path.string() + " --format kml --out " + (dir_ / "m.kml").string() + kBudget);
  ASSERT_LE(kml.result.exit_code, 1) << kml.result.output;
  std::ifstream k(dir_ / "m.kml");
  const std::string text((std::istreambuf_iterator<char>(k)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<name>&lt;b&gt;&amp;&apos;&quot;course&quot;&apos;</name>"), std::string::npos) << text.substr(0, 300);
  EXPECT_NE(text.find("<name>G,1 &quot;north&quot;</name>"), std::string::npos);
}

// --- the budget -----------------------------------------------------------------------------------------

TEST_F(CliHostile, ATimeLimitStopsTheRunNamingThePhase) {
  const std::string course_path = std::string(SLALOM_SOURCE_DIR) + "/assets/courses/default.course.json";
  plant_stale_outputs("plan");
  // Flown by the F-16 (over a second of CPU): the point-mass model now plans and flies it in about 0.3 s.
  const Timed t = run_cli("plan " + course_path + " --out " + (dir_ / "out").string() + " --aircraft-model f16 --time-limit 0.3");
  EXPECT_EQ(t.result.exit_code, 1) << t.result.output;
  EXPECT_NE(t.result.output.find("time limit of 0.3 s ran out while "), std::string::npos) << t.result.output;
  EXPECT_LT(t.seconds, 0.3 + 1.0 + 2.0);
  expect_no_outputs("time limit");
}

TEST_F(CliHostile, AMemoryLimitStopsTheRunNamingThePhase) {
#if defined(SLALOM_SANITIZED)
  GTEST_SKIP() << "no address-space limit under AddressSanitizer";
#endif
  // A known box 1.9 km wide, away from the gates: within what the map may use, far more than 300 MB of blocks.
  J j = base_course();
  j["world"]["max"] = {3000, 3000, 320};
  j["obstacles"].push_back({{"type", "box"}, {"min", {1000, 1000, 0}}, {"max", {2900, 2900, 40}}, {"known", true}});
  const fs::path path = course(j);
  plant_stale_outputs("plan");
  const Timed t = run_cli("plan " + path.string() + " --out " + (dir_ / "out").string() + " --memory-limit 300" + kBudget);
  EXPECT_EQ(t.result.exit_code, 1) << t.result.output;
  EXPECT_NE(t.result.output.find("out of memory while building the map"), std::string::npos) << t.result.output;
  EXPECT_LT(t.seconds, kTimeLimitS);
  expect_no_outputs("memory limit");
}

TEST_F(CliHostile, RenderStopsAtItsBudgetNamingThePhase) {
  if (run_cli("--help").result.output.find("  render") == std::string::npos) GTEST_SKIP() << "built without ui/";
  const fs::path png = dir_ / "view.png";
  const auto render = [&](const std::string& course_path, const std::string& budget) {
    write("view.png", "stale\n");
    return run_cli("render " + course_path + " --out " + png.string() + " --size 160x100 " + budget);
  };
  const std::string course_path = std::string(SLALOM_SOURCE_DIR) + "/assets/courses/default.course.json";
  const Timed slow = render(course_path, "--aircraft-model f16 --time-limit 0.3");  // as in ATimeLimitStops...
  EXPECT_EQ(slow.result.exit_code, 1) << slow.result.output;
  EXPECT_NE(slow.result.output.find("slalom render: "), std::string::npos) << slow.result.output;
  EXPECT_NE(slow.result.output.find("time limit of 0.3 s ran out while "), std::string::npos) << slow.result.output;
  EXPECT_LT(slow.seconds, 0.3 + 1.0 + 2.0);
  EXPECT_FALSE(fs::exists(png)) << "the earlier PNG is removed";
  expect_no_outputs("render time limit");
#if !defined(SLALOM_SANITIZED)
  J j = base_course();  // as in AMemoryLimitStopsTheRunNamingThePhase
  j["world"]["max"] = {3000, 3000, 320};
  j["obstacles"].push_back({{"type", "box"}, {"min", {1000, 1000, 0}}, {"max", {2900, 2900, 40}}, {"known", true}});
  const Timed big = render(course(j).string(), "--memory-limit 300" + kBudget);
  EXPECT_EQ(big.result.exit_code, 1) << big.result.output;
  EXPECT_NE(big.result.output.find("slalom render: out of memory while building the map"), std::string::npos) << big.result.output;
  EXPECT_FALSE(fs::exists(png));
  expect_no_outputs("render memory limit");
#endif
  const Timed fine = render(course_path, kBudget + " --memory-limit 8192");
  EXPECT_EQ(fine.result.exit_code, 0) << fine.result.output;
  EXPECT_TRUE(fs::exists(png)) << "the budget flags do not stop a render that fits";
  EXPECT_EQ(run_cli("render " + course_path + " --out " + png.string() + " --time-limit 0").result.exit_code, 2);
}

TEST_F(CliHostile, BadBudgetsAreUsageErrors) {
  for (const char* option : {"--time-limit 0", "--time-limit -1", "--memory-limit 10", "--memory-limit x", "--max-course-mb 0"}) {
    const Timed t = run_cli("plan x.course.json --out " + (dir_ / "out").string() + " " + option);
    EXPECT_EQ(t.result.exit_code, 2) << option << "\n" << t.result.output;
  }
}

}  // namespace
