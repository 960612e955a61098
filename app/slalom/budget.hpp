#pragma once

#include "args.hpp"

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace slalom::app {

// The resources one `slalom plan/export/check` run may take (--time-limit S, --memory-limit MB), and
// the phase it is in, so that running out says where.

struct ResourceBudget {
  double time_limit_s = 120.0;
  double memory_limit_mb = 8192.0;
};

// The value flags budget_from() reads, and their help text.
const std::set<std::string, std::less<>>& budget_flags();
extern const char* const kBudgetHelp;
ResourceBudget budget_from(const Args& args);  // UsageError on a bad value

// What the run is doing ("reading the course", "building the map", ...): a string literal. main() and
// the watchdog name it when the run fails or runs out.
void set_phase(const char* phase);
const char* current_phase();

// Holds a run to its budget while it lives. Memory: the address-space limit (RLIMIT_AS; not under
// AddressSanitizer, which reserves terabytes of shadow), so an allocation beyond it throws std::bad_alloc,
// which main() reports with the phase. Time: at the deadline a watchdog sets cancel() (the planner stops
// its search and the flight ends; expired() then holds); a phase that cannot be cancelled (building the
// map) is ended a second later by the watchdog itself: it prints "<command>: time limit of S s ran out
// while <phase>", removes `outputs` and exits 1.
class BudgetGuard {
 public:
  BudgetGuard(const ResourceBudget& budget, std::string command, std::vector<std::filesystem::path> outputs);
  BudgetGuard(const BudgetGuard&) = delete;
  BudgetGuard& operator=(const BudgetGuard&) = delete;
  ~BudgetGuard();

  const std::atomic<bool>* cancel() const { return &expired_; }
  bool expired() const { return expired_.load(); }
  // "time limit of 120 s ran out while flying"
  std::string expiry_message() const;

 private:
  void watch();

  ResourceBudget budget_;
  std::string command_;
  std::vector<std::filesystem::path> outputs_;
  std::atomic<bool> expired_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread watchdog_;
};

// Exit status when the budget runs out: the course could not be planned with what it was given.
inline constexpr int kExitOutOfBudget = 1;

}  // namespace slalom::app
