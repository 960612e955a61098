// The editor's main window under xvfb-run: tools driven by simulated mouse input on the 3D view, undo,
// files, prompts, recovery and the plan worker.
#include "editor_test_support.hpp"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFile>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>

#include "slalom/scene/course_io.hpp"
#include "slalom/ui/editor/autosave.hpp"
#include "slalom/ui/editor/gate_list.hpp"
#include "slalom/ui/editor/property_panel.hpp"
#include "slalom/ui/editor/tools.hpp"

#include <atomic>
#include <thread>

namespace slalom::ui {
namespace {

using scene::ItemRef;
using test::EditorWindowTest;

const QString kTwoGates = QStringLiteral(SLALOM_SOURCE_DIR "/assets/courses/two-gates.course.json");

// Where a click at the view's centre lands at the working height.
std::pair<QPointF, Eigen::Vector3d> centre_on_plane(MainWindow& w) {
  const QPointF centre(w.viewport().width() / 2.0, w.viewport().height() / 2.0);
  const auto at = w.viewport().pick_on_plane(centre, w.working_height());
  EXPECT_TRUE(at.has_value());
  return {centre, at.value_or(Eigen::Vector3d::Zero())};
}

// A widget point on which pick_item() answers `item`: the centre of a gate, or a point on its hoop.
std::optional<QPointF> pickable_point(const Viewport& view, const scene::Gate& gate, ItemRef item) {
  const Eigen::Vector3d side = scene::direction_from_deg(gate.yaw_deg + 90, 0);
  const Eigen::Vector3d candidates[] = {gate.position, gate.position + gate.radius * Eigen::Vector3d::UnitZ(),
                                        gate.position + gate.radius * side, gate.position - gate.radius * side,
                                        gate.position + 0.95 * gate.radius * side};
  for (const auto& c : candidates) {
    const auto p = test::screen_point_of(view, c);
    if (p && view.pick_item(*p) == item) return p;
  }
  return std::nullopt;
}

void write_file(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

TEST_F(EditorWindowTest, AddGateByClickThenDragItUndoAndRedo) {
  MainWindow& w = *window_;
  w.set_working_height(70);
  w.set_tool(EditorToolKind::add_gate);
  const auto before = w.document().course();
  const auto [centre, expected] = centre_on_plane(w);
  test::click(w.viewport(), centre);
  ASSERT_EQ(w.document().course().gates.size(), before.gates.size() + 1);
  const scene::Gate added = w.document().course().gates.back();
  EXPECT_LT((added.position - expected).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(added.position.z(), 70);
  EXPECT_EQ(added.id, "G1");
  const ItemRef ref{ItemRef::Kind::gate, static_cast<int>(w.document().course().gates.size()) - 1};
  EXPECT_EQ(w.document().selection(), ref);
  EXPECT_TRUE(w.isWindowModified());

  w.set_tool(EditorToolKind::select_move);
  const auto grab = pickable_point(w.viewport(), added, ref);
  ASSERT_TRUE(grab.has_value()) << "no pixel picks the new gate";
  const QPointF to = *grab + QPointF(60, 25);
  const auto grab_world = w.viewport().pick_on_plane(*grab, added.position.z());
  const auto to_world = w.viewport().pick_on_plane(to, added.position.z());
  ASSERT_TRUE(grab_world && to_world);
  const std::size_t steps = w.document().step_count();
  test::drag(w.viewport(), *grab, to);
  const scene::Gate moved = w.document().course().gates.back();
  const Eigen::Vector3d expected_move = *to_world - *grab_world;
  EXPECT_LT((moved.position - (added.position + expected_move)).norm(), 1e-6);
  EXPECT_DOUBLE_EQ(moved.position.z(), added.position.z()) << "a plain drag stays on the horizontal plane";
  EXPECT_EQ(w.document().step_count(), steps + 1) << "a drag is one undo step";

  w.undo();
  EXPECT_EQ(w.document().course().gates.back(), added);
  w.undo();
  EXPECT_EQ(w.document().course(), before);
  EXPECT_FALSE(w.isWindowModified());
  w.redo();
  w.redo();
  EXPECT_EQ(w.document().course().gates.back(), moved);
}

TEST_F(EditorWindowTest, ShiftDragChangesHeightAndCtrlDragTurnsAGate) {
  MainWindow& w = *window_;
  w.set_working_height(60);
  w.set_tool(EditorToolKind::add_gate);
  test::click(w.viewport(), centre_on_plane(w).first);
  const scene::Gate added = w.document().course().gates.back();
  const ItemRef ref{ItemRef::Kind::gate, 0};
  w.set_tool(EditorToolKind::select_move);
  const auto grab = pickable_point(w.viewport(), added, ref);
  ASSERT_TRUE(grab.has_value());

  test::drag(w.viewport(), *grab, *grab + QPointF(0, -40), Qt::ShiftModifier);
  const scene::Gate raised = w.document().course().gates.back();
  EXPECT_GT(raised.position.z(), added.position.z()) << "dragging up raises it";
  EXPECT_LT((raised.position - added.position).head<2>().norm(), 1e-6) << "and does not move it sideways";

  const auto grab2 = pickable_point(w.viewport(), raised, ref);
  ASSERT_TRUE(grab2.has_value());
  test::drag(w.viewport(), *grab2, *grab2 + QPointF(-30, 0), Qt::ControlModifier);
  const scene::Gate turned = w.document().course().gates.back();
  EXPECT_NEAR(std::remainder(turned.yaw_deg - raised.yaw_deg, 360.0), 30 * SelectMoveTool::kYawDegPerPixel, 1e-9);
  EXPECT_EQ(turned.position, raised.position);
}

TEST_F(EditorWindowTest, AddBoxAndSphereThenDeleteAndDuplicate) {
  MainWindow& w = *window_;
  w.set_working_height(40);
  const auto [centre, at] = centre_on_plane(w);
  w.set_tool(EditorToolKind::add_box);
  test::click(w.viewport(), centre);
  w.set_tool(EditorToolKind::add_sphere);
  test::click(w.viewport(), centre + QPointF(40, 0));
  const auto& obstacles = w.document().course().obstacles;
  ASSERT_EQ(obstacles.size(), 2u);
  const auto& box = std::get<scene::BoxShape>(obstacles[0].shape);
  EXPECT_LT(((box.min + box.max) / 2 - at).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(std::get<scene::SphereShape>(obstacles[1].shape).center.z(), 40);

  w.duplicate_selection();  // the sphere, selected as it was added
  ASSERT_EQ(obstacles.size(), 3u);
  EXPECT_EQ(w.document().selection(), (ItemRef{ItemRef::Kind::obstacle, 2}));
  w.document().set_selection(ItemRef{ItemRef::Kind::obstacle, 0});
  w.delete_selection();
  ASSERT_EQ(obstacles.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<scene::SphereShape>(obstacles[0].shape));
  w.undo();
  EXPECT_TRUE(std::holds_alternative<scene::BoxShape>(w.document().course().obstacles[0].shape));
}

TEST_F(EditorWindowTest, PropertyPanelEditIsUndoableFromTheWindow) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kTwoGates));
  w.document().set_selection(ItemRef{ItemRef::Kind::gate, 1});
  auto* yaw = w.property_panel().findChild<QDoubleSpinBox*>("gate.yaw_deg");
  ASSERT_NE(yaw, nullptr);
  const double old_yaw = w.document().course().gates[1].yaw_deg;
  yaw->setValue(135.5);
  emit yaw->editingFinished();
  EXPECT_EQ(w.document().course().gates[1].yaw_deg, 135.5);
  EXPECT_TRUE(w.windowTitle().contains("two-gates.course.json"));
  EXPECT_TRUE(w.isWindowModified());
  w.undo();
  EXPECT_EQ(w.document().course().gates[1].yaw_deg, old_yaw);
  EXPECT_EQ(yaw->value(), old_yaw);
  EXPECT_FALSE(w.isWindowModified());
}

TEST_F(EditorWindowTest, SaveAndReloadGiveTheSameCourse) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kTwoGates));
  w.set_tool(EditorToolKind::add_gate);
  test::click(w.viewport(), centre_on_plane(w).first);
  auto settings = scene::settings_of(w.document().course());
  settings.home = scene::GeoHome{40.4433, -79.9436, 300};
  w.document().execute(std::make_unique<scene::ReplaceSettings>("Course settings", settings));
  const QString saved = path("saved.course.json");
  ASSERT_TRUE(w.save_as(saved));
  EXPECT_FALSE(w.isWindowModified());
  EXPECT_EQ(w.file_path(), QFileInfo(saved).absoluteFilePath());
  EXPECT_EQ(w.recent_files().value(0), QFileInfo(saved).absoluteFilePath());
  const scene::Course edited = w.document().course();

  auto other = make_window();
  ASSERT_TRUE(other->open_file(saved));
  EXPECT_EQ(other->document().course(), edited);
}

