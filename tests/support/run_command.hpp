#pragma once

// Runs a shell command line for the tests that drive executables (the CLI, node validators): its exit
// status and everything it printed, stdout and stderr together.

#include <atomic>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>
#include <sys/wait.h>

namespace slalom::test {

struct RunResult {
  int exit_code;
  std::string output;
};

inline RunResult run_command(const std::string& command_line) {
  FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Runs the command lines two at a time (the machine's two cores); the results in the same order.
inline std::vector<RunResult> run_commands_two_at_a_time(const std::vector<std::string>& command_lines) {
  std::vector<RunResult> runs(command_lines.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::jthread> workers;
  for (int w = 0; w < 2; ++w)
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < command_lines.size(); i = next++) runs[i] = run_command(command_lines[i]);
    });
  workers.clear();  // joins
  return runs;
}

}  // namespace slalom::test
