// The glTF export read back as a viewer would (tests/tools/node's Khronos validator checks the format):
// every node's transform applied to its mesh, the result checked against the course in ENU, each
// triangle's winding against its normals.
#include "export_test_support.hpp"

#include "slalom/scene/mission_export.hpp"

#include "slalom/planning/moving_obstacle.hpp"

#include "../support/run_command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <unistd.h>

namespace slalom::scene {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;
using nlohmann::json;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint32_t u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes.at(at + static_cast<std::size_t>(i)));
  return v;
}

// A .glb taken apart by the rules of the container (glTF 2.0, section 4.4), independently of the writer.
struct Glb {
  json doc;
  std::string bin;

  explicit Glb(const std::string& file) {
    EXPECT_EQ(file.substr(0, 4), "glTF");
    EXPECT_EQ(u32(file, 4), 2u);
    EXPECT_EQ(u32(file, 8), file.size()) << "the header's length is the file's";
    const std::uint32_t json_length = u32(file, 12);
    EXPECT_EQ(file.substr(16, 4), "JSON");
    EXPECT_EQ(json_length % 4, 0u);
    doc = json::parse(file.substr(20, json_length));
    const std::size_t bin_at = 20 + json_length;
    EXPECT_EQ(file.substr(bin_at + 4, 4), std::string("BIN\0", 4));
    bin = file.substr(bin_at + 8, u32(file, bin_at));
    EXPECT_GE(bin.size(), doc["buffers"][0]["byteLength"].get<std::size_t>());
  }

  // The elements of a float VEC3 or UNSIGNED_INT SCALAR accessor.
  std::vector<Vector3d> vec3s(int accessor) const {
    const json& a = doc["accessors"][accessor];
    EXPECT_EQ(a["componentType"], 5126);
    EXPECT_EQ(a["type"], "VEC3");
    std::vector<Vector3d> out;
    const char* p = bytes(a);
    for (std::size_t i = 0; i < a["count"].get<std::size_t>(); ++i) {
      float f[3];
      std::memcpy(f, p + 12 * i, 12);
      out.emplace_back(f[0], f[1], f[2]);
    }
    return out;
  }
  std::vector<float> scalars(int accessor) const {
    const json& a = doc["accessors"][accessor];
    EXPECT_EQ(a["componentType"], 5126);
    EXPECT_EQ(a["type"], "SCALAR");
    std::vector<float> out(a["count"].get<std::size_t>());
    std::memcpy(out.data(), bytes(a), 4 * out.size());
    return out;
  }
  std::vector<std::uint32_t> indices(int accessor) const {
    const json& a = doc["accessors"][accessor];
    EXPECT_EQ(a["componentType"], 5125);
    std::vector<std::uint32_t> out(a["count"].get<std::size_t>());
    std::memcpy(out.data(), bytes(a), 4 * out.size());
    return out;
  }

  // Each node with a mesh, by name, with the transform from its mesh to ENU (the root's turn to y-up
  // undone).
  std::map<std::string, std::pair<int, Eigen::Affine3d>> placed() const {
    std::map<std::string, std::pair<int, Eigen::Affine3d>> out;
    const Eigen::Affine3d y_up_to_enu(Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX()));
    for (const int root : doc["scenes"][0]["nodes"]) walk(root, y_up_to_enu, out);
    return out;
  }

 private:
  const char* bytes(const json& accessor) const {
    const json& view = doc["bufferViews"][accessor["bufferView"].get<int>()];
    return bin.data() + view.value("byteOffset", std::size_t{0}) + accessor.value("byteOffset", std::size_t{0});
  }
  void walk(int index, const Eigen::Affine3d& parent, std::map<std::string, std::pair<int, Eigen::Affine3d>>& out) const {
    const json& n = doc["nodes"][index];
    Eigen::Affine3d local = Eigen::Affine3d::Identity();
    if (n.contains("translation")) local.translate(Vector3d(n["translation"][0], n["translation"][1], n["translation"][2]));
    if (n.contains("rotation")) local.rotate(Eigen::Quaterniond(n["rotation"][3], n["rotation"][0], n["rotation"][1], n["rotation"][2]));
    if (n.contains("scale")) local.scale(Vector3d(n["scale"][0], n["scale"][1], n["scale"][2]));
    const Eigen::Affine3d world = parent * local;
    if (n.contains("mesh")) out[n["name"].get<std::string>()] = {n["mesh"].get<int>(), world};
    for (const int child : n.value("children", json::array())) walk(child, world, out);
  }
};

