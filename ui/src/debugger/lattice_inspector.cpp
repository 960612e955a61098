#include "slalom/ui/debugger/lattice_inspector.hpp"

#include "slalom/ui/debugger/trace_player_overlays.hpp"

#include "slalom/planning/lattice_successors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace slalom::ui {

using planning::Direction26;

Eigen::Vector3i CostSlice::offset(int a, int b) const {
  Eigen::Vector3i o = Eigen::Vector3i::Zero();
  o[normal_axis] = level;
  o[(normal_axis + 1) % 3] = a;
  o[(normal_axis + 2) % 3] = b;
  return o;
}

LatticeInspector::LatticeInspector(const Eigen::Vector3d& world_min, const Eigen::Vector3d& world_max,
                                   const planning::AircraftLimits& limits, int region)
    : world_min_(world_min), world_max_(world_max), limits_(limits), region_(region) {
  set_policy(policy_);
  set_cell(geometry_.counts / 2);
}

void LatticeInspector::set_policy(planning::VerticalPolicy policy) {
  policy_ = policy;
  geometry_ = planning::LatticeGeometry::fit(world_min_, world_max_, planning::lattice_cell_size(limits_, policy));
  set_cell(cell_);
}

void LatticeInspector::set_cell(const Eigen::Vector3i& cell) {
  cell_ = cell.cwiseMax(0).cwiseMin(geometry_.counts - Eigen::Vector3i::Ones());
}

void LatticeInspector::set_cell_at(const Eigen::Vector3d& point) { set_cell(geometry_.cell_containing(point)); }

void LatticeInspector::set_parent(Direction26 parent) { parent_ = parent; }

std::vector<Direction26> LatticeInspector::allowed() const { return planning::lattice_successors(parent_, policy_); }

const planning::CostToGoTable& LatticeInspector::table() {
  auto& t = tables_[policy_];
  if (!t) t = std::make_unique<planning::CostToGoTable>(region_, policy_, geometry_.cell_size);
  return *t;
}

CostSlice LatticeInspector::slice(int normal_axis, int level) {
  const planning::CostToGoTable& t = table();
  CostSlice s;
  s.radius = t.radius();
  s.normal_axis = normal_axis;
  s.level = std::clamp(level, -s.radius, s.radius);
  for (int b = -s.radius; b <= s.radius; ++b) {
    for (int a = -s.radius; a <= s.radius; ++a) {
      double best = std::numeric_limits<double>::infinity();
      for (const Direction26 arrival : Direction26::all()) best = std::min(best, t.cost(parent_, s.offset(a, b), arrival));
      if (s.offset(a, b) == Eigen::Vector3i::Zero()) best = 0.0;  // the start itself
      s.costs.push_back(best);
      if (std::isfinite(best)) s.max_finite = std::max(s.max_finite, best);
    }
  }
  return s;
}

Overlays LatticeInspector::overlays(const CostSlice* slice, int neighbourhood) const {
  Overlays o;
  const Eigen::Vector3d centre = geometry_.centre(cell_);
  const Eigen::Vector3d size = geometry_.cell_size;
  const auto at = [&](const Eigen::Vector3i& offset) {
    return (centre + offset.cast<double>().cwiseProduct(size)).cast<float>();
  };
  // The cell's box.
  const Eigen::Vector3f lo = (centre - size / 2).cast<float>(), hi = (centre + size / 2).cast<float>();
  const auto corner = [&](int x, int y, int z) {
    return Eigen::Vector3f(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
  };
  for (int z = 0; z < 2; ++z)
    o.polylines.push_back({{corner(0, 0, z), corner(1, 0, z), corner(1, 1, z), corner(0, 1, z), corner(0, 0, z)}, kCellBoxRgba});
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y) o.polylines.push_back({{corner(x, y, 0), corner(x, y, 1)}, kCellBoxRgba});
  char text[96];
  std::snprintf(text, sizeof text, "SX=%.1f SZ=%.1f", size.x(), size.z());
  o.labels.push_back({hi, text, kCellBoxRgba});

  // The lattice connections around the cell, faint; then the 26 directions from it.
  const Eigen::Vector3i n = Eigen::Vector3i::Constant(neighbourhood);
  for (int dz = -n.z(); dz <= n.z(); ++dz)
    for (int dy = -n.y(); dy <= n.y(); ++dy)
      for (int dx = -n.x(); dx <= n.x(); ++dx) {
        const Eigen::Vector3i a(dx, dy, dz);
        if (!geometry_.contains(cell_ + a)) continue;
        for (const Direction26 d : Direction26::all()) {
          const Eigen::Vector3i b = a + d.offset();
          // Each link once, within the neighbourhood and the lattice.
          if (d.index() < d.opposite().index() || b.cwiseAbs().maxCoeff() > neighbourhood || !geometry_.contains(cell_ + b)) continue;
          o.segments.push_back(at(a));
          o.segments.push_back(at(b));
          o.segment_rgba.emplace_back(0.5f, 0.5f, 0.6f, 0.25f);
        }
      }
  for (const Direction26 d : Direction26::all()) {
    o.segments.push_back(at(Eigen::Vector3i::Zero()));
    o.segments.push_back(at(d.offset()));
    o.segment_rgba.emplace_back(0.85f, 0.85f, 0.9f, 0.7f);
  }
  o.polylines.push_back({{at(-parent_.offset()), at(Eigen::Vector3i::Zero())}, kParentMoveRgba});
  for (const Direction26 d : allowed()) o.polylines.push_back({{at(Eigen::Vector3i::Zero()), at(d.offset())}, kAllowedMoveRgba});

  // The turning circles: radius 1.5 Sx, tangent to the parent's horizontal heading at the cell centre.
  if (!parent_.is_vertical()) {
    const Eigen::Vector3d heading = Eigen::Vector3d(parent_.dx(), parent_.dy(), 0).normalized();
    const Eigen::Vector3d left(-heading.y(), heading.x(), 0);
    constexpr int kSides = 64;
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector3d c = centre + side * turning_radius() * left;
      Polyline circle{{}, kTurningCircleRgba};
      for (int i = 0; i <= kSides; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kSides;
        circle.points.push_back((c + turning_radius() * Eigen::Vector3d(std::cos(a), std::sin(a), 0)).cast<float>());
      }
      o.polylines.push_back(std::move(circle));
    }
  }

  if (slice != nullptr) {
    for (int b = -slice->radius; b <= slice->radius; ++b)
      for (int a = -slice->radius; a <= slice->radius; ++a) {
        const double c = slice->at(a, b);
        if (!std::isfinite(c)) continue;
        o.points.push_back(at(slice->offset(a, b)));
        o.point_rgba.push_back(heat_colour(slice->max_finite > 0 ? static_cast<float>(c / slice->max_finite) : 0.0f));
      }
    o.point_size_px = 10.0f;
  }
  return o;
}

}  // namespace slalom::ui