TEST_F(EditorWindowTest, UnsavedChangesPromptOnOpenAndClose) {
  MainWindow& w = *window_;
  w.set_tool(EditorToolKind::add_gate);
  test::click(w.viewport(), centre_on_plane(w).first);
  const scene::Course work = w.document().course();

  answers_->unsaved = UnsavedChoice::cancel;
  EXPECT_FALSE(w.open_file(kTwoGates));
  EXPECT_EQ(answers_->unsaved_asked, 1);
  EXPECT_EQ(w.document().course(), work) << "cancel keeps the work";
  EXPECT_FALSE(w.close());
  EXPECT_EQ(answers_->unsaved_asked, 2);
  EXPECT_TRUE(w.isVisible());

  answers_->unsaved = UnsavedChoice::save;
  answers_->save_name = path("kept.course.json");
  EXPECT_TRUE(w.open_file(kTwoGates));
  const auto kept = scene::load_course(answers_->save_name.toStdString());
  ASSERT_TRUE(kept.ok()) << kept.message();
  EXPECT_EQ(*kept.course, work) << "save wrote the work before opening";
  EXPECT_EQ(w.document().course().name, "two gates");

  answers_->unsaved = UnsavedChoice::discard;
  w.document().execute(scene::move_item(w.document().course(), ItemRef{ItemRef::Kind::gate, 0}, {5, 0, 0}));
  EXPECT_TRUE(w.new_course());
  EXPECT_EQ(answers_->unsaved_asked, 4);
  EXPECT_TRUE(w.document().course().gates.empty());
  EXPECT_TRUE(w.close()) << "nothing unsaved: no prompt";
  EXPECT_EQ(answers_->unsaved_asked, 4);
}

