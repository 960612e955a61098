#include "bench.hpp"

#include <sys/resource.h>
#include <ctime>

#include <algorithm>
#include <iostream>
#include <numeric>

namespace slalom::bench {

namespace {
std::vector<Experiment>& registry() {
  static std::vector<Experiment> all;
  return all;
}
}  // namespace

bool register_experiment(Experiment e) {
  registry().push_back(std::move(e));
  return true;
}

double median(std::vector<double> v) { return percentile(std::move(v), 50.0); }

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = p / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(rank);
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::size_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

double process_cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace slalom::bench

int main(int argc, char** argv) {
  auto& all = slalom::bench::registry();
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help") {
    std::cout << "usage: slalom-bench EXPERIMENT [--json] [options]\n\nexperiments:\n";
    for (const auto& e : all) std::cout << "  " << e.name << "\t" << e.summary << "\n";
    return args.empty() ? 2 : 0;
  }
  for (const auto& e : all) {
    if (e.name != args[0]) continue;
    std::vector<std::string_view> rest;
    bool json = false;
    for (std::size_t i = 1; i < args.size(); ++i) {
      if (args[i] == "--json") json = true;
      else rest.push_back(args[i]);
    }
    return e.run(rest, json);
  }
  std::cerr << "slalom-bench: unknown experiment '" << args[0] << "'\n";
  return 2;
}
