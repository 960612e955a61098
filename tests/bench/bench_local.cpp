// slalom-bench local: the local best-first planner over the default primitive table, on random subgoals
// 10-15 primitives away in free space and in an obstacle field, per heuristic (primitives only, as the
// paper); A* and weighted A* for comparison; gate poses off the lattice, with and without analytic shots;
// the F-16 model side by side; and the paper's Fig. 8 scene (h2 climbs straight over a wall, h1 turns
// around first).
#include "bench.hpp"

#include "slalom/planning/dubins_airplane.hpp"
#include "slalom/planning/f16/f16_aircraft_model.hpp"
#include "slalom/planning/local_search.hpp"
#include "slalom/planning/point_mass_model.hpp"
#include "slalom/planning/primitive_generator.hpp"
#include "slalom/scene/analytic_space.hpp"

#include "fig8_search.hpp"
#include "../support/random_subgoal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>

namespace slalom::bench {
namespace {

using namespace slalom::planning;

constexpr int kGoals = 200;
constexpr std::uint64_t kMaxExpansions = 5000;

AircraftState level_start(double z) {
  AircraftState s;
  s.position = {0, 0, z};
  return s;
}

std::vector<LocalGoal> goals(const PrimitiveTable& table, const SpaceQuery& space, const AircraftState& start,
                             int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<LocalGoal> out;
  while (static_cast<int>(out.size()) < count)
    if (auto g = test::random_subgoal(rng, table, space, start)) out.push_back(*g);
  return out;
}

// Gate poses as the runtime refines towards them, not ends of the planner's own primitives: 60-150 m
// ahead (bearing within 80 degrees of the heading), a height change up to 0.8 tan(mu_max) of the
// distance and at most 0.4 of it (no helix needed), any yaw, pitch up to 20 degrees, 5 m clear of
// obstacles; the default goal region (3 m, 10 degrees).
std::vector<LocalGoal> gate_poses(const SpaceQuery& space, const AircraftState& start, const AircraftLimits& limits,
                                  int count, std::uint64_t seed) {
  constexpr double kDeg = std::numbers::pi / 180;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> distance(60, 150), bearing(-80, 80), rise(-1, 1), yaw(-180, 180), pitch(-20, 20);
  const double max_rise = std::min(0.4, 0.8 * std::tan(limits.max_climb));
  std::vector<LocalGoal> out;
  while (static_cast<int>(out.size()) < count) {
    const double d = distance(rng), b = bearing(rng) * kDeg + start.yaw;
    LocalGoal g;
    g.pose.position = start.position + Eigen::Vector3d(d * std::cos(b), d * std::sin(b), rise(rng) * max_rise * d);
    g.pose.yaw = yaw(rng) * kDeg;
    g.pose.pitch = pitch(rng) * kDeg;
    if (space.clearance(g.pose.position, 5.0) >= 5.0) out.push_back(g);
  }
  return out;
}

struct Result {
  double time_ms_median = 0, time_ms_p95 = 0, expanded_mean = 0, success_rate = 0, length_ratio_to_reference = 0;
  double cpu_ms_median = 0;  // the search thread's CPU time: comparable across loads
  double shot_rate = 0;  // found paths that end in an analytic shot
};

Result measure(const PrimitiveTable& table, const SpaceQuery& space, const AircraftModel& model,
               const LocalSearchSettings& settings, const AircraftState& start, const std::vector<LocalGoal>& gs,
               std::uint64_t max_expansions = kMaxExpansions) {
  const AircraftLimits limits = model.limits();
  LocalPlanner planner(table, space, model, settings);
  std::vector<double> times, cpu_times, expanded, ratios;
  int found = 0, shots = 0;
  for (const LocalGoal& g : gs) {
    SearchStatus status{};
    const double cpu0 = thread_cpu_s();
    times.push_back(time_ms([&] {
      planner.reset(start, g);
      status = planner.run(StopCondition::after_expansions(max_expansions));
    }));
    cpu_times.push_back(1000.0 * (thread_cpu_s() - cpu0));
    expanded.push_back(static_cast<double>(planner.stats().expanded));
    if (status != SearchStatus::found) continue;
    ++found;
    shots += planner.goal_shot() != nullptr;
    const Pose from{start.position, start.yaw, start.pitch};
    ratios.push_back(planner.path_length() / dubins_airplane_length(from, g.pose, limits).length);
  }
  std::sort(times.begin(), times.end());
  const double p95 = times[static_cast<std::size_t>(0.95 * static_cast<double>(times.size() - 1))];
  return {median(times), p95, mean(expanded), static_cast<double>(found) / static_cast<double>(gs.size()), mean(ratios),
          median(cpu_times), found == 0 ? 0.0 : static_cast<double>(shots) / found};
}

std::string to_json(const Result& r) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "{\"time_ms_median\": %.3f, \"expanded_mean\": %.1f, \"success_rate\": %.3f, "
                "\"length_ratio_to_reference\": %.3f}",
                r.time_ms_median, r.expanded_mean, r.success_rate, r.length_ratio_to_reference);
  return buf;
}

