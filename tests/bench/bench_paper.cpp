// slalom-bench paper --out DIR [--images SUBDIR] [--small] [--queries N]: the paper's results next to
// ours, as one Markdown page (DIR/paper.md) with its images (DIR/SUBDIR/*.png): Table I (run as the
// `global` experiment in a child process, so both print the same numbers), Fig. 7 (global paths for two
// gates), Fig. 8 (h1 vs h2 at a wall), Fig. 9 (where the local search expands), Fig. 10 (a two-phase
// flight with unknown spheres). `--small` is the test's setting: few queries, cells and goals.
// docs/paper.md is made by `slalom-bench paper --out docs --images images/paper`.

#include "bench.hpp"

#include "slalom/planning/dubins_airplane.hpp"
#include "slalom/planning/global_planner.hpp"
#include "slalom/planning/local_search.hpp"
#include "slalom/planning/point_mass_model.hpp"
#include "slalom/planning/primitive_generator.hpp"
#include "slalom/scene/analytic_space.hpp"
#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/course_io.hpp"
#include "slalom/ui/debugger/local_search_recording.hpp"
#include "slalom/ui/debugger/search_debugger.hpp"
#include "slalom/ui/playback/flight_overlays.hpp"
#include "slalom/ui/render/offscreen_context.hpp"

#include "fig8_search.hpp"
#include "slalom_version.hpp"

#include <QGuiApplication>
#include <QPainter>

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <variant>

namespace slalom::bench {
namespace {

namespace fs = std::filesystem;
using namespace slalom::planning;

constexpr double kDeg = std::numbers::pi / 180.0;
const QColor kPageRgb(32, 34, 38);
const QColor kTextRgb(225, 225, 225);
const Eigen::Vector4f kLatticePathRgba{0.3f, 0.8f, 1.0f, 1.0f};
const Eigen::Vector4f kFlownRgba{1.0f, 0.85f, 0.2f, 1.0f};

struct Settings {
  fs::path out;
  std::string images;  // folder of the images, relative to `out` (and so in the page's links)
  bool small = false;
  int queries = 100;
};

// Where the page's figures go and how the page links them.
class Figures {
 public:
  explicit Figures(const Settings& s) : dir_(s.out / s.images), prefix_(s.images.empty() ? "" : s.images + "/") {
    fs::create_directories(dir_);
  }
  // Saves the PNG and returns the Markdown image; throws naming the file when it cannot be written.
  std::string save(const QImage& image, const std::string& name, const std::string& alt) const {
    const fs::path file = dir_ / name;
    if (!image.save(QString::fromStdString(file.string()), "PNG"))
      throw std::runtime_error(file.string() + ": cannot write the PNG file");
    return "![" + alt + "](" + prefix_ + name + ")";
  }

