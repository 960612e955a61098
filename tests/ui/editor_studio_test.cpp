// Issue 16 under xvfb-run: a studio a course designer can live in. Each test drives the real window and
// asserts on the document, the exported file, the view's size and the camera.
#include "editor_test_support.hpp"

#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QStatusBar>
#include <QtTest/QTest>

#include "slalom/scene/course_io.hpp"
#include "slalom/ui/editor/flight_plan_job.hpp"
#include "slalom/ui/editor/problems_panel.hpp"
#include "slalom/ui/editor/property_panel.hpp"
#include "slalom/ui/editor/tools.hpp"
#include "slalom/ui/playback/playback_dock.hpp"

namespace slalom::ui {
namespace {

using scene::ItemRef;
using test::EditorWindowTest;

const QString kDefault = QStringLiteral(SLALOM_SOURCE_DIR "/assets/courses/default.course.json");
const QString kTwoGates = QStringLiteral(SLALOM_SOURCE_DIR "/assets/courses/two-gates.course.json");
const QString kMap = QStringLiteral(SLALOM_SOURCE_DIR "/assets/maps/geb079.bt");
constexpr int kFlightTimeoutMs = 180'000;  // a hang guard

QAction* action(MainWindow& w, const QString& name) {
  auto* a = w.findChild<QAction*>(name);
  EXPECT_NE(a, nullptr) << name.toStdString();
  return a;
}

void plan_and_wait(MainWindow& w) {
  ASSERT_TRUE(action(w, "plan")->isEnabled());
  action(w, "plan")->trigger();
  ASSERT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }, kFlightTimeoutMs));
}

// The gate waypoints of a QGroundControl plan file (the exporter names them after the gates).
int gates_in_plan_file(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return -1;
  const QJsonDocument plan = QJsonDocument::fromJson(f.readAll());
  return static_cast<int>(plan.object()["mission"].toObject()["items"].toArray().size());
}

// A course of `gates` gates in a row, saved as `file`.
void write_course(const QString& file, int gates) {
  scene::Course c;
  c.name = "row";
  c.world = {{0, 0, 0}, {800, 400, 200}};
  c.start = {{40, 200, 60}, 0, 0};
  for (int i = 0; i < gates; ++i) c.gates.push_back({"G" + std::to_string(i + 1), {120.0 + 90 * i, 200, 60}, 0, 0, 10});
  scene::save_course(c, file.toStdString());
}

class StudioTest : public EditorWindowTest {
 protected:
  void SetUp() override {
    EditorWindowTest::SetUp();
    window_->set_plan_job(flight_plan_job());
  }
  QString status_label() const { return window_->findChild<QLabel*>("plan_state")->text(); }
};

// Defect 1: a plan belongs to the document and the revision it was made from.
TEST_F(StudioTest, ExportNeverWritesThePlanOfAnotherCourse) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  plan_and_wait(w);
  ASSERT_TRUE(w.plan_worker().outcome().ok) << w.plan_worker().outcome().message;
  EXPECT_EQ(w.document_plan().state(), scene::PlanState::current);
  EXPECT_TRUE(action(w, "export_qgc-plan")->isEnabled());
  const int six_gate_items = [&] {
    EXPECT_TRUE(w.export_mission(scene::ExportFormat::qgc_plan, path("default.plan")));
    return gates_in_plan_file(path("default.plan"));
  }();
  ASSERT_GE(six_gate_items, 8);

  ASSERT_TRUE(w.open_file(kTwoGates));
  write_course(path("seven.course.json"), 7);
  ASSERT_TRUE(w.open_file(path("seven.course.json")));
  EXPECT_EQ(w.document_plan().state(), scene::PlanState::none);
  EXPECT_FALSE(action(w, "export_qgc-plan")->isEnabled()) << "opening a course drops the plan";
  EXPECT_TRUE(w.viewport().overlays().polylines.empty()) << "and its path";
  EXPECT_FALSE(w.export_mission(scene::ExportFormat::qgc_plan, path("seven.plan")));
  EXPECT_FALSE(QFile::exists(path("seven.plan")));
  ASSERT_EQ(answers_->errors.size(), 1);
  EXPECT_TRUE(answers_->errors[0].contains("plan the course first"));
  EXPECT_EQ(status_label(), "Not planned");
}

