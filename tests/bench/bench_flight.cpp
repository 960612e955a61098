// slalom-bench flight: the two-phase runtime end to end on shipped courses (issue 4), per aircraft model.
// `--city` flies the generated city instead (issue 13: 5 km, 2000 buildings, 10 gates); `--geb079` the
// default course with the geb079 scan placed in it at its own resolution; `--traffic [--count N]
// [--first SEED]` N crossing-traffic courses (issue 17, tests/support/traffic_course_generator.hpp, a
// fifth of them the F-16's), each checked by the flight checker, with the replan latency (wall and CPU)
// over all of them and over the default and ten-gates courses (point-mass) flown in the same run.
#include "bench.hpp"

#include "../support/city_generator.hpp"
#include "../support/flight_checker.hpp"
#include "../support/traffic_course_generator.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/course_io.hpp"

#include <charconv>
#include <limits>
#include <map>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace slalom::bench {
namespace {

namespace fs = std::filesystem;

nlohmann::json fly(const std::string& name, const scene::Course& course, const fs::path& dir, const std::string& model,
                   const scene::EnvironmentSettings& environment = {}) {
  scene::FlightOptions options;
  options.aircraft_model = model;
  options.environment = environment;
  scene::CourseFlight flight;
  // Wall time of everything `slalom plan` does but writing files: primitives, map, global plan, flight.
  const double cpu0 = process_cpu_ms();
  const double total_ms = time_ms([&] { flight = scene::fly_course(course, dir, options); });
  const double total_cpu_ms = process_cpu_ms() - cpu0;
  const auto& r = flight.result;
  std::vector<double> replan_ms, replan_cpu_ms;
  for (const auto& e : r.events)
    if (e.kind != planning::runtime::PlanEvent::Kind::global_initial && e.kind != planning::runtime::PlanEvent::Kind::emergency) {
      replan_ms.push_back(e.time_ms);
      replan_cpu_ms.push_back(e.cpu_ms);
    }
  std::size_t detours = 0, detoured_obstacles = 0;
  for (const auto& e : r.traffic) {
    detours += e.detours;
    detoured_obstacles += e.detours > 0 ? 1 : 0;
  }
  return {
      {"course", name},
      {"traffic_detours", detours},
      {"traffic_detoured_obstacles", detoured_obstacles},
      {"reason", r.reason},
      {"trajectory_csv", r.traffic.empty() ? std::string() : scene::trajectory_csv(r)},
      {"replan_ms", replan_ms},
      {"replan_cpu_ms", replan_cpu_ms},
      {"model", model},
      {"status", planning::runtime::to_string(r.status)},
      {"gates_passed", r.gates_passed.size()},
      {"gates", course.gates.size()},
      {"replans", r.replans},
      {"plan_and_fly_ms", total_ms},
      {"plan_and_fly_cpu_ms", total_cpu_ms},
      {"flight_time_s", r.trajectory.empty() ? 0.0 : r.trajectory.back().t},
      {"global_time_ms", r.global_time_ms},
      {"local_time_ms", r.local_time_ms},
      {"planning_calls", replan_ms.size()},
      {"replan_ms_p50", percentile(replan_ms, 50)},
      {"replan_ms_p99", percentile(replan_ms, 99)},
      {"replan_ms_max", replan_ms.empty() ? 0.0 : *std::max_element(replan_ms.begin(), replan_ms.end())},
      {"replan_cpu_ms_p99", percentile(replan_cpu_ms, 99)},
      {"emergency_update_ms_p50", percentile(r.emergency_update_ms, 50)},
      {"emergency_update_ms_p99", percentile(r.emergency_update_ms, 99)},
      {"peak_rss_mb", static_cast<double>(peak_rss_bytes()) / 1e6},
  };
}

int run(std::span<const std::string_view> args, bool json) {
  std::vector<std::string> models{"point-mass", "f16"};
  const fs::path courses = fs::path(SLALOM_SOURCE_DIR) / "assets/courses";
  const auto load = [&](const char* name) {
    auto l = scene::load_course(courses / name);
    if (!l.ok()) throw std::runtime_error(l.message());
    return *l.course;
  };
  nlohmann::json out = {{"flights", nlohmann::json::array()}};
  const std::string_view which = args.empty() ? "" : args[0];
  if (which == "--city") {
    // The city's streets are 30 m wide: a 6 m clearance cap keeps the map's shells to the streets' scale.
    out["flights"].push_back(fly("city 13", test::CityGenerator(13).make(), {}, "point-mass", {1.0, 6.0}));
  } else if (which == "--geb079") {
    scene::Course c = load("default.course.json");
    c.octomap = scene::OctomapRef{(fs::path(SLALOM_SOURCE_DIR) / "assets/maps/geb079.bt").string(),
                                  Eigen::Vector3d(250, 300, 0.3), 30.0};
    out["flights"].push_back(fly("default + geb079", c, courses, "point-mass"));
  } else if (which == "--traffic") {
    std::uint32_t count = 50, first = 1;
    for (std::size_t i = 1; i + 1 < args.size(); i += 2) {
      std::uint32_t value = 0;
      if (std::from_chars(args[i + 1].data(), args[i + 1].data() + args[i + 1].size(), value).ec != std::errc{} ||
          (args[i] != "--count" && args[i] != "--first")) {
        std::cerr << "slalom-bench flight --traffic: expected --count N or --first SEED, got " << args[i] << "\n";
        return 2;
      }
      (args[i] == "--count" ? count : first) = value;
    }
    nlohmann::json& traffic = out["traffic"];
    std::size_t clean = 0, movers = 0, blind_hits = 0, detoured = 0;
    double closest = std::numeric_limits<double>::infinity();
    // Replan latency per model: the F-16's shots fly its full dynamics (a replan p99 of 14-19 ms on the
    // static courses already), the point-mass's do not.
    std::map<std::string, std::vector<double>> wall, cpu;
    traffic["unclean"] = nlohmann::json::array();
    for (std::uint32_t seed = first; seed < first + count; ++seed) {
      test::TrafficCourseGenerator generator(seed);
      const scene::Course course = generator.make();
      auto f = fly("traffic " + std::to_string(seed), course, {}, course.aircraft.model);
      for (const auto& ms : f["replan_ms"]) wall[course.aircraft.model].push_back(ms.get<double>());
      for (const auto& ms : f["replan_cpu_ms"]) cpu[course.aircraft.model].push_back(ms.get<double>());
      // The checker sees the trajectory.csv text of each flight: flown in traffic, and blind (which timed it).
      const auto limits = course.aircraft.model == "f16" ? test::FlightLimits::f16() : test::FlightLimits::of(course.aircraft);
      const auto check_csv = [&](const std::string& text) {
        std::istringstream csv(text);
        return test::check_flight(course, test::parse_trajectory(csv, "trajectory.csv"), limits);
      };
      const auto flown = check_csv(f["trajectory_csv"].get<std::string>());
      const auto blind = check_csv(scene::trajectory_csv(generator.blind_flight()));
      for (std::size_t j = 0; j < course.obstacles.size(); ++j) {
        ++movers;
        blind_hits += blind.closest_moving[j] <= 0.0 ? 1 : 0;
        closest = std::min(closest, flown.closest_moving[j]);
      }
      detoured += f["traffic_detoured_obstacles"].get<std::size_t>();
      const bool ok = f["status"] == "ok" && flown.gates_passed == course.gates.size() && flown.violations.empty();
      clean += ok ? 1 : 0;
      if (!ok)
        traffic["unclean"].push_back({{"seed", seed}, {"model", course.aircraft.model}, {"status", f["status"]}, {"reason", f["reason"]},
                                      {"violation", flown.violations.empty() ? std::string() : flown.violations.front()}});
      out["flights"].push_back(std::move(f));
    }
    traffic["first_seed"] = first;
    traffic["courses"] = count;
    traffic["clean"] = clean;
    traffic["moving_obstacles"] = movers;
    traffic["blind_hits"] = blind_hits;
    traffic["detoured_obstacles"] = detoured;
    traffic["closest_approach_m"] = closest;
    // The reference in the same run: the static courses' replans, per model.
    std::map<std::string, std::vector<double>> reference_wall, reference_cpu;
    for (const std::string model : {"point-mass", "f16"})
      for (const char* name : {"default.course.json", "ten-gates.course.json"}) {
        auto f = fly(name, load(name), courses, model);
        for (const auto& ms : f["replan_ms"]) reference_wall[model].push_back(ms.get<double>());
        for (const auto& ms : f["replan_cpu_ms"]) reference_cpu[model].push_back(ms.get<double>());
        out["flights"].push_back(std::move(f));
      }
    for (const std::string model : {"point-mass", "f16"}) {
      const auto& w = wall[model];
      const auto& c = cpu[model];
      traffic[model] = {
          {"replans", w.size()},
          {"replan_ms_p50", percentile(w, 50)},
          {"replan_ms_p99", percentile(w, 99)},
          {"replan_ms_max", w.empty() ? 0.0 : *std::max_element(w.begin(), w.end())},
          {"replan_cpu_ms_p50", percentile(c, 50)},
          {"replan_cpu_ms_p99", percentile(c, 99)},
          {"replan_cpu_ms_max", c.empty() ? 0.0 : *std::max_element(c.begin(), c.end())},
          {"reference_replan_ms_p99", percentile(reference_wall[model], 99)},
          {"reference_replan_cpu_ms_p99", percentile(reference_cpu[model], 99)},
      };
    }
  } else {
    if (which == "--point-mass-only") models = {"point-mass"};
    for (const auto& model : models)
      for (const char* name : {"default.course.json", "ten-gates.course.json"}) out["flights"].push_back(fly(name, load(name), courses, model));
  }
  for (auto& f : out["flights"]) {  // summarised above and in the percentiles
    f.erase("replan_ms");
    f.erase("replan_cpu_ms");
    f.erase("trajectory_csv");
  }
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& f : out["flights"])
      std::cout << f["course"].get<std::string>() << " [" << f["model"].get<std::string>() << "]: " << f["status"].get<std::string>()
                << ", plan+fly " << f["plan_and_fly_ms"].get<double>() << " ms, replan p50/p99 "
                << f["replan_ms_p50"].get<double>() << "/" << f["replan_ms_p99"].get<double>() << " ms, emergency p99 "
                << f["emergency_update_ms_p99"].get<double>() << " ms\n";
    if (out.contains("traffic")) std::cout << "traffic: " << out["traffic"].dump() << "\n";
  }
  return 0;
}

const bool registered = register_experiment(
    {"flight",
     "plan and fly the default and the 10-gate course (both aircraft models): wall time, replan and emergency latency; "
     "--traffic [--count N=50] [--first SEED=1] crossing-traffic courses, checked",
     run});

}  // namespace
}  // namespace slalom::bench