std::string gate_json(const Result& r) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "{\"time_ms_median\": %.3f, \"time_ms_p95\": %.3f, \"cpu_ms_median\": %.3f, \"expanded_mean\": %.1f, "
                "\"success_rate\": %.3f, \"shot_rate\": %.3f, \"length_ratio_to_reference\": %.3f}",
                r.time_ms_median, r.time_ms_p95, r.cpu_ms_median, r.expanded_mean, r.success_rate, r.shot_rate,
                r.length_ratio_to_reference);
  return buf;
}

// Gate poses in `space`: h2 greedy, at most kGateExpansions (the runtime's bound, LocalSearchPlanner),
// without shots (the search before them) and with them every `shot_interval` expansions; `intervals`
// adds a sweep of that interval.
constexpr std::uint64_t kGateExpansions = 2500;

std::string gate_poses_json(const PrimitiveTable& table, const SpaceQuery& space, const AircraftModel& model,
                            const AircraftState& start, bool intervals, std::uint64_t seed = 21) {
  const auto gs = gate_poses(space, start, model.limits(), kGoals, seed);
  const auto run = [&](int interval) {
    LocalSearchSettings settings;
    settings.shot_interval = interval;
    return measure(table, space, model, settings, start, gs, kGateExpansions);
  };
  std::ostringstream out;
  out << "{\"primitives_only\": " << gate_json(run(0)) << ", \"shots\": " << gate_json(run(LocalSearchSettings{}.shot_interval));
  if (intervals) {
    out << ", \"shot_interval\": {";
    for (const int n : {1, 3, 10, 30, 100}) out << (n == 1 ? "" : ", ") << "\"" << n << "\": " << gate_json(run(n));
    out << "}";
  }
  out << "}";
  return out.str();
}

// 40 boxes of 3-10 m a side, uniformly placed in x 10..90, y -50..50, z 30..70 (seed 3), in a world of
// 400 x 400 x 100 m; the aircraft starts at (0, 0, 50) heading +x.
scene::AnalyticSpace obstacle_field() {
  scene::AnalyticSpace space(scene::WorldBounds{{-200, -200, 0}, {200, 200, 100}});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(10, 90), y(-50, 50), z(30, 70), size(3, 10);
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d c(x(rng), y(rng), z(rng)), h(size(rng), size(rng), size(rng));
    space.add(scene::BoxShape{c - h / 2, c + h / 2});
  }
  return space;
}

// The paper's Fig. 8 (tests/support/fig8_scene.hpp): h2 climbs straight over the wall, h1 turns around first.
struct Fig8Result {
  bool found = false;
  std::uint64_t expanded = 0;
  test::Fig8Passage passage;
};

Fig8Result fig8(const PrimitiveTable& table, LocalHeuristic h) {
  const Fig8Search search(table, h);
  Fig8Result out;
  out.found = search.found();
  out.expanded = search.planner().stats().expanded;
  out.passage = search.passage();
  return out;
}

std::string fig8_json(const PrimitiveTable& table) {
  std::ostringstream out;
  out << "{";
  for (const LocalHeuristic h : {LocalHeuristic::h1, LocalHeuristic::h2}) {
    const Fig8Result r = fig8(table, h);
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "\"%s\": {\"found\": %s, \"expanded\": %llu, \"climb_m\": %.1f, \"lateral_m\": %.1f, \"turn_deg\": %.0f}",
                  std::string(to_string(h)).c_str(), r.found ? "true" : "false",
                  static_cast<unsigned long long>(r.expanded), r.passage.climb_m, r.passage.lateral_m, r.passage.turn_deg);
    out << (h == LocalHeuristic::h1 ? "" : ", ") << buf;
  }
  out << "}";
  return out.str();
}