TEST_F(StudioTest, AnEditMarksThePlanOutOfDateAndExportAsksFirst) {
  MainWindow& w = *window_;
  write_course(path("three.course.json"), 3);
  ASSERT_TRUE(w.open_file(path("three.course.json")));
  plan_and_wait(w);
  ASSERT_TRUE(w.plan_worker().outcome().ok) << w.plan_worker().outcome().message;
  EXPECT_TRUE(status_label().contains("up to date")) << status_label().toStdString();
  const auto flown_colour = w.viewport().overlays().polylines.back().rgba;

  w.document().execute(scene::add_gate(w.document().course(), scene::Gate{"", {480, 200, 60}, 0, 0, 10}));
  EXPECT_EQ(w.document_plan().state(), scene::PlanState::out_of_date);
  EXPECT_TRUE(status_label().contains("out of date")) << status_label().toStdString();
  EXPECT_NE(w.viewport().overlays().polylines.back().rgba, flown_colour) << "the old path is drawn faded";

  // Cancel: nothing written.
  answers_->out_of_date = OutOfDateExportChoice::cancel;
  EXPECT_FALSE(w.export_mission(scene::ExportFormat::qgc_plan, path("x.plan")));
  EXPECT_EQ(answers_->out_of_date_asked, 1);
  EXPECT_FALSE(QFile::exists(path("x.plan")));
  // The old plan, said so in the status bar.
  answers_->out_of_date = OutOfDateExportChoice::export_old_plan;
  EXPECT_TRUE(w.export_mission(scene::ExportFormat::qgc_plan, path("old.plan")));
  EXPECT_TRUE(w.statusBar()->currentMessage().contains("out-of-date")) << w.statusBar()->currentMessage().toStdString();
  const int old_items = gates_in_plan_file(path("old.plan"));
  // Plan again, then the export of the four-gate course.
  answers_->out_of_date = OutOfDateExportChoice::plan_again;
  EXPECT_FALSE(w.export_mission(scene::ExportFormat::qgc_plan, path("new.plan")));
  ASSERT_TRUE(w.plan_worker().running());
  ASSERT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }, kFlightTimeoutMs));
  ASSERT_TRUE(w.plan_worker().outcome().ok) << w.plan_worker().outcome().message;
  ASSERT_TRUE(QFile::exists(path("new.plan")));
  EXPECT_GT(gates_in_plan_file(path("new.plan")), old_items) << "one more gate waypoint";
  EXPECT_EQ(w.document_plan().state(), scene::PlanState::current);

  // Undoing the new gate makes the four-gate plan out of date in turn.
  w.undo();
  EXPECT_EQ(w.document_plan().state(), scene::PlanState::out_of_date);
}

// Defect 2: the map is drawn; what cannot be read is shown.
TEST_F(StudioTest, ImportedOctomapIsDrawnAndAMissingMapIsAProblem) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  EXPECT_EQ(w.viewport().drawn_voxels(), 0u);
  ASSERT_TRUE(w.import_octomap(kMap));
  EXPECT_GT(w.viewport().drawn_voxels(), 1000u) << "the map's occupied leaves are drawn";
  EXPECT_TRUE(answers_->errors.isEmpty()) << answers_->errors.join("\n").toStdString();
  EXPECT_TRUE(w.problems_panel().file_problems().empty());

  // A course naming a map that is not there: the view says so in Problems.
  scene::Course c = w.document().course();
  c.octomap = scene::OctomapRef{"maps/gone.bt"};
  scene::save_course(c, path("gone.course.json").toStdString());
  answers_->unsaved = UnsavedChoice::discard;
  ASSERT_TRUE(w.open_file(path("gone.course.json")));
  ASSERT_EQ(w.problems_panel().file_problems().size(), 1u);
  EXPECT_NE(w.problems_panel().file_problems()[0].find("gone.bt"), std::string::npos);
  EXPECT_TRUE(w.problems_panel().item(0)->text().contains("gone.bt"));
}

double area(const QWidget& widget) { return static_cast<double>(widget.width()) * widget.height(); }

