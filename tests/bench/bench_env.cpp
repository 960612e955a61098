// slalom-bench env: the environment's query throughput (sparse block map against OctoMap's search() and
// the exact analytic shapes, same points, same run), the time to build the map for the default course and
// for geb079 (alone, and placed in the default course at its own resolution), and the time to sense an
// unknown obstacle into it. `--boxes N` and `--city` instead build the map of N random boxes in a 600 m
// world or of the generated city (5 km, 2000 buildings): one case a process, so peak RSS is that case's.
#include "bench.hpp"

#include "../support/city_generator.hpp"

#include "slalom/scene/analytic_space.hpp"
#include "slalom/scene/course_io.hpp"
#include "slalom/scene/environment.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace slalom::bench {
namespace {

using scene::Environment;
using scene::EnvironmentSettings;

constexpr int kRounds = 3;

// The machine is shared (load averages of 10-15 on 2 cores are common), so wall time over-states what a
// call costs: builds and updates report process CPU time beside wall time, and queries are timed in small
// batches whose fastest decile is taken (a batch that was not preempted).
struct Cost {
  double wall_ms = 1e300, cpu_ms = 1e300;  // best of kRounds
};

template <class F>
Cost cost_of(F&& f) {
  Cost c;
  for (int i = 0; i < kRounds; ++i) {
    const double cpu0 = process_cpu_ms();
    c.wall_ms = std::min(c.wall_ms, time_ms(f));
    c.cpu_ms = std::min(c.cpu_ms, process_cpu_ms() - cpu0);
  }
  return c;
}

// Nanoseconds per call of q: the fastest decile of batches of 1000 calls over the points. The results are
// summed so the calls are not optimised away.
template <class Q>
double ns_per_query(const std::vector<Eigen::Vector3d>& points, Q&& q, double& sink) {
  constexpr std::size_t kBatch = 1000;
  std::vector<double> batch_ns;
  for (std::size_t b = 0; b + kBatch <= points.size(); b += kBatch)
    batch_ns.push_back(time_ms([&] {
                         for (std::size_t i = b; i < b + kBatch; ++i) sink += q(points[i]);
                       }) *
                       1e6 / kBatch);
  return percentile(batch_ns, 10.0);
}

std::vector<Eigen::Vector3d> random_points(const scene::WorldBounds& w, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> out(n);
  for (auto& p : out) p = w.min + (w.max - w.min).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
  return out;
}

struct QueryTimes {
  double point_free = 0, octree_search = 0, analytic_point_free = 0, clearance = 0, analytic_clearance = 0,
         segment_free0 = 0, segment_free_m = 0, sphere_traced_default_m = 0, analytic_segment_free_m = 0;
};

QueryTimes time_queries(const Environment& env, const scene::AnalyticSpace* exact, std::size_t n, double seg_length,
                        double margin) {
  QueryTimes t;
  double sink = 0;
  const std::vector<Eigen::Vector3d> points = random_points(env.world(), n, 1);
  t.point_free = ns_per_query(points, [&](const Eigen::Vector3d& p) { return env.point_free(p); }, sink);
  t.octree_search = ns_per_query(points, [&](const Eigen::Vector3d& p) { return env.octree_occupied(p); }, sink);
  t.clearance = ns_per_query(points, [&](const Eigen::Vector3d& p) { return env.clearance(p, 10.0); }, sink);
  if (exact != nullptr) {
    t.analytic_point_free = ns_per_query(points, [&](const Eigen::Vector3d& p) { return exact->point_free(p); }, sink);
    t.analytic_clearance = ns_per_query(points, [&](const Eigen::Vector3d& p) { return exact->clearance(p, 10.0); }, sink);
  }
  // Segments of a lattice move's length in random directions from the same points.
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> ends(points.size() / 10);
  for (std::size_t i = 0; i < ends.size(); ++i)
    ends[i] = points[i] + Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * seg_length;
  const std::vector<Eigen::Vector3d> starts(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(ends.size()));
  const auto per_segment = [&](auto&& q) {
    std::size_t i = 0;
    return ns_per_query(starts, [&](const Eigen::Vector3d& a) { return q(a, ends[i++ % ends.size()]); }, sink);
  };
  t.segment_free0 = per_segment([&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return env.segment_free(a, b, 0.0); });
  t.segment_free_m = per_segment([&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return env.segment_free(a, b, margin); });
  // planning's default sphere tracing over our clearance(): what the override saves.
  t.sphere_traced_default_m = per_segment(
      [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return env.planning::SpaceQuery::segment_free(a, b, margin); });
  if (exact != nullptr)
    t.analytic_segment_free_m =
        per_segment([&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return exact->segment_free(a, b, margin); });
  if (sink == -1.0) std::cerr << "";
  return t;
}

std::string queries_json(const QueryTimes& t) {
  char s[768];
  std::snprintf(s, sizeof s,
                "{\"point_free_ns\": %.1f, \"octree_search_ns\": %.1f, \"analytic_point_free_ns\": %.1f, "
                "\"clearance_ns\": %.1f, \"analytic_clearance_ns\": %.1f, \"segment_free_margin0_ns\": %.1f, "
                "\"segment_free_margin_ns\": %.1f, \"default_sphere_traced_margin_ns\": %.1f, "
                "\"analytic_segment_free_margin_ns\": %.1f}",
                t.point_free, t.octree_search, t.analytic_point_free, t.clearance, t.analytic_clearance, t.segment_free0,
                t.segment_free_m, t.sphere_traced_default_m, t.analytic_segment_free_m);
  return s;
}

std::string footprint_json(const scene::MapFootprint& f) {
  char s[256];
  std::snprintf(s, sizeof s, "{\"occupied_voxels\": %zu, \"blocks\": %zu, \"field_blocks\": %zu, \"map_mb\": %.1f}",
                f.occupied_voxels, f.blocks, f.field_blocks, static_cast<double>(f.bytes) / 1e6);
  return s;
}

// Boxes of 4-30 m sides and 5-100 m heights anywhere in a 600 m world, the default course's kind of obstacle.
scene::Course random_boxes(int count, unsigned seed) {
  scene::Course c;
  c.world = {Eigen::Vector3d::Zero(), Eigen::Vector3d(600, 600, 200)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d size(4 + 26 * u(rng), 4 + 26 * u(rng), 5 + 95 * u(rng));
    const Eigen::Vector3d lo(u(rng) * (600 - size.x()), u(rng) * (600 - size.y()), 0.0);
    c.obstacles.push_back({scene::BoxShape{lo, lo + size}, true});
  }
  return c;
}

// One map build, timed once (the big cases take seconds; their process is theirs alone).
int run_build_case(const std::string& name, const scene::Course& course, const EnvironmentSettings& settings, bool json) {
  const double cpu0 = process_cpu_ms();
  std::optional<Environment> env;
  const double wall = time_ms([&] { env.emplace(course, std::filesystem::path{}, settings); });
  const double cpu = process_cpu_ms() - cpu0;
  const scene::MapFootprint f = env->footprint();
  if (json)
    std::printf("{\"case\": \"%s\", \"obstacles\": %zu, \"world\": [%.0f, %.0f, %.0f], \"resolution\": 1.0, "
                "\"clearance_cap\": %.1f, \"build\": {\"wall_ms\": %.1f, \"cpu_ms\": %.1f}, \"map\": %s, \"peak_rss_mb\": %.0f}\n",
                name.c_str(), course.obstacles.size(), course.world.max.x(), course.world.max.y(), course.world.max.z(),
                env->clearance_cap(), wall,
                cpu, footprint_json(f).c_str(), static_cast<double>(peak_rss_bytes()) / 1e6);
  else
    std::printf("%s: %zu obstacles, build %.1f ms (cpu %.1f), %zu voxels in %zu blocks (%zu with a field), %.1f MB, "
                "peak RSS %.0f MB\n",
                name.c_str(), course.obstacles.size(), wall, cpu, f.occupied_voxels, f.blocks, f.field_blocks,
                static_cast<double>(f.bytes) / 1e6, static_cast<double>(peak_rss_bytes()) / 1e6);
  return 0;
}

int run(std::span<const std::string_view> args, bool json) {
  std::size_t n = 1000000;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--queries" && i + 1 < args.size()) n = std::stoul(std::string(args[i + 1]));
    if (args[i] == "--boxes" && i + 1 < args.size()) {
      const int count = std::stoi(std::string(args[i + 1]));
      return run_build_case(std::to_string(count) + " boxes", random_boxes(count, 13), {}, json);
    }
    // The flight bench's city settings: a 6 m cap keeps the buildings' shells to the streets' scale.
    if (args[i] == "--city") return run_build_case("city", test::CityGenerator(13).make(), {1.0, 6.0}, json);
  }
  const std::filesystem::path assets = std::filesystem::path(SLALOM_SOURCE_DIR) / "assets";

