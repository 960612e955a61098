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
#include "slalom/scene/environment.hpp"
#include "slalom/ui/editor/flight_plan_job.hpp"
#include "slalom/ui/editor/problems_panel.hpp"
#include "slalom/ui/editor/property_panel.hpp"
#include "slalom/ui/editor/tools.hpp"
#include "slalom/ui/playback/playback_dock.hpp"
#include "slalom/ui/playback/playback_timeline.hpp"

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
// Gate waypoints in a QGC plan: the items with an acceptance radius (the gate's); start, turn and end
// waypoints have none, and how many of those a flight needs depends on how straight it flew.
int gates_in_plan_file(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return -1;
  const QJsonDocument plan = QJsonDocument::fromJson(f.readAll());
  int gates = 0;
  for (const QJsonValue& item : plan.object()["mission"].toObject()["items"].toArray())
    gates += item.toObject()["params"].toArray()[1].toDouble() > 0.0 ? 1 : 0;
  return gates;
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
  const int six_gates = [&] {
    EXPECT_TRUE(w.export_mission(scene::ExportFormat::qgc_plan, path("default.plan")));
    return gates_in_plan_file(path("default.plan"));
  }();
  ASSERT_EQ(six_gates, 6);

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
  const int old_gates = gates_in_plan_file(path("old.plan"));
  EXPECT_EQ(old_gates, 3);
  // Plan again, then the export of the four-gate course.
  answers_->out_of_date = OutOfDateExportChoice::plan_again;
  EXPECT_FALSE(w.export_mission(scene::ExportFormat::qgc_plan, path("new.plan")));
  ASSERT_TRUE(w.plan_worker().running());
  ASSERT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }, kFlightTimeoutMs));
  ASSERT_TRUE(w.plan_worker().outcome().ok) << w.plan_worker().outcome().message;
  ASSERT_TRUE(QFile::exists(path("new.plan")));
  EXPECT_EQ(gates_in_plan_file(path("new.plan")), old_gates + 1) << "one more gate waypoint";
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

// Defect 2: importing a map builds the planner's map at once. geb079 reaches below the default world's
// origin: it is moved into the view, drawn there at its leaf size, and the planner's map of the course
// takes it whole. A map larger than the world is clipped, and the import says so (a dialog and Problems).
TEST_F(StudioTest, ImportingAMapBuildsItThereAndShowsWhatItCannotUse) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  const scene::WorldBounds world = w.document().course().world;
  ASSERT_TRUE(w.import_octomap(kMap));
  EXPECT_TRUE(answers_->errors.isEmpty()) << answers_->errors.join("\n").toStdString();
  ASSERT_TRUE(w.document().course().octomap.has_value());
  EXPECT_FALSE(w.document().course().octomap->translate.isZero()) << "moved into the world";
  EXPECT_TRUE(w.statusBar()->currentMessage().contains("Imported geb079.bt")) << w.statusBar()->currentMessage().toStdString();
  ASSERT_GT(w.viewport().drawn_voxels(), 1000u);
  double lowest = 1e9;
  for (const Voxel& v : w.viewport().voxels()) {
    EXPECT_TRUE(world.contains(v.center.cast<double>()));
    // At the leaf size: the map's 0.08 m, or a pruned node of 2^k of them.
    const double leaves = std::log2(v.size / 0.08);
    EXPECT_NEAR(leaves, std::round(leaves), 1e-5) << v.size;
    lowest = std::min<double>(lowest, v.center.z());
  }
  EXPECT_LT(lowest - world.min.z(), 0.5) << "on the ground";
  const scene::Environment planned(w.document().course(), SLALOM_SOURCE_DIR "/assets/courses");
  EXPECT_TRUE(planned.warnings().empty()) << planned.warnings().front();
  EXPECT_GT(planned.voxel_count(), w.viewport().drawn_voxels()) << "the map is in the planner's world too";
  w.undo();
  EXPECT_EQ(w.viewport().drawn_voxels(), 0u);

  // A world smaller than the map (39 m long): clipped, said at once and kept in Problems until undone.
  scene::Course small = w.document().course();
  small.world = {{0, 0, 0}, {30, 30, 12}};
  small.aircraft.min_turn_radius = small.aircraft.min_vertical_turn_radius = 2;
  small.aircraft.sensor_range = 10;
  small.start = {{3, 3, 6}, 0, 0};
  small.gates = {{"G1", {20, 15, 6}, 0, 0, 2}};
  small.obstacles.clear();
  scene::save_course(small, path("small.course.json").toStdString());
  answers_->unsaved = UnsavedChoice::discard;
  ASSERT_TRUE(w.open_file(path("small.course.json"))) << answers_->errors.join("\n").toStdString();
  ASSERT_TRUE(w.import_octomap(kMap));
  ASSERT_EQ(answers_->errors.size(), 1) << answers_->errors.join("\n").toStdString();
  EXPECT_TRUE(answers_->errors[0].contains("outside the world")) << answers_->errors[0].toStdString();
  ASSERT_EQ(w.problems_panel().file_problems().size(), 1u);
  EXPECT_NE(w.problems_panel().file_problems()[0].find("geb079.bt"), std::string::npos);
  w.undo();
  EXPECT_TRUE(w.problems_panel().file_problems().empty());
}