// Defect 3: the 3D view stays the largest thing on screen with every debugger open, at both sizes.
TEST_F(StudioTest, DebuggerDocksNeverCrushTheView) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  for (const QSize size : {QSize(1600, 1000), QSize(1000, 700)}) {
    w.resize(size);
    QCoreApplication::processEvents();  // laid out at the new size, as before a user's next click
    for (const char* name : {"debug_global_search", "debug_local_search", "inspect_lattice", "fly_and_play_back"}) {
      action(w, name)->trigger();
      QCoreApplication::processEvents();
      ASSERT_TRUE(test::wait_until([&] { return w.size() == size; }, 2000))
          << name << " forced the window to " << w.width() << "x" << w.height();
      const QWidget& view = w.viewport();
      for (auto* dock : w.findChildren<QDockWidget*>()) {
        if (!dock->isVisible() || dock->visibleRegion().isEmpty()) continue;  // closed, or a tab behind another
        EXPECT_GT(area(view), area(*dock)) << name << " at " << size.width() << ": " << dock->objectName().toStdString();
      }
      EXPECT_GE(view.height(), size.height() / 2) << name << " at " << size.width();
      EXPECT_GE(view.width(), size.width() / 2) << name << " at " << size.width();
    }
    w.playback().stop();
  }
  // View lists every dock.
  QStringList listed;
  for (auto* menu : w.menuBar()->findChildren<QMenu*>()) {
    if (menu->title() != "&View") continue;
    for (auto* a : menu->actions()) listed << a->text();
  }
  for (auto* dock : w.findChildren<QDockWidget*>()) EXPECT_TRUE(listed.contains(dock->windowTitle())) << dock->windowTitle().toStdString();
}

TEST_F(StudioTest, TheWindowOpensAtMostOfTheScreenAndRestoresItsGeometryWithoutAClose) {
  window_.reset();
  QSettings().clear();
  EditorOptions options;
  options.prompts = test::answered_by(answers_);
  options.recovery_dir = path("recovery");
  {
    MainWindow fresh(options);
    const QRect screen = QGuiApplication::primaryScreen()->availableGeometry();
    EXPECT_NEAR(fresh.width(), screen.width() * 0.8, screen.width() * 0.05);
    EXPECT_NEAR(fresh.height(), screen.height() * 0.8, screen.height() * 0.05);
    fresh.show();
    fresh.resize(900, 640);
    ASSERT_TRUE(test::wait_until([&] { return QSettings().contains("window/geometry"); }, 3000))
        << "the layout is saved soon after it changes";
    QTest::qWait(600);
    // No close: as after a crash.
  }
  MainWindow again(options);
  again.show();
  QCoreApplication::processEvents();
  EXPECT_EQ(again.size(), QSize(900, 640));
}