 private:
  fs::path dir_;
  std::string prefix_;
};

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// Thousands separated by commas, as in docs/benchmarks.md.
std::string count(double v) {
  std::string digits = std::to_string(static_cast<long long>(std::llround(v)));
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(static_cast<std::size_t>(i), ",");
  return digits;
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string one, five, fifteen;
  f >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

// ---- drawing helpers (QPainter on QImage; the page's text lives in the images only where the
// figure is a grid that would not read without it) ----

QFont label_font(int pixels, bool bold = false) {
  QFont f("DejaVu Sans");
  f.setPixelSize(pixels);
  f.setBold(bold);
  return f;
}

struct Panel {
  QImage image;
  QString caption;  // under the image
};

// Panels in a grid of `columns`, column titles above, one caption line under each panel.
QImage panel_grid(const std::vector<Panel>& panels, int columns, const QStringList& column_titles) {
  constexpr int kTitle = 22, kCaption = 20, kGap = 4;
  const int w = panels.front().image.width(), h = panels.front().image.height();
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  QImage grid(columns * (w + kGap) - kGap, kTitle + rows * (h + kCaption + kGap), QImage::Format_RGB32);
  grid.fill(kPageRgb);
  QPainter p(&grid);
  p.setPen(kTextRgb);
  p.setFont(label_font(13, true));
  for (int c = 0; c < columns && c < column_titles.size(); ++c)
    p.drawText(QRect(c * (w + kGap), 0, w, kTitle), Qt::AlignCenter, column_titles[c]);
  p.setFont(label_font(12));
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int c = static_cast<int>(i) % columns, r = static_cast<int>(i) / columns;
    const int x = c * (w + kGap), y = kTitle + r * (h + kCaption + kGap);
    p.drawImage(x, y, panels[i].image);
    p.drawText(QRect(x, y + h, w, kCaption), Qt::AlignCenter, panels[i].caption);
  }
  return grid;
}

ui::Polyline polyline(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4f& rgba) {
  ui::Polyline line{.points = {}, .rgba = rgba};
  for (const auto& p : points) line.points.push_back(p.cast<float>());
  return line;
}

// A dotted line (the paper draws the global path dotted): dashes of `dash` metres every 2 `dash`.
void add_dashed(ui::Overlays& o, const std::vector<Eigen::Vector3d>& points, double dash, const Eigen::Vector4f& rgba) {
  double along = 0.0;
  ui::Polyline current{.points = {}, .rgba = rgba};
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d a = points[i], d = points[i + 1] - a;
    const double length = d.norm();
    for (double s = 0.0; s < length;) {
      const bool on = std::fmod(along, 2 * dash) < dash;
      const double step = std::min(length - s, dash - std::fmod(along, dash));
      if (on) {
        if (current.points.empty()) current.points.push_back((a + d * (s / length)).cast<float>());
        current.points.push_back((a + d * ((s + step) / length)).cast<float>());
      } else if (!current.points.empty()) {
        o.polylines.push_back(current);
        current.points.clear();
      }
      s += step;
      along += step;
    }
  }
  if (current.points.size() >= 2) o.polylines.push_back(current);
}

// ---- Table I ----

struct TableOne {
  nlohmann::json json;
  std::string command;
};

// The `global` experiment's Table I part, run as a child of this executable.
TableOne run_table_one(int queries) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  TableOne t;
  t.command = "slalom-bench global --part table --json --queries " + std::to_string(queries);
  FILE* pipe = popen(("'" + self + "' global --part table --json --queries " + std::to_string(queries)).c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + self);
  std::string out;
  char buf[4096];
  while (const std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  if (pclose(pipe) != 0) throw std::runtime_error(t.command + " failed");
  t.json = nlohmann::json::parse(out);
  return t;
}

std::string table_one_section(const TableOne& t) {
  const auto& rows = t.json.at("heuristics");
  const auto row = [&](const std::string& name) -> const nlohmann::json& {
    for (const auto& r : rows)
      if (r.at("name") == name) return r;
    throw std::runtime_error("Table I: no row " + name);
  };
  const auto line = [&](const std::string& label, const nlohmann::json& r) {
    return "| " + label + " | " + count(r.at("expanded_mean")) + " | " + count(r.at("revisited_mean")) + " | " +
           fixed(r.at("time_ms_mean").get<double>() / 1000.0, 4) + " |\n";
  };
  const nlohmann::json& euclid = row("euclidean");
  const nlohmann::json& hstar = row("precomputed-9");
  const auto& grid = t.json.at("grid");
  std::ostringstream s;
  s << "## Table I: use of different heuristics in the global grid search\n\n"
    << "| Iteration | No. of nodes visited | No. of nodes revisited | Avg. runtime (sec) |\n|---|---:|---:|---:|\n"
    << line("Euclidean", euclid) << line("h* (9x9x9)", hstar)
    << "| *ours, beyond the paper:* | | | |\n"
    << line("h* (15x15x15)", row("precomputed-15")) << line("h* (21x21x21)", row("precomputed-21"))
    << line("admissible h* (9x9x9)", row("precomputed-admissible-9"))
    << line("admissible h* (15x15x15)", row("precomputed-admissible-15"))
    << line("obstacle-aware (9x9x9)", row("obstacle-aware-9")) << "\n";
  const int found = euclid.at("found");
  s << "Averaged over the " << found << " of " << grid.at("queries").get<int>()
    << " random (start node, goal node) pairs that have a path (seed 42; "
    << grid.at("unreachable_queries").get<int>() << " are unreachable) on a 50 x 50 x 50 lattice of "
    << fixed(grid.at("cell_size_m")[0].get<double>(), 2) << " m cells (paper airframe, successive vertical policy), "
    << fixed(100 * grid.at("blocked_cell_fraction").get<double>(), 1)
    << " % of cells blocked by towers and slabs. Visited = expansions (re-expansions included), revisited = "
       "re-expansions of closed nodes. Command: `" << t.command << "` (what this page runs). Medians, suboptimal "
       "paths (cost above the Euclidean A* optimum) and the table's precompute time:\n\n"
    << "| heuristic | median runtime (ms) | suboptimal paths (worst) | table precompute (ms) |\n|---|---:|---:|---:|\n";
  for (const auto& r : rows)
    s << "| " << r.at("name").get<std::string>() << " | " << fixed(r.at("time_ms_median"), 2) << " | "
      << r.at("suboptimal").get<int>() << " (+" << fixed(100 * r.at("worst_cost_excess").get<double>(), 1) << " %) | "
      << (r.at("precompute_ms").get<double>() > 0 ? fixed(r.at("precompute_ms"), 1)
          : r.at("name") == "euclidean"          ? "-"
                                                 : "(shared)")
      << " |\n";
  const double ratio_nodes = hstar.at("expanded_mean").get<double>() / euclid.at("expanded_mean").get<double>();
  const double ratio_time = hstar.at("time_ms_mean").get<double>() / euclid.at("time_ms_mean").get<double>();
  s << "\n**The paper** shows that the precomputed optimal cost-to-go h* (Dijkstra over a 9x9x9 region of the "
       "obstacle-free lattice) speeds up the global A* over the Euclidean distance, averaged over 100 random runs "
       "in a 50^3 world with obstacles; its numbers are lost from our copy of the text (docs/planner-spec.md). "
       "**We get** h* visiting "
    << fixed(100 * ratio_nodes, 1) << " % of the Euclidean search's nodes in " << fixed(100 * ratio_time, 1)
    << " % of its mean time. **Where it differs and why**: h* is not admissible outside its region (the paper's "
       "rule adds the Euclidean distance from the region's nearest node with the same connection), so A* revisits "
       "nodes and returns some paths a few percent longer than the optimum; the Euclidean heuristic is consistent "
       "and revisits none. Our obstacles are a seeded field of towers and slabs, not the paper's Fig. 5 scene, "
       "which the text does not describe; Table I's queries have one goal node each, as the paper's (the two-gate "
       "setting is Fig. 7's). Below the paper's rows are ours: a 21^3 region visits "
    << fixed(100 * row("precomputed-21").at("expanded_mean").get<double>() / hstar.at("expanded_mean").get<double>(), 0)
    << " % of the 9^3 region's nodes; the admissible variant and the obstacle-aware heuristic "
       "(docs/global-planner.md) return "
    << row("precomputed-admissible-9").at("suboptimal").get<int>() + row("obstacle-aware-9").at("suboptimal").get<int>()
    << " suboptimal paths between them and pay for it in expansions and time.\n\n";
  return s.str();
}

// ---- Fig. 7 ----

struct Fig7Cell {
  std::string g2_name;
  double g1_yaw_deg;
  GlobalPlanResult hstar, euclid;
};

scene::Course fig7_course(double g1_yaw_deg, const Eigen::Vector3d& g2, double g2_yaw_deg) {
  scene::Course c;
  c.name = "fig7";
  c.world = {{0, 0, 0}, {480, 400, 120}};
  c.start = {{40, 200, 60}, 0.0, 0.0};
  c.gates = {{.id = "G1", .position = {240, 200, 60}, .yaw_deg = g1_yaw_deg, .pitch_deg = 0, .radius = 12},
             {.id = "G2", .position = g2, .yaw_deg = g2_yaw_deg, .pitch_deg = 0, .radius = 12}};
  return c;
}

std::string fig7_section(const Settings& settings, const Figures& figures) {
  struct Row {
    std::string name;
    Eigen::Vector3d g2;
    double yaw_deg;
  };
  std::vector<Row> rows = {{"north-east, heading north", {400, 340, 60}, 90},
                           {"south-west, heading west", {80, 60, 60}, 180},
                           {"north-west, 40 m up, heading south", {120, 340, 100}, -90}};
  if (settings.small) rows.resize(1);
  const std::vector<double> g1_yaws = {0.0, 180.0};
  std::vector<Panel> panels;
  std::vector<Fig7Cell> cells;
  GlobalPlanner planner;
  const ui::ViewSize size{280, 236};
  for (const Row& row : rows)
    for (const double g1_yaw : g1_yaws) {
      const scene::Course course = fig7_course(g1_yaw, row.g2, row.yaw_deg);
      const scene::AnalyticSpace space(course.world);
      Fig7Cell cell{row.name, g1_yaw, {}, {}};
      cell.hstar = planner.plan(ui::global_request(course, space, GlobalHeuristicKind::precomputed));
      cell.euclid = planner.plan(ui::global_request(course, space, GlobalHeuristicKind::euclidean));
      if (cell.hstar.status != SearchStatus::found) throw std::runtime_error("Fig. 7: no path for G2 " + row.name);
      ui::Overlays o;
      o.polylines.push_back(polyline(cell.hstar.waypoints, kLatticePathRgba));
      for (const auto& p : cell.hstar.waypoints) o.points.push_back(p.cast<float>());
      o.point_rgba.assign(o.points.size(), kLatticePathRgba);
      o.point_size_px = 4.0f;
      const QImage image = ui::render_image(ui::make_render_scene(course, "."), o, ui::ViewPreset::top, size);
      panels.push_back({image, QString("cost %1 m, %2 expansions")
                                   .arg(cell.hstar.cost, 0, 'f', 0)
                                   .arg(QString::fromStdString(count(static_cast<double>(cell.hstar.stats.expanded))))});
      cells.push_back(std::move(cell));
    }
  const QImage grid = panel_grid(panels, 2, {"G1 heading east", "G1 heading west"});
  std::ostringstream s;
  s << "## Fig. 7: obstacle-free paths from the global grid planner\n\n"
    << figures.save(grid, "fig7.png", "Fig. 7: lattice paths for two gates, top view") << "\n\n"
    << "Top views, north up, 480 x 400 m; start at (40, 200, 60) heading east (green dart), G1 at (240, 200, 60), "
       "the lattice path (h* 9x9x9, successive vertical policy, 13.33 m cells) in blue with its nodes. Each row puts "
       "G2 elsewhere; the numbers under each cell are the path's cost and the A* expansions.\n\n"
    << "| G2 | G1 heading | cost h* (m) | cost Euclidean = optimum (m) | expansions h* | expansions Euclidean |\n"
       "|---|---|---:|---:|---:|---:|\n";
  int optimal = 0;
  double worst_excess = 0.0;
  for (const Fig7Cell& c : cells) {
    worst_excess = std::max(worst_excess, c.hstar.cost / c.euclid.cost - 1.0);
    s << "| " << c.g2_name << " | " << (c.g1_yaw_deg == 0 ? "east" : "west") << " | " << fixed(c.hstar.cost, 1)
      << " | " << fixed(c.euclid.cost, 1) << " | " << count(static_cast<double>(c.hstar.stats.expanded)) << " | "
      << count(static_cast<double>(c.euclid.stats.expanded)) << " |\n";
    optimal += c.hstar.cost <= c.euclid.cost + 1e-6;
  }
  s << "\n**The paper** shows a grid of obstacle-free paths through two gates, G1's orientation opposite in each "
       "column and G2 elsewhere in each row, to show that the lattice paths need room in front of a node to turn "
       "around or to climb, since a node only connects forward. **We get** the same behaviour: with G1 facing west "
       "the path flies past G1, turns on circles of the lattice's 20 m minimum radius (three 45-degree moves) and "
       "comes back through it; G2 behind or above the aircraft costs a further turn or a climb at 45 degrees. h* is "
       "optimal in "
    << optimal << " of " << cells.size()
    << " cells (the Euclidean A* is the optimum), the others up to " << fixed(100 * worst_excess, 1)
    << " % longer (h* is not admissible outside its 9^3 region, Table I), with far fewer expansions. **Where it "
       "differs and why**: the "
       "paper's start, gate positions and world size are not given, so ours are chosen to show each case; the paper "
       "draws the paths in 3D, we draw them from above (the climb to the raised G2 shows as the straight approach).\n\n";
  return s.str();
}

// ---- Fig. 8 ----

struct Fig8Run {
  LocalHeuristic heuristic = LocalHeuristic::h2;
  bool found = false;
  std::uint64_t expanded = 0;
  test::Fig8Passage passage;
  std::vector<Eigen::Vector3d> points;
  double length_m = 0, time_ms = 0;
};

Fig8Run fig8_run(const PrimitiveTable& table, LocalHeuristic h) {
  Fig8Run r;
  r.heuristic = h;
  std::optional<Fig8Search> search;
  r.time_ms = time_ms([&] { search.emplace(table, h); });
  r.found = search->found();
  r.expanded = search->planner().stats().expanded;
  r.points = search->planner().path_points();
  r.passage = search->passage();
  r.length_m = search->planner().path_length();
  return r;
}

std::string fig8_section(const Figures& figures) {
  const test::Fig8Scene scene;
  const PrimitiveTable table = generate_primitives(PointMassModel(test::fig8_limits()));
  const std::vector<Fig8Run> runs = {fig8_run(table, LocalHeuristic::h1), fig8_run(table, LocalHeuristic::h2)};
  scene::Course course;
  course.world = {{-30, -60, 0}, {100, 60, 100}};
  course.start = {scene.start, 0.0, 0.0};
  course.gates = {{.id = "goal", .position = scene.goal, .yaw_deg = 0, .pitch_deg = 0, .radius = 3}};
  course.obstacles = {{scene::BoxShape{scene.wall_min, scene.wall_max}, true}};
  const ui::RenderScene top_scene = ui::make_render_scene(course, ".");
  // From the side the 100 m deep wall would hide the paths behind its near half: cut it to 10 m there.
  course.obstacles = {{scene::BoxShape{{scene.wall_min.x(), -5, 0}, {scene.wall_max.x(), 5, scene.wall_max.z()}}, true}};
  const ui::RenderScene side_scene = ui::make_render_scene(course, ".");
  const ui::ViewSize size{390, 250};
  const Eigen::AlignedBox3d side_box(Eigen::Vector3d(-8, -5, 36), Eigen::Vector3d(70, 5, 64));
  const Eigen::AlignedBox3d top_box(Eigen::Vector3d(-12, -50, 45), Eigen::Vector3d(72, 50, 55));
  std::vector<Panel> panels;
  const std::vector<Eigen::Vector4f> colours = {{1.0f, 0.55f, 0.15f, 1.0f}, kLatticePathRgba};
  for (const auto& [preset, box] : {std::pair{ui::ViewPreset::side, side_box}, std::pair{ui::ViewPreset::top, top_box}})
    for (std::size_t i = 0; i < runs.size(); ++i) {
      ui::Overlays o;
      o.polylines.push_back(polyline(runs[i].points, colours[i]));
      const QImage image = ui::render_image(preset == ui::ViewPreset::side ? side_scene : top_scene, o,
                                            ui::fit_camera(box, preset, size.aspect()), size);
      panels.push_back({image, QString("%1, %2: climbs %3 m, %4 m aside, turns %5 deg")
                                   .arg(preset == ui::ViewPreset::side ? "side" : "top")
                                   .arg(QString::fromUtf8(to_string(runs[i].heuristic).data()))
                                   .arg(runs[i].passage.climb_m, 0, 'f', 1)
                                   .arg(runs[i].passage.lateral_m, 0, 'f', 1)
                                   .arg(runs[i].passage.turn_deg, 0, 'f', 0)});
    }
  std::ostringstream s;
  s << "## Fig. 8: obstacle avoidance with the local planner, h1 vs h2\n\n"
    << figures.save(panel_grid(panels, 2, {"(a) h1", "(b) h2"}), "fig8.png",
                    "Fig. 8: h1 turns around, h2 climbs over the wall")
    << "\n\nTop row from the side (from the south, x to the right, z up; the wall cut to 10 m deep so that it hides "
       "nothing), bottom row from above. The wall (x 40..41 m, "
       "100 m wide, top 4 m above the start) stands between the start (0, 0, 50) and the goal (60, 0, 50), both "
       "level heading east; climb slope 0.2 (mu_max = atan 0.2) as in the paper; greedy best-first search over the "
       "point-mass primitives (tests/support/fig8_scene.hpp derives the scene).\n\n"
       "| heuristic | found | expanded | climb above start (m) | farthest aside (m) | largest heading change (deg) | "
       "path length (m) | time (ms) |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const Fig8Run& r : runs)
    s << "| " << to_string(r.heuristic) << " | " << (r.found ? "yes" : "no") << " | " << count(static_cast<double>(r.expanded))
      << " | " << fixed(r.passage.climb_m, 1) << " | " << fixed(r.passage.lateral_m, 1) << " | "
      << fixed(r.passage.turn_deg, 0) << " | " << fixed(r.length_m, 1) << " | " << fixed(r.time_ms, 0) << " |\n";
  s << "\n**The paper** shows the same wall flown with h1 (a: the aircraft moves horizontally, since h1 charges a "
       "climb only through a helical turn) and with h2 (b: it climbs straight over). **We get** h1 turning by "
    << fixed(runs[0].passage.turn_deg, 0) << " degrees and swinging " << fixed(runs[0].passage.lateral_m, 0)
    << " m aside before it passes, and h2 going straight over (" << fixed(runs[1].passage.turn_deg, 0)
    << " degrees, " << fixed(runs[1].passage.lateral_m, 1)
    << " m aside). **Where it differs and why**: the paper's h1 goes round the obstacle, ours turns around in "
       "front of it and then climbs over, because our wall is built wider than the search can reach round (the "
       "paper does not give its obstacle's size); both searches spend tens of thousands of expansions in front of "
       "the wall (the greedy order flies level to it first), where the paper's figure suggests far fewer. Panel "
       "(d) of the paper (a goal too close, a 270-degree turn) is not reproduced.\n\n";
  return s.str();
}

// ---- Fig. 9 ----

// A goal a user would set: 40-100 m away in any bearing, any heading, up to 10 m up or down, level.
std::vector<LocalGoal> fig9_goals(int n, const Eigen::Vector3d& start) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> distance(40, 100), angle(-std::numbers::pi, std::numbers::pi), dz(-10, 10);
  std::vector<LocalGoal> goals;
  for (int i = 0; i < n; ++i) {
    const double d = distance(rng), bearing = angle(rng);
    LocalGoal g;
    g.pose = {start + Eigen::Vector3d(d * std::cos(bearing), d * std::sin(bearing), dz(rng)), angle(rng), 0.0};
    goals.push_back(g);
  }
  return goals;
}