// "primitives_per_node", "free" and "obstacles" (per heuristic, primitives only) of one aircraft model's
// table, and "gate_poses".
std::string model_fields(const PrimitiveTable& table, const AircraftModel& model, const SpaceQuery& free_space,
                         const SpaceQuery& field, const AircraftState& start, bool intervals) {
  std::ostringstream out;
  out << "\"primitives_per_node\": " << table.mean_primitives_per_entry();
  const auto free_goals = goals(table, free_space, start, kGoals, 11);
  const auto field_goals = goals(table, field, start, kGoals, 12);
  for (const auto& [name, space, gs] : {std::tuple{"free", &free_space, &free_goals},
                                        std::tuple{"obstacles", &field, &field_goals}}) {
    out << ", \"" << name << "\": {";
    bool first = true;
    for (const LocalHeuristic h : {LocalHeuristic::euclidean, LocalHeuristic::h1, LocalHeuristic::h2}) {
      LocalSearchSettings settings;
      settings.heuristic = h;
      settings.shot_interval = 0;
      out << (first ? "" : ", ") << "\"" << to_string(h) << "\": " << to_json(measure(table, *space, model, settings, start, *gs));
      first = false;
    }
    out << "}";
  }
  out << ", \"gate_poses\": " << gate_poses_json(table, free_space, model, start, false)
      << ", \"gate_poses_obstacles\": " << gate_poses_json(table, field, model, start, intervals);
  return out.str();
}

int run(std::span<const std::string_view> args, bool json) {
  const AircraftLimits limits;
  if (!args.empty() && args[0] == "gate_poses") {
    // --seed N: another set of 200 poses (21 is the one recorded; fresh seeds check what was tuned on it).
    std::uint64_t seed = 21;
    if (args.size() == 3 && args[1] == "--seed") {
      seed = std::strtoull(std::string(args[2]).c_str(), nullptr, 10);
    } else if (args.size() != 1) {
      std::cerr << "slalom-bench local gate_poses [--seed N]\n";
      return 2;
    }
    const PointMassModel model(limits);
    const f16::F16AircraftModel f16_model(f16::F16ModelConfig{}, limits.speed);
    const scene::AnalyticSpace free_space(scene::WorldBounds{{-500, -500, -450}, {500, 500, 550}});
    const scene::AnalyticSpace field = obstacle_field();
    const PrimitiveTable table = generate_primitives(model), f16_table = generate_primitives(f16_model);
    std::cout << "{\"seed\": " << seed
              << ", \"gate_poses\": " << gate_poses_json(table, free_space, model, level_start(50), false, seed)
              << ", \"gate_poses_obstacles\": " << gate_poses_json(table, field, model, level_start(50), true, seed)
              << ", \"f16\": {\"gate_poses\": " << gate_poses_json(f16_table, free_space, f16_model, level_start(50), false, seed)
              << ", \"gate_poses_obstacles\": " << gate_poses_json(f16_table, field, f16_model, level_start(50), false, seed)
              << "}}\n";
    return 0;
  }
  if (!args.empty() && args[0] == "fig8") {
    std::cout << "{\"fig8\": " << fig8_json(generate_primitives(PointMassModel(test::fig8_limits()))) << "}\n";
    return 0;
  }
  const PointMassModel model(limits);
  const PrimitiveTable table = generate_primitives(model);
  const AircraftState start = level_start(50);
  const scene::AnalyticSpace free_space(scene::WorldBounds{{-500, -500, -450}, {500, 500, 550}});
  const scene::AnalyticSpace field = obstacle_field();
  const auto free_goals = goals(table, free_space, start, kGoals, 11);

  std::ostringstream out;
  out << "{" << model_fields(table, model, free_space, field, start, true);
  // The paper's aircraft side by side: its own table and limits (measured, docs/f16-model.md), goals
  // drawn from its own primitives with the same seeds.
  const f16::F16AircraftModel f16_model(f16::F16ModelConfig{}, limits.speed);
  const PrimitiveTable f16_table = generate_primitives(f16_model);
  out << ", \"f16\": {" << model_fields(f16_table, f16_model, free_space, field, start, false) << "}";
  // Orderings with h2 on the first 50 free-space goals: A* expands far more (the paper's remark).
  const std::vector<LocalGoal> few(free_goals.begin(), free_goals.begin() + 50);
  out << ", \"orderings_h2_free_50\": {";
  bool first = true;
  for (const auto& [name, weights] : {std::pair{"greedy", SearchWeights{0, 1}}, std::pair{"weighted_astar_w3", SearchWeights{1, 3}},
                                      std::pair{"astar", SearchWeights{1, 1}}}) {
    LocalSearchSettings settings;
    settings.weights = weights;
    settings.shot_interval = 0;
    out << (first ? "" : ", ") << "\"" << name << "\": " << to_json(measure(table, free_space, model, settings, start, few));
    first = false;
  }
  out << "}";

  out << ", \"fig8\": " << fig8_json(generate_primitives(PointMassModel(test::fig8_limits())));
  out << "}\n";
  if (!json) std::cout << "local planner (JSON fields as in docs/benchmarks.md):\n";
  std::cout << out.str();
  return 0;
}

const bool registered = register_experiment(
    {"local", "local best-first planner: 200 subgoals 10-15 primitives away, free and obstacles, per heuristic; "
     "200 gate poses with and without analytic shots ('local gate_poses' runs only those)", run});

}  // namespace
}  // namespace slalom::bench
