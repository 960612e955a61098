#pragma once

#include <chrono>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace slalom::bench {

// A `slalom-bench NAME [--json]` experiment. Each bench_*.cpp registers one; `--json` prints one JSON
// object on stdout, otherwise a readable table.
struct Experiment {
  std::string name;
  std::string summary;
  std::function<int(std::span<const std::string_view> args, bool json)> run;
};

bool register_experiment(Experiment e);

// Wall time of one call, milliseconds.
template <class F>
double time_ms(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the calling thread, seconds: what a computation costs on a machine shared with others.
double thread_cpu_s();

double median(std::vector<double> v);
double mean(const std::vector<double>& v);
double percentile(std::vector<double> v, double p);  // p in [0, 100]
// Peak resident set size of this process so far, bytes (getrusage).
std::size_t peak_rss_bytes();
// User plus system CPU time of this process so far, milliseconds (getrusage): on the shared machine the
// figure to compare, since wall time at a load of 10+ is several times an idle machine's.
double process_cpu_ms();

}  // namespace slalom::bench