constexpr int kBins = 12;        // distance to the goal over the start's distance, bins of 0.1; the last is open
constexpr double kBinWidth = 0.1;

// Expansions by the expanded node's distance to the goal, split by whether the search reached it.
struct Histogram {
  using Bins = std::array<double, kBins>;
  Bins reached{}, failed{};
  int searches = 0, found = 0;
  std::vector<double> expanded;
  static double total(const Bins& b) { return std::accumulate(b.begin(), b.end(), 0.0); }
  Bins all() const {
    Bins sum;
    for (int i = 0; i < kBins; ++i) sum[i] = reached[i] + failed[i];
    return sum;
  }
};

// The share of bins [from, to] in all of `b`.
double share(const Histogram::Bins& b, int from, int to) {
  const double total = Histogram::total(b);
  double s = 0;
  for (int i = from; i <= to; ++i) s += b[static_cast<std::size_t>(i)];
  return total > 0 ? s / total : 0.0;
}

Histogram expansion_histogram(const PrimitiveTable& table, const SpaceQuery& space, const AircraftLimits& limits,
                              const SearchWeights& weights, const std::vector<LocalGoal>& goals, const AircraftState& start) {
  LocalSearchSettings settings;
  settings.weights = weights;
  LocalPlanner planner(table, space, limits, settings);
  Histogram h;
  for (const LocalGoal& g : goals) {
    planner.reset(start, g);
    const bool found = planner.run(StopCondition::after_expansions(5000)) == SearchStatus::found;
    h.found += found;
    ++h.searches;
    Histogram::Bins& bins = found ? h.reached : h.failed;
    h.expanded.push_back(static_cast<double>(planner.stats().expanded));
    const double d0 = (g.pose.position - start.position).norm();
    for (const auto& n : planner.nodes()) {
      if (n.expansions == 0) continue;
      const double d = (n.state.aircraft.position - g.pose.position).norm() / d0;
      bins[static_cast<std::size_t>(std::min(kBins - 1, static_cast<int>(d / kBinWidth)))] += n.expansions;
    }
  }
  return h;
}