// Defect 2, a map the builder refuses outright (a .bt cut short, as a failed copy leaves it): one dialog
// naming the file, and the course as it was: no map, no undo step, nothing drawn.
TEST_F(StudioTest, AMapTheBuilderRefusesIsSaidAndChangesNothing) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kDefault));
  QFile whole(kMap);
  ASSERT_TRUE(whole.open(QIODevice::ReadOnly));
  const QByteArray bytes = whole.readAll();
  QFile cut(path("cut.bt"));
  ASSERT_TRUE(cut.open(QIODevice::WriteOnly));
  cut.write(bytes.left(bytes.size() / 2));
  cut.close();
  EXPECT_FALSE(w.import_octomap(path("cut.bt")));
  ASSERT_EQ(answers_->errors.size(), 1);
  EXPECT_TRUE(answers_->errors[0].contains("cut.bt")) << answers_->errors[0].toStdString();
  EXPECT_FALSE(w.document().course().octomap.has_value());
  EXPECT_FALSE(w.document().can_undo());
  EXPECT_FALSE(w.document().modified());
  EXPECT_EQ(w.viewport().drawn_voxels(), 0u);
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

// Defect 8: an edit without a plan (or with an out-of-date one) ends the playback of the old course and
// its drawing; a selection does not; Fly Again flies the course as edited.
TEST_F(StudioTest, AnEditEndsThePlaybackOfTheOldCoursePlanOrNoPlan) {
  MainWindow& w = *window_;
  ASSERT_TRUE(w.open_file(kTwoGates));
  ASSERT_EQ(w.document_plan().state(), scene::PlanState::none);
  action(w, "fly_and_play_back")->trigger();
  ASSERT_TRUE(test::wait_until([&] { return w.viewport().overlays().aircraft_position.has_value(); }, 60'000));
  w.document().set_selection(ItemRef{ItemRef::Kind::gate, 0});
  QTest::qWait(100);
  EXPECT_NE(w.playback().worker(), nullptr) << "a selection is no edit: the flight goes on";
  EXPECT_TRUE(w.viewport().overlays().aircraft_position.has_value());

  w.document().execute(scene::add_gate(w.document().course(), scene::Gate{"", {500, 500, 60}, 0, 0, 8}));
  QTest::qWait(100);  // playback frames that would still draw
  EXPECT_EQ(w.playback().worker(), nullptr) << "the flight of the course before the edit ends";
  EXPECT_FALSE(w.viewport().overlays().aircraft_position.has_value());
  EXPECT_TRUE(w.viewport().overlays().polylines.empty()) << "no trail, sensor or emergency circle stays";
  ASSERT_TRUE(w.playback().course().has_value());
  EXPECT_EQ(w.playback().course()->gates.size(), 3u) << "Fly Again flies the edited course";

  // With a plan made out of date before the playback started, the next edit (an undo) ends it too and
  // the view goes back to the faded plan.
  w.undo();
  plan_and_wait(w);
  ASSERT_TRUE(w.plan_worker().outcome().ok) << w.plan_worker().outcome().message;
  const std::size_t plan_lines = w.plan_worker().outcome().overlays.polylines.size();
  w.document().execute(scene::add_gate(w.document().course(), scene::Gate{"", {500, 500, 60}, 0, 0, 8}));
  ASSERT_EQ(w.document_plan().state(), scene::PlanState::out_of_date);
  action(w, "fly_and_play_back")->trigger();
  ASSERT_TRUE(test::wait_until([&] { return w.viewport().overlays().aircraft_position.has_value(); }, 60'000));
  w.undo();  // the plan is current again; the flight is of the three-gate course
  QTest::qWait(100);
  EXPECT_EQ(w.playback().worker(), nullptr);
  EXPECT_EQ(w.viewport().overlays().polylines.size(), plan_lines) << "the plan's path, not the playback's circles";
  EXPECT_EQ(w.document_plan().state(), scene::PlanState::current);
}

// Defect 1, last part: a flight flown in Fly and Play Back is a plan of the course and revision it flew.
TEST_F(StudioTest, AFlightFlownInThePlaybackIsThePlanExportWrites) {
  MainWindow& w = *window_;
  write_course(path("three.course.json"), 3);
  ASSERT_TRUE(w.open_file(path("three.course.json")));
  EXPECT_FALSE(action(w, "export_csv")->isEnabled());
  action(w, "fly_and_play_back")->trigger();
  w.playback().set_speed(100);
  ASSERT_TRUE(test::wait_until([&] { return w.document_plan().state() != scene::PlanState::none; }, kFlightTimeoutMs));
  ASSERT_EQ(w.document_plan().state(), scene::PlanState::current);
  const scene::PlannedFlight& flight = *w.document_plan().flight();
  EXPECT_EQ(flight.origin, "Fly and Play Back");
  EXPECT_TRUE(flight.complete) << w.playback().status_text().toStdString();
  EXPECT_EQ(flight.flown.size(), w.playback().snapshot()->flown.trajectory.size());
  EXPECT_TRUE(status_label().contains("Fly and Play Back")) << status_label().toStdString();
  EXPECT_TRUE(action(w, "export_csv")->isEnabled());

  ASSERT_TRUE(w.export_mission(scene::ExportFormat::csv, path("played.csv")));
  EXPECT_TRUE(w.statusBar()->currentMessage().contains("Fly and Play Back")) << w.statusBar()->currentMessage().toStdString();
  const auto gate_rows = [&](const QString& file) {
    QFile f(file);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << file.toStdString();
    QStringList names;
    for (const QByteArray& line : f.readAll().split('\n')) {
      const QList<QByteArray> cells = line.split(',');
      if (cells.size() > 2 && cells[1] == "gate") names << QString::fromLatin1(cells[2]);
    }
    return names.join(' ');
  };
  EXPECT_EQ(gate_rows(path("played.csv")), "G1 G2 G3");
  // The export is of the flown path: its last waypoint is where the playback's aircraft ended.
  const planning::AircraftState last = flight.flown.back();
  EXPECT_LT((last.position - w.playback().snapshot()->flown.trajectory.back().position).norm(), 1e-9);

  // After closing the playback the view draws the flight as the plan's path; an edit makes it out of date
  // and Export asks before writing the old flight of three gates.
  w.findChild<QDockWidget*>("playback_dock")->close();
  QCoreApplication::processEvents();
  ASSERT_EQ(w.viewport().overlays().polylines.size(), 1u);
  EXPECT_EQ(w.viewport().overlays().polylines[0].points.size(), flight.flown.size());
  w.document().execute(scene::add_gate(w.document().course(), scene::Gate{"", {480, 200, 60}, 0, 0, 10}));
  EXPECT_EQ(w.document_plan().state(), scene::PlanState::out_of_date);
  answers_->out_of_date = OutOfDateExportChoice::export_old_plan;
  ASSERT_TRUE(w.export_mission(scene::ExportFormat::csv, path("old.csv")));
  EXPECT_EQ(answers_->out_of_date_asked, 1);
  EXPECT_EQ(gate_rows(path("old.csv")), "G1 G2 G3");

  // A flight cut short is no plan; another course drops the flight.
  action(w, "fly_and_play_back")->trigger();
  ASSERT_TRUE(test::wait_until([&] { return w.playback().snapshot().has_value(); }, 60'000));
  answers_->unsaved = UnsavedChoice::discard;
  ASSERT_TRUE(w.open_file(kTwoGates));
  QTest::qWait(100);
  EXPECT_EQ(w.document_plan().state(), scene::PlanState::none);
  EXPECT_FALSE(action(w, "export_csv")->isEnabled());
}

// Defect 6: the replan an injected obstacle causes shows in the playback's counters and on its timeline.
TEST_F(StudioTest, TheReplanAnInjectionCausesShowsInTheCountersAndOnTheTimeline) {
  MainWindow& w = *window_;
  write_course(path("three.course.json"), 3);  // no obstacle: every replan is the injection's
  ASSERT_TRUE(w.open_file(path("three.course.json")));
  action(w, "fly_and_play_back")->trigger();
  PlaybackDock& playback = w.playback();
  ASSERT_TRUE(test::wait_until([&] { return playback.snapshot() && playback.time() > 5.0; }, 60'000));
  playback.set_playing(false);
  QCoreApplication::processEvents();
  EXPECT_TRUE(playback.status_text().contains("replans 0")) << playback.status_text().toStdString();
  const auto replan_markers = [&](double after) {
    return std::count_if(playback.timeline().markers().begin(), playback.timeline().markers().end(), [&](const PlaybackMarker& m) {
      return m.t >= after && (m.kind == planning::runtime::PlanEvent::Kind::local_detour ||
                              m.kind == planning::runtime::PlanEvent::Kind::global_replan);
    });
  };
  EXPECT_EQ(replan_markers(0.0), 0);

  // A click of the inject tool on the path ahead of the aircraft, beyond the sensor range.
  const double injected_at = playback.time();
  const Eigen::Vector3d here = playback.snapshot()->flown.trajectory.back().position;
  const Eigen::Vector3d ahead = point_ahead(playback.snapshot()->path, here, 100.0);
  Viewport& view = w.viewport();
  view.set_view(ViewPreset::top);
  const auto at = view.project(ahead);
  ASSERT_TRUE(at.has_value());
  playback.set_inject_tool(true);
  test::click(view, *at);
  playback.set_inject_tool(false);
  ASSERT_EQ(playback.injected_count(), 1u);

  playback.set_speed(100);
  playback.set_playing(true);
  ASSERT_TRUE(test::wait_until([&] { return playback.worker() && playback.worker()->finished() && !playback.playing(); },
                               kFlightTimeoutMs));
  const FlightSnapshot& done = *playback.snapshot();
  ASSERT_EQ(done.injected.size(), 1u);
  EXPECT_TRUE(done.injected[0].sensed);
  EXPECT_GE(done.flown.replans, 1u);
  EXPECT_TRUE(playback.status_text().contains(QString("replans %1 ").arg(done.flown.replans)))
      << playback.status_text().toStdString();
  EXPECT_TRUE(playback.status_text().contains("injected 1 (1 sensed)")) << playback.status_text().toStdString();
  EXPECT_GE(replan_markers(injected_at), 1) << "the timeline marks the replan after the injection";
  ASSERT_EQ(playback.timeline().sensing_times().size(), 1u);
  EXPECT_GE(playback.timeline().sensing_times()[0], injected_at);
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
