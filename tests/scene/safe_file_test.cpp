#include "slalom/scene/safe_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using slalom::scene::FileReadError;
using slalom::scene::StagedOutputs;

class SafeFile : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("safe_file-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator())); }
  std::string text(const fs::path& p) const {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  FileReadError::Reason reason_of(const fs::path& p, std::uint64_t max_bytes = 1 << 20) const {
    try {
      slalom::scene::read_input_file(p, max_bytes, "course");
    } catch (const FileReadError& e) {
      EXPECT_NE(std::string(e.what()).find("course '" + p.string() + "': "), std::string::npos) << e.what();
      return e.reason();
    }
    ADD_FAILURE() << p << " was read";
    return FileReadError::Reason::malformed;
  }
  fs::path dir_;
};

TEST_F(SafeFile, StagedOutputsAppearTogetherAtCommitAndNotBefore) {
  std::ofstream(dir_ / "report.json") << "old";
  {
    StagedOutputs out;
    out.stage(dir_ / "trajectory.csv", "t\n");
    out.stage(dir_ / "report.json", "new");
    EXPECT_FALSE(fs::exists(dir_ / "trajectory.csv"));
    EXPECT_EQ(text(dir_ / "report.json"), "old") << "a reader sees the old file until the commit";
    out.commit();
  }
  EXPECT_EQ(text(dir_ / "trajectory.csv"), "t\n");
  EXPECT_EQ(text(dir_ / "report.json"), "new");
  EXPECT_EQ(entries(), 2u) << "no temporary file left";
}

TEST_F(SafeFile, AnUncommittedStageLeavesNothing) {
  {
    StagedOutputs out;
    out.stage(dir_ / "a.csv", "a");
    out.stage(dir_ / "b.csv", "b");
  }
  EXPECT_EQ(entries(), 0u);
  EXPECT_THROW(slalom::scene::write_file_atomically(dir_ / "missing" / "x.csv", "x"), slalom::scene::FileWriteError);
}

TEST_F(SafeFile, InputsThatAreNotSmallRegularFilesAreRefusedByReason) {
  using R = FileReadError::Reason;
  EXPECT_EQ(reason_of(dir_ / "none.json"), R::not_found);
  EXPECT_EQ(reason_of(dir_), R::not_regular);
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(reason_of(dir_ / "fifo"), R::not_regular);  // refused by type: reading would block
  EXPECT_EQ(reason_of("/dev/zero"), R::not_regular);
  std::ofstream(dir_ / "big") << std::string(2000, 'x');
  EXPECT_EQ(reason_of(dir_ / "big", 1000), R::too_large);
  EXPECT_EQ(slalom::scene::read_input_file(dir_ / "big", 2000, "course").size(), 2000u);
  if (::geteuid() != 0) {
    fs::permissions(dir_ / "big", fs::perms::none);
    EXPECT_EQ(reason_of(dir_ / "big", 4000), R::unreadable);
  }
}

}  // namespace