  const scene::CourseLoad load = scene::load_course(assets / "courses/default.course.json");
  if (!load.ok()) {
    std::cerr << load.message();
    return 2;
  }
  const scene::Course& course = *load.course;
  const std::filesystem::path dir = assets / "courses";
  const Cost build_default = cost_of([&] { Environment(course, dir); });
  Environment env(course, dir);
  const scene::AnalyticSpace exact(course);
  const QueryTimes dq = time_queries(env, &exact, n, 13.3, 2.0);  // a lattice move, the runtime's margin

  // Sensing one unknown 15 m balloon with the sensor range: voxels, tree and distance field.
  const scene::Obstacle& balloon = *std::find_if(course.obstacles.begin(), course.obstacles.end(),
                                                 [](const scene::Obstacle& o) { return !o.known; });
  const Eigen::Vector3d near = std::get<scene::SphereShape>(balloon.shape).center + Eigen::Vector3d(50, 0, 0);
  Cost sense;
  for (int i = 0; i < kRounds; ++i) {
    Environment fresh(course, dir);
    const double cpu0 = process_cpu_ms();
    sense.wall_ms = std::min(sense.wall_ms, time_ms([&] { fresh.sense(near, course.aircraft.sensor_range); }));
    sense.cpu_ms = std::min(sense.cpu_ms, process_cpu_ms() - cpu0);
  }
  const Cost sense_nothing = cost_of([&] { env.sense({1, 1, 1}, 1.0); });

