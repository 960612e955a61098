// slalom-bench global [--json] [--queries N] [--part table|growth|steep]: the paper's Table I (Euclidean vs precomputed h*
// on a 50^3 lattice with obstacles, random start and goal nodes from a fixed seed), the precompute time
// of each table, how far the paper's outside-region rule overestimates, how the cost grows with the
// world (100^3, 200^3 corner to corner), and the F-16's initial plan on legs steeper than its climb
// limit, with and without the helix move.

#include "bench.hpp"

#include "../planning/global_test_world.hpp"
#include "slalom/planning/f16/f16_aircraft_model.hpp"
#include "slalom/planning/global_planner.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <tuple>

namespace slalom::bench {
namespace {

using namespace slalom::planning;
using planning::testing::Box;
using planning::testing::BoxWorld;

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string one;
  f >> one;
  return one.empty() ? "?" : one;
}

// The obstacle field, in units of the world edge so that it scales with the world: 40 towers standing
// on the ground (footprint 4-16 % of the edge, height 10-60 %) and 10 floating slabs (10-30 % by 10-30 %,
// 2-6 % thick), from seed 1.
std::vector<Box> obstacle_field(const Eigen::Vector3d& world) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Box> boxes;
  const auto place = [&](double sx, double sy, double sz, bool on_ground) {
    const Eigen::Vector3d size(sx * world.x(), sy * world.y(), sz * world.z());
    Eigen::Vector3d lo(u(rng) * (world.x() - size.x()), u(rng) * (world.y() - size.y()),
                       on_ground ? 0.0 : u(rng) * (world.z() - size.z()));
    boxes.push_back({lo, lo + size});
  };
  for (int n = 0; n < 40; ++n) place(0.04 + 0.12 * u(rng), 0.04 + 0.12 * u(rng), 0.1 + 0.5 * u(rng), true);
  for (int n = 0; n < 10; ++n) place(0.1 + 0.2 * u(rng), 0.1 + 0.2 * u(rng), 0.02 + 0.04 * u(rng), false);
  return boxes;
}

struct World {
  LatticeGeometry geometry;
  std::unique_ptr<BoxWorld> space;
  std::unique_ptr<LatticeOccupancy> occupancy;
  SuccessorTable successors{VerticalPolicy::successive};
};

constexpr double kMargin = 1.0;

std::unique_ptr<World> make_world(int cells) {
  auto w = std::make_unique<World>();
  const Eigen::Vector3d cell = lattice_cell_size(AircraftLimits{}, VerticalPolicy::successive);
  const Eigen::Vector3d size = Eigen::Vector3d::Constant(cells).cwiseProduct(cell);
  w->geometry = LatticeGeometry::fit(Eigen::Vector3d::Zero(), size, cell);
  w->space = std::make_unique<BoxWorld>(Eigen::Vector3d::Zero(), size, obstacle_field(size));
  w->occupancy = std::make_unique<LatticeOccupancy>(w->geometry, *w->space, kMargin);
  return w;
}

double blocked_fraction(const World& w) {
  std::uint32_t blocked = 0;
  for (std::uint32_t i = 0; i < w.geometry.cell_count(); ++i) blocked += !w.occupancy->cell_free(w.geometry.cell(i));
  return static_cast<double>(blocked) / w.geometry.cell_count();
}

