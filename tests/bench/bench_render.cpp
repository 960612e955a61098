// slalom-bench render: frames per second of the offscreen renderer at 1280x720 (the `slalom render`
// path: EGL surfaceless), for the default course and with a 100,000-segment search tree, at 1 sample per
// pixel (the renderer's own cost, the target) and at the screenshots' 4.
#include "bench.hpp"

#include "slalom/scene/course_io.hpp"
#include "slalom/ui/render/offscreen_context.hpp"
#include "slalom/ui/render/renderer.hpp"

#include <charconv>
#include <cstdio>
#include <ctime>
#include <malloc.h>
#include <cmath>
#include <iostream>

namespace slalom::bench {

namespace {

constexpr ui::ViewSize kSize{1280, 720};

// A global-search-like tree: breadth-first over an 8 m lattice from the start cell, 26-connected, one
// segment from each reached cell to its parent (what the A* closed set looks like), coloured by depth.
ui::Overlays tree_overlay(const scene::Course& course, std::size_t segments) {
  constexpr double kCell = 8.0;
  const Eigen::Vector3d origin = course.world.min;
  const Eigen::Vector3i cells = ((course.world.max - origin) / kCell).array().floor().cast<int>().max(1);
  const auto index = [&](const Eigen::Vector3i& c) { return (c.z() * cells.y() + c.y()) * cells.x() + c.x(); };
  const auto centre = [&](const Eigen::Vector3i& c) {
    return Eigen::Vector3f((origin + (c.cast<double>().array() + 0.5).matrix() * kCell).cast<float>());
  };
  std::vector<int> depth(static_cast<std::size_t>(cells.prod()), -1);
  const Eigen::Vector3i start = ((course.start.position - origin) / kCell).cast<int>().cwiseMax(0).cwiseMin(cells - Eigen::Vector3i::Ones());
  std::vector<Eigen::Vector3i> frontier{start};
  depth[index(start)] = 0;
  ui::Overlays o;
  for (std::size_t head = 0; head < frontier.size() && o.segment_rgba.size() < segments; ++head) {
    const Eigen::Vector3i c = frontier[head];
    for (int d = 0; d < 27 && o.segment_rgba.size() < segments; ++d) {
      const Eigen::Vector3i n = c + Eigen::Vector3i(d % 3 - 1, d / 3 % 3 - 1, d / 9 - 1);
      if (d == 13 || (n.array() < 0).any() || (n.array() >= cells.array()).any() || depth[index(n)] >= 0) continue;
      depth[index(n)] = depth[index(c)] + 1;
      frontier.push_back(n);
      o.segments.push_back(centre(c));
      o.segments.push_back(centre(n));
      const float t = std::min(1.0f, static_cast<float>(depth[index(n)]) / 60.0f);
      o.segment_rgba.emplace_back(0.2f + 0.8f * t, 0.8f - 0.5f * t, 1.0f - 0.8f * t, 1.0f);
    }
  }
  return o;
}

struct FrameStats {
  int frames = 0;
  double fps = 0, median_ms = 0, p95_ms = 0;
  double cpu_ms = 0;  // CPU time of the whole process (llvmpipe's threads included) per frame
};

// The machine is shared: wall time depends on the others' load, CPU time much less.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double load_average() {
  double one_minute = 0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &one_minute) != 1) one_minute = 0;
    std::fclose(f);
  }
  return one_minute;
}

// Renders `frames` frames while the camera orbits (the data stays uploaded), waiting for each to finish.
FrameStats measure(ui::OffscreenContext& context, ui::Renderer& renderer, const ui::Camera& start, int frames) {
  ui::Camera camera = start;
  for (int i = 0; i < 3; ++i) {  // warm-up: shader compilation inside the driver, first-use allocations
    renderer.render(camera, kSize);
    context.finish();
  }
  std::vector<double> ms;
  double total = 0;
  const double cpu0 = process_cpu_ms();
  for (int i = 0; i < frames; ++i) {
    camera.orbit(0.01, 0.0);
    ms.push_back(time_ms([&] {
      renderer.render(camera, kSize);
      context.finish();
    }));
    total += ms.back();
  }
  return {frames, 1000.0 * frames / total, median(ms), percentile(ms, 95), (process_cpu_ms() - cpu0) / frames};
}