Course course() {
  Course c;
  c.name = "glTF test";
  c.world = {{-100, -50, 0}, {500, 400, 150}};
  c.start = {{20, 30, 40}, 0, 0};
  c.gates = {{"level", {100, 100, 50}, 0, 0, 8},
             {"yawed and pitched", {250, 200, 70}, 60, 30, 12},
             {"small", {300, 100, 60}, -135, -20, 2},
             {"same radius", {400, 300, 80}, 90, 0, 8}};
  c.obstacles = {{BoxShape{{100, 250, 0}, {140, 300, 80}}, true},
                 {SphereShape{{300, 150, 60}, 12}, false},
                 {BoxShape{{-80, 0, 0}, {-60, 5, 20}}, false}};
  return c;
}

std::vector<planning::AircraftState> flight() {
  test::SyntheticFlight f({20, 30, 40}, 0.3);
  f.straight(100).arc(std::numbers::pi, 30).straight(80, 0.2);
  return f.samples();
}

class GltfExport : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("gltf-" + std::to_string(::getpid()) + "-" +
                                           testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    export_mission(course_, flight_, ExportFormat::gltf, dir_ / "c.glb");
    glb_ = std::make_unique<Glb>(read_bytes(dir_ / "c.glb"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The vertices of a placed node's mesh in ENU.
  std::vector<Vector3d> vertices(const std::string& node) const {
    const auto placed = glb_->placed();
    const auto it = placed.find(node);
    if (it == placed.end()) {
      ADD_FAILURE() << "no node named " << node;
      return {};
    }
    const json& primitive = glb_->doc["meshes"][it->second.first]["primitives"][0];
    std::vector<Vector3d> out;
    for (const Vector3d& v : glb_->vec3s(primitive["attributes"]["POSITION"])) out.push_back(it->second.second * v);
    return out;
  }

  const Course course_ = course();
  const std::vector<planning::AircraftState> flight_ = flight();
  fs::path dir_;
  std::unique_ptr<Glb> glb_;
};

TEST_F(GltfExport, EachGateIsANodeNamedByItsIdWithItsHoopInPlace) {
  for (const Gate& g : course_.gates) {
    SCOPED_TRACE(g.id);
    const Vector3d normal = direction_from_deg(g.yaw_deg, g.pitch_deg);
    const double tube = std::max(0.3, 0.06 * g.radius);
    const std::vector<Vector3d> hoop = vertices(g.id);
    ASSERT_FALSE(hoop.empty());
    double farthest = 0;
    for (const Vector3d& v : hoop) {
      const Vector3d d = v - g.position;
      const double along = d.dot(normal);
      const double across = (d - along * normal).norm();
      EXPECT_LE(std::abs(along), tube + 1e-3) << "within the tube of the gate's plane";
      EXPECT_NEAR(across, g.radius, tube + 1e-3) << "on the hoop";
      farthest = std::max(farthest, across);
    }
    EXPECT_NEAR(farthest, g.radius + tube, 1e-3);
  }
  // Hoops of radius 8, 12 and 2 (two gates share the first); known and unknown box, unknown sphere;
  // ground, start, flown path.
  EXPECT_EQ(glb_->doc["meshes"].size(), 3u + 3u + 3u);
}

TEST_F(GltfExport, ObstaclesGroundAndStartAreWhereTheCourseSays) {
  const auto bounds = [&](const std::string& node) {
    Eigen::AlignedBox3d box;
    for (const Vector3d& v : vertices(node)) box.extend(v);
    return box;
  };
  for (std::size_t i = 0; i < course_.obstacles.size(); ++i) {
    const std::string name = "obstacles[" + std::to_string(i) + "]";
    SCOPED_TRACE(name);
    const Eigen::AlignedBox3d b = bounds(name);
    if (const auto* box = std::get_if<BoxShape>(&course_.obstacles[i].shape)) {
      EXPECT_LT((b.min() - box->min).norm(), 1e-4);
      EXPECT_LT((b.max() - box->max).norm(), 1e-4);
    } else {
      const auto& s = std::get<SphereShape>(course_.obstacles[i].shape);
      for (const Vector3d& v : vertices(name)) EXPECT_NEAR((v - s.center).norm(), s.radius, 1e-4);
    }
  }
  const Eigen::AlignedBox3d ground = bounds("ground");
  EXPECT_LT((ground.max() - Vector3d(course_.world.max.x(), course_.world.max.y(), course_.world.min.z())).norm(), 1e-4);
  EXPECT_NEAR(ground.min().z(), course_.world.min.z() - 0.5, 1e-4);
  EXPECT_LT((bounds("start").center() - course_.start.position).norm(), 1e-4);
}

TEST_F(GltfExport, TheFlownPathTubeFollowsTheFlight) {
  const std::vector<Vector3d> tube = vertices("flown path");
  ASSERT_FALSE(tube.empty());
  for (const Vector3d& v : tube) {
    double nearest = 1e9;
    for (const auto& s : flight_) nearest = std::min(nearest, (s.position - v).norm());
    EXPECT_NEAR(nearest, 0.5, 1e-3) << "the tube's rings sit around samples of the flight";
  }
  EXPECT_LT(tube.size(), 6 * flight_.size() / 3) << "straight legs keep only their ends";
}

TEST_F(GltfExport, EveryTriangleFacesWhereItsNormalsPoint) {
  for (const json& mesh : glb_->doc["meshes"]) {
    SCOPED_TRACE(mesh["name"].get<std::string>());
    const json& p = mesh["primitives"][0];
    const auto positions = glb_->vec3s(p["attributes"]["POSITION"]);
    const auto normals = glb_->vec3s(p["attributes"]["NORMAL"]);
    const auto indices = glb_->indices(p["indices"]);
    ASSERT_EQ(positions.size(), normals.size());
    ASSERT_EQ(indices.size() % 3, 0u);
    int wrong = 0;
    for (std::size_t t = 0; t < indices.size(); t += 3) {
      const Vector3d& a = positions.at(indices[t]);
      const Vector3d face = (positions.at(indices[t + 1]) - a).cross(positions.at(indices[t + 2]) - a);
      const Vector3d normal = normals[indices[t]] + normals[indices[t + 1]] + normals[indices[t + 2]];
      wrong += face.dot(normal) <= 0.0;
    }
    EXPECT_EQ(wrong, 0) << "of " << indices.size() / 3 << " triangles, counter-clockwise seen from outside";
    for (const Vector3d& n : normals) EXPECT_NEAR(n.norm(), 1.0, 1e-5);
  }
}

// Straight up, then east, straight back west, then north: where the tube's frame would lie along the
// path or its direction vanish.
TEST_F(GltfExport, APathThatClimbsAndTurnsBackKeepsUnitNormals) {
  std::vector<planning::AircraftState> flown;
  for (const Vector3d& p : {Vector3d(40, 40, 60), Vector3d(40, 40, 150), Vector3d(400, 40, 150), Vector3d(100, 40, 150),
                            Vector3d(100, 300, 150), Vector3d(100, 300, 20)}) {
    flown.emplace_back();
    flown.back().position = p;
  }
  export_mission(course_, flown, ExportFormat::gltf, dir_ / "turns.glb");
  const Glb glb(read_bytes(dir_ / "turns.glb"));
  const int mesh = glb.placed().at("flown path").first;
  const auto normals = glb.vec3s(glb.doc["meshes"][mesh]["primitives"][0]["attributes"]["NORMAL"]);
  ASSERT_EQ(normals.size(), 6u * flown.size());
  for (const Vector3d& n : normals) EXPECT_NEAR(n.norm(), 1.0, 1e-5);
}

TEST_F(GltfExport, TheGltfFormNamesItsBufferAndHoldsTheSameAsset) {
  const fs::path gltf = dir_ / "my mission #1.gltf";
  export_mission(course_, flight_, ExportFormat::gltf, gltf);
  json doc = json::parse(read_bytes(gltf));
  EXPECT_EQ(doc["buffers"][0]["uri"], "my%20mission%20%231.bin");
  EXPECT_EQ(read_bytes(dir_ / "my mission #1.bin").substr(0, glb_->doc["buffers"][0]["byteLength"]),
            glb_->bin.substr(0, glb_->doc["buffers"][0]["byteLength"]));
  doc["buffers"][0].erase("uri");
  EXPECT_EQ(doc, glb_->doc);
}

// Names as a course may hold them (quotes, backslashes, any script) reach the nodes as they are; bytes
// that are not UTF-8 (possible from the GUI) become U+FFFD instead of failing the export. A course with
// no unknown obstacle has no material for them (the validator reports unused objects).
TEST_F(GltfExport, NamesAreKeptAndOnlyUsedMaterialsWritten) {
  Course c = course_;
  c.obstacles.resize(1);  // the known box
  c.gates[0].id = "Tor \"\u00fcber\" \\ \u2192 \U0001F680";
  c.gates[1].id = "bad \xff byte";
  export_mission(c, flight_, ExportFormat::gltf, dir_ / "names.glb");
  const Glb glb(read_bytes(dir_ / "names.glb"));
  const auto placed = glb.placed();
  EXPECT_TRUE(placed.contains(c.gates[0].id));
  EXPECT_TRUE(placed.contains("bad \uFFFD byte"));
  std::set<int> used;
  for (const json& m : glb.doc["meshes"]) used.insert(m["primitives"][0]["material"].get<int>());
  EXPECT_EQ(used.size(), glb.doc["materials"].size());
  for (const json& m : glb.doc["materials"]) EXPECT_NE(m["name"], "unknown obstacle");
}

// A looping sphere that goes round several times during the flight and a box that stops before it
// ends: each node's translation is keyed from 0 to the flight's end, every key where the planner's own
// motion model puts the obstacle at that time, and LINEAR interpolation between the keys stays on the
// motion (the keys are its corners) at every time of the flight.
TEST_F(GltfExport, MovingObstaclesAreAnimatedAsTheirMotionOverTheFlight) {
  Course c = course_;
  c.obstacles[1].motion = ObstacleMotion{{{300, 180, 60}, {330, 160, 70}}, 2.5, true};  // a lap of about 30 s
  c.obstacles[2].motion = ObstacleMotion{{{-70, 50, 10}}, 1.0, false};                   // stops after 47.5 s
  export_mission(c, flight_, ExportFormat::gltf, dir_ / "moving.glb");
  const Glb glb(read_bytes(dir_ / "moving.glb"));
  const double end = flight_.back().time;
  ASSERT_GT(end, 100.0);
  ASSERT_EQ(glb.doc["animations"].size(), 1u);
  const json& animation = glb.doc["animations"][0];
  ASSERT_EQ(animation["channels"].size(), 2u) << "one per moving obstacle; the fixed box has none";
  std::set<std::string> animated;
  for (const json& channel : animation["channels"]) {
    const json& node = glb.doc["nodes"][channel["target"]["node"].get<int>()];
    const std::string name = node["name"];
    SCOPED_TRACE(name);
    animated.insert(name);
    EXPECT_EQ(channel["target"]["path"], "translation");
    const std::size_t index = std::stoul(name.substr(name.find('[') + 1));
    const Obstacle& o = c.obstacles.at(index);
    ASSERT_TRUE(o.motion);
    // The model independently of the export: from the file's centre through the waypoints.
    const auto* sphere = std::get_if<SphereShape>(&o.shape);
    const auto* box = std::get_if<BoxShape>(&o.shape);
    const Vector3d centre = sphere ? sphere->center : Vector3d((box->min + box->max) / 2);
    const Vector3d reference = sphere ? sphere->center : box->min;  // what the node's translation places
    const planning::ObstacleMotion model(centre, o.motion->waypoints, o.motion->speed, o.motion->loop);
    const auto translation_at = [&](double t) { return Vector3d(reference + model.position_at(t) - centre); };

    const json& sampler = animation["samplers"][channel["sampler"].get<int>()];
    EXPECT_EQ(sampler["interpolation"], "LINEAR");
    const std::vector<float> times = glb.scalars(sampler["input"]);
    const std::vector<Vector3d> keys = glb.vec3s(sampler["output"]);
    ASSERT_EQ(times.size(), keys.size());
    ASSERT_GE(times.size(), 3u);
    EXPECT_EQ(times.front(), 0.0f);
    EXPECT_NEAR(times.back(), end, 1e-3);
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (k > 0) {
        EXPECT_LT(times[k - 1], times[k]);
      }
      EXPECT_LT((keys[k] - translation_at(times[k])).norm(), 1e-3) << "key " << k << " at " << times[k] << " s";
    }
    for (double t = 0.0; t <= end; t += end / 997) {
      const std::size_t k = std::min<std::size_t>(
          static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), static_cast<float>(t)) - times.begin()),
          times.size() - 1);
      const double s = std::clamp((t - times[k - 1]) / (times[k] - times[k - 1]), 0.0, 1.0);
      const Vector3d drawn = keys[k - 1] + s * (keys[k] - keys[k - 1]);
      EXPECT_LT((drawn - translation_at(t)).norm(), 1e-2) << "at " << t << " s";
    }
  }
  EXPECT_EQ(animated, (std::set<std::string>{"obstacles[1]", "obstacles[2]"}));

  if (std::system("command -v node >/dev/null 2>&1") != 0) GTEST_SKIP() << "node is not installed";
  const auto r = test::run_command("node " + std::string(SLALOM_SOURCE_DIR) + "/tests/tools/node/validate-gltf.mjs " +
                                   (dir_ / "moving.glb").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("errors 0, warnings 0"), std::string::npos) << r.output;
}

// Without a moving obstacle the asset has no animation, as before.
TEST_F(GltfExport, AFixedCourseHasNoAnimation) { EXPECT_FALSE(glb_->doc.contains("animations")); }

TEST_F(GltfExport, AGltfNamedLikeItsBufferIsRefused) {
  EXPECT_THROW(export_mission(course_, flight_, ExportFormat::gltf, dir_ / "c.bin"), MissionExportError);
  EXPECT_FALSE(fs::exists(dir_ / "c.bin"));
}

}  // namespace
}  // namespace slalom::scene
