#include "slalom/scene/mesh_import.hpp"
#include "slalom/scene/voxelize.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>

namespace slalom::scene {
namespace {

const std::filesystem::path kMeshes = std::filesystem::path(SLALOM_SOURCE_DIR) / "assets/meshes";
const CellBox kEverywhere{Eigen::Vector3i::Constant(-1000), Eigen::Vector3i::Constant(1000)};

CellBox bounds(const std::vector<Eigen::Vector3i>& cells) {
  CellBox b{Eigen::Vector3i::Constant(1 << 30), Eigen::Vector3i::Constant(-(1 << 30))};
  for (const auto& c : cells) {
    b.min = b.min.cwiseMin(c);
    b.max = b.max.cwiseMax(c);
  }
  return b;
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

class EachFormat : public testing::TestWithParam<std::string> {};

TEST_P(EachFormat, UnitCubeScaledTenFillsAThousandVoxels) {
  const TriangleMesh cube = load_mesh(kMeshes / ("cube." + GetParam()));
  EXPECT_EQ(cube.triangles.size(), 12u);
  MeshShape shape;
  shape.scale = 10.0;
  const auto cells = voxelize_mesh(placed(cube, shape), 1.0, kEverywhere);
  EXPECT_EQ(cells.size(), 1000u);
  EXPECT_EQ(bounds(cells), (CellBox{Eigen::Vector3i::Zero(), Eigen::Vector3i::Constant(9)}));
  // Off the grid the cube covers parts of 11 cells per axis.
  shape.translate = Eigen::Vector3d(0.5, 0.5, 0.5);
  EXPECT_EQ(voxelize_mesh(placed(cube, shape), 1.0, kEverywhere).size(), 1331u);
}

INSTANTIATE_TEST_SUITE_P(Formats, EachFormat, testing::Values("obj", "stl", "ply", "glb"));

TEST(MeshImport, InteriorIsFilledNotJustTheSurface) {
  MeshShape shape;
  shape.scale = 20.0;
  const auto cells = voxelize_mesh(placed(load_mesh(kMeshes / "cube.obj"), shape), 1.0, kEverywhere);
  const std::set<std::array<int, 3>> set = [&] {
    std::set<std::array<int, 3>> s;
    for (const auto& c : cells) s.insert({c.x(), c.y(), c.z()});
    return s;
  }();
  EXPECT_EQ(set.size(), cells.size());  // no duplicates
  EXPECT_TRUE(set.contains({10, 10, 10}));
  EXPECT_EQ(cells.size(), 8000u);
}

TEST(MeshImport, TowerVolumeIsPrismPlusPyramid) {
  const TriangleMesh tower = load_mesh(kMeshes / "tower.obj");
  const auto cells = voxelize_mesh(placed(tower, MeshShape{}), 1.0, kEverywhere);
  // 10 x 10 x 60 prism and a 10 x 10 x 10 pyramid (333 m^3), plus the roof's surface voxels.
  EXPECT_GE(cells.size(), 6000u + 300u);
  EXPECT_LE(cells.size(), 6000u + 550u);
  EXPECT_EQ(bounds(cells), (CellBox{Eigen::Vector3i(-5, -5, 0), Eigen::Vector3i(4, 4, 69)}));
}

TEST(MeshImport, RotationsApplyAboutXThenYThenZThenTranslate) {
  const TriangleMesh tower = load_mesh(kMeshes / "tower.obj");
  MeshShape shape;
  shape.rotate_deg = Eigen::Vector3d(90, 0, 90);  // x: up becomes -y; then z: -y becomes +x
  shape.translate = Eigen::Vector3d(100, 0, 50);
  const CellBox b = bounds(voxelize_mesh(placed(tower, shape), 1.0, kEverywhere));
  EXPECT_EQ(b, (CellBox{Eigen::Vector3i(100, -5, 45), Eigen::Vector3i(169, 4, 54)}));

  shape.rotate_deg = Eigen::Vector3d(0, 0, 90);
  shape.translate = Eigen::Vector3d(20, 0, 0);
  shape.scale = 10.0;
  EXPECT_EQ(bounds(voxelize_mesh(placed(load_mesh(kMeshes / "cube.stl"), shape), 1.0, kEverywhere)),
            (CellBox{Eigen::Vector3i(10, 0, 0), Eigen::Vector3i(19, 9, 9)}));
}

TEST(MeshImport, FromMemoryMatchesFromFile) {
  std::ifstream in(kMeshes / "cube.glb", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const TriangleMesh mesh =
      load_mesh_from_memory(std::as_bytes(std::span(bytes.data(), bytes.size())), "glb", "cube.glb (memory)");
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.vertices.size(), load_mesh(kMeshes / "cube.glb").vertices.size());
}

TEST(MeshImport, MissingFileNamesFileAndReason) {
  try {
    load_mesh("/nonexistent/dir/tower.obj");
    FAIL() << "no error";
  } catch (const MeshImportError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/tower.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST(MeshImport, BrokenFilesNameTheFile) {
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"slalom_broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1 2\n"},
           {"slalom_broken.glb", "glTF\x02\0\0\0garbage"},
           // Not a truncated STL: Debian's assimp 5.2.4 leaks on those (docs/fuzzing.md), which ASan reports.
           {"slalom_broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n"},
       }) {
    const auto path = write_temp(name, text);
    try {
      load_mesh(path);
      FAIL() << name << ": no error";
    } catch (const MeshImportError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
  }
}

TEST(MeshImport, ZeroTrianglesIsAnError) {
  const auto path = write_temp("slalom_points_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  try {
    load_mesh(path);
    FAIL() << "no error";
  } catch (const MeshImportError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace slalom::scene

namespace slalom::scene {
namespace {

// fuzz_mesh found assimp 5.2's PLY parser looping forever on these headers (a NUL, an unknown keyword).
TEST(MeshImport, MalformedPlyHeadersAreRefusedNotHung) {
  for (const char* name : {"regression_ply_nul_header", "regression_ply_bad_keyword"}) {
    std::ifstream in(std::filesystem::path(SLALOM_SOURCE_DIR) / "tests/fuzz/corpus/mesh" / name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1u) << name;
    EXPECT_THROW(load_mesh_from_memory(std::as_bytes(std::span(bytes.data() + 1, bytes.size() - 1)), "ply", name),
                 MeshImportError);
  }
}

// fuzz_mesh's finding: a PLY face whose count is not a number is a face of no vertices, on which
// assimp's Triangulate asserts and aborts the process. Refused as malformed, from memory and from a file.
TEST(MeshImport, AFaceWithNoVerticesIsMalformedNotAnAbort) {
  std::ifstream in(std::filesystem::path(SLALOM_SOURCE_DIR) / "tests/fuzz/corpus/mesh/regression_ply_empty_face", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1u);
  const std::string ply = bytes.substr(1);  // after the fuzzer's format byte
  const auto expect_malformed = [](const std::function<TriangleMesh()>& load) {
    try {
      load();
      ADD_FAILURE() << "accepted";
    } catch (const MeshImportError& e) {
      EXPECT_NE(std::string(e.what()).find("malformed: face 4 has no vertices"), std::string::npos) << e.what();
    }
  };
  expect_malformed([&] { return load_mesh_from_memory(std::as_bytes(std::span(ply.data(), ply.size())), "ply", "empty_face.ply"); });
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / "empty_face.ply";
  std::ofstream(file, std::ios::binary) << ply;
  expect_malformed([&] { return load_mesh(file); });
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace slalom::scene