// Each series as a share of its own expansions, side by side per bin.
QImage histogram_image(const std::vector<std::pair<QString, Histogram::Bins>>& series) {
  const std::array<QColor, 3> colours = {QColor(77, 204, 255), QColor(150, 150, 160), QColor(255, 140, 38)};
  QImage image(640, 340, QImage::Format_RGB32);
  image.fill(kPageRgb);
  QPainter p(&image);
  const QRect plot(64, 36, 550, 240);
  double top = 0.05;
  for (const auto& [name, bins] : series)
    for (int b = 0; b < kBins; ++b) top = std::max(top, share(bins, b, b));
  top = std::ceil(top * 20.0) / 20.0;
  p.setFont(label_font(11));
  for (int k = 0; k <= 4; ++k) {
    const double v = top * k / 4;
    const int y = plot.bottom() - static_cast<int>(v / top * plot.height());
    p.setPen(QColor(70, 70, 76));
    p.drawLine(plot.left(), y, plot.right(), y);
    p.setPen(kTextRgb);
    p.drawText(QRect(0, y - 8, plot.left() - 6, 16), Qt::AlignRight | Qt::AlignVCenter, QString("%1 %").arg(100 * v, 0, 'f', 1));
  }
  const double bw = static_cast<double>(plot.width()) / kBins;
  const int bar = static_cast<int>((bw - 6) / static_cast<double>(series.size()));
  for (int b = 0; b < kBins; ++b) {
    const int x = plot.left() + static_cast<int>(b * bw);
    for (std::size_t k = 0; k < series.size(); ++k) {
      const int h = static_cast<int>(share(series[k].second, b, b) / top * plot.height());
      p.fillRect(QRect(x + 3 + static_cast<int>(k) * bar, plot.bottom() - h, bar, h), colours[k % colours.size()]);
    }
    p.setPen(kTextRgb);
    p.drawText(QRect(x, plot.bottom() + 4, static_cast<int>(bw), 16), Qt::AlignCenter,
               b == kBins - 1 ? QString("%1+").arg(b * kBinWidth, 0, 'f', 1) : QString::number(b * kBinWidth, 'f', 1));
  }
  p.setPen(kTextRgb);
  p.drawLine(plot.bottomLeft(), plot.bottomRight());
  p.drawText(QRect(plot.left(), plot.bottom() + 22, plot.width(), 18), Qt::AlignCenter,
             "distance to the goal / the start's distance to the goal (0 = at the goal)");
  p.setFont(label_font(13, true));
  p.drawText(QRect(0, 4, image.width(), 20), Qt::AlignCenter, "Share of expansions by distance to the goal (h2)");
  p.setFont(label_font(11));
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int y = plot.top() + 4 + static_cast<int>(k) * 20;
    p.fillRect(QRect(plot.right() - 270, y, 12, 12), colours[k % colours.size()]);
    p.drawText(QRect(plot.right() - 252, y - 4, 262, 20), Qt::AlignLeft | Qt::AlignVCenter, series[k].first);
  }
  return image;
}