// Random start and goal nodes: free cells, a startable start direction, a goal that can be entered and
// left along its direction.
std::vector<GlobalQuery> random_queries(const World& w, int count) {
  std::mt19937 rng(42);
  const Eigen::Vector3i n = w.geometry.counts;
  std::vector<GlobalQuery> out;
  const auto random_cell = [&] {
    return Eigen::Vector3i(std::uniform_int_distribution<int>(0, n.x() - 1)(rng),
                           std::uniform_int_distribution<int>(0, n.y() - 1)(rng),
                           std::uniform_int_distribution<int>(0, n.z() - 1)(rng));
  };
  std::uniform_int_distribution<int> dir(0, 25);
  while (static_cast<int>(out.size()) < count) {
    GlobalQuery q;
    q.start = {random_cell(), Direction26::from_index(dir(rng))};
    const LatticeNode goal{random_cell(), Direction26::from_index(dir(rng))};
    const Eigen::Vector3i before = goal.cell - goal.direction.offset();
    if (!can_start_with(q.start.direction, VerticalPolicy::successive) || !w.occupancy->cell_free(q.start.cell) ||
        !can_pass_gate_with(goal.direction, VerticalPolicy::successive) || !w.geometry.contains(before) ||
        !w.occupancy->move_free(before, goal.direction) || !w.occupancy->move_free(goal.cell, goal.direction))
      continue;
    q.gates = {goal};
    out.push_back(q);
  }
  return out;
}

constexpr int kLongLegCells = 32;  // global_search.cpp's threshold, to split the rows' times by leg length

struct HeuristicRow {
  std::string name;
  double precompute_ms = 0, precompute_cpu_ms = 0;
  int found = 0, suboptimal = 0;
  double worst_excess = 0;  // largest (cost / optimal cost - 1) over the queries
  std::vector<double> expanded, revisited, generated, time_ms, cpu_ms;
  std::vector<double> time_ms_short, time_ms_long;  // legs up to / beyond 32 cells across
};

// Steep legs for the F-16 (10-degree climb limit), where the lattice must spiral.
struct SteepRow {
  std::string name;
  bool helix;
  GlobalHeuristicKind kind;
  std::vector<double> time_ms, expanded;
  int found = 0, runs = 0;
  double cost_sum = 0;
};

// Issue 12's course (the leg G1 -> G2 climbs 146 m over 295 m, G2 -> G3 descends 56 m over 250 m) and
// `fresh` random two-gate courses in the same world, seed 7: gates 200-450 m apart in plan view at any
// heading, climbing or descending 0.25-0.6 of that distance (14-31 degrees).
std::vector<GlobalPlanRequest> steep_requests(const AircraftLimits& limits, const BoxWorld& space, int fresh) {
  GlobalPlanRequest base;
  base.world_max = {650, 650, 300};
  base.limits = limits;
  base.space = &space;
  std::vector<GlobalPlanRequest> out;
  GlobalPlanRequest issue = base;
  issue.start = {{60, 300, 60}, 0.0, 0.0};
  issue.gates = {{{260, 300, 60}, {1, 0, 0}}, {{555, 300, 206}, {1, 0, 0}}, {{400, 500, 150}, {-1, 0, 0}}};
  out.push_back(issue);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  while (static_cast<int>(out.size()) < fresh + 1) {
    const double yaw = 2 * std::numbers::pi * u(rng), gate_yaw = 2 * std::numbers::pi * u(rng);
    const double distance = 200 + 250 * u(rng), climb = (u(rng) < 0.5 ? -1 : 1) * distance * (0.25 + 0.35 * u(rng));
    const Eigen::Vector3d a(80 + 490 * u(rng), 80 + 490 * u(rng), climb > 0 ? 40 + 40 * u(rng) : 220 + 40 * u(rng));
    const Eigen::Vector3d b = a + Eigen::Vector3d(distance * std::cos(yaw), distance * std::sin(yaw), climb);
    if ((b.head<2>().array() < 80).any() || (b.head<2>().array() > 570).any() || b.z() < 30 || b.z() > 270) continue;
    GlobalPlanRequest r = base;
    r.start = {a, gate_yaw, 0.0};
    r.gates = {{b, Eigen::Vector3d(std::cos(gate_yaw + 1), std::sin(gate_yaw + 1), 0)}};
    out.push_back(r);
  }
  return out;
}

struct GrowthRow {
  int cells;
  std::string heuristic;
  SearchStatus status;
  SearchStats stats;
  double time_ms, cpu_ms, cost, peak_rss_mb;
};

