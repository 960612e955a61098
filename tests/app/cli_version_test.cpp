// --version, and the man page against --help.
#include "../support/read_text.hpp"
#include "../support/run_command.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using slalom::test::run_command;

std::string git_revision() {
  const auto r = run_command("git -C " + std::string(SLALOM_SOURCE_DIR) + " rev-parse --short=12 HEAD");
  return r.exit_code == 0 ? r.output.substr(0, 12) : "";
}

TEST(CliVersion, PrintsTheProjectVersionAndTheGitRevision) {
  const auto r = run_command(std::string(SLALOM_CLI) + " --version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output.rfind("slalom " SLALOM_PROJECT_VERSION, 0), 0u) << r.output;
  const std::string revision = git_revision();
  if (revision.empty()) GTEST_SKIP() << "not a git checkout";
  EXPECT_NE(r.output.find("(git " + revision), std::string::npos) << r.output;
}

// packaging/slalom.1 is written by hand from --help: every command listed there has its entry.
TEST(CliManPage, DescribesEveryCommandOfHelp) {
  const std::string man = slalom::test::read_text(std::string(SLALOM_SOURCE_DIR) + "/packaging/slalom.1");
  ASSERT_FALSE(man.empty());
  const auto help = run_command(std::string(SLALOM_CLI) + " --help").output;
  const std::string marker = "commands:\n";
  std::size_t at = help.find(marker);
  ASSERT_NE(at, std::string::npos) << help;
  int commands = 0;
  for (at += marker.size(); at < help.size() && help.compare(at, 2, "  ") == 0; at = help.find('\n', at) + 1) {
    const std::size_t start = at + 2;
    const std::string name = help.substr(start, help.find(' ', start) - start);
    ++commands;
    EXPECT_TRUE(man.find(".BI \"" + name + " ") != std::string::npos || man.find(".BI " + name + "\n") != std::string::npos)
        << "packaging/slalom.1 lacks the command " << name;
  }
  // render is listed only when the CLI is built with ui/ (the sanitizer pass builds without it).
  EXPECT_GE(commands, help.find("\n  render") == std::string::npos ? 4 : 5);
}

}  // namespace