  scene::Course map;
  map.world = {Eigen::Vector3d(-8, -7.5, -0.3), Eigen::Vector3d(31, 7.4, 2.8)};
  map.octomap = scene::OctomapRef{(assets / "maps/geb079.bt").string()};
  const EnvironmentSettings fine{0.08, 2.0};
  const Cost build_geb = cost_of([&] { Environment(map, {}, fine); });
  const Environment geb(map, {}, fine);
  const QueryTimes gq = time_queries(geb, nullptr, n, 1.0, 0.2);  // indoors: 1 m moves, 0.2 m margin

  // Peak RSS so far: the cases main's dense build also ran (default course and geb079 alone), for a
  // like-for-like memory figure.
  const double peak_rss_dense_cases_mb = static_cast<double>(peak_rss_bytes()) / 1e6;
  // geb079 placed in the default course: obstacles at 1 m, the map at its own 0.08 m.
  scene::Course placed = course;
  placed.octomap = scene::OctomapRef{(assets / "maps/geb079.bt").string(), Eigen::Vector3d(250, 300, 0.3), 30.0};
  const Cost build_placed = cost_of([&] { Environment(placed, dir); });
  const Environment with_geb(placed, dir);
  const QueryTimes pq = time_queries(with_geb, nullptr, n, 13.3, 2.0);

  const auto cost_json = [](const Cost& c) {
    char b[96];
    std::snprintf(b, sizeof b, "{\"wall_ms\": %.2f, \"cpu_ms\": %.2f}", c.wall_ms, c.cpu_ms);
    return std::string(b);
  };
  if (json) {
    std::printf(
        "{\"queries\": %zu, \"default_course\": {\"resolution\": 1.0, \"clearance_cap\": %.1f, \"voxels\": %zu, "
        "\"build\": %s, \"sense_balloon\": %s, \"sense_nothing_in_range\": %s, \"queries_ns\": %s}, "
        "\"map\": %s, \"geb079\": {\"resolution\": 0.08, \"voxels\": %zu, \"build\": %s, \"queries_ns\": %s}, "
        "\"default_with_geb079\": {\"map_resolution\": %.2f, \"build\": %s, \"map\": %s, \"queries_ns\": %s}, "
        "\"peak_rss_mb_dense_cases\": %.0f, \"peak_rss_mb\": %.0f}\n",
        n, env.clearance_cap(), env.voxel_count(), cost_json(build_default).c_str(), cost_json(sense).c_str(),
        cost_json(sense_nothing).c_str(), queries_json(dq).c_str(), footprint_json(env.footprint()).c_str(),
        geb.voxel_count(), cost_json(build_geb).c_str(), queries_json(gq).c_str(), with_geb.finest_resolution(),
        cost_json(build_placed).c_str(), footprint_json(with_geb.footprint()).c_str(), queries_json(pq).c_str(),
        peak_rss_dense_cases_mb, static_cast<double>(peak_rss_bytes()) / 1e6);
    return 0;
  }
  const auto table = [](const char* name, const QueryTimes& t) {
    std::printf("%s (ns/query)\n  point_free %.1f   octree search %.1f   analytic point_free %.1f\n"
                "  clearance %.1f   analytic clearance %.1f\n"
                "  segment_free margin 0: %.1f   margin m: %.1f   default sphere tracing margin m: %.1f   analytic: %.1f\n",
                name, t.point_free, t.octree_search, t.analytic_point_free, t.clearance, t.analytic_clearance,
                t.segment_free0, t.segment_free_m, t.sphere_traced_default_m, t.analytic_segment_free_m);
  };
  std::printf("default course, 1 m: %zu voxels, build %.1f ms (cpu %.1f), sense a balloon %.2f ms (cpu %.2f), "
              "nothing in range %.4f ms\n",
              env.voxel_count(), build_default.wall_ms, build_default.cpu_ms, sense.wall_ms, sense.cpu_ms,
              sense_nothing.wall_ms);
  table("default course", dq);
  std::printf("geb079, 0.08 m: %zu voxels, build %.1f ms (cpu %.1f)\n", geb.voxel_count(), build_geb.wall_ms,
              build_geb.cpu_ms);
  table("geb079", gq);
  std::printf("default course with geb079 at %.2f m: build %.1f ms (cpu %.1f)\n", with_geb.finest_resolution(),
              build_placed.wall_ms, build_placed.cpu_ms);
  table("default course with geb079", pq);
  return 0;
}

const bool registered = register_experiment(
    {"env", "environment: point/clearance/segment query ns (dense vs OctoMap vs analytic), map build, sense", run});

}  // namespace
}  // namespace slalom::bench