std::string fig9_section(const Settings& settings, const Figures& figures) {
  const AircraftLimits limits;
  const PrimitiveTable table = generate_primitives(PointMassModel(limits));
  const scene::AnalyticSpace space(scene::WorldBounds{{-500, -500, -450}, {500, 500, 550}});
  AircraftState start;
  start.position = {0, 0, 50};
  start.speed = limits.speed;

  // The motion trees: one goal position, four goal headings (the paper varies the goal's yaw).
  const Eigen::Vector3d goal_position(80, 30, 50);
  std::vector<Panel> panels;
  std::ostringstream rows;
  std::string unreached;  // the panels whose goal is not reached, "180, -90"
  const ui::ViewSize size{390, 270};
  scene::Course course;
  course.world = {{-40, -60, 0}, {130, 100, 100}};
  course.start = {start.position, 0.0, 0.0};
  const ui::RenderScene render_scene = ui::make_render_scene(course, ".");
  for (const double yaw_deg : {0.0, 90.0, 180.0, -90.0}) {
    ui::LocalSearchQuery query;
    query.start = start;
    query.goal.pose = {goal_position, yaw_deg * kDeg, 0.0};
    ui::LocalSearchRecording recording(table, space, limits, query);
    recording.player().seek(recording.player().size());  // the finished search
    Eigen::AlignedBox3d box(start.position);
    box.extend(goal_position);
    for (const auto& p : recording.positions()) box.extend(p.cast<double>());
    box.min() -= Eigen::Vector3d::Constant(10);
    box.max() += Eigen::Vector3d::Constant(10);
    ui::Overlays o = ui::local_search_overlays(recording, ui::LocalColourBy::depth);
    o.labels.clear();  // the debugger's current-node label: the panel's caption says more
    const auto& planner = recording.planner();
    panels.push_back({ui::render_image(render_scene, o, ui::fit_camera(box, ui::ViewPreset::top, size.aspect()), size),
                      QString("goal yaw %1 deg: %2%3 expanded, %4 queued")
                          .arg(yaw_deg, 0, 'f', 0)
                          .arg(planner.status() == SearchStatus::found ? "" : "NOT FOUND, ")
                          .arg(planner.stats().expanded)
                          .arg(planner.open_nodes().size())});
    if (planner.status() != SearchStatus::found) unreached += (unreached.empty() ? "" : ", ") + fixed(yaw_deg, 0);
    const Pose from{start.position, start.yaw, start.pitch};
    rows << "| " << fixed(yaw_deg, 0) << " | " << (planner.status() == SearchStatus::found ? "yes" : "no") << " | "
         << planner.stats().expanded << " | " << planner.nodes().size() << " | " << fixed(planner.path_length(), 1)
         << " | " << fixed(planner.path_length() / dubins_airplane_length(from, query.goal.pose, limits).length, 3)
         << " | " << fixed(recording.time_ms(), 2) << " |\n";
  }
  const int goals = settings.small ? 6 : 100, astar_goals = settings.small ? 2 : 10;
  const std::vector<LocalGoal> gs = fig9_goals(goals, start.position);
  const Histogram greedy = expansion_histogram(table, space, limits, {0, 1}, gs, start);
  const Histogram astar = expansion_histogram(table, space, limits, {1, 1},
                                              std::vector<LocalGoal>(gs.begin(), gs.begin() + astar_goals), start);
  const Histogram::Bins astar_all = astar.all();
  const std::vector<std::pair<QString, Histogram::Bins>> series = {
      {QString("best-first, goal reached (%1 searches)").arg(greedy.found), greedy.reached},
      {QString("best-first, not reached (%1)").arg(greedy.searches - greedy.found), greedy.failed},
      {QString("A*, all (%1, %2 reached)").arg(astar.searches).arg(astar.found), astar_all}};
  const auto near = [](const Histogram::Bins& b) { return share(b, 0, 1); };
  // The upper edge of the bin holding the median expansion.
  const auto median_distance = [](const Histogram::Bins& b) {
    int bin = 0;
    while (bin < kBins - 1 && share(b, 0, bin) < 0.5) ++bin;
    return (bin + 1) * kBinWidth;
  };

  std::ostringstream s;
  s << "## Fig. 9: the local planner in the absence of obstacles\n\n"
    << figures.save(panel_grid(panels, 2, {}), "fig9-trees.png", "Fig. 9: local best-first motion trees, top view") << "\n\n"
    << figures.save(histogram_image(series), "fig9-histogram.png", "Fig. 9: expansions by distance to the goal")
    << "\n\nTop views, each framed on its own tree: the start (0, 0, 50) heading east (green dart), the goal region "
       "(green ball: 3 m, 10 degrees, with its heading) at (80, 30, 50) with a different heading in each panel; every "
       "motion primitive of the tree drawn, coloured by depth (blue shallow, red deep), closed nodes faded, the path "
       "in yellow. Greedy best-first with h2 over "
    << fixed(table.mean_primitives_per_entry(), 1)
    << " point-mass primitives per node (the paper: 41), at most 5,000 expansions (the runtime's bound).\n\n"
       "| goal yaw (deg) | found | expanded | nodes generated | path length (m) | length / Dubins airplane | time (ms) |\n"
       "|---:|---|---:|---:|---:|---:|---:|\n"
    << rows.str()
    << "\nThe histogram: " << greedy.searches << " goals a user would set (seed 9: 40-100 m away in any bearing, any "
       "heading, up to 10 m up or down, level), each expansion binned by the expanded node's distance to the goal "
       "over the start's; each series as a share of its own expansions. Best-first reached "
    << greedy.found << " of " << greedy.searches << " goals within 5,000 expansions (median "
    << count(median(greedy.expanded)) << " expansions per search); A* (g + h2) on the first " << astar.searches
    << " reached " << astar.found << ".\n\n"
    << "**The paper** shows the motion trees for goals of different yaw, all reached with few expansions, and says "
       "more expansions happen near the goal (small heuristic, fine adjustment to enter the goal region) while A* "
       "generates more nodes in the middle of the way. **We get** small trees and near-Dubins paths where the goal "
       "heading agrees with the way there. Of the best-first searches that reach their goal, half the expansions lie "
       "within "
    << fixed(median_distance(greedy.reached), 1) << " of the start's distance from the goal (A*: "
    << fixed(median_distance(astar_all), 1) << "), so they are "
    << (median_distance(greedy.reached) < median_distance(astar_all) ? "nearer the goal than A*'s, as the paper says"
                                                                       : "not nearer the goal than A*'s")
    << "; but only " << fixed(100 * near(greedy.reached), 0)
    << " % lie within 0.2 of it. **Where it differs and why**: the paper's expansions crowd at the goal region; ours "
       "crowd some 10-40 m before it, where the search settles the goal heading (h2's Dubins terms change fastest "
       "there). "
    << (unreached.empty() ? std::string("Every panel's goal is reached")
                          : "The goal of the " + unreached + " degree panel(s) is not reached within the runtime's "
                            "5,000 expansions (greedy h2 keeps refining the approach instead of flying the loop)")
    << ", and best-first reaches " << fixed(100.0 * greedy.found / std::max(1, greedy.searches), 0)
    << " % of the random goals. `slalom-bench local` draws its subgoals from ends of the planner's own "
       "primitive walks and reports a far higher success rate; these goals are poses a user sets. Our primitives come from a point-mass model, not the paper's F-16.\n\n";
  return s.str();
}

