#include "slalom/ui/debugger/lattice_inspector_dock.hpp"

#include "editor_test_support.hpp"

#include "slalom/planning/lattice_successors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace slalom::ui {
namespace {

using planning::Direction26;
using planning::VerticalPolicy;

LatticeInspector inspector() { return LatticeInspector({0, 0, 0}, {400, 400, 200}, planning::AircraftLimits{}); }

std::size_t count(const Overlays& o, const Eigen::Vector4f& rgba) {
  return static_cast<std::size_t>(std::count_if(o.polylines.begin(), o.polylines.end(), [&](const Polyline& p) { return p.rgba == rgba; }));
}

TEST(DebuggerLatticeInspector, DrawsTheAllowedMovesOfThePolicy) {
  LatticeInspector li = inspector();
  li.set_parent({1, 0, 0});
  for (const VerticalPolicy p : {VerticalPolicy::successive, VerticalPolicy::alternating, VerticalPolicy::looping}) {
    li.set_policy(p);
    const Overlays o = li.overlays();
    EXPECT_EQ(count(o, kAllowedMoveRgba), planning::lattice_successors({1, 0, 0}, p).size());
    EXPECT_EQ(count(o, kParentMoveRgba), 1u);
    // Each allowed move ends at the neighbour cell's centre.
    const Eigen::Vector3d centre = li.geometry().centre(li.cell());
    for (const Polyline& line : o.polylines) {
      if (line.rgba != kAllowedMoveRgba) continue;
      const Eigen::Vector3d step = (line.points[1].cast<double>() - centre).cwiseQuotient(li.geometry().cell_size);
      EXPECT_NEAR((step - step.array().round().matrix()).norm(), 0.0, 1e-4);
      EXPECT_GT(step.x(), 0.0);  // forward only after an eastward move
    }
  }
  // After a climb: looping may pull straight up, successive may climb on or level off, alternating must level off.
  li.set_parent({1, 0, 1});
  li.set_policy(VerticalPolicy::alternating);
  const std::size_t alternating = li.allowed().size();
  li.set_policy(VerticalPolicy::successive);
  const std::size_t successive = li.allowed().size();
  EXPECT_LT(alternating, successive);
  li.set_policy(VerticalPolicy::looping);
  const auto looping = li.allowed();
  EXPECT_GT(looping.size(), successive);
  EXPECT_NE(std::find(looping.begin(), looping.end(), Direction26(0, 0, 1)), looping.end());
  li.set_policy(VerticalPolicy::successive);
  li.set_parent({0, 0, 1});
  EXPECT_TRUE(li.allowed().empty());
  EXPECT_EQ(count(li.overlays(), kTurningCircleRgba), 0u);  // no heading to turn from
}

TEST(DebuggerLatticeInspector, TurningCirclesHaveRadiusOneAndAHalfCellsAndTouchTheCell) {
  LatticeInspector li = inspector();
  li.set_parent({1, 1, 0});
  const Overlays o = li.overlays();
  const Eigen::Vector3d centre = li.geometry().centre(li.cell());
  EXPECT_NEAR(li.turning_radius(), 1.5 * li.geometry().cell_size.x(), 1e-12);
  EXPECT_NEAR(li.turning_radius(), planning::AircraftLimits{}.min_turn_radius, 1e-9);  // Sx = 2/3 Rh,min
  std::size_t circles = 0;
  for (const Polyline& line : o.polylines) {
    if (line.rgba != kTurningCircleRgba) continue;
    ++circles;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i) mean += line.points[i].cast<double>();
    mean /= static_cast<double>(line.points.size() - 1);
    EXPECT_NEAR((mean - centre).norm(), li.turning_radius(), 1e-3);                  // centred beside the cell
    EXPECT_NEAR((mean - centre).dot(Eigen::Vector3d(1, 1, 0).normalized()), 0.0, 1e-3);  // tangent to the heading
  }
  EXPECT_EQ(circles, 2u);
}

TEST(DebuggerLatticeInspector, TheSliceIsTheTablesCheapestArrival) {
  LatticeInspector li = inspector();
  li.set_parent({1, 0, 0});
  const CostSlice s = li.slice(2, 0);
  const planning::CostToGoTable& t = li.table();
  ASSERT_EQ(s.radius, t.radius());
  EXPECT_EQ(s.at(0, 0), 0.0);
  const double sx = li.geometry().cell_size.x();
  EXPECT_NEAR(s.at(1, 0), sx, 1e-9);  // one move straight on
  EXPECT_NEAR(s.at(2, 1), s.at(2, -1), 1e-9);  // mirror symmetric about the heading
  for (int b = -s.radius; b <= s.radius; ++b)
    for (int a = -s.radius; a <= s.radius; ++a) {
      double best = std::numeric_limits<double>::infinity();
      for (const Direction26 arrival : Direction26::all()) best = std::min(best, t.cost({1, 0, 0}, s.offset(a, b), arrival));
      if (a != 0 || b != 0) {
        EXPECT_EQ(s.at(a, b), best);
        EXPECT_GE(s.at(a, b), std::hypot(a, b) * sx - 1e-9);  // never shorter than the straight line
      }
    }
  // Behind the aircraft costs more than the same distance ahead: it has to turn around.
  EXPECT_GT(s.at(-2, 0), s.at(2, 0));
  const Overlays o = li.overlays(&s);
  EXPECT_GT(o.points.size(), 0u);
  EXPECT_LE(o.points.size(), s.costs.size());
}

TEST(DebuggerLatticeInspectorDock, PicksCellsSwitchesPolicyAndShowsTheHeatMap) {
  test::app();
  Overlays shown;
  LatticeInspectorDock dock([&](Overlays o) { shown = std::move(o); });
  scene::Course course;
  course.world = {{0, 0, 0}, {400, 300, 150}};
  course.start = {{50, 150, 75}, 0, 0};
  dock.set_course(course);
  ASSERT_TRUE(dock.inspector());
  const Eigen::Vector3i start_cell = dock.inspector()->geometry().cell_containing(course.start.position);
  EXPECT_EQ(dock.inspector()->cell(), start_cell);
  EXPECT_TRUE(dock.info_text().contains("successive"));
  dock.set_parent({1, 0, 1});
  const std::size_t successive = count(shown, kAllowedMoveRgba);
  dock.set_policy(VerticalPolicy::looping);
  EXPECT_GT(count(shown, kAllowedMoveRgba), successive);
  EXPECT_TRUE(dock.info_text().contains("looping"));

  dock.set_slice(true, 2, 0);
  ASSERT_TRUE(dock.slice());
  const int n = 2 * dock.slice()->radius + 1;
  EXPECT_EQ(dock.heat_map().width(), 16 * n);
  // The centre pixel (cost 0) is blue, the cell behind is warmer.
  const QColor centre = dock.heat_map().pixelColor(16 * (n / 2) + 8, 16 * (n / 2) + 8);
  EXPECT_GT(centre.blue(), 200);
  EXPECT_LT(centre.red(), 50);

  const auto view = test::top_view(course, dock.pick_tool());
  const Eigen::Vector3d target(300, 100, dock.inspector()->geometry().centre(dock.inspector()->cell()).z());
  ASSERT_TRUE(test::press_at(*view, target));
  EXPECT_EQ(dock.inspector()->cell(), dock.inspector()->geometry().cell_containing(target));
}

}  // namespace
}  // namespace slalom::ui
