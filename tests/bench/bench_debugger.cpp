// slalom-bench debugger: the trace player over a global lattice search of >= 100,000 events: build
// (one pass + checkpoints), random seeks, single steps forwards and back, and frames per second of
// drawing the replayed state (overlays rebuilt and uploaded each frame, as while scrubbing) offscreen;
// and the local debugger's motion tree of a 15-expansion search drawn as primitive curves.
#include "bench.hpp"

#include "../ui/debugger_fixtures.hpp"
#include "slalom/ui/debugger/local_search_recording.hpp"
#include "slalom/ui/render/offscreen_context.hpp"
#include "slalom/ui/render/renderer.hpp"
#include "slalom/ui/debugger/trace_player.hpp"
#include "slalom/ui/debugger/trace_player_overlays.hpp"

#include "slalom/scene/analytic_space.hpp"
#include "slalom/scene/course_flight.hpp"

#include "slalom/planning/primitive_generator.hpp"

#include <iostream>
#include <optional>
#include <random>

namespace slalom::bench {

namespace {

constexpr ui::ViewSize kSize{1280, 720};
constexpr std::size_t kMinEvents = 100000;
constexpr std::uint64_t kLocalSteps = 15;

// A 15-expansion local search (start west of a sphere, the goal east of it) and the frames per second
// of drawing its motion tree as primitive curves (overlays rebuilt and uploaded each frame) at kSize.
struct LocalTreeResult {
  std::size_t nodes = 0, segments = 0;
  double fps = 0.0, frame_median_ms = 0.0;
};

LocalTreeResult local_tree_fps(ui::OffscreenContext& context, ui::Renderer& renderer) {
  scene::Course course;
  course.world = {{0, 0, 0}, {300, 200, 100}};
  course.start = {{40, 100, 50}, 0, 0};
  course.gates = {{"G1", {170, 100, 50}, 0, 0, 8}};
  course.obstacles = {{scene::SphereShape{{105, 100, 50}, 14}, true}};
  const scene::AnalyticSpace space(course);
  const auto model = scene::make_aircraft_model("point-mass", course.aircraft);
  const planning::PrimitiveTable table = planning::generate_primitives(*model);
  ui::LocalSearchQuery query = *ui::course_local_query(course, planning::LocalHeuristic::h2);
  query.max_expansions = kLocalSteps;
  ui::LocalSearchRecording recording(table, space, model->limits(), query);
  renderer.set_course(course);
  const ui::Camera camera = ui::fit_camera(ui::course_extent(course), ui::ViewPreset::iso, kSize.aspect());
  LocalTreeResult r;
  r.nodes = recording.positions().size();
  std::vector<double> frame_ms;
  constexpr int kFrames = 30;
  for (int i = 0; i < kFrames + 3; ++i) {
    const double ms = time_ms([&] {
      // Scrub through the search as the dock does: each frame at another cursor, the last at the end.
      recording.player().seek(recording.player().size() * static_cast<std::size_t>(i % kFrames + 1) / kFrames);
      renderer.set_overlays(ui::local_search_overlays(recording, ui::LocalColourBy::depth));
      renderer.render(camera, kSize);
      context.finish();
    });
    if (i >= 3) frame_ms.push_back(ms);
  }
  r.fps = 1000.0 / mean(frame_ms);
  r.frame_median_ms = median(frame_ms);
  recording.player().seek(recording.player().size());
  r.segments = ui::local_search_overlays(recording, ui::LocalColourBy::depth).segments.size() / 2;
  return r;
}

int run(std::span<const std::string_view> args, bool json) {
  if (!args.empty()) {
    std::cerr << "usage: slalom-bench debugger [--json]\n";
    return 2;
  }
  // Grow the lattice until the search's trace is long enough. Dijkstra weights (h unused for ordering)
  // make a large trace on a small lattice: the search as wide as a debugger is asked to show.
  planning::SearchTrace trace;
  std::unique_ptr<ui::testing::GlobalScenario> scenario;
  planning::GlobalSearch search;
  for (int n = 12; trace.size() < kMinEvents; n += 4) {
    trace.clear();
    scenario = std::make_unique<ui::testing::GlobalScenario>(Eigen::Vector3i(n, n / 2 + 2, 6));
    search.set_trace(&trace);
    search.reset(*scenario->problem, {1.0, 0.0});
    search.run();
  }
  const std::vector<Eigen::Vector3f> positions = scenario->positions(search);
  std::optional<ui::TracePlayer> player;
  const double build_ms = time_ms([&] { player.emplace(trace); });

  std::mt19937 rng(1);
  std::vector<double> seek_us;
  for (int i = 0; i < 200; ++i) {
    const std::size_t target = std::uniform_int_distribution<std::size_t>(0, trace.size())(rng);
    seek_us.push_back(1e3 * time_ms([&] { player->seek(target); }));
  }
  player->seek(0);
  const double forward_ms = time_ms([&] { while (player->step_forward()) {} });
  const double back_ms = time_ms([&] { while (player->step_back()) {} });
  const double step_ns = 1e6 * (forward_ms + back_ms) / (2.0 * static_cast<double>(trace.size()));

  // Drawing while scrubbing: every frame seeks, rebuilds the overlays and uploads them.
  ui::OffscreenContext context(kSize, 1);
  ui::Renderer renderer;
  scene::Course course;
  course.world = {Eigen::Vector3d::Zero(), scenario->geometry.counts.cast<double>().cwiseProduct(scenario->geometry.cell_size)};
  course.start.position = scenario->geometry.centre(scenario->problem->query().start.cell);
  renderer.set_course(course);
  const ui::Camera camera = ui::fit_camera(ui::course_extent(course), ui::ViewPreset::iso, kSize.aspect());
  constexpr int kFrames = 30;
  std::vector<double> frame_ms, seek_ms, overlay_ms, upload_ms, draw_ms;
  for (int i = 0; i < kFrames + 3; ++i) {
    ui::Overlays o;
    double parts[4];
    parts[0] = time_ms([&] { player->seek(trace.size() * static_cast<std::size_t>(i % kFrames + 1) / kFrames); });
    parts[1] = time_ms([&] { o = ui::trace_overlays(*player, positions, {}); });
    parts[2] = time_ms([&] { renderer.set_overlays(o); });
    parts[3] = time_ms([&] {
      renderer.render(camera, kSize);
      context.finish();
    });
    if (i < 3) continue;  // the first frames compile shaders inside the driver
    frame_ms.push_back(parts[0] + parts[1] + parts[2] + parts[3]);
    seek_ms.push_back(parts[0]);
    overlay_ms.push_back(parts[1]);
    upload_ms.push_back(parts[2]);
    draw_ms.push_back(parts[3]);
  }
  const double fps = 1000.0 / mean(frame_ms);
  // What a frame costs without overlays: the floor under the scrub's draw time.
  renderer.set_overlays({});
  std::vector<double> empty_ms;
  for (int i = 0; i < 10; ++i) empty_ms.push_back(time_ms([&] {
    renderer.render(camera, kSize);
    context.finish();
  }));
  const std::size_t points = player->counts().open + player->counts().closed;
  const LocalTreeResult local = local_tree_fps(context, renderer);

  if (json) {
    std::cout << "{\"experiment\": \"debugger\", \"events\": " << trace.size() << ", \"nodes\": " << search.nodes().size()
              << ", \"build_ms\": " << build_ms << ", \"seek_median_us\": " << median(seek_us)
              << ", \"seek_p95_us\": " << percentile(seek_us, 95) << ", \"step_ns\": " << step_ns
              << ", \"scrub_frame_median_ms\": " << median(frame_ms) << ", \"scrub_fps\": " << fps
              << ", \"scrub_seek_ms\": " << mean(seek_ms) << ", \"scrub_overlays_ms\": " << mean(overlay_ms)
              << ", \"scrub_upload_ms\": " << mean(upload_ms) << ", \"scrub_draw_ms\": " << mean(draw_ms)
              << ", \"empty_draw_ms\": " << mean(empty_ms)
              << ", \"local_steps\": " << kLocalSteps << ", \"local_nodes\": " << local.nodes
              << ", \"local_segments\": " << local.segments << ", \"local_tree_fps\": " << local.fps
              << ", \"local_tree_frame_median_ms\": " << local.frame_median_ms
              << ", \"points_at_end\": " << points << ", \"width\": " << kSize.width_px << ", \"height\": " << kSize.height_px
              << ", \"gl\": \"" << context.gl_renderer() << "\"}\n";
  } else {
    std::cout << "debugger: " << trace.size() << " events over " << search.nodes().size() << " nodes\n"
              << "  player build: " << build_ms << " ms\n"
              << "  seek: median " << median(seek_us) << " us, p95 " << percentile(seek_us, 95) << " us\n"
              << "  step (forward and back): " << step_ns << " ns per event\n"
              << "  scrub and draw at " << kSize.width_px << "x" << kSize.height_px << ": " << fps << " fps (median "
              << median(frame_ms) << " ms per frame, " << points << " points at the end)\n"
              << "    mean ms per frame: seek " << mean(seek_ms) << ", overlays " << mean(overlay_ms) << ", upload "
              << mean(upload_ms) << ", draw " << mean(draw_ms) << " (without overlays " << mean(empty_ms) << ")\n"
              << "  local motion tree of a " << kLocalSteps << "-expansion search (" << local.nodes << " nodes, "
              << local.segments << " curve segments at the end) scrubbed and drawn: " << local.fps << " fps (median "
              << local.frame_median_ms << " ms per frame)\n";
  }
  return 0;
}

const bool registered = register_experiment({"debugger", "trace player: seek/step costs and scrub fps over a 100k-event trace; local motion-tree fps", run});

}  // namespace

}  // namespace slalom::bench
