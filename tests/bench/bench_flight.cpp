// slalom-bench flight: the two-phase runtime end to end on shipped courses (issue 4), per aircraft model.
// `--city` flies the generated city instead (issue 13: 5 km, 2000 buildings, 10 gates); `--geb079` the
// default course with the geb079 scan placed in it at its own resolution; `--traffic` the first 20
// crossing-traffic courses (issue 17, tests/support/traffic_course_generator.hpp), with the replan
// latency over all of them.
#include "bench.hpp"

#include "../support/city_generator.hpp"
#include "../support/traffic_course_generator.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/course_io.hpp"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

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
  std::vector<double> replan_ms;
  for (const auto& e : r.events)
    if (e.kind != planning::runtime::PlanEvent::Kind::global_initial) replan_ms.push_back(e.time_ms);
  std::size_t detours = 0;
  for (const auto& e : r.traffic) detours += e.detours;
  return {
      {"course", name},
      {"traffic_detours", detours},
      {"replan_ms", replan_ms},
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
    std::vector<double> all;
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
      auto f = fly("traffic " + std::to_string(seed), test::TrafficCourseGenerator(seed).make(), {}, "point-mass");
      for (const auto& ms : f["replan_ms"]) all.push_back(ms.get<double>());
      out["flights"].push_back(std::move(f));
    }
    out["traffic_replans"] = all.size();
    out["traffic_replan_ms_p50"] = percentile(all, 50);
    out["traffic_replan_ms_p99"] = percentile(all, 99);
    out["traffic_replan_ms_max"] = all.empty() ? 0.0 : *std::max_element(all.begin(), all.end());
  } else {
    if (which == "--point-mass-only") models = {"point-mass"};
    for (const auto& model : models)
      for (const char* name : {"default.course.json", "ten-gates.course.json"}) out["flights"].push_back(fly(name, load(name), courses, model));
  }
  for (auto& f : out["flights"]) f.erase("replan_ms");  // summarised above and in the percentiles
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& f : out["flights"])
      std::cout << f["course"].get<std::string>() << " [" << f["model"].get<std::string>() << "]: " << f["status"].get<std::string>()
                << ", plan+fly " << f["plan_and_fly_ms"].get<double>() << " ms, replan p50/p99 "
                << f["replan_ms_p50"].get<double>() << "/" << f["replan_ms_p99"].get<double>() << " ms, emergency p99 "
                << f["emergency_update_ms_p99"].get<double>() << " ms\n";
    if (out.contains("traffic_replan_ms_p99"))
      std::cout << "traffic: " << out["traffic_replans"] << " replans, p50/p99/max " << out["traffic_replan_ms_p50"] << "/"
                << out["traffic_replan_ms_p99"] << "/" << out["traffic_replan_ms_max"] << " ms\n";
  }
  return 0;
}

const bool registered = register_experiment(
    {"flight", "plan and fly the default and the 10-gate course (both aircraft models): wall time, replan and emergency latency", run});

}  // namespace
}  // namespace slalom::bench