// ---- Fig. 10 ----

std::string fig10_section(const Figures& figures) {
  const fs::path file = fs::path(SLALOM_SOURCE_DIR) / "assets/courses/default.course.json";
  const scene::CourseLoad load = scene::load_course(file);
  if (!load.ok()) throw std::runtime_error(load.message());
  const scene::Course& course = *load.course;
  scene::CourseFlight flight;
  const double total_ms = time_ms([&] { flight = scene::fly_course(course, file.parent_path()); });
  const auto& r = flight.result;
  using Kind = runtime::PlanEvent::Kind;

  ui::Overlays o;
  if (flight.initial_global) add_dashed(o, flight.initial_global->waypoints, 6.0, ui::kGlobalRouteRgba);
  std::vector<Eigen::Vector3d> flown;
  for (const auto& sample : r.trajectory) flown.push_back(sample.position);
  o.polylines.push_back(polyline(flown, kFlownRgba));
  // Local plans are recorded in the order of their events; the detours are the paper's AB and CD.
  std::size_t local = 0;
  char letter = 'A';
  std::ostringstream events;
  for (const auto& e : r.events) {
    std::string where;
    if (e.kind == Kind::local_detour || e.kind == Kind::local_gate) {
      const auto& plan = r.local_plans.at(local++);
      if (e.kind == Kind::local_detour && plan.found && plan.points.size() >= 2) {
        o.polylines.push_back(polyline(plan.points, ui::kLocalPathRgba));
        const std::string a(1, letter), b(1, static_cast<char>(letter + 1));
        o.labels.push_back({plan.points.front().cast<float>() + Eigen::Vector3f(0, 0, 12), a, {1, 1, 1, 1}});
        o.labels.push_back({plan.points.back().cast<float>() + Eigen::Vector3f(0, 0, 12), b, {1, 1, 1, 1}});
        where = a + " to " + b;
        letter = static_cast<char>(letter + 2);
      }
    }
    events << "| " << fixed(e.t, 1) << " | " << runtime::to_string(e.kind) << " | " << (e.success ? "yes" : "no")
           << " | " << count(static_cast<double>(e.expanded)) << " | " << fixed(e.time_ms, 1) << " | " << where << " |\n";
  }
  // Sensed: the first trajectory sample within sensor range of any part of the sphere.
  std::ostringstream spheres;
  int sensed = 0;
  for (const scene::Obstacle& obstacle : course.obstacles) {
    const auto* sphere = std::get_if<scene::SphereShape>(&obstacle.shape);
    if (obstacle.known || !sphere) continue;
    std::optional<double> t;
    for (const auto& sample : r.trajectory)
      if ((sample.position - sphere->center).norm() - sphere->radius <= course.aircraft.sensor_range) {
        t = sample.t;
        break;
      }
    if (t) {
      ++sensed;
      for (auto& line : ui::outline(*sphere, ui::kSensedRgba)) o.polylines.push_back(std::move(line));
    }
    spheres << "| (" << fixed(sphere->center.x(), 0) << ", " << fixed(sphere->center.y(), 0) << ", "
            << fixed(sphere->center.z(), 0) << ") | " << fixed(sphere->radius, 0) << " | "
            << (t ? fixed(*t, 1) : std::string("never")) << " |\n";
  }
  const ui::RenderScene render_scene = ui::make_render_scene(course, file.parent_path().string());
  const ui::ViewSize size{800, 520};
  const std::string iso = figures.save(ui::render_image(render_scene, o, ui::ViewPreset::iso, size), "fig10-iso.png",
                                       "Fig. 10: two-phase flight, from the south-west");
  const std::string top = figures.save(ui::render_image(render_scene, o, ui::ViewPreset::top, size), "fig10-top.png",
                                       "Fig. 10: two-phase flight, from above");
  std::size_t detours = 0;
  for (const auto& e : r.events) detours += e.kind == Kind::local_detour;

  std::ostringstream s;
  s << "## Fig. 10: a two-phase flight with unknown obstacles\n\n" << iso << "\n\n" << top << "\n\n"
    << "`assets/courses/default.course.json` flown by the point-mass model (what `slalom plan` does): known boxes "
       "solid, unknown spheres translucent and outlined red once within sensor range ("
    << fixed(course.aircraft.sensor_range, 0)
    << " m), the first global path dotted blue, the local detours cyan (from A to B, C to D, ...), the flown path "
       "yellow. Status "
    << runtime::to_string(r.status) << ", " << r.gates_passed.size() << " of " << course.gates.size() << " gates, "
    << fixed(r.trajectory.empty() ? 0.0 : r.trajectory.back().t, 0) << " s of flight, planned and flown in "
    << fixed(total_ms, 0) << " ms.\n\n"
    << "| unknown sphere centre (m) | radius (m) | first within sensor range (s) |\n|---|---:|---:|\n" << spheres.str()
    << "\nPlanning events (replans) of the flight:\n\n"
       "| t (s) | event | found | expanded | time (ms) | detour |\n|---:|---|---|---:|---:|---|\n"
    << events.str()
    << "\n**The paper** shows a slalom through gates among known boxes: the global grid path (dotted) is planned over "
       "the known boxes, the spheres are unknown until the aircraft senses them at A and C, and the local planner "
       "flies dynamically feasible detours AB and CD back to subgoals B and D on the global path (solid: the flown "
       "path). **We get** "
    << sensed << " of the unknown spheres sensed, " << detours << " local detour call(s) and " << r.replans
    << " replan(s) in all (a sphere beside the path is sensed but needs no detour); besides the detours, the runtime calls the local planner before each gate to meet its "
       "heading (`local_gate` events, docs/runtime.md), which the paper mentions but does not draw. **Where it "
       "differs and why**: our course is our own (the paper's positions are not given), and the aircraft is the "
       "point-mass model at the paper's limits rather than the scaled F-16 (`slalom plan --aircraft-model f16` "
       "flies that one).\n\n";
  return s.str();
}

