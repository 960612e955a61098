#include "slalom/ui/debugger/search_debugger.hpp"

#include "editor_test_support.hpp"

#include "slalom/ui/debugger/search_controls.hpp"
#include "slalom/ui/debugger/table_one_chart.hpp"

#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QTableWidget>

#include <gtest/gtest.h>

namespace slalom::ui {
namespace {

scene::Course small_course() {
  scene::Course c;
  c.name = "debugger";
  c.world = {{0, 0, 0}, {320, 160, 90}};
  c.start = {{30, 80, 45}, 0, 0};
  c.gates = {{"G1", {290, 80, 45}, 0, 0, 12}};
  c.obstacles = {{scene::SphereShape{{160, 80, 45}, 25}, true}};
  return c;
}

struct Dock {
  Overlays shown;
  int shows = 0;
  SearchDebugger debugger{[this](Overlays o) {
    shown = std::move(o);
    ++shows;
  }};
};

TEST(DebuggerSearchDock, StepsAndStepsBackThroughTheGlobalSearch) {
  test::app();
  Dock dock;
  EXPECT_FALSE(dock.debugger.search());  // no course yet
  dock.debugger.set_course(small_course(), {});
  ASSERT_TRUE(dock.debugger.search());
  const TracePlayer& player = *dock.debugger.player();
  ASSERT_EQ(dock.debugger.global_search().status(), planning::SearchStatus::found);
  EXPECT_EQ(player.cursor(), 0u);

  dock.debugger.controls().step(1);  // the root's expansion and the nodes it opened
  EXPECT_EQ(player.counts().expanded, 1u);
  EXPECT_GT(player.counts().open, 0u);
  EXPECT_EQ(dock.shown.points.size(), player.counts().open + player.counts().closed);
  EXPECT_TRUE(dock.debugger.node_text().contains("g 0.0"));

  dock.debugger.controls().step(25);
  EXPECT_EQ(player.counts().expanded, 26u);
  dock.debugger.controls().step_back(25);
  EXPECT_EQ(player.counts().expanded, 1u);
  dock.debugger.controls().reset();
  EXPECT_EQ(player.cursor(), 0u);
  EXPECT_TRUE(dock.shown.points.empty());

  dock.debugger.controls().seek(player.size());
  EXPECT_EQ(player.counts().expanded, dock.debugger.global_search().stats().expanded);
  ASSERT_EQ(dock.shown.polylines.size(), 1u);  // the path
  EXPECT_EQ(dock.shown.polylines[0].points.size(), dock.debugger.global_search().path().size());
  EXPECT_TRUE(dock.debugger.status_text().contains("found"));
}

TEST(DebuggerSearchDock, RunPlaysUntilTheEndOfTheTrace) {
  test::app();
  Dock dock;
  dock.debugger.set_course(small_course(), {});
  ASSERT_TRUE(dock.debugger.search());
  dock.debugger.controls().set_speed(100000);
  dock.debugger.controls().set_running(true);
  EXPECT_TRUE(test::wait_until([&] { return dock.debugger.player()->at_end(); }, 60'000));
}

TEST(DebuggerSearchDock, CompareFillsTableOne) {
  test::app();
  Dock dock;
  dock.debugger.set_course(small_course(), {});
  dock.debugger.compare();
  QTableWidget* table = dock.debugger.table();
  ASSERT_EQ(table->rowCount(), 4);
  EXPECT_EQ(table->item(0, 0)->text(), "euclidean");
  EXPECT_EQ(table->item(2, 0)->text(), "precomputed-admissible");
  EXPECT_EQ(table->item(3, 0)->text(), "obstacle-aware");
  // The chart shows the same rows: expanded and revisited bars, time as a line.
  const auto& rows = dock.debugger.chart()->rows();
  ASSERT_EQ(rows.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[static_cast<std::size_t>(i)].heuristic, table->item(i, 0)->text());
    EXPECT_EQ(QString::number(rows[static_cast<std::size_t>(i)].expanded), table->item(i, 1)->text());
  }
  const auto series = dock.debugger.chart()->chart()->series();
  ASSERT_EQ(series.size(), 2);
  const auto* bars = qobject_cast<QBarSeries*>(series[0]);
  ASSERT_TRUE(bars);
  ASSERT_EQ(bars->barSets().size(), 2);
  EXPECT_EQ(bars->barSets()[0]->count(), 4);
  EXPECT_DOUBLE_EQ(bars->barSets()[0]->at(0), static_cast<double>(rows[0].expanded));
  // The admissible heuristics find the same (optimal) cost.
  EXPECT_EQ(table->item(0, 4)->text(), table->item(2, 4)->text());
  EXPECT_EQ(table->item(0, 4)->text(), table->item(3, 4)->text());
  for (int r = 0; r < 4; ++r) EXPECT_GT(table->item(r, 1)->text().toLongLong(), 0) << r;
}

}  // namespace
}  // namespace slalom::ui
