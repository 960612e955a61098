// `slalom-bench export`: mission export of large courses (issue 14: 10,000 gates as glTF in <= 2 s).
// Courses of N gates on a grid, the flown path a polyline through them sampled every 0.5 m; each format
// written to a temporary folder, best of 3; csv and kml in the same run are the reference.
#include "bench.hpp"

#include "slalom/scene/mission_export.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace slalom::bench {
namespace {

scene::Course grid_course(int gates) {
  scene::Course c;
  c.name = "export bench";
  const int side = static_cast<int>(std::ceil(std::sqrt(gates)));
  c.world.min = {0, 0, 0};
  c.world.max = Eigen::Vector3d(40.0 * side + 40, 40.0 * side + 40, 200);
  c.start.position = {20, 20, 50};
  c.gates.resize(static_cast<std::size_t>(gates));
  for (int i = 0; i < gates; ++i) {
    scene::Gate& g = c.gates[static_cast<std::size_t>(i)];
    g.id = std::to_string(i + 1);
    g.id.insert(0, 1, 'G');
    g.position = Eigen::Vector3d(40.0 + 40.0 * (i % side), 40.0 + 40.0 * (i / side), 50);
  }
  c.obstacles.resize(50);
  for (int i = 0; i < 50; ++i) {
    c.obstacles[static_cast<std::size_t>(i)].shape = scene::BoxShape{Eigen::Vector3d(60.0 * i, 10, 0), Eigen::Vector3d(60.0 * i + 10, 20, 30)};
    c.obstacles[static_cast<std::size_t>(i)].known = i % 2 == 0;
  }
  return c;
}

std::vector<planning::AircraftState> flown_through(const scene::Course& c) {
  std::vector<planning::AircraftState> flown;
  Eigen::Vector3d at = c.start.position;
  double t = 0;
  for (const scene::Gate& g : c.gates) {
    const Eigen::Vector3d step = g.position - at;
    const int n = std::max(1, static_cast<int>(step.norm() / 0.5));
    for (int k = 0; k < n; ++k) {
      planning::AircraftState s;
      s.position = at + step * (static_cast<double>(k) / n);
      s.time = t += 0.25;
      s.speed = 2.0;
      flown.push_back(s);
    }
    at = g.position;
  }
  return flown;
}

int run(std::span<const std::string_view>, bool json) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("slalom-bench-export-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  nlohmann::json out = nlohmann::json::array();
  for (const int gates : {1000, 10000}) {
    const scene::Course course = grid_course(gates);
    const auto flown = flown_through(course);
    for (const auto& [format, file] : std::vector<std::pair<scene::ExportFormat, std::string>>{
             {scene::ExportFormat::csv, "m.csv"}, {scene::ExportFormat::kml, "m.kml"},
             {scene::ExportFormat::gltf, "m.glb"}, {scene::ExportFormat::gltf, "m.gltf"}}) {
      std::vector<double> ms;
      for (int round = 0; round < 3; ++round)
        ms.push_back(time_ms([&] { scene::export_mission(course, flown, format, dir / file); }));
      const double best = *std::min_element(ms.begin(), ms.end());
      out.push_back({{"gates", gates}, {"samples", flown.size()}, {"file", file}, {"best_ms", best},
                     {"median_ms", median(ms)}, {"bytes", std::filesystem::file_size(dir / file)}});
      if (!json) std::printf("%6d gates %8zu samples  %-7s best %8.1f ms  median %8.1f ms\n", gates, flown.size(), file.c_str(), best, median(ms)), std::fflush(stdout);
    }
  }
  std::filesystem::remove_all(dir);
  if (json) std::printf("%s\n", nlohmann::json{{"experiment", "export"}, {"runs", out}, {"peak_rss_bytes", peak_rss_bytes()}}.dump(2).c_str());
  return 0;
}

const bool registered = register_experiment({"export", "mission export of 1,000 and 10,000 gates: csv, kml, glb, gltf", run});

}  // namespace
}  // namespace slalom::bench
