#include "slalom/scene/commands.hpp"
#include "slalom/scene/document.hpp"

#include <gtest/gtest.h>

namespace slalom::scene {
namespace {

Course two_gate_course() {
  Course c;
  c.name = "two gates";
  c.world = {{0, 0, 0}, {660, 660, 300}};
  c.start = {{40, 40, 60}, 0, 0};
  c.gates = {{"G1", {300, 100, 60}, 0, 0, 8}, {"G2", {300, 400, 90}, 180, 0, 8}};
  c.obstacles = {{BoxShape{{150, 0, 0}, {200, 200, 120}}, true}, {SphereShape{{420, 150, 70}, 15}, false}};
  return c;
}

const ItemRef kGate0{ItemRef::Kind::gate, 0};
const ItemRef kGate1{ItemRef::Kind::gate, 1};
const ItemRef kBox{ItemRef::Kind::obstacle, 0};

// Every kind of edit, applied and undone one by one, must give back the exact course of each step.
TEST(CourseDocument, UndoAndRedoRestoreEveryStateExactly) {
  CourseDocument doc(two_gate_course());
  std::vector<Course> states{doc.course()};
  auto run = [&](std::unique_ptr<Command> command) {
    doc.execute(std::move(command));
    states.push_back(doc.course());
  };
  run(add_gate(doc.course(), Gate{"", {500, 500, 100}, 90, 5, 10}));
  run(add_obstacle(doc.course(), Obstacle{SphereShape{{10, 20, 30}, 4}, true}));
  run(duplicate_item(doc.course(), kGate0, {10, 0, 0}));
  run(std::make_unique<RemoveItem>(kBox));
  run(std::make_unique<ReorderGate>(3, 0));
  Gate renamed = doc.course().gates[1];
  renamed.id = "Entry";
  renamed.pitch_deg = 12.5;
  run(std::make_unique<ReplaceItem>("Rename", ItemRef{ItemRef::Kind::gate, 1}, renamed));
  run(std::make_unique<ReplaceItem>("Move start", ItemRef{ItemRef::Kind::start, 0},
                                    StartPose{{1, 2, 3}, 45, -3}));
  CourseSettings settings = settings_of(doc.course());
  settings.world.max.z() = 500;
  settings.aircraft.min_turn_radius = 35;
  settings.align_tolerance_deg = 10;
  settings.home = GeoHome{40.4, -79.9, 300};
  settings.octomap = OctomapRef{"maps/site.bt"};
  run(std::make_unique<ReplaceSettings>("Course settings", settings));
  ASSERT_EQ(doc.step_count(), states.size() - 1);

  for (std::size_t i = states.size() - 1; i > 0; --i) {
    doc.undo();
    EXPECT_EQ(doc.course(), states[i - 1]) << "after undoing step " << i;
  }
  EXPECT_FALSE(doc.can_undo());
  for (std::size_t i = 1; i < states.size(); ++i) {
    doc.redo();
    EXPECT_EQ(doc.course(), states[i]) << "after redoing step " << i;
  }
  EXPECT_FALSE(doc.can_redo());
}

TEST(CourseDocument, AddGateGetsAFreshIdAndDuplicateSitsAfterTheOriginal) {
  CourseDocument doc(two_gate_course());
  doc.execute(add_gate(doc.course(), Gate{}));
  EXPECT_EQ(doc.course().gates.back().id, "G3");
  doc.execute(duplicate_item(doc.course(), kGate0, {0, 20, 0}));
  ASSERT_EQ(doc.course().gates.size(), 4u);
  EXPECT_EQ(doc.course().gates[1].id, "G4");
  EXPECT_EQ(doc.course().gates[1].position, Eigen::Vector3d(300, 120, 60));
  EXPECT_EQ(doc.course().gates[2].id, "G2");
  EXPECT_EQ(doc.undo_name(), "Duplicate");
}

// A moving obstacle moved (dragged, duplicated) keeps its path's shape: start and waypoints shift together.
TEST(CourseDocument, MovingAnObstacleWithAMotionMovesItsWaypoints) {
  Course c = two_gate_course();
  c.obstacles[1].motion = ObstacleMotion{{{420, 300, 70}, {300, 300, 100}}, 1.5, true};
  CourseDocument doc(c);
  const ItemRef sphere{ItemRef::Kind::obstacle, 1};
  doc.execute(move_item(doc.course(), sphere, {10, -5, 2}));
  const Obstacle& moved = doc.course().obstacles[1];
  EXPECT_EQ(std::get<SphereShape>(moved.shape).center, Eigen::Vector3d(430, 145, 72));
  ASSERT_TRUE(moved.motion);
  EXPECT_EQ(moved.motion->waypoints[0], Eigen::Vector3d(430, 295, 72));
  EXPECT_EQ(moved.motion->waypoints[1], Eigen::Vector3d(310, 295, 102));
  EXPECT_EQ(moved.motion->speed, 1.5);
  EXPECT_TRUE(moved.motion->loop);
  doc.undo();
  EXPECT_EQ(doc.course(), c);
}

TEST(CourseDocument, ReorderMovesOneGateAndShiftsTheOthers) {
  Course c = two_gate_course();
  c.gates.push_back({"G3", {1, 1, 1}, 0, 0, 8});
  CourseDocument doc(c);
  doc.execute(std::make_unique<ReorderGate>(0, 2));
  EXPECT_EQ(doc.course().gates[0].id, "G2");
  EXPECT_EQ(doc.course().gates[1].id, "G3");
  EXPECT_EQ(doc.course().gates[2].id, "G1");
  doc.execute(std::make_unique<ReorderGate>(2, 1));
  EXPECT_EQ(doc.course().gates[1].id, "G1");
  EXPECT_EQ(doc.course().gates[2].id, "G3");
}

TEST(CourseDocument, ADragInATransactionIsOneStep) {
  CourseDocument doc(two_gate_course());
  const Course before = doc.course();
  doc.begin_transaction("Move");
  for (int i = 1; i <= 10; ++i) doc.execute(move_item(doc.course(), kGate0, {1, 0, 0}));
  doc.execute(move_item(doc.course(), kBox, {0, 0, 5}));
  doc.commit_transaction();
  EXPECT_EQ(doc.step_count(), 1u);
  EXPECT_EQ(doc.undo_name(), "Move");
  EXPECT_EQ(doc.course().gates[0].position, Eigen::Vector3d(310, 100, 60));
  const Course after = doc.course();
  doc.undo();
  EXPECT_EQ(doc.course(), before);
  doc.redo();
  EXPECT_EQ(doc.course(), after);
}

TEST(CourseDocument, ConsecutiveMovesOfTheSameItemMergeUntilSealed) {
  CourseDocument doc(two_gate_course());
  doc.execute(move_item(doc.course(), kGate0, {1, 0, 0}));
  doc.execute(move_item(doc.course(), kGate0, {1, 0, 0}));
  EXPECT_EQ(doc.step_count(), 1u);
  doc.execute(move_item(doc.course(), kGate1, {1, 0, 0}));  // another item: its own step
  EXPECT_EQ(doc.step_count(), 2u);
  doc.seal();
  doc.execute(move_item(doc.course(), kGate1, {1, 0, 0}));
  EXPECT_EQ(doc.step_count(), 3u);
  Gate g = doc.course().gates[1];
  g.radius = 3;
  doc.execute(std::make_unique<ReplaceItem>("Set radius", kGate1, g));  // not mergeable
  doc.execute(move_item(doc.course(), kGate1, {1, 0, 0}));
  EXPECT_EQ(doc.step_count(), 5u);
  doc.undo();
  doc.undo();
  doc.undo();
  doc.undo();
  EXPECT_EQ(doc.course().gates[0].position.x(), 302);
  EXPECT_EQ(doc.course().gates[1].position.x(), 300);
}

TEST(CourseDocument, CancelledTransactionLeavesNoTrace) {
  CourseDocument doc(two_gate_course());
  const Course before = doc.course();
  doc.begin_transaction("Move");
  doc.execute(move_item(doc.course(), kGate0, {5, 5, 5}));
  doc.cancel_transaction();
  EXPECT_EQ(doc.course(), before);
  EXPECT_EQ(doc.step_count(), 0u);
  EXPECT_FALSE(doc.modified());
  doc.begin_transaction("Nothing");
  EXPECT_FALSE(doc.commit_transaction());
  EXPECT_EQ(doc.step_count(), 0u);
}

TEST(CourseDocument, ModifiedFollowsTheSavedStep) {
  CourseDocument doc(two_gate_course());
  EXPECT_FALSE(doc.modified());
  doc.execute(move_item(doc.course(), kGate0, {1, 0, 0}));
  EXPECT_TRUE(doc.modified());
  doc.undo();
  EXPECT_FALSE(doc.modified());
  doc.redo();
  doc.mark_saved();
  EXPECT_FALSE(doc.modified());
  doc.execute(move_item(doc.course(), kGate0, {1, 0, 0}));  // sealed by the save: a new step
  EXPECT_EQ(doc.step_count(), 2u);
  doc.undo();
  EXPECT_FALSE(doc.modified());
  doc.undo();
  EXPECT_TRUE(doc.modified());
  doc.execute(move_item(doc.course(), kGate1, {1, 0, 0}));  // drops the saved step from the redo tail
  EXPECT_TRUE(doc.modified());
  doc.undo();
  EXPECT_TRUE(doc.modified());
  doc.reset(two_gate_course());
  EXPECT_FALSE(doc.modified());
  EXPECT_FALSE(doc.can_undo());
  doc.reset(two_gate_course(), false);  // a restored recovery: unsaved until saved
  EXPECT_TRUE(doc.modified());
  doc.mark_saved();
  EXPECT_FALSE(doc.modified());
}

TEST(CourseDocument, NotifiesWhichItemChangedAndHistoryEvents) {
  CourseDocument doc(two_gate_course());
  std::vector<Change> changes;
  std::vector<HistoryEvent::Kind> history;
  auto s1 = doc.changed().subscribe([&](const Change& c) { changes.push_back(c); });
  auto s2 = doc.history().subscribe([&](const HistoryEvent& e) { history.push_back(e.kind); });

  doc.execute(move_item(doc.course(), kGate1, {1, 0, 0}));
  doc.execute(move_item(doc.course(), kGate1, {1, 0, 0}));
  doc.execute(std::make_unique<RemoveItem>(kBox));
  doc.undo();
  const std::vector<Change> expected{{Change::Kind::item_changed, kGate1},
                                     {Change::Kind::item_changed, kGate1},
                                     {Change::Kind::item_removed, kBox},
                                     {Change::Kind::item_added, kBox}};
  EXPECT_EQ(changes, expected);
  using K = HistoryEvent::Kind;
  EXPECT_EQ(history, (std::vector<K>{K::pushed, K::merged, K::pushed, K::undone}));

  s1.reset();
  doc.redo();
  EXPECT_EQ(changes.size(), expected.size());  // unsubscribed
}

TEST(CourseDocument, SelectionFollowsInsertsAndRemovals) {
  CourseDocument doc(two_gate_course());
  std::vector<std::optional<ItemRef>> seen;
  auto s = doc.selection_changed().subscribe([&](const std::optional<ItemRef>& item) { seen.push_back(item); });
  doc.set_selection(kGate1);
  doc.execute(std::make_unique<InsertItem>("Add gate", kGate0, Gate{"G0", {}, 0, 0, 8}));
  EXPECT_EQ(doc.selection(), (ItemRef{ItemRef::Kind::gate, 2}));
  doc.execute(std::make_unique<RemoveItem>(kGate0));
  EXPECT_EQ(doc.selection(), kGate1);
  EXPECT_EQ(doc.course().gates[1].id, "G2");
  doc.execute(std::make_unique<RemoveItem>(kGate1));
  EXPECT_EQ(doc.selection(), std::nullopt);
  EXPECT_EQ(seen.size(), 4u);
}

TEST(Notifier, SubscriptionMayOutliveTheNotifierAndHandlersMayUnsubscribeOthers) {
  Notifier<int>::Subscription late;
  {
    Notifier<int> n;
    int calls = 0;
    Notifier<int>::Subscription second;
    auto first = n.subscribe([&](int) {
      ++calls;
      second.reset();
    });
    second = n.subscribe([&](int) { ++calls; });
    n.notify(1);
    EXPECT_EQ(calls, 1);
    late = n.subscribe([](int) {});
  }
  late.reset();  // the notifier is gone: nothing to do, no crash
}

}  // namespace
}  // namespace slalom::scene
