#include "slalom/ui/debugger/search_controls.hpp"

#include "editor_test_support.hpp"

#include "slalom/ui/debugger/trace_player.hpp"

#include <QSlider>

#include <gtest/gtest.h>

namespace slalom::ui {
namespace {

// Node i is expanded and opens node i + 1: a chain of `expansions` expansions after the root's opening.
planning::SearchTrace chain_trace(std::uint32_t expansions) {
  using planning::SearchEventKind;
  constexpr std::uint32_t kNoNode = planning::SearchEvent::kNoNode;
  planning::SearchTrace trace{{SearchEventKind::opened, 0, kNoNode, 0.0f, 0.0f}};
  for (std::uint32_t i = 0; i < expansions; ++i) {
    trace.push_back({SearchEventKind::closed, i, i == 0 ? kNoNode : i - 1, static_cast<float>(i), 0.0f});
    trace.push_back({SearchEventKind::opened, i + 1, i, static_cast<float>(i + 1), 0.0f});
  }
  return trace;
}

TEST(DebuggerSearchControls, MoveTheLentPlayerAndKeepTheTimelineOnItsCursor) {
  test::app();
  SearchControls controls(10, 20);
  int moves = 0;
  QObject::connect(&controls, &SearchControls::moved, [&] { ++moves; });
  auto* timeline = controls.findChild<QSlider*>();
  ASSERT_TRUE(timeline);

  // No player: nothing to move, nothing to run.
  controls.step(3);
  controls.seek(5);
  controls.set_running(true);
  EXPECT_FALSE(controls.running());
  EXPECT_EQ(moves, 0);

  TracePlayer player(chain_trace(200));
  controls.set_player(&player);
  EXPECT_EQ(timeline->maximum(), static_cast<int>(player.size()));
  controls.step(3);
  EXPECT_EQ(player.counts().expanded, 3u);
  EXPECT_EQ(timeline->value(), static_cast<int>(player.cursor()));
  controls.step_back(2);
  EXPECT_EQ(player.counts().expanded, 1u);
  EXPECT_EQ(moves, 2);

  // Dragging the timeline seeks.
  timeline->setValue(static_cast<int>(player.size() / 2));
  EXPECT_EQ(player.cursor(), player.size() / 2);
  EXPECT_EQ(moves, 3);
  controls.reset();
  EXPECT_EQ(player.cursor(), 0u);
  EXPECT_EQ(timeline->value(), 0);

  // Running plays to the end of the trace and stops there.
  controls.set_speed(100000);
  controls.set_running(true);
  EXPECT_TRUE(controls.running());
  EXPECT_TRUE(test::wait_until([&] { return !controls.running(); }, 60'000));
  EXPECT_TRUE(player.at_end());
  EXPECT_EQ(timeline->value(), timeline->maximum());

  controls.set_player(nullptr);
  EXPECT_EQ(timeline->maximum(), 0);
}

}  // namespace
}  // namespace slalom::ui
