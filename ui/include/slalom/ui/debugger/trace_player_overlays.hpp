#pragma once

// The replayed search state as viewport overlays: open and closed nodes as points coloured by f, g or h,
// re-opened nodes ticked, the current node labelled, the search tree as segments and the path.

#include "slalom/ui/render/render_scene.hpp"
#include "slalom/ui/debugger/trace_player.hpp"

#include <Eigen/Core>

#include <span>
#include <string_view>
#include <vector>

namespace slalom::ui {

enum class TraceColourBy { f, g, h, depth };

constexpr std::string_view to_string(TraceColourBy c) {
  switch (c) {
    case TraceColourBy::f: return "f";
    case TraceColourBy::g: return "g";
    case TraceColourBy::h: return "h";
    case TraceColourBy::depth: return "depth";
  }
  return "?";
}

// Blue (0) to red (1) through green and yellow; t is clamped.
Eigen::Vector4f heat_colour(float t, float alpha = 1.0f);

struct TraceOverlayOptions {
  TraceColourBy colour_by = TraceColourBy::f;
  bool points = true;  // open (opaque) and closed (faded) nodes
  bool tree = false;   // a segment from every seen node to its parent (the local planner's motion tree)
};

// Depth of every seen node in the tree at the cursor (the root 0), -1 for unseen nodes.
std::vector<int> trace_depths(const TracePlayer& player);

// `positions[i]` is where node i of the trace is drawn (a lattice cell centre, a primitive's end).
Overlays trace_overlays(const TracePlayer& player, std::span<const Eigen::Vector3f> positions,
                        const TraceOverlayOptions& options);

}  // namespace slalom::ui