// Over offsets outside region `small` and inside `truth` (exact there), how much the paper's rule
// overestimates the free-lattice optimum.
struct Admissibility {
  int region, truth_region;
  std::size_t entries = 0, over = 0;
  double max_over_m = 0, max_ratio = 1;
};

Admissibility paper_rule_admissibility(const CostToGoTable& small, const CostToGoTable& truth) {
  Admissibility a{small.region(), truth.region()};
  const int r = truth.radius();
  for (const Direction26 start : {Direction26(1, 0, 0), Direction26(1, 1, 0), Direction26(1, 0, 1), Direction26(1, 1, 1)})
    for (int z = -r; z <= r; ++z)
      for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) {
          const Eigen::Vector3i o(x, y, z);
          if (small.in_region(o)) continue;
          for (const Direction26 e : Direction26::all()) {
            const double t = truth.cost(start, o, e);
            if (!std::isfinite(t)) continue;
            const double p = small.paper_estimate(start, o, e);
            ++a.entries;
            if (p > t + 1e-9) {
              ++a.over;
              a.max_over_m = std::max(a.max_over_m, p - t);
              a.max_ratio = std::max(a.max_ratio, p / t);
            }
          }
        }
  return a;
}

int run_global(std::span<const std::string_view> args, bool json) {
  int queries = 100;
  std::string part = "all";  // table | growth | all
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == "--queries") queries = std::stoi(std::string(args[i + 1]));
    if (args[i] == "--part") part = std::string(args[i + 1]);
  }
  if (part == "growth" || part == "steep") queries = 0;
  const std::string load = load_average();

  // Table I.
  auto world = make_world(50);
  const double blocked = blocked_fraction(*world);
  const double warm_ms = time_ms([&] {
    for (std::uint32_t i = 0; i < world->geometry.cell_count(); ++i)
      for (const Direction26 d : Direction26::all()) world->occupancy->move_free(world->geometry.cell(i), d);
  });
  const std::vector<GlobalQuery> qs = random_queries(*world, queries);
  const Eigen::Vector3d cell = world->geometry.cell_size;

  struct Variant {
    std::string name;
    GlobalHeuristicKind kind;
    int region;
  };
  const std::vector<Variant> variants = {
      {"euclidean", GlobalHeuristicKind::euclidean, 0},
      {"precomputed-9", GlobalHeuristicKind::precomputed, 9},
      {"precomputed-15", GlobalHeuristicKind::precomputed, 15},
      {"precomputed-21", GlobalHeuristicKind::precomputed, 21},
      {"precomputed-admissible-9", GlobalHeuristicKind::precomputed_admissible, 9},
      {"precomputed-admissible-15", GlobalHeuristicKind::precomputed_admissible, 15},
      {"obstacle-aware-9", GlobalHeuristicKind::obstacle_aware, 9},
      {"per-leg-9", GlobalHeuristicKind::per_leg, 9},
  };
  std::map<int, std::shared_ptr<const CostToGoTable>> tables;
  std::vector<HeuristicRow> rows;
  std::vector<double> optimal(qs.size(), std::nan(""));  // -1: unreachable
  GlobalSearch search;
  for (const Variant& v : variants) {
    if (part == "growth" && v.region != 9 && v.region != 21) continue;  // only the tables the admissibility check needs
    HeuristicRow row;
    row.name = v.name;
    std::shared_ptr<const CostToGoTable> table;
    if (v.region > 0) {
      auto& t = tables[v.region];
      if (!t) {
        const double c0 = thread_cpu_ms();
        row.precompute_ms = time_ms([&] { t = std::make_shared<const CostToGoTable>(v.region, VerticalPolicy::successive, cell); });
        row.precompute_cpu_ms = thread_cpu_ms() - c0;
      }
      table = t;
    }
    const GlobalHeuristic h(v.kind, cell, table);
    for (std::size_t q = 0; q < qs.size(); ++q) {
      if (!std::isnan(optimal[q]) && optimal[q] < 0) continue;  // unreachable: Euclidean A* proved it
      const GlobalProblem problem(*world->occupancy, world->successors, h, qs[q]);
      const double c0 = thread_cpu_ms();
      const double ms = time_ms([&] {
        search.reset(problem);
        search.run();
      });
      if (search.status() != SearchStatus::found) {
        // Table I averages solvable queries; an unreachable goal only tells how big the lattice is.
        if (v.kind == GlobalHeuristicKind::euclidean) optimal[q] = -1.0;
        continue;
      }
      row.cpu_ms.push_back(thread_cpu_ms() - c0);
      row.time_ms.push_back(ms);
      const bool long_leg = (qs[q].gates[0].cell - qs[q].start.cell).head<2>().cwiseAbs().maxCoeff() > kLongLegCells;  // as per-leg decides
      (long_leg ? row.time_ms_long : row.time_ms_short).push_back(ms);
      row.expanded.push_back(static_cast<double>(search.stats().expanded));
      row.revisited.push_back(static_cast<double>(search.stats().revisited));
      row.generated.push_back(static_cast<double>(search.stats().generated));
      ++row.found;
      const double cost = search.node(search.goal_node()).g;
      if (v.kind == GlobalHeuristicKind::euclidean) optimal[q] = cost;
      if (!std::isnan(optimal[q]) && cost > optimal[q] + 1e-6) {
        ++row.suboptimal;
        row.worst_excess = std::max(row.worst_excess, cost / optimal[q] - 1.0);
      }
    }
    std::cerr << "global: " << row.name << ": " << mean(row.expanded) << " expanded, " << mean(row.time_ms)
              << " ms mean\n";  // progress: the whole run takes minutes on a loaded machine
    if (row.found > 0) rows.push_back(std::move(row));
  }
  const Admissibility adm = paper_rule_admissibility(*tables[9], *tables[21]);

  // Growth: corner to corner through the facade (lattice set-up, lazy occupancy and search).
  std::vector<GrowthRow> growth;
  world.reset();
  for (const int n : {100, 200}) {
    if (part == "table" || part == "steep") break;
    const Eigen::Vector3d size = Eigen::Vector3d::Constant(n).cwiseProduct(cell);
    const BoxWorld space(Eigen::Vector3d::Zero(), size, obstacle_field(size));
    GlobalPlanRequest request;
    request.world_max = size;
    request.start = {cell * 2.5, 0.0, 0.0};
    request.gates = {{size - cell * 3.5, Eigen::Vector3d(1, 1, 0)}};
    request.space = &space;
    request.settings.clearance_margin = kMargin;
    GlobalPlanner planner;
    // Obstacle-aware first: peak RSS is a high-water mark, so its row shows its own peak.
    for (const GlobalHeuristicKind kind : {GlobalHeuristicKind::obstacle_aware, GlobalHeuristicKind::per_leg,
                                           GlobalHeuristicKind::precomputed, GlobalHeuristicKind::precomputed_admissible}) {
      if (n == 200 && kind == GlobalHeuristicKind::precomputed_admissible) continue;  // minutes on this machine
      request.settings.heuristic = kind;
      planner.table_for(request);  // precomputed once per planner, not part of the query
      const double c0 = thread_cpu_ms();
      const GlobalPlanResult r = planner.plan(request);
      growth.push_back({n, std::string(to_string(kind)) + "-9", r.status, r.stats, r.time_ms, thread_cpu_ms() - c0, r.cost,
                        peak_rss_bytes() / 1048576.0});
      std::cerr << "global: " << n << "^3 " << growth.back().heuristic << ": " << r.stats.expanded << " expanded, "
                << r.time_ms << " ms\n";
    }
  }

  // Steep legs: the F-16's measured limits, the initial plan as `slalom plan` makes it (2 M expansions).
  std::vector<SteepRow> steep;
  if (part == "all" || part == "steep") {
    const AircraftLimits f16 = f16::f16_limits(f16::F16ModelConfig{}, 2.0);
    const BoxWorld space(Eigen::Vector3d::Zero(), {650, 650, 300});
    const std::vector<GlobalPlanRequest> requests = steep_requests(f16, space, 10);
    for (const auto& [name, helix, kind] : {std::tuple{"helix, precomputed", true, GlobalHeuristicKind::precomputed},
                                            std::tuple{"helix, per-leg", true, GlobalHeuristicKind::per_leg},
                                            std::tuple{"no helix, precomputed", false, GlobalHeuristicKind::precomputed}}) {
      SteepRow row;
      row.name = name;
      row.helix = helix;
      row.kind = kind;
      steep.push_back(row);
    }
    GlobalPlanner planner;
    for (SteepRow& row : steep)
      for (std::size_t i = 0; i < requests.size(); ++i) {
        if (!row.helix && i > 0) break;  // 2 M expansions: the issue's course only
        GlobalPlanRequest r = requests[i];
        r.settings.helix_moves = row.helix;
        r.settings.heuristic = row.kind;
        planner.table_for(r);
        const GlobalPlanResult p = planner.plan(r, StopCondition::after_expansions(2'000'000));
        ++row.runs;
        row.time_ms.push_back(p.time_ms);
        row.expanded.push_back(static_cast<double>(p.stats.expanded));
        if (p.status == SearchStatus::found) {
          ++row.found;
          row.cost_sum += p.cost;
        }
        std::cerr << "global: steep " << i << " " << row.name << ": " << to_string(p.status) << ", "
                  << p.stats.expanded << " expanded, " << p.time_ms << " ms, " << p.helices << " helices\n";
      }
  }

  std::ostringstream out;
  out << std::setprecision(6);
  if (json) {
    out << "{\"machine\": {\"cores\": 2, \"load_average_1min\": " << load << "},\n";
    out << " \"grid\": {\"cells\": [50, 50, 50], \"cell_size_m\": [" << cell.x() << ", " << cell.y() << ", " << cell.z()
        << "], \"policy\": \"successive\", \"blocked_cell_fraction\": " << blocked << ", \"queries\": " << qs.size()
        << ", \"seed\": 42, \"unreachable_queries\": " << std::count(optimal.begin(), optimal.end(), -1.0)
        << ", \"occupancy_warmup_ms\": " << warm_ms << "},\n";
    out << " \"heuristics\": [\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const HeuristicRow& r = rows[i];
      out << "  {\"name\": \"" << r.name << "\", \"expanded_mean\": " << mean(r.expanded)
          << ", \"revisited_mean\": " << mean(r.revisited) << ", \"generated_mean\": " << mean(r.generated)
          << ", \"time_ms_mean\": " << mean(r.time_ms) << ", \"time_ms_median\": " << median(r.time_ms)
          << ", \"cpu_ms_mean\": " << mean(r.cpu_ms) << ", \"cpu_ms_median\": " << median(r.cpu_ms)
          << ", \"found\": " << r.found << ", \"suboptimal\": " << r.suboptimal
          << ", \"worst_cost_excess\": " << r.worst_excess << ", \"precompute_ms\": " << r.precompute_ms
          << ", \"precompute_cpu_ms\": " << r.precompute_cpu_ms << ", \"time_ms_median_short_legs\": "
          << median(r.time_ms_short) << ", \"time_ms_median_long_legs\": " << median(r.time_ms_long) << "}"
          << (i + 1 < rows.size() ? "," : "") << "\n";
    }
    out << " ],\n \"paper_rule_admissibility\": {\"region\": " << adm.region << ", \"truth_region\": " << adm.truth_region
        << ", \"entries\": " << adm.entries << ", \"overestimated\": " << adm.over << ", \"max_over_m\": " << adm.max_over_m
        << ", \"max_ratio\": " << adm.max_ratio << "},\n \"growth\": [\n";
    for (std::size_t i = 0; i < growth.size(); ++i) {
      const GrowthRow& g = growth[i];
      out << "  {\"cells\": " << g.cells << ", \"heuristic\": \"" << g.heuristic << "\", \"status\": \""
          << to_string(g.status) << "\", \"expanded\": " << g.stats.expanded << ", \"revisited\": " << g.stats.revisited
          << ", \"generated\": " << g.stats.generated << ", \"time_ms\": " << g.time_ms << ", \"cpu_ms\": " << g.cpu_ms
          << ", \"cost_m\": " << g.cost << ", \"peak_rss_mb\": " << g.peak_rss_mb << "}"
          << (i + 1 < growth.size() ? "," : "") << "\n";
    }
    out << " ],\n \"steep_f16\": [\n";
    for (std::size_t i = 0; i < steep.size(); ++i) {
      const SteepRow& r = steep[i];
      out << "  {\"name\": \"" << r.name << "\", \"runs\": " << r.runs << ", \"found\": " << r.found
          << ", \"issue_course_ms\": " << (r.time_ms.empty() ? 0.0 : r.time_ms[0])
          << ", \"issue_course_expanded\": " << (r.expanded.empty() ? 0.0 : r.expanded[0])
          << ", \"time_ms_median\": " << median(r.time_ms) << ", \"time_ms_max\": "
          << (r.time_ms.empty() ? 0.0 : *std::max_element(r.time_ms.begin(), r.time_ms.end()))
          << ", \"expanded_median\": " << median(r.expanded) << "}" << (i + 1 < steep.size() ? "," : "") << "\n";
    }
    out << " ]}\n";
  } else {
    out << "Table I: 50^3 cells, successive, " << qs.size() << " random queries (seed 42), " << blocked * 100
        << " % cells blocked, load " << load << "\n";
    out << std::left << std::setw(28) << "heuristic" << std::right << std::setw(11) << "expanded" << std::setw(11)
        << "revisited" << std::setw(10) << "mean ms" << std::setw(10) << "med ms" << std::setw(10) << "cpu med"
        << std::setw(8) << "subopt" << std::setw(12) << "table ms" << "\n";
    for (const HeuristicRow& r : rows)
      out << std::left << std::setw(28) << r.name << std::right << std::setw(11) << mean(r.expanded) << std::setw(11)
          << mean(r.revisited) << std::setw(10) << mean(r.time_ms) << std::setw(10) << median(r.time_ms) << std::setw(10)
          << median(r.cpu_ms) << std::setw(8) << r.suboptimal << std::setw(12) << r.precompute_ms << "\n";
    out << "paper rule, region " << adm.region << " vs exact " << adm.truth_region << ": " << adm.over << " of "
        << adm.entries << " entries overestimated, by up to " << adm.max_over_m << " m (x" << adm.max_ratio << ")\n";
    for (const GrowthRow& g : growth)
      out << g.cells << "^3 corner to corner, " << g.heuristic << ": " << to_string(g.status) << ", "
          << g.stats.expanded << " expanded, " << g.time_ms << " ms (cpu " << g.cpu_ms << "), peak RSS " << g.peak_rss_mb
          << " MB\n";
    for (const SteepRow& r : steep)
      out << "steep F-16 legs, " << r.name << ": " << r.found << "/" << r.runs << " found, issue course "
          << (r.time_ms.empty() ? 0.0 : r.time_ms[0]) << " ms, median " << median(r.time_ms) << " ms, max "
          << (r.time_ms.empty() ? 0.0 : *std::max_element(r.time_ms.begin(), r.time_ms.end())) << " ms\n";
  }
  std::cout << out.str();
  return 0;
}

const bool registered = register_experiment(
    {"global", "Table I: global A* with Euclidean vs precomputed h*, table precompute, 100^3 and 200^3 growth",
     run_global});

}  // namespace
}  // namespace slalom::bench
