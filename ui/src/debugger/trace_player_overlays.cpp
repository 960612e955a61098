#include "slalom/ui/debugger/trace_player_overlays.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace slalom::ui {

Eigen::Vector4f heat_colour(float t, float alpha) {
  t = std::clamp(t, 0.0f, 1.0f);
  // Piecewise linear through blue, cyan, green, yellow, red.
  const float r = std::clamp(2.0f * t - 0.5f, 0.0f, 1.0f);
  const float g = t < 0.75f ? std::clamp(2.0f * t, 0.0f, 1.0f) : std::clamp(4.0f * (1.0f - t), 0.0f, 1.0f);
  const float b = std::clamp(1.0f - 2.0f * t, 0.0f, 1.0f);
  return {r, g, b, alpha};
}

// Parents are resolved once each.
std::vector<int> trace_depths(const TracePlayer& player) {
  const auto nodes = player.nodes();
  std::vector<int> depth(nodes.size(), -1);
  std::vector<std::uint32_t> chain;
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].status == TraceNodeStatus::unseen || depth[i] >= 0) continue;
    std::uint32_t k = i;
    while (k != TracePlayer::kNoNode && depth[k] < 0 && chain.size() <= nodes.size()) {
      chain.push_back(k);
      k = nodes[k].parent;
    }
    int d = k == TracePlayer::kNoNode ? -1 : depth[k];
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) depth[*it] = ++d;
    chain.clear();
  }
  return depth;
}

Overlays trace_overlays(const TracePlayer& player, std::span<const Eigen::Vector3f> positions,
                        const TraceOverlayOptions& options) {
  Overlays o;
  const auto nodes = player.nodes();
  const std::size_t n = std::min(nodes.size(), positions.size());
  const std::vector<int> depth = options.colour_by == TraceColourBy::depth ? trace_depths(player) : std::vector<int>{};
  const int max_depth = depth.empty() ? 1 : std::max(1, *std::max_element(depth.begin(), depth.end()));
  const auto value = [&](std::uint32_t i) {
    const TraceNodeState& s = nodes[i];
    switch (options.colour_by) {
      case TraceColourBy::f: return player.max_f() > 0 ? (s.g + s.h) / player.max_f() : 0.0f;
      case TraceColourBy::g: return player.max_g() > 0 ? s.g / player.max_g() : 0.0f;
      case TraceColourBy::h: return player.max_h() > 0 ? s.h / player.max_h() : 0.0f;
      case TraceColourBy::depth: return static_cast<float>(depth[i]) / static_cast<float>(max_depth);
    }
    return 0.0f;
  };
  const std::size_t seen = player.counts().open + player.counts().closed;
  if (options.points) {
    o.points.reserve(seen);
    o.point_rgba.reserve(seen);
    // Dense sets overlap anyway, and smaller points cost a software rasteriser less while scrubbing.
    o.point_size_px = seen < 8000 ? 6.0f : seen < 30000 ? 4.0f : 3.0f;
  }
  if (options.tree) {
    o.segments.reserve(2 * seen);
    o.segment_rgba.reserve(seen);
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const TraceNodeState& s = nodes[i];
    if (s.status == TraceNodeStatus::unseen) continue;
    const Eigen::Vector4f colour = heat_colour(value(i), s.status == TraceNodeStatus::open ? 1.0f : 0.35f);
    if (options.points) {
      o.points.push_back(positions[i]);
      o.point_rgba.push_back(colour);
    }
    if (options.tree && s.parent != TracePlayer::kNoNode && s.parent < n) {
      o.segments.push_back(positions[s.parent]);
      o.segments.push_back(positions[i]);
      o.segment_rgba.push_back(colour);
    }
    if (s.reopened) {  // a short magenta tick above the node
      o.segments.push_back(positions[i]);
      o.segments.push_back(positions[i] + Eigen::Vector3f(0, 0, 2.0f));
      o.segment_rgba.emplace_back(1.0f, 0.0f, 1.0f, 1.0f);
    }
  }
  const std::uint32_t current = player.current_node();
  if (current != TracePlayer::kNoNode && current < n) {
    const TraceNodeState& s = nodes[current];
    char text[96];
    std::snprintf(text, sizeof text, "* g=%.1f h=%.1f f=%.1f", static_cast<double>(s.g), static_cast<double>(s.h),
                  static_cast<double>(s.g + s.h));
    o.labels.push_back({positions[current], text, {1, 1, 1, 1}});
  }
  if (!player.path().empty()) {
    Polyline path{{}, {1.0f, 0.9f, 0.1f, 1.0f}};
    for (const std::uint32_t i : player.path())
      if (i < n) path.points.push_back(positions[i]);
    o.polylines.push_back(std::move(path));
  }
  return o;
}

}  // namespace slalom::ui