TEST_F(EditorWindowTest, OpeningAMalformedCourseShowsTheLoaderMessageAndKeepsTheWork) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kTwoGates));
  w.document().execute(scene::move_item(w.document().course(), ItemRef{ItemRef::Kind::gate, 0}, {0, 5, 0}));
  const scene::Course work = w.document().course();
  const QString bad = path("bad.course.json");
  write_file(bad, "{ \"format\": \"slalom-course\", \"version\": 1, \"world\": { \"min\": [0, 0, 0] ");
  answers_->unsaved = UnsavedChoice::discard;
  EXPECT_FALSE(w.open_file(bad));
  ASSERT_EQ(answers_->errors.size(), 1);
  EXPECT_TRUE(answers_->errors[0].contains("bad.course.json")) << answers_->errors[0].toStdString();
  EXPECT_TRUE(answers_->errors[0].contains("line")) << answers_->errors[0].toStdString();
  EXPECT_EQ(w.document().course(), work);
  EXPECT_TRUE(w.isWindowModified());
  EXPECT_TRUE(w.file_path().endsWith("two-gates.course.json"));

  const QString wrong = path("wrong.course.json");
  write_file(wrong, "{ \"format\": \"slalom-course\", \"version\": 1, \"world\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] },"
                    " \"start\": { \"position\": [0, 0, 0] }, \"gates\": [ { \"id\": \"A\", \"position\": \"here\" } ] }");
  EXPECT_FALSE(w.open_file(wrong));
  ASSERT_EQ(answers_->errors.size(), 2);
  EXPECT_TRUE(answers_->errors[1].contains("gates[0].position")) << answers_->errors[1].toStdString();
  EXPECT_EQ(w.document().course(), work);
  EXPECT_TRUE(w.document().can_undo()) << "the history is kept too";
}

