// slalom-bench courses: the runtime on seeded stress courses (issue 12), flown in parallel, each checked
// by the independent flight checker from its trajectory.csv alone.
#include "bench.hpp"

#include "../support/flight_checker.hpp"
#include "../support/stress_course_generator.hpp"

#include "slalom/scene/course_flight.hpp"

#include "slalom/planning/dubins_airplane.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <ctime>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <thread>

namespace slalom::bench {
namespace {

struct Flown {
  std::uint32_t seed = 0;
  std::string model;
  std::string status, reason;
  std::size_t gates = 0, gates_passed = 0;
  std::vector<std::string> violations;
  double plan_fly_s = 0.0;      // wall
  double plan_fly_cpu_s = 0.0;  // this thread's CPU time: what the flight costs on a machine shared by others
  double length_ratio = 0.0;  // valid flights only
  std::size_t refine_calls = 0, refine_found = 0;  // the approach searches (local_gate)
  std::size_t shot_calls = 0, shot_found = 0;      // the far shots tried before them (gate_shot)
  std::map<std::string, std::size_t> approaches;    // how the path through each passed gate was made
  std::size_t replans = 0;
  bool valid() const { return violations.empty() && gates_passed == gates; }
  bool time_limit() const { return reason == "time limit"; }
};

// The shortest Dubins-airplane length from the start through every gate's pose, at the model's limits.
double reference_length(const scene::Course& course, const planning::AircraftLimits& limits) {
  constexpr double kDeg = std::numbers::pi / 180;
  planning::Pose from{course.start.position, course.start.yaw_deg * kDeg, course.start.pitch_deg * kDeg};
  double length = 0.0;
  for (const auto& g : course.gates) {
    const planning::Pose to{g.position, g.yaw_deg * kDeg, g.pitch_deg * kDeg};
    length += planning::dubins_airplane_length(from, to, limits).length;
    from = to;
  }
  return length;
}

Flown fly(std::uint32_t seed, double far_shot_m) {
  const scene::Course course = test::StressCourseGenerator(seed).make();
  Flown out;
  out.seed = seed;
  out.model = course.aircraft.model;
  out.gates = course.gates.size();
  scene::CourseFlight flight;
  const double cpu0 = thread_cpu_s();
  scene::FlightOptions options;
  options.runtime.gate_shot_distance = far_shot_m;
  out.plan_fly_s = time_ms([&] { flight = scene::fly_course(course, ".", options); }) / 1000.0;
  out.plan_fly_cpu_s = thread_cpu_s() - cpu0;
  const auto& r = flight.result;
  out.status = planning::runtime::to_string(r.status);
  out.reason = r.reason;
  out.replans = r.replans;
  for (const auto& e : r.events) {
    if (e.kind == planning::runtime::PlanEvent::Kind::local_gate) {
      ++out.refine_calls;
      out.refine_found += e.success ? 1 : 0;
    } else if (e.kind == planning::runtime::PlanEvent::Kind::gate_shot) {
      ++out.shot_calls;
      out.shot_found += e.success ? 1 : 0;
    }
  }
  for (const auto& g : r.gates_passed) ++out.approaches[planning::runtime::to_string(g.approach)];
  // The checker sees only the file's text.
  std::istringstream csv(scene::trajectory_csv(r));
  const auto samples = test::parse_trajectory(csv, "trajectory.csv");
  const auto limits = out.model == "f16" ? test::FlightLimits::f16() : test::FlightLimits::of(course.aircraft);
  const auto check = test::check_flight(course, samples, limits);
  out.gates_passed = check.gates_passed;
  out.violations = check.violations;
  if (out.valid()) out.length_ratio = check.length_to_last_gate / reference_length(course, flight.limits);
  return out;
}

nlohmann::json summary(const std::vector<const Flown*>& flights) {
  std::size_t valid = 0, time_limit = 0, calls = 0, found = 0, shots = 0, shots_found = 0;
  std::vector<double> ratios, seconds, cpu_seconds;
  std::map<std::string, std::size_t> approaches;
  for (const Flown* f : flights) {
    for (const auto& [how, n] : f->approaches) approaches[how] += n;
    valid += f->valid() ? 1 : 0;
    time_limit += f->time_limit() ? 1 : 0;
    calls += f->refine_calls;
    found += f->refine_found;
    shots += f->shot_calls;
    shots_found += f->shot_found;
    if (f->valid()) ratios.push_back(f->length_ratio);
    seconds.push_back(f->plan_fly_s);
    cpu_seconds.push_back(f->plan_fly_cpu_s);
  }
  const auto n = static_cast<double>(std::max<std::size_t>(flights.size(), 1));
  return {
      {"flights", flights.size()},
      {"valid", valid},
      {"valid_fraction", static_cast<double>(valid) / n},
      {"gate_refinement_calls", calls},
      {"gate_refinement_success_rate", calls == 0 ? 1.0 : static_cast<double>(found) / static_cast<double>(calls)},
      {"gate_shot_calls", shots},
      {"gate_approaches", approaches},
      {"gate_shot_success_rate", shots == 0 ? 1.0 : static_cast<double>(shots_found) / static_cast<double>(shots)},
      {"time_limit_flights", time_limit},
      {"length_ratio_median", median(ratios)},
      {"length_ratio_p95", percentile(ratios, 95)},
      {"plan_fly_s_median", median(seconds)},
      {"plan_fly_s_max", seconds.empty() ? 0.0 : *std::max_element(seconds.begin(), seconds.end())},
      {"plan_fly_cpu_s_median", median(cpu_seconds)},
      {"plan_fly_cpu_s_max", cpu_seconds.empty() ? 0.0 : *std::max_element(cpu_seconds.begin(), cpu_seconds.end())},
  };
}

int run(std::span<const std::string_view> args, bool json) {
  // The runtime's gate_shot_distance; --far-shot-m 0 flies the reference without far shots.
  double far_shot_m = planning::runtime::RuntimeSettings{}.gate_shot_distance;
  std::uint32_t count = 200, first = 1;
  unsigned threads = 2;
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
    unsigned value = 0;
    if (std::from_chars(args[i + 1].data(), args[i + 1].data() + args[i + 1].size(), value).ec != std::errc{}) {
      std::cerr << "slalom-bench courses: " << args[i] << " needs a number\n";
      return 2;
    }
    if (args[i] == "--count") count = value;
    else if (args[i] == "--first") first = value;
    else if (args[i] == "--threads") threads = std::max(1u, value);
    else if (args[i] == "--far-shot-m") far_shot_m = value;
    else {
      std::cerr << "slalom-bench courses: unknown option " << args[i] << " (--count N, --first SEED, --threads N, --far-shot-m M)\n";
      return 2;
    }
  }
  std::vector<Flown> flown(count);
  std::atomic<std::uint32_t> next{0};
  const double wall_ms = time_ms([&] {
    std::vector<std::jthread> workers;
    for (unsigned t = 0; t < threads; ++t)
      workers.emplace_back([&] {
        for (std::uint32_t i = next++; i < count; i = next++) {
          flown[i] = fly(first + i, far_shot_m);
          const Flown& f = flown[i];
          // Progress on stderr, one line a flight (a long run stopped early still says what it flew).
          std::ostringstream line;
          line << "seed " << f.seed << " " << f.model << " " << (f.valid() ? "valid" : "INVALID") << " " << f.status
                    << " refine " << f.refine_found << "/" << f.refine_calls << " shot " << f.shot_found << "/"
                    << f.shot_calls << " ratio " << f.length_ratio << " wall "
                    << f.plan_fly_s << " s cpu " << f.plan_fly_cpu_s << " s\n";
          std::cerr << line.str();
        }
      });
  });