// Defect 4: frame search and frame selection; the wheel zooms to the cursor.
TEST_F(StudioTest, FrameSelectionAndZoomToTheCursor) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  Viewport& view = w.viewport();
  const scene::Gate gate = w.document().course().gates[2];
  w.document().set_selection(ItemRef{ItemRef::Kind::gate, 2});
  action(w, "frame_selection")->trigger();
  EXPECT_LT((view.camera().target - gate.position).norm(), 1e-6);
  const auto p = view.project(gate.position + gate.radius * Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(p.has_value());
  const double radius_px = std::abs(p->y() - view.height() / 2.0);
  EXPECT_GT(radius_px, view.height() * 0.2) << "the gate fills the view";

  // Zoom in at a point off centre: the world point under the cursor stays under it.
  w.viewport().fit_to_course();
  const QPointF cursor(view.width() * 0.8, view.height() * 0.3);
  const auto under = view.pick_on_plane(cursor, 0.0);
  ASSERT_TRUE(under.has_value());
  const double before = view.camera().distance;
  for (int i = 0; i < 5; ++i) {
    QWheelEvent wheel(cursor, view.mapToGlobal(cursor), {}, QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
  }
  EXPECT_LT(view.camera().distance, before * 0.6);
  const auto now = view.project(*under);
  ASSERT_TRUE(now.has_value());
  EXPECT_LT(std::hypot(now->x() - cursor.x(), now->y() - cursor.y()), 3.0) << "zoom to the cursor";
}

TEST_F(StudioTest, TheLocalDebuggerFramesItsSearchAndFrameSearchFramesTheGlobalOne) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  const scene::Course& c = w.document().course();
  action(w, "debug_local_search")->trigger();
  Viewport& view = w.viewport();
  // The start and the first gate both in view and far apart on screen (not a speck).
  const auto a = view.project(c.start.position), b = view.project(c.gates[0].position);
  ASSERT_TRUE(a && b);
  for (const QPointF& p : {*a, *b}) {
    EXPECT_TRUE(QRectF(0, 0, view.width(), view.height()).contains(p));
  }
  EXPECT_GT(std::hypot(a->x() - b->x(), a->y() - b->y()), view.width() * 0.3);

  action(w, "debug_global_search")->trigger();
  for (auto* b : w.findChild<QDockWidget*>("search_debugger_dock")->findChildren<QPushButton*>()) {
    if (b->text() == "Step xN") b->click();  // 100 expansions: a tree to frame
  }
  view.set_view(ViewPreset::top);
  view.set_camera([&] {
    Camera far = view.camera();
    far.distance *= 8;
    return far;
  }());
  action(w, "frame_search")->trigger();
  const auto box = view.overlays_extent();
  ASSERT_TRUE(box.has_value());
  for (int i = 0; i < 8; ++i) {
    const auto corner = view.project(box->corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    ASSERT_TRUE(corner.has_value());
    EXPECT_TRUE(QRectF(-2, -2, view.width() + 4, view.height() + 4).contains(*corner));
  }
  EXPECT_LT(view.camera().distance, 3 * (box->sizes().norm() + 10)) << "framed close, not from afar";
}

// Defect 5: undo from any widget, except while a text field is being edited.
TEST_F(StudioTest, UndoShortcutsWorkAfterAPropertyEdit) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kTwoGates));
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  w.document().set_selection(ItemRef{ItemRef::Kind::gate, 1});
  auto* yaw = w.property_panel().findChild<QDoubleSpinBox*>("gate.yaw_deg");
  ASSERT_NE(yaw, nullptr);
  const double old_yaw = w.document().course().gates[1].yaw_deg;
  yaw->setFocus();
  ASSERT_TRUE(test::wait_until([&] { return yaw->hasFocus(); }, 2000));
  yaw->selectAll();
  QTest::keyClicks(yaw, "135");
  QTest::keyClick(yaw, Qt::Key_Return);
  ASSERT_EQ(w.document().course().gates[1].yaw_deg, 135.0);
  ASSERT_TRUE(yaw->hasFocus());

  QTest::keyClick(yaw, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w.document().course().gates[1].yaw_deg, old_yaw) << "Ctrl+Z with the spin box focused";
  QTest::keyClick(yaw, Qt::Key_Y, Qt::ControlModifier);
  EXPECT_EQ(w.document().course().gates[1].yaw_deg, 135.0) << "Ctrl+Y redoes";
  QTest::keyClick(yaw, Qt::Key_Z, Qt::ControlModifier);
  QTest::keyClick(yaw, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(w.document().course().gates[1].yaw_deg, 135.0) << "Ctrl+Shift+Z redoes";

  // While typing, Ctrl+Z undoes the typing, not the document.
  QTest::keyClick(yaw, Qt::Key_Backspace);
  const std::size_t steps = w.document().step_count();
  QTest::keyClick(yaw, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(w.document().course().gates[1].yaw_deg, 135.0);
  EXPECT_EQ(w.document().step_count(), steps);
  EXPECT_TRUE(w.document().can_undo());

  EXPECT_EQ(action(w, "save_as")->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
}

// Defect 6: an obstacle injected while paused is drawn at once, on the path under the cursor, once.
TEST_F(StudioTest, InjectingWhilePausedIsDrawnAtOnceOnThePathAndNotTwice) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  action(w, "fly_and_play_back")->trigger();
  PlaybackDock& playback = w.playback();
  ASSERT_TRUE(test::wait_until([&] { return playback.snapshot() && playback.snapshot()->path.size() > 20; }, 60'000));
  playback.set_playing(false);
  QCoreApplication::processEvents();
  Viewport& view = w.viewport();
  view.set_view(ViewPreset::iso);
  const auto& path_points = playback.snapshot()->path;
  const Eigen::Vector3d target = path_points[path_points.size() / 2];
  const auto at = view.project(target);
  ASSERT_TRUE(at.has_value());
  const auto point = playback.injection_point(view, *at);
  ASSERT_TRUE(point.has_value());
  EXPECT_LT((*point - target).norm(), 1.0) << "snapped onto the path, not the aircraft-height plane";

  playback.set_inject_tool(true);
  test::send_mouse(view, QEvent::MouseMove, *at, Qt::NoButton, Qt::NoButton);
  EXPECT_FALSE(view.ghost().empty()) << "a preview before the click";
  const std::size_t lines_before = view.overlays().polylines.size();
  test::click(view, *at);
  EXPECT_EQ(playback.injected_count(), 1u);
  EXPECT_GT(view.overlays().polylines.size(), lines_before) << "drawn the moment it is placed, while paused";
  test::click(view, *at);
  EXPECT_EQ(playback.injected_count(), 1u) << "a second click queues no duplicate";
  EXPECT_TRUE(playback.status_text().contains("already placed")) << playback.status_text().toStdString();
  EXPECT_TRUE(playback.status_text().contains("injected 1")) << playback.status_text().toStdString();
  playback.set_inject_tool(false);
  EXPECT_TRUE(view.ghost().empty());
  playback.stop();
}

// Defect 7: new items inside the world, on the grid when snapping; a ghost before the click.
TEST_F(StudioTest, PlacementStaysInsideTheWorldSnapsAndShowsAGhost) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  const scene::WorldBounds world = w.document().course().world;
  w.set_working_height(40);
  w.set_tool(EditorToolKind::add_gate);
  Viewport& view = w.viewport();
  // A point of the view that meets the working plane outside the world.
  std::optional<QPointF> outside;
  for (int y = 0; y < view.height() && !outside; y += 10) {
    for (int x = 0; x < view.width() && !outside; x += 10) {
      const auto at = view.pick_on_plane(QPointF(x, y), 40);
      if (at && (at->y() < world.min.y() - 20 || at->x() < world.min.x() - 20)) outside = QPointF(x, y);
    }
  }
  ASSERT_TRUE(outside.has_value()) << "the fitted view shows ground outside the world";
  test::send_mouse(view, QEvent::MouseMove, *outside, Qt::NoButton, Qt::NoButton);
  EXPECT_FALSE(view.ghost().empty()) << "a ghost before the click";
  for (const auto& p : view.ghost().front().points) {
    EXPECT_TRUE(world.contains(p.cast<double>())) << "the ghost is where the gate will be";
  }
  test::click(view, *outside);
  const scene::Gate added = w.document().course().gates.back();
  EXPECT_TRUE(world.contains(added.position - Eigen::Vector3d::Constant(added.radius)));
  EXPECT_TRUE(world.contains(added.position + Eigen::Vector3d::Constant(added.radius)));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(added.position[i] * 100, std::round(added.position[i] * 100), 1e-6) << "to the cm";

  // Snapping: on the 5 m grid and at a 15-degree heading.
  w.set_snap({true, 5.0, 15.0});
  const QPointF centre(view.width() / 2.0 + 13, view.height() / 2.0 + 7);
  test::click(view, centre);
  const scene::Gate snapped_gate = w.document().course().gates.back();
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(std::remainder(snapped_gate.position[i], 5.0), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(snapped_gate.yaw_deg, 15.0), 0.0, 1e-9);
  w.set_tool(EditorToolKind::select_move);
  EXPECT_TRUE(view.ghost().empty()) << "the ghost goes with its tool";

  // An imported mesh lands on the ground at the view's centre.
  QFile mesh(path("tower.obj"));
  ASSERT_TRUE(mesh.open(QIODevice::WriteOnly));
  mesh.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  mesh.close();
  ASSERT_TRUE(w.import_mesh(path("tower.obj")));
  const auto& placed = std::get<scene::MeshShape>(w.document().course().obstacles.back().shape);
  const auto ground = view.pick_on_plane(QPointF(view.width() / 2.0, view.height() / 2.0), world.min.z());
  ASSERT_TRUE(ground.has_value());
  EXPECT_LT((placed.translate - *ground).norm(), 5.0);
  EXPECT_DOUBLE_EQ(placed.translate.z(), world.min.z());
  EXPECT_GT((placed.translate - world.min).norm(), 50.0) << "not the world's corner";
}

// Defect 8: no overlay of an old flight stays drawn.
TEST_F(StudioTest, PlaybackOverlaysGoWithTheDockAndAfterAnEdit) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kTwoGates));
  action(w, "fly_and_play_back")->trigger();
  ASSERT_TRUE(test::wait_until([&] { return w.viewport().overlays().aircraft_position.has_value(); }, 60'000));
  auto* dock = w.findChild<QDockWidget*>("playback_dock");
  dock->close();
  QCoreApplication::processEvents();
  EXPECT_FALSE(w.viewport().overlays().aircraft_position.has_value());
  EXPECT_TRUE(w.viewport().overlays().polylines.empty()) << "sensor and emergency circles gone with the dock";
  EXPECT_EQ(w.playback().worker(), nullptr);

  // Plan, then play back, then plan again: the playback's drawing does not stay over the new plan.
  plan_and_wait(w);
  ASSERT_TRUE(w.plan_worker().outcome().ok);
  action(w, "fly_and_play_back")->trigger();
  ASSERT_TRUE(test::wait_until([&] { return w.playback().snapshot().has_value(); }, 60'000));
  plan_and_wait(w);
  QTest::qWait(100);  // playback frames that would still draw
  EXPECT_EQ(w.playback().worker(), nullptr);
  EXPECT_EQ(w.viewport().overlays().polylines.size(), w.plan_worker().outcome().overlays.polylines.size());
}

// Defect 9: the buttons stay where they are while the status texts change.
TEST_F(StudioTest, DebuggerButtonsDoNotMoveWhenTheirLabelsChange) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  action(w, "debug_global_search")->trigger();
  auto* dock = w.findChild<QDockWidget*>("search_debugger_dock");
  QPushButton* step_n = nullptr;
  for (auto* b : dock->findChildren<QPushButton*>()) {
    if (b->text() == "Step xN") step_n = b;
  }
  ASSERT_NE(step_n, nullptr);
  QCoreApplication::processEvents();
  const QPoint at = step_n->mapTo(&w, QPoint(0, 0));
  const int dock_width = dock->width();
  for (int i = 0; i < 5; ++i) {
    step_n->click();
    QCoreApplication::processEvents();
    EXPECT_EQ(step_n->mapTo(&w, QPoint(0, 0)), at) << "after click " << i;
    EXPECT_EQ(dock->width(), dock_width);
  }
}

// Smaller points: file dialogs start at the course, Export suggests a name, Open Recent tells files apart,
// a new course is ready to fly.
TEST_F(StudioTest, DialogsStartAtTheCourseAndRecentFilesAreToldApart) {
  MainWindow& w = *window_;
  EXPECT_TRUE(w.document().course().gates.size() == 1u) << "a new course has a start and one gate";
  for (const auto& p : w.problems_panel().problems()) EXPECT_NE(p.severity, scene::Problem::Severity::error) << p.message;

  QDir().mkpath(path("a"));
  QDir().mkpath(path("b"));
  write_course(path("a/default.course.json"), 2);
  write_course(path("b/default.course.json"), 3);
  ASSERT_TRUE(w.open_file(path("a/default.course.json")));
  ASSERT_TRUE(w.open_file(path("b/default.course.json")));
  QStringList texts;
  for (auto* menu : w.menuBar()->findChildren<QMenu*>()) {
    if (menu->title() != "Open &Recent") continue;
    for (auto* a : menu->actions()) texts << a->text();
  }
  ASSERT_EQ(texts.size(), 2);
  EXPECT_NE(texts[0], texts[1]);
  EXPECT_TRUE(texts[0].contains(QDir::toNativeSeparators(path("b"))));

  answers_->save_name.clear();
  action(w, "save_as")->trigger();
  EXPECT_EQ(answers_->save_start, QFileInfo(path("b/default.course.json")).absoluteFilePath());
  w.plan();
  ASSERT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }, kFlightTimeoutMs));
  action(w, "export_kml")->trigger();
  EXPECT_EQ(answers_->save_start, QFileInfo(path("b/default.kml")).absoluteFilePath());
  answers_->open_name.clear();
  for (auto* menu : w.menuBar()->findChildren<QMenu*>()) {
    if (menu->title() != "&File") continue;
    for (auto* a : menu->actions()) {
      if (a->text() == "Import &Mesh...") a->trigger();
    }
  }
  EXPECT_EQ(answers_->open_start, QFileInfo(path("b")).absoluteFilePath());
}

}  // namespace
}  // namespace slalom::ui