TEST_F(EditorWindowTest, AutosaveRecoveryIsOfferedAfterACrash) {
  ASSERT_TRUE(window_->open_file(kTwoGates));
  window_->document().execute(
      scene::move_item(window_->document().course(), ItemRef{ItemRef::Kind::gate, 1}, {0, 0, 12.5}));
  const scene::Course work = window_->document().course();
  Autosave* autosave = window_->findChild<Autosave*>();
  ASSERT_NE(autosave, nullptr);
  autosave->write_now();
  window_.reset();  // a crash: no close, the recovery file stays

  answers_->restore = true;
  window_ = make_window();
  EXPECT_TRUE(window_->offer_recovery());
  EXPECT_EQ(answers_->restore_asked, 1);
  EXPECT_EQ(window_->document().course(), work);
  EXPECT_TRUE(window_->isWindowModified()) << "restored work is unsaved";
  EXPECT_TRUE(window_->file_path().endsWith("two-gates.course.json")) << "and belongs to its file";

  answers_->unsaved = UnsavedChoice::discard;
  EXPECT_TRUE(window_->close());  // a clean end removes the recovery
  window_ = make_window();
  EXPECT_FALSE(window_->offer_recovery());
  EXPECT_EQ(answers_->restore_asked, 1);
}

TEST_F(EditorWindowTest, RecoveryOlderThanItsSavedFileIsNotOffered) {
  const QString saved = path("course.course.json");
  ASSERT_TRUE(window_->open_file(kTwoGates));
  ASSERT_TRUE(window_->save_as(saved));
  window_->document().execute(scene::move_item(window_->document().course(), ItemRef{ItemRef::Kind::gate, 0}, {1, 0, 0}));
  window_->findChild<Autosave*>()->write_now();
  window_.reset();
  // The file was saved again later, by another session.
  QFile f(saved);
  ASSERT_TRUE(f.open(QIODevice::Append));
  f.setFileTime(QDateTime::currentDateTime().addSecs(60), QFileDevice::FileModificationTime);
  f.close();
  window_ = make_window();
  EXPECT_FALSE(window_->offer_recovery());
  EXPECT_EQ(answers_->restore_asked, 0);
}