  std::vector<const Flown*> all, point_mass, f16;
  nlohmann::json failures = nlohmann::json::array();
  for (const Flown& f : flown) {
    all.push_back(&f);
    (f.model == "f16" ? f16 : point_mass).push_back(&f);
    if (!f.valid() || f.time_limit())
      failures.push_back({{"seed", f.seed}, {"model", f.model}, {"status", f.status}, {"reason", f.reason},
                          {"gates_passed", f.gates_passed}, {"gates", f.gates}, {"replans", f.replans},
                          {"plan_fly_s", f.plan_fly_s}, {"plan_fly_cpu_s", f.plan_fly_cpu_s},
                          {"violation", f.violations.empty() ? std::string() : f.violations.front()}});
  }
  nlohmann::json out = summary(all);
  out["first_seed"] = first;
  out["threads"] = threads;
  out["far_shot_m"] = far_shot_m;
  out["wall_s"] = wall_ms / 1000.0;
  out["point-mass"] = summary(point_mass);
  out["f16"] = summary(f16);
  out["failures"] = failures;
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const char* key : {"valid_fraction", "gate_refinement_success_rate", "time_limit_flights", "length_ratio_median",
                            "length_ratio_p95", "plan_fly_s_median", "plan_fly_s_max", "plan_fly_cpu_s_median", "plan_fly_cpu_s_max"})
      std::cout << key << ": " << out[key] << " (point-mass " << out["point-mass"][key] << ", f16 " << out["f16"][key] << ")\n";
    for (const auto& f : failures) std::cout << "failed: " << f.dump() << "\n";
  }
  return 0;
}

const bool registered = register_experiment(
    {"courses",
     "fly seeded stress courses (tests/support/stress_course_generator.hpp) in parallel, check each flight: "
     "[--count N=200] [--first SEED=1] [--threads N=2]",
     run});

}  // namespace
}  // namespace slalom::bench
