#include "slalom/scene/asset_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace slalom::scene {
namespace {

namespace fs = std::filesystem;

// An installed program finds PREFIX/share/slalom-studio from PREFIX/bin, wherever PREFIX is; without an
// installed tree beside it, the fallback (the source tree) is used.
TEST(AssetDir, FoundUnderThePrefixOfTheExecutable) {
  const fs::path prefix = fs::path(testing::TempDir()) / ("asset_dir-" + std::to_string(::getpid())) / "usr";
  fs::remove_all(prefix.parent_path());
  fs::create_directories(prefix / "bin");
  const fs::path fallback = "/source/assets";
  EXPECT_EQ(asset_dir_for(prefix / "bin" / "slalom", fallback), fallback);
  fs::create_directories(prefix / "share" / "slalom-studio" / "courses");
  EXPECT_EQ(asset_dir_for(prefix / "bin" / "slalom", fallback), prefix / "share" / "slalom-studio");
  fs::remove_all(prefix.parent_path());
}

TEST(AssetDir, ABuildTreeProgramGetsTheFallback) {
  // This test program runs from the build tree, where no share/slalom-studio lies beside it.
  EXPECT_EQ(asset_dir("/source/assets"), fs::path("/source/assets"));
}

}  // namespace
}  // namespace slalom::scene