TEST_F(EditorWindowTest, ImportMeshAndOctomapStorePathsRelativeToTheCourse) {
  MainWindow& w = *window_;
  const QString mesh = path("site/meshes/tower.obj");
  const QString map = path("site/maps/site.bt");
  QDir().mkpath(path("site/meshes"));
  QDir().mkpath(path("site/maps"));
  write_file(mesh, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_TRUE(QFile::copy(SLALOM_SOURCE_DIR "/assets/maps/geb079.bt", map));
  write_file(path("site/maps/broken.bt"), "# Octomap OcTree binary file\nid OcTree\n");
  ASSERT_TRUE(w.save_as(path("site/course.course.json")));
  ASSERT_TRUE(w.import_mesh(mesh));
  ASSERT_TRUE(w.import_octomap(map));
  const auto& c = w.document().course();
  ASSERT_EQ(c.obstacles.size(), 1u);
  EXPECT_EQ(std::get<scene::MeshShape>(c.obstacles[0].shape).file, "meshes/tower.obj");
  ASSERT_TRUE(c.octomap.has_value());
  EXPECT_EQ(c.octomap->file, "maps/site.bt");
  EXPECT_FALSE(w.import_mesh(path("missing.obj")));
  EXPECT_FALSE(w.import_octomap(path("site/maps/broken.bt")));
  ASSERT_EQ(answers_->errors.size(), 2);
  EXPECT_TRUE(answers_->errors[0].contains("missing.obj")) << answers_->errors[0].toStdString();
  EXPECT_TRUE(answers_->errors[1].contains("broken.bt")) << answers_->errors[1].toStdString();
  EXPECT_EQ(c.obstacles.size(), 1u);
  EXPECT_EQ(c.octomap->file, "maps/site.bt");

  // A failed save leaves the paths as they were.
  EXPECT_FALSE(w.save_as(path("missing-folder/course.course.json")));
  EXPECT_EQ(answers_->errors.size(), 3);
  EXPECT_EQ(std::get<scene::MeshShape>(c.obstacles[0].shape).file, "meshes/tower.obj");

  // Saved elsewhere, the course still names the same files.
  QDir().mkpath(path("elsewhere"));
  ASSERT_TRUE(w.save_as(path("elsewhere/course.course.json")));
  EXPECT_EQ(std::get<scene::MeshShape>(c.obstacles[0].shape).file, "../site/meshes/tower.obj");
  EXPECT_EQ(c.octomap->file, "../site/maps/site.bt");
}

TEST_F(EditorWindowTest, ExportMissionListsEveryFormatDisabledUntilWired) {
  QStringList formats;
  for (auto* menu : window_->menuBar()->findChildren<QMenu*>()) {
    if (menu->title() != "&Export Mission") continue;
    for (auto* action : menu->actions()) {
      formats << action->text();
      EXPECT_FALSE(action->isEnabled());
      EXPECT_FALSE(action->toolTip().isEmpty());
    }
  }
  EXPECT_EQ(formats, (QStringList{"qgc-plan", "wpl", "kml", "csv", "gltf"}));
}

TEST_F(EditorWindowTest, PlanRunsInAWorkerWithProgressCancelAndFailureMessages) {
  MainWindow& w = *window_;
  auto* plan = w.findChild<QAction*>("plan");
  ASSERT_NE(plan, nullptr);
  EXPECT_FALSE(plan->isEnabled()) << "no planner wired";

  std::atomic<bool> started{false};
  w.set_plan_job([&](const scene::Course&, const std::string&, const planning::StopCondition& stop,
                     const PlanProgress& progress) {
    started = true;
    std::uint64_t n = 0;
    while (!stop.should_stop(n)) {
      progress(-1, "expanding");
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      ++n;
    }
    return PlanOutcome{};
  });
  EXPECT_TRUE(plan->isEnabled());
  QString stage;
  QObject::connect(&w.plan_worker(), &PlanWorker::progress, [&](double, const QString& s) { stage = s; });
  w.plan();
  EXPECT_TRUE(w.plan_worker().running());
  EXPECT_TRUE(test::wait_until([&] { return stage == "expanding"; })) << "progress arrives in the GUI thread";
  EXPECT_TRUE(started);
  w.plan_worker().cancel();
  EXPECT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }));
  ASSERT_EQ(answers_->errors.size(), 1);
  EXPECT_TRUE(answers_->errors[0].contains("planning cancelled"));

  w.set_plan_job([](const scene::Course&, const std::string&, const planning::StopCondition&,
                    const PlanProgress&) -> PlanOutcome { throw std::runtime_error("no path to gate G2"); });
  w.plan();
  EXPECT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }));
  ASSERT_EQ(answers_->errors.size(), 2);
  EXPECT_TRUE(answers_->errors[1].contains("no path to gate G2"));

  w.set_plan_job([](const scene::Course& course, const std::string&, const planning::StopCondition&,
                    const PlanProgress& progress) {
    progress(1.0, "done");
    PlanOutcome out;
    out.ok = true;
    out.message = "planned " + std::to_string(course.gates.size()) + " gates";
    out.overlays.polylines.push_back({{{0, 0, 0}, {1, 1, 1}}, {1, 0, 0, 1}});
    return out;
  });
  w.plan();
  EXPECT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }));
  EXPECT_TRUE(w.plan_worker().outcome().ok);
  EXPECT_EQ(w.plan_worker().outcome().overlays.polylines.size(), 1u);
  EXPECT_EQ(answers_->errors.size(), 2);
}

}  // namespace
}  // namespace slalom::ui