struct Run {
  int samples = 1;
  FrameStats course_only, with_tree;
  double upload_ms = 0;
};

Run measure_both(const scene::Course& course, const ui::Overlays& tree, int samples, int frames) {
  ui::OffscreenContext context(kSize, samples);
  ui::Renderer renderer;
  renderer.set_scene(ui::make_render_scene(course, SLALOM_SOURCE_DIR "/assets/courses"));
  const ui::Camera camera = ui::fit_camera(ui::course_extent(course), ui::ViewPreset::iso, kSize.aspect());
  Run run{samples, measure(context, renderer, camera, frames), {}, 0};
  run.upload_ms = time_ms([&] {
    renderer.set_overlays(tree);
    context.finish();
  });
  run.with_tree = measure(context, renderer, camera, frames);
  return run;
}

void print(std::ostream& out, const char* name, const FrameStats& s, bool json) {
  if (json) {
    out << "\"" << name << "\": {\"frames\": " << s.frames << ", \"fps\": " << s.fps << ", \"median_ms\": " << s.median_ms
        << ", \"p95_ms\": " << s.p95_ms << ", \"cpu_ms_per_frame\": " << s.cpu_ms << "}";
  } else {
    out << "  " << name << ": " << s.fps << " fps (median " << s.median_ms << " ms, p95 " << s.p95_ms << " ms, CPU "
        << s.cpu_ms << " ms per frame, " << s.frames << " frames)\n";
  }
}

int run(std::span<const std::string_view> args, bool json) {
  int frames = 30;
  constexpr std::size_t kSegments = 100000;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--frames" && i + 1 < args.size()) {
      const auto v = args[++i];
      if (std::from_chars(v.data(), v.data() + v.size(), frames).ec != std::errc() || frames < 1) {
        std::cerr << "render: --frames expects a positive integer\n";
        return 2;
      }
    } else {
      std::cerr << "usage: slalom-bench render [--json] [--frames N]\n";
      return 2;
    }
  }
  // Mesa allocates and frees large per-frame buffers; without this glibc returns them to the kernel every
  // frame and the page faults cost more CPU than drawing (see docs/benchmarks.md).
  mallopt(M_MMAP_THRESHOLD, 128 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  const std::string path = std::string(SLALOM_SOURCE_DIR) + "/assets/courses/default.course.json";
  const scene::CourseLoad load = scene::load_course(path);
  if (!load.ok()) {
    std::cerr << load.message();
    return 2;
  }
  const ui::Overlays tree = tree_overlay(*load.course, kSegments);
  std::vector<Run> runs;
  std::string gl;
  for (const int samples : {1, ui::kScreenshotSamples}) runs.push_back(measure_both(*load.course, tree, samples, frames));
  {
    const ui::OffscreenContext context({1, 1}, 1);
    gl = context.gl_renderer();
  }
  if (json) {
    std::cout << "{\"experiment\": \"render\", \"width\": " << kSize.width_px << ", \"height\": " << kSize.height_px
              << ", \"segments\": " << tree.segment_rgba.size() << ", \"gl\": \"" << gl
              << "\", \"load_average\": " << load_average() << ", \"runs\": [";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      std::cout << (i ? ", " : "") << "{\"samples\": " << runs[i].samples << ", ";
      print(std::cout, "default_course", runs[i].course_only, true);
      std::cout << ", ";
      print(std::cout, "segments_100k", runs[i].with_tree, true);
      std::cout << ", \"segments_upload_ms\": " << runs[i].upload_ms << "}";
    }
    std::cout << "]}\n";
  } else {
    std::cout << "render " << kSize.width_px << "x" << kSize.height_px << ", " << gl << ", load average " << load_average()
              << "\n";
    for (const Run& r : runs) {
      std::cout << r.samples << " sample(s) per pixel:\n";
      print(std::cout, "default course", r.course_only, false);
      print(std::cout, "with 100,000 segments", r.with_tree, false);
      std::cout << "  segment upload (once): " << r.upload_ms << " ms\n";
    }
  }
  return 0;
}

const bool registered = register_experiment({"render", "offscreen fps at 1280x720: default course, +100k segments", run});

}  // namespace

}  // namespace slalom::bench