int usage() {
  std::cerr << "usage: slalom-bench paper --out DIR [--images SUBDIR] [--small] [--queries N]\n";
  return 2;
}

int run(std::span<const std::string_view> args, bool /*json*/) {
  Settings settings;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const bool has_value = i + 1 < args.size();
    if (args[i] == "--out" && has_value) settings.out = std::string(args[++i]);
    else if (args[i] == "--images" && has_value) settings.images = std::string(args[++i]);
    else if (args[i] == "--small") settings.small = true;
    else if (args[i] == "--queries" && has_value) {
      const auto v = args[++i];
      if (std::from_chars(v.data(), v.data() + v.size(), settings.queries).ec != std::errc() || settings.queries < 1) {
        std::cerr << "paper: --queries expects a positive integer\n";
        return 2;
      }
    } else {
      return usage();
    }
  }
  if (settings.out.empty()) return usage();
  if (settings.small && settings.queries == 100) settings.queries = 3;
  // QPainter's text needs a QGuiApplication; the offscreen platform needs no display (the 3D views
  // use their own EGL context).
  qputenv("QT_QPA_PLATFORM", "offscreen");
  int argc = 1;
  char name[] = "slalom-bench";
  char* argv[] = {name, nullptr};
  const QGuiApplication app(argc, argv);
  try {
    const Figures figures(settings);
    const std::string load_before = load_average();
    std::ostringstream page;
    std::string gl;
    {
      const ui::OffscreenContext context({1, 1}, 1);
      gl = context.gl_renderer();
    }
    const auto start = std::chrono::steady_clock::now();
    const std::string table = table_one_section(run_table_one(settings.queries));
    std::cerr << "paper: Table I done\n";
    const std::string fig7 = fig7_section(settings, figures);
    std::cerr << "paper: Fig. 7 done\n";
    const std::string fig8 = fig8_section(figures);
    std::cerr << "paper: Fig. 8 done\n";
    const std::string fig9 = fig9_section(settings, figures);
    std::cerr << "paper: Fig. 9 done\n";
    const std::string fig10 = fig10_section(figures);
    const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    page << "# The paper, reproduced\n\n"
         << "Hwangbo, Kuffner and Kanade, *Efficient Two-phase 3D Motion Planning for Small Fixed-wing UAVs*, ICRA "
            "2007: its Table I and Figs. 7-10 next to what Slalom Studio gets. Made by one command, "
         << "`slalom-bench paper --out " << settings.out.string()
         << (settings.images.empty() ? "" : " --images " + settings.images) << (settings.small ? " --small" : "")
         << "` (tests/bench/bench_paper.cpp), at "
         << (*SLALOM_GIT_REVISION ? "git revision " SLALOM_GIT_REVISION : "version " SLALOM_VERSION) << ", on " << utc_now() << " in " << fixed(total_s, 0)
         << " s on a 2-core machine shared with other work (load average " << load_before << " before, "
         << load_average() << " after; times are wall times under that load). Renderer: " << gl
         << ". Our reading of the paper is docs/planner-spec.md; the full benchmarks are in docs/benchmarks.md.\n\n"
         << table << fig7 << fig8 << fig9 << fig10;
    const fs::path md = settings.out / "paper.md";
    std::ofstream f(md);
    f << page.str();
    if (!f.flush()) throw std::runtime_error(md.string() + ": cannot write");
    std::cout << md.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "paper: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

const bool registered = register_experiment(
    {"paper", "the paper's Table I and Figs. 7-10 as a Markdown page with images (--out DIR)", run});

}  // namespace
}  // namespace slalom::bench
