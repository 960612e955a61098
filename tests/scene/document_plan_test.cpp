// The plan that belongs to a document (issue 16, defect 1) and the Save As path rebasing, without Qt.
#include "slalom/scene/commands.hpp"
#include "slalom/scene/document.hpp"
#include "slalom/scene/document_paths.hpp"
#include "slalom/scene/document_plan.hpp"

#include <gtest/gtest.h>

namespace slalom::scene {
namespace {

Course course_with_gates(int gates) {
  Course c;
  c.name = "gates " + std::to_string(gates);
  c.world = {{0, 0, 0}, {660, 660, 300}};
  c.start = {{40, 40, 60}, 0, 0};
  for (int i = 0; i < gates; ++i) c.gates.push_back({"G" + std::to_string(i + 1), {100.0 + 60 * i, 300, 60}, 0, 0, 8});
  return c;
}

PlannedFlight flight_of(const Course& course) {
  PlannedFlight f;
  f.course = course;
  f.flown.resize(3);
  f.complete = true;
  f.origin = "Plan";
  return f;
}

TEST(DocumentPlan, AnEditMakesThePlanOutOfDateAndUndoingItMakesItCurrentAgain) {
  CourseDocument doc(course_with_gates(6));
  DocumentPlan plan(doc);
  std::vector<PlanState> told;
  auto sub = plan.state_changed().subscribe([&](const PlanState& s) { told.push_back(s); });
  EXPECT_EQ(plan.state(), PlanState::none);
  ASSERT_TRUE(plan.record(flight_of(doc.course()), doc.generation()));
  EXPECT_EQ(plan.state(), PlanState::current);
  doc.execute(add_gate(doc.course(), Gate{"", {500, 500, 100}, 90, 0, 10}));
  EXPECT_EQ(plan.state(), PlanState::out_of_date);
  ASSERT_NE(plan.flight(), nullptr);
  EXPECT_EQ(plan.flight()->course.gates.size(), 6u) << "the flight keeps the course it flew";
  doc.undo();
  EXPECT_EQ(plan.state(), PlanState::current);
  EXPECT_EQ(told, (std::vector<PlanState>{PlanState::current, PlanState::out_of_date, PlanState::current}));
}

TEST(DocumentPlan, OpeningAnotherCourseDropsThePlan) {
  CourseDocument doc(course_with_gates(6));
  DocumentPlan plan(doc);
  ASSERT_TRUE(plan.record(flight_of(doc.course()), doc.generation()));
  doc.reset(course_with_gates(2));
  EXPECT_EQ(plan.state(), PlanState::none);
  EXPECT_EQ(plan.flight(), nullptr);
  // Even a course equal to the planned one is another document: the plan does not come back.
  doc.reset(course_with_gates(6));
  EXPECT_EQ(plan.flight(), nullptr);
}

TEST(DocumentPlan, AFlightPlannedBeforeAnotherCourseWasOpenedIsNotRecorded) {
  CourseDocument doc(course_with_gates(6));
  DocumentPlan plan(doc);
  const auto planned_from = doc.generation();
  const Course planned = doc.course();
  doc.reset(course_with_gates(7));  // opened while the planner ran
  EXPECT_FALSE(plan.record(flight_of(planned), planned_from));
  EXPECT_EQ(plan.state(), PlanState::none);
  EXPECT_TRUE(plan.record(flight_of(doc.course()), doc.generation()));
  EXPECT_EQ(plan.flight()->course.gates.size(), 7u);
}

TEST(DocumentPlan, DropForgetsTheFlight) {
  CourseDocument doc(course_with_gates(1));
  DocumentPlan plan(doc);
  ASSERT_TRUE(plan.record(flight_of(doc.course()), doc.generation()));
  plan.drop();
  EXPECT_EQ(plan.state(), PlanState::none);
  EXPECT_FALSE(plan_state_text(PlanState::out_of_date).empty());
  EXPECT_TRUE(plan_state_text(PlanState::current).empty());
}

TEST(DocumentPaths, RebasedPathNamesTheSameFileFromTheNewFolder) {
  EXPECT_EQ(rebased_path("meshes/tower.obj", "/a/courses", "/a/out"), "../courses/meshes/tower.obj");
  EXPECT_EQ(rebased_path("../maps/x.bt", "/a/courses", "/a"), "maps/x.bt");
  EXPECT_EQ(rebased_path("t.obj", "/a/courses", "/a/courses/sub"), "../t.obj");
  EXPECT_EQ(rebased_path("/abs/t.obj", "/a", "/b"), "/abs/t.obj");
  EXPECT_EQ(rebased_path("t.obj", "/a", "/a"), "t.obj");
}

TEST(DocumentPaths, RebaseIsOneUndoableStepAndNothingWhenNoNameChanges) {
  Course c = course_with_gates(1);
  MeshShape mesh;
  mesh.file = "meshes/tower.obj";
  c.obstacles.push_back({mesh, true});
  MeshShape absolute;
  absolute.file = "/data/absolute.obj";
  c.obstacles.push_back({absolute, true});
  c.octomap = OctomapRef{"maps/city.bt"};
  CourseDocument doc(c);
  EXPECT_FALSE(rebase_relative_paths(doc, "/a/courses", "/a/courses", "Save As"));
  EXPECT_EQ(doc.step_count(), 0u);
  ASSERT_TRUE(rebase_relative_paths(doc, "/a/courses", "/a/out", "Save As"));
  EXPECT_EQ(doc.step_count(), 1u);
  EXPECT_EQ(doc.undo_name(), "Save As");
  EXPECT_EQ(std::get<MeshShape>(doc.course().obstacles[0].shape).file, "../courses/meshes/tower.obj");
  EXPECT_EQ(std::get<MeshShape>(doc.course().obstacles[1].shape).file, "/data/absolute.obj");
  EXPECT_EQ(doc.course().octomap->file, "../courses/maps/city.bt");
  doc.undo();
  EXPECT_EQ(doc.course(), c);
}

}  // namespace
}  // namespace slalom::scene
