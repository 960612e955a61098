#include "budget.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sys/resource.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define SLALOM_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SLALOM_UNDER_ASAN 1
#endif
#endif

namespace slalom::app {

namespace {

std::atomic<const char*> g_phase{"starting"};

constexpr double kMinMemoryMb = 256.0;   // below, the program and its libraries do not fit
constexpr double kGraceSeconds = 1.0;    // for a cancelled search to unwind before the watchdog ends the run

void write_stderr(const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(2, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

const std::set<std::string, std::less<>>& budget_flags() {
  static const std::set<std::string, std::less<>> flags{"--time-limit", "--memory-limit"};
  return flags;
}

const char* const kBudgetHelp =
    "resource options:\n"
    "  --time-limit S         stop after S seconds of wall time, exit 1 naming the phase (default 120)\n"
    "  --memory-limit MB      stop when the run would use more than MB megabytes, exit 1 naming the phase\n"
    "                         (default 8192; at least 256)\n";

ResourceBudget budget_from(const Args& args) {
  ResourceBudget budget;
  budget.time_limit_s = args.number("--time-limit", budget.time_limit_s);
  if (!(budget.time_limit_s > 0.0 && budget.time_limit_s <= 1e6))
    throw UsageError{"--time-limit: expected a number of seconds greater than 0"};
  budget.memory_limit_mb = args.number("--memory-limit", budget.memory_limit_mb);
  if (!(budget.memory_limit_mb >= kMinMemoryMb && budget.memory_limit_mb <= 1e9))
    throw UsageError{"--memory-limit: expected a number of megabytes of at least " + seconds_text(kMinMemoryMb)};
  return budget;
}

void set_phase(const char* phase) { g_phase.store(phase); }
const char* current_phase() { return g_phase.load(); }

BudgetGuard::BudgetGuard(const ResourceBudget& budget, std::string command, std::vector<std::filesystem::path> outputs)
    : budget_(budget), command_(std::move(command)), outputs_(std::move(outputs)) {
#ifndef SLALOM_UNDER_ASAN
  const auto bytes = static_cast<rlim_t>(budget.memory_limit_mb * 1024.0 * 1024.0);
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && (limit.rlim_max == RLIM_INFINITY || bytes <= limit.rlim_max)) {
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_AS, &limit);
  }
#endif
  watchdog_ = std::thread([this] { watch(); });
}

BudgetGuard::~BudgetGuard() {
  {
    const std::lock_guard lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  watchdog_.join();
}

std::string BudgetGuard::expiry_message() const {
  return "time limit of " + seconds_text(budget_.time_limit_s) + " s ran out while " + current_phase();
}

void BudgetGuard::watch() {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(budget_.time_limit_s));
  std::unique_lock lock(mutex_);
  if (wake_.wait_until(lock, deadline, [this] { return done_; })) return;
  expired_.store(true);
  const auto grace = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(kGraceSeconds));
  if (wake_.wait_for(lock, grace, [this] { return done_; })) return;
  // The main thread is in a phase that does not look at cancel(): end the run from here.
  write_stderr(command_ + ": " + expiry_message() + "\n");
  for (const auto& p : outputs_) {
    ::unlink(p.c_str());
    // And the temporary file or folder (safe_file: ".NAME.XXXXXX" beside it) a write may be filling.
    std::error_code ec;
    const std::string prefix = "." + p.filename().string() + ".";
    for (const auto& e : std::filesystem::directory_iterator(p.parent_path().empty() ? "." : p.parent_path(), ec)) {
      const std::string name = e.path().filename().string();
      if (name.size() == prefix.size() + 6 && name.starts_with(prefix)) std::filesystem::remove_all(e.path(), ec);
    }
  }
  std::fflush(nullptr);
  ::_exit(kExitOutOfBudget);
}

}  // namespace slalom::app
