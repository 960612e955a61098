// `slalom render`: the 3D view drawn headlessly (EGL surfaceless, no X server) to a PNG.
#if SLALOM_HAVE_RENDER

#include "budget.hpp"
#include "command.hpp"
#include "course_job.hpp"

#include "slalom/ui/debugger/global_search_recording.hpp"
#include "slalom/ui/debugger/lattice_inspector.hpp"
#include "slalom/ui/debugger/local_search_recording.hpp"
#include "slalom/ui/render/offscreen_context.hpp"
#include "slalom/ui/debugger/search_debugger.hpp"
#include "slalom/ui/debugger/trace_player_overlays.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/environment.hpp"
#include "slalom/scene/safe_file.hpp"

#include "slalom/planning/primitive_generator.hpp"

#include <QBuffer>
#include <QByteArray>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <new>
#include <numbers>
#include <optional>
#include <tuple>

namespace slalom::app {

namespace {

constexpr int kMaxSidePx = 8192;

ui::ViewSize parse_size(const std::string& text) {
  const auto x = text.find('x');
  const auto side = [&](std::string_view s) {
    int v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || v < 1 || v > kMaxSidePx) {
      throw UsageError{"--size expects WIDTHxHEIGHT with sides from 1 to " + std::to_string(kMaxSidePx) +
                       " pixels, got '" + text + "'"};
    }
    return v;
  };
  if (x == std::string::npos) side("");  // throws with the message
  return {side(std::string_view(text).substr(0, x)), side(std::string_view(text).substr(x + 1))};
}

ui::ViewPreset parse_view(const std::string& text) {
  if (text == "iso") return ui::ViewPreset::iso;
  if (text == "top") return ui::ViewPreset::top;
  if (text == "side") return ui::ViewPreset::side;
  throw UsageError{"--view expects iso, top or side, got '" + text + "'"};
}

// The first global lattice path (dashed-looking cyan) and the flown trajectory (yellow), as in Fig. 10.
ui::Overlays flight_overlays(const scene::CourseFlight& flight) {
  ui::Overlays overlays;
  if (flight.initial_global) {
    ui::Polyline global{.points = {}, .rgba = {0.3f, 0.8f, 1.0f, 1.0f}};
    for (const auto& p : flight.initial_global->waypoints) global.points.push_back(p.cast<float>());
    overlays.polylines.push_back(std::move(global));
  }
  ui::Polyline flown{.points = {}, .rgba = {1.0f, 0.85f, 0.2f, 1.0f}};
  for (const auto& s : flight.result.trajectory) flown.points.push_back(s.position.cast<float>());
  overlays.polylines.push_back(std::move(flown));
  return overlays;
}

enum class RenderMode { flight, search_global, search_local, inspector };

RenderMode parse_mode(const std::string& text) {
  if (text == "flight") return RenderMode::flight;
  if (text == "search-global") return RenderMode::search_global;
  if (text == "search-local") return RenderMode::search_local;
  if (text == "inspector") return RenderMode::inspector;
  throw UsageError{"--mode expects flight, search-global, search-local or inspector, got '" + text + "'"};
}

// The cursor `at` (a fraction of the trace's events) in a player.
void seek_fraction(ui::TracePlayer& player, double at) {
  player.seek(static_cast<std::size_t>(std::lround(at * static_cast<double>(player.size()))));
}

// The global debugger's view: open/closed nodes coloured by f, the path once found.
ui::Overlays global_search_overlays(const scene::Course& course, const std::string& course_path,
                                    const scene::FlightOptions& options, double at) {
  const scene::Environment environment(course, std::filesystem::path(course_path).parent_path(), options.environment);
  planning::GlobalPlanRequest request = ui::global_request(course, environment, options.global.heuristic);
  request.settings = options.global;
  planning::GlobalPlanner planner;
  const planning::GlobalPlanContext context(request, planner.table_for(request));
  planning::GlobalSearch search;
  ui::RecordedGlobalSearch recorded = ui::record_global_search(search, context);
  ui::TracePlayer player(std::move(recorded.trace));
  seek_fraction(player, at);
  std::cout << "global search: " << player.counts().expanded << " of " << search.stats().expanded << " expansions\n";
  return ui::trace_overlays(player, recorded.positions, {ui::TraceColourBy::f, true, false});
}

// The local debugger's view: start to the first gate, the motion tree (and its shots) coloured by depth.
ui::Overlays local_search_overlays(const scene::Course& course, const std::string& course_path,
                                   const scene::FlightOptions& options, double at) {
  const auto query = ui::course_local_query(course, planning::LocalHeuristic::h2);
  if (!query) throw UsageError{"--mode search-local needs a course with a gate"};
  const scene::Environment environment(course, std::filesystem::path(course_path).parent_path(), options.environment);
  const auto model = scene::make_aircraft_model(options.aircraft_model.value_or(course.aircraft.model), course.aircraft);
  const planning::PrimitiveTable table = planning::generate_primitives(*model);
  ui::LocalSearchRecording recording(table, environment, *model, *query);
  seek_fraction(recording.player(), at);
  std::cout << "local search: " << recording.player().counts().expanded << " of "
            << recording.planner().stats().expanded << " expansions\n";
  return ui::local_search_overlays(recording, ui::LocalColourBy::depth);
}

// The inspector at the start cell, parent the start heading rounded to one of the 8 horizontal
// directions, the cost-to-go slice in the start's horizontal plane; framed on the slice.
std::pair<ui::Overlays, ui::Camera> inspector_view(const scene::Course& course, const scene::FlightOptions& options,
                                                   ui::ViewPreset preset, const ui::ViewSize& size) {
  ui::LatticeInspector inspector(course.world.min, course.world.max, scene::aircraft_limits(course.aircraft),
                                 options.global.region);
  inspector.set_policy(options.global.policy);
  inspector.set_cell_at(course.start.position);
  const double octant = std::round(course.start.yaw_deg / 45.0) * std::numbers::pi / 4.0;
  inspector.set_parent({static_cast<int>(std::lround(std::cos(octant))), static_cast<int>(std::lround(std::sin(octant))), 0});
  const ui::CostSlice slice = inspector.slice(2, 0);
  const Eigen::Vector3d centre = inspector.geometry().centre(inspector.cell());
  const Eigen::Vector3d half = (slice.radius + 1) * inspector.geometry().cell_size;
  return {inspector.overlays(&slice), ui::fit_camera(Eigen::AlignedBox3d(centre - half, centre + half), preset, size.aspect())};
}

int run_render(std::span<const std::string_view> raw) {
  auto flags = flight_flags();
  flags.insert(input_flags().begin(), input_flags().end());
  flags.insert(budget_flags().begin(), budget_flags().end());
  flags.insert({"--out", "--size", "--view", "--mode", "--at"});
  const Args args(raw, flags, {"--no-path"});
  const std::string path = args.positional_at(0, "COURSE");
  if (args.positional().size() > 1) throw UsageError{"unexpected argument '" + args.positional()[1] + "'"};
  const std::string out = args.required("--out");
  const ui::ViewSize size = parse_size(args.value_or("--size", "1280x720"));
  const ui::ViewPreset view = parse_view(args.value_or("--view", "iso"));
  const RenderMode mode = parse_mode(args.value_or("--mode", "flight"));
  // The flight is drawn at a time (where the moving obstacles are), a search at a fraction of its replay.
  const bool flight_mode = mode == RenderMode::flight;
  const double at = args.number("--at", flight_mode ? 0.0 : 1.0);
  if (flight_mode && !(at >= 0.0 && at <= 1e9)) throw UsageError{"--at expects a time in seconds, 0 or more"};
  if (!flight_mode && !(at >= 0.0 && at <= 1.0)) throw UsageError{"--at expects a fraction of the search from 0 to 1"};

  scene::FlightOptions options = flight_options(args);
  const scene::FileLimits limits = file_limits(args);
  const ResourceBudget budget = budget_from(args);

  // A failed render leaves no PNG that could pass for its own.
  if (!remove_earlier_outputs("slalom render", {out})) return kExitBadInput;
  const BudgetGuard guard(budget, "slalom render", {out});
  options.cancel = guard.cancel();

  const auto course = load_course_or_report(path, std::cerr, limits);
  if (!course) return kExitBadInput;
  set_phase("building the scene");
  const ui::RenderScene scene = ui::make_render_scene(flight_mode ? scene::course_at(*course, at) : *course,
                                                      std::filesystem::path(path).parent_path().string());
  for (const std::string& problem : scene.problems) std::cerr << problem << "\n";
  if (!scene.problems.empty()) return kExitBadInput;  // a mesh or map file that cannot be read
  ui::Overlays overlays;
  std::optional<ui::Camera> camera;
  try {
    switch (mode) {
      case RenderMode::flight:
        if (!args.has("--no-path")) {
          const auto flight = fly_or_report(*course, path, options);
          if (!flight) return kExitBadInput;
          overlays = flight_overlays(*flight);
        }
        break;
      case RenderMode::search_global:
        set_phase("recording the global search");
        overlays = global_search_overlays(*course, path, options, at);
        break;
      case RenderMode::search_local:
        set_phase("recording the local search");
        overlays = local_search_overlays(*course, path, options, at);
        break;
      case RenderMode::inspector:
        set_phase("building the lattice inspector");
        std::tie(overlays, camera) = inspector_view(*course, options, view, size);
        break;
    }
  } catch (const UsageError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // main() names the phase that ran out of memory
  } catch (const std::exception& e) {
    std::cerr << "slalom render: " << path << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (guard.expired()) {  // the flight was cancelled: its path is not the one asked for
    std::cerr << "slalom render: " << path << ": " << guard.expiry_message() << "; nothing written\n";
    return kExitOutOfBudget;
  }
  set_phase("rendering");
  const QImage image = camera ? ui::render_image(scene, overlays, *camera, size) : ui::render_image(scene, overlays, view, size);
  set_phase("writing the PNG");
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) {
    std::cerr << "slalom render: " << out << ": cannot encode the PNG image\n";
    return kExitBadInput;
  }
  try {
    scene::write_file_atomically(out, std::string_view(png.constData(), static_cast<std::size_t>(png.size())));
  } catch (const scene::FileWriteError& e) {
    std::cerr << "slalom render: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << out << ": " << size.width_px << "x" << size.height_px << "\n";
  return kExitOk;
}

const bool registered = register_command({
    "render",
    "draw the 3D view of a course to a PNG, headless",
    "usage: slalom render COURSE --out FILE.png [--size WxH] [--view iso|top|side]\n"
    "                     [--mode flight|search-global|search-local|inspector] [--at FRACTION|SECONDS]\n"
    "                     [options]\n\n"
    "Renders COURSE offscreen (OpenGL through EGL on Mesa's surfaceless platform: no X server or DISPLAY\n"
    "needed) with the renderer of slalom-studio, framed from the chosen view, and writes a PNG.\n"
    "  --size WxH   image size in pixels (default 1280x720)\n"
    "  --view V     iso (default: from the south-west, above), top (north up) or side (from the south)\n"
    "  --no-path    draw the course only; by default it is planned and flown first and the global lattice\n"
    "               path (cyan) and the flown trajectory (yellow) are drawn\n"
    "  --mode M     what is drawn over the course (the debugger's views, docs/debugger.md):\n"
    "                 flight (default) the flight as above\n"
    "                 search-global  the global A* replayed to --at: open and closed nodes coloured by f\n"
    "                                (blue low, red high), the path once found\n"
    "                 search-local   the local best-first search from the start to the first gate replayed\n"
    "                                to --at: the motion tree coloured by depth, the queue, the goal region\n"
    "                 inspector      the lattice inspector at the start cell (parent: the start heading):\n"
    "                                allowed moves, turning circles, the cost-to-go slice; framed on it\n"
    "  --at F       search modes: how far into the recorded search, 0 (start) to 1 (finished, default);\n"
    "               flight mode: the time in seconds at which every moving obstacle is drawn (default 0)\n\n"
    "The PNG is written whole or not at all (a temporary file beside it, renamed); a run that fails\n"
    "removes FILE.\n\n"
    + std::string(kFlightOptionsHelp) + kInputOptionsHelp + kBudgetHelp +
    "\nExits 0 on success, 1 out of time or memory (the phase named, nothing written), 2 on a bad course (or\n"
    "a mesh or map it references), bad options or an unwritable output file.\n",
    run_render,
});

}  // namespace

}  // namespace slalom::app

#endif  // SLALOM_HAVE_RENDER
