#include "slalom/ui/editor/main_window.hpp"

#include "slalom/scene/course_flight.hpp"
#include "slalom/scene/course_io.hpp"
#include "slalom/scene/document_paths.hpp"
#include "slalom/scene/environment.hpp"
#include "slalom/scene/mesh_import.hpp"
#include "slalom/scene/octomap_io.hpp"
#include "slalom/ui/editor/autosave.hpp"
#include "slalom/ui/editor/course_settings_dialog.hpp"
#include "slalom/ui/editor/flight_plan_job.hpp"
#include "slalom/ui/editor/gate_list.hpp"
#include "slalom/ui/editor/problems_panel.hpp"
#include "slalom/ui/editor/property_panel.hpp"
#include "slalom/ui/debugger/lattice_inspector_dock.hpp"
#include "slalom/ui/debugger/local_search_debugger.hpp"
#include "slalom/ui/playback/playback_dock.hpp"
#include "slalom/ui/debugger/search_debugger.hpp"
#include "slalom/ui/editor/tools.hpp"
#include "slalom/ui/editor/undo_adapter.hpp"
#include "slalom/ui/render/viewport.hpp"

#include <QAbstractSpinBox>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QRegularExpression>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <utility>

namespace slalom::ui {
namespace {

constexpr int kMaxRecentFiles = 8;
constexpr const char* kCourseFilter = "Slalom courses (*.course.json *.json);;All files (*)";
// The formats of `slalom export` (docs/file-formats.md), with their file dialog filters and the
// extension of the suggested file name.
struct ExportFormatUi {
  scene::ExportFormat format;
  const char* filter;
  const char* extension;
};
constexpr ExportFormatUi kExportFormats[] = {
    {scene::ExportFormat::qgc_plan, "QGroundControl plan (*.plan)", "plan"},
    {scene::ExportFormat::wpl, "QGC WPL 110 (*.waypoints *.txt)", "waypoints"},
    {scene::ExportFormat::kml, "KML (*.kml)", "kml"},
    {scene::ExportFormat::csv, "CSV (*.csv)", "csv"},
    {scene::ExportFormat::gltf, "glTF binary (*.glb);;glTF (*.gltf)", "glb"}};

// Where an imported map goes: its own frame when it lies inside the world (a map made for the course),
// else on the ground at `target` (the view's centre), moved inside the world where it fits; to the cm.
Eigen::Vector3d octomap_translation(const scene::OctomapSummary& map, const scene::WorldBounds& world,
                                    const Eigen::Vector3d& target) {
  if (world.contains(map.min) && world.contains(map.max)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d half = (map.max - map.min) / 2.0;
  Eigen::Vector3d centre(target.x(), target.y(), world.min.z() + half.z());
  for (int i = 0; i < 3; ++i) {
    const double lo = world.min[i] + half[i], hi = world.max[i] - half[i];
    centre[i] = lo <= hi ? std::clamp(centre[i], lo, hi) : (world.min[i] + world.max[i]) / 2.0;
  }
  return ((centre - (map.min + map.max) / 2.0) * 100.0).array().round().matrix() / 100.0;
}

// A new course is ready to fly: a start and one gate ahead of it.
scene::Course new_course_value() {
  scene::Course c;
  c.name = "untitled";
  c.world = {{0, 0, 0}, {660, 660, 300}};
  c.start = {{40, 40, 60}, 0, 0};
  c.gates.push_back({"G1", {200, 40, 60}, 0, 0, 8});
  return c;
}

// Shown in front of its tab group, given 30 % of the width (the right column) or a quarter of the
// height (below): the 3D view keeps the most room either way.
void open_dock(QMainWindow& window, QDockWidget* dock) {
  dock->show();
  dock->raise();
  if (window.dockWidgetArea(dock) == Qt::RightDockWidgetArea) {
    window.resizeDocks({dock}, {window.width() * 3 / 10}, Qt::Horizontal);
  } else if (window.dockWidgetArea(dock) == Qt::BottomDockWidgetArea) {
    window.resizeDocks({dock}, {window.height() / 4}, Qt::Vertical);
  }
}

}  // namespace

EditorPrompts EditorPrompts::dialogs() {
  EditorPrompts p;
  p.unsaved_changes = [](QWidget* parent, const QString& name) {
    const auto answer = QMessageBox::warning(parent, QObject::tr("Unsaved changes"),
                                             QObject::tr("%1 has unsaved changes. Save them?").arg(name),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                             QMessageBox::Save);
    return answer == QMessageBox::Save      ? UnsavedChoice::save
           : answer == QMessageBox::Discard ? UnsavedChoice::discard
                                            : UnsavedChoice::cancel;
  };
  p.restore_recovery = [](QWidget* parent, const QString& name, const QDateTime& written) {
    return QMessageBox::question(parent, QObject::tr("Restore unsaved work?"),
                                 QObject::tr("Slalom Studio did not close cleanly. Restore the unsaved changes "
                                             "to %1 from %2?")
                                     .arg(name, written.toString(Qt::TextDate))) == QMessageBox::Yes;
  };
  p.show_error = [](QWidget* parent, const QString& title, const QString& message) {
    QMessageBox::critical(parent, title, message);
  };
  p.open_file_name = [](QWidget* parent, const QString& caption, const QString& filter, const QString& start) {
    return QFileDialog::getOpenFileName(parent, caption, start, filter);
  };
  p.save_file_name = [](QWidget* parent, const QString& caption, const QString& filter, const QString& start) {
    return QFileDialog::getSaveFileName(parent, caption, start, filter);
  };
  p.out_of_date_export = [](QWidget* parent, const QString& message) {
    QMessageBox box(QMessageBox::Question, QObject::tr("Plan out of date"), message, QMessageBox::Cancel, parent);
    auto* again = box.addButton(QObject::tr("Plan Again and Export"), QMessageBox::AcceptRole);
    auto* old = box.addButton(QObject::tr("Export the Old Plan"), QMessageBox::DestructiveRole);
    box.setDefaultButton(again);
    box.exec();
    return box.clickedButton() == again ? OutOfDateExportChoice::plan_again
           : box.clickedButton() == old ? OutOfDateExportChoice::export_old_plan
                                        : OutOfDateExportChoice::cancel;
  };
  return p;
}

MainWindow::MainWindow(EditorOptions options, QWidget* parent)
    : QMainWindow(parent),
      options_(std::move(options)),
      document_(new_course_value()),
      plan_(document_),
      undo_(std::make_unique<UndoAdapter>(document_)),
      viewport_(new Viewport(this)),
      plan_worker_(new PlanWorker(this)) {
  if (options_.recovery_dir.isEmpty()) {
    options_.recovery_dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  }
  setCentralWidget(viewport_);
  viewport_->setFocusPolicy(Qt::StrongFocus);
  viewport_->set_course(&document_.course());

  const auto height = [this] { return working_height(); };
  const auto snap = [this] { return this->snap(); };
  select_tool_ = std::make_unique<SelectMoveTool>(document_, snap);
  gate_tool_ = std::make_unique<AddTool>(document_, scene::ItemRef::Kind::gate, height, new_gate_at, snap);
  box_tool_ = std::make_unique<AddTool>(document_, scene::ItemRef::Kind::obstacle, height, new_box_at, snap);
  sphere_tool_ = std::make_unique<AddTool>(document_, scene::ItemRef::Kind::obstacle, height, new_sphere_at, snap);

  build_docks();
  build_file_menu();
  build_edit_menu();
  build_view_menu();
  build_plan_menu();
  build_tools();
  set_tool(EditorToolKind::select_move);
  // Undo and redo reach the window's actions from any widget but a text field being edited.
  qApp->installEventFilter(this);

  autosave_ = new Autosave(document_, options_.recovery_dir, options_.autosave_interval_ms, this);
  connect(autosave_, &Autosave::write_failed, this,
          [this](const QString& message) { statusBar()->showMessage(tr("Autosave failed: %1").arg(message)); });
  connect(plan_worker_, &PlanWorker::progress, this, [this](double fraction, const QString& stage) {
    plan_progress_->setRange(0, fraction < 0 ? 0 : 1000);
    if (fraction >= 0) plan_progress_->setValue(static_cast<int>(fraction * 1000));
    plan_stage_->setText(stage);
  });
  connect(plan_worker_, &PlanWorker::finished, this, &MainWindow::plan_finished);
  connect(viewport_, &Viewport::scene_problems_changed, this, &MainWindow::update_file_problems);
  update_file_problems();

  on_change_ = document_.changed().subscribe([this](const scene::Change&) {
    viewport_->course_changed();
    update_title();
    update_file_problems();  // a map's build warnings hold while the course keeps that map
    follow_course_in_playback();
  });
  on_history_ = document_.history().subscribe([this](const scene::HistoryEvent&) {
    update_title();
    update_actions();
  });
  on_selection_ = document_.selection_changed().subscribe([this](const std::optional<scene::ItemRef>& item) {
    viewport_->set_selection(item);
    update_actions();
  });
  on_plan_state_ = plan_.state_changed().subscribe([this](const scene::PlanState&) { plan_state_changed(); });

  layout_timer_ = new QTimer(this);
  layout_timer_->setSingleShot(true);
  layout_timer_->setInterval(500);
  connect(layout_timer_, &QTimer::timeout, this, &MainWindow::save_layout);
  place_window();
  update_title();
  update_actions();
  plan_state_changed();
}

MainWindow::~MainWindow() {
  qApp->removeEventFilter(this);
  // Child widgets hold references to the document, a member: they go first, while it is alive.
  viewport_->set_tool(nullptr);
  plan_worker_->cancel();
  qDeleteAll(findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly));
  delete autosave_;
}

// One helper for every dock: named for saveState, tabbed with `tab_with` so the 3D view keeps its room,
// and wrapped in a scroll area when its content is taller than a small screen allows.
QDockWidget* MainWindow::add_dock(QWidget* content, const QString& title, const char* name, Qt::DockWidgetArea area,
                                  QDockWidget* tab_with, bool scroll) {
  auto* d = new QDockWidget(title, this);
  d->setObjectName(name);
  // A label's text never widens its dock: status lines wrap instead, so buttons stay under the cursor.
  for (auto* label : content->findChildren<QLabel*>()) {
    label->setSizePolicy(QSizePolicy::Ignored, label->sizePolicy().verticalPolicy());
    label->setWordWrap(true);
  }
  if (scroll) {
    auto* area_widget = new QScrollArea;
    area_widget->setWidgetResizable(true);
    area_widget->setFrameShape(QFrame::NoFrame);
    area_widget->setWidget(content);
    d->setWidget(area_widget);
  } else {
    d->setWidget(content);
  }
  addDockWidget(area, d);
  if (tab_with != nullptr) tabifyDockWidget(tab_with, d);
  return d;
}

void MainWindow::build_docks() {
  setDockOptions(dockOptions() | QMainWindow::AllowTabbedDocks | QMainWindow::GroupedDragging);
  property_panel_ = new PropertyPanel(document_);
  gate_list_ = new GateList(document_);
  problems_panel_ = new ProblemsPanel(document_);
  properties_dock_ = add_dock(property_panel_, tr("Properties"), "properties_dock", Qt::RightDockWidgetArea);
  // One tab group on the right: a debugger opened there gets the whole column, not a sliver above Gates.
  add_dock(gate_list_, tr("Gates"), "gates_dock", Qt::RightDockWidgetArea, properties_dock_);
  problems_dock_ = add_dock(problems_panel_, tr("Problems"), "problems_dock", Qt::BottomDockWidgetArea);
  connect(problems_panel_, &ProblemsPanel::highlighted, this,
          [this](const std::vector<scene::ItemRef>& items) { viewport_->set_highlighted(items); });
  viewport_->set_highlighted({});

  // The debuggers tab with Properties on the right; the playback (a wide timeline) with Problems below.
  // Made hidden, so View lists them from the start; Plan's actions fill and show them.
  const auto show = [this](Overlays o) { show_tool_overlays(std::move(o)); };
  search_debugger_ = new SearchDebugger(show);
  local_debugger_ = new LocalSearchDebugger(show);
  lattice_inspector_ = new LatticeInspectorDock(show);
  playback_ = new PlaybackDock(viewport_, [this] { restore_tool(); });
  struct Tool {
    QWidget* content;
    QString title;
    const char* name;
  };
  for (const Tool& t : {Tool{search_debugger_, tr("Global Search Debugger"), "search_debugger_dock"},
                        Tool{local_debugger_, tr("Local Search Debugger"), "local_search_debugger_dock"},
                        Tool{lattice_inspector_, tr("Lattice Inspector"), "lattice_inspector_dock"}}) {
    add_dock(t.content, t.title, t.name, Qt::RightDockWidgetArea, properties_dock_, true)->hide();
  }
  playback_dock_ = add_dock(playback_, tr("Playback"), "playback_dock", Qt::BottomDockWidgetArea, problems_dock_, true);
  playback_dock_->hide();
  properties_dock_->raise();
  problems_dock_->raise();
  // A pick tool belongs to its open dock; the playback's drawing goes with its dock.
  for (const char* name : {"local_search_debugger_dock", "lattice_inspector_dock"}) {
    connect(findChild<QDockWidget*>(name), &QDockWidget::visibilityChanged, this, [this](bool visible) {
      if (!visible) restore_tool();
    });
  }
  connect(playback_, &PlaybackDock::flight_ended, this, &MainWindow::record_playback_flight);
  connect(playback_dock_, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible || playback_dock_->isVisible()) return;  // hidden behind a tab is still open
    playback_->stop();
    show_plan_overlays();
  });
  for (auto* dock : findChildren<QDockWidget*>()) {
    connect(dock, &QDockWidget::visibilityChanged, this, [this] { layout_timer_->start(); });
    connect(dock, &QDockWidget::dockLocationChanged, this, [this] { layout_timer_->start(); });
  }

  plan_progress_ = new QProgressBar;
  plan_progress_->setFixedWidth(160);
  plan_progress_->hide();
  // Fixed widths: a status text that changes never moves the widgets beside it.
  plan_stage_ = new QLabel;
  plan_stage_->setFixedWidth(220);
  plan_state_ = new QLabel;
  plan_state_->setObjectName("plan_state");
  plan_state_->setFixedWidth(260);
  statusBar()->addPermanentWidget(plan_state_);
  statusBar()->addPermanentWidget(plan_stage_);
  statusBar()->addPermanentWidget(plan_progress_);
}

void MainWindow::build_file_menu() {
  auto* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] { new_course(); });
  file->addAction(tr("&Open..."), QKeySequence::Open, this, [this] {
    if (!keep_work()) return;
    const QString path = options_.prompts.open_file_name(this, tr("Open Course"), kCourseFilter, dialog_folder());
    if (!path.isEmpty()) load(path);
  });
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  rebuild_recent_menu();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { save(); });
  // Ctrl+Shift+S on every platform (QKeySequence::SaveAs is empty on some).
  file->addAction(tr("Save &As..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), this, [this] {
    const QString suggested = file_path_.isEmpty() ? QDir(dialog_folder()).filePath("untitled.course.json") : file_path_;
    const QString path = options_.prompts.save_file_name(this, tr("Save Course As"), kCourseFilter, suggested);
    if (!path.isEmpty()) save_as(path);
  })->setObjectName("save_as");
  file->addSeparator();
  file->addAction(tr("Import &Mesh..."), this, [this] {
    const QString path = options_.prompts.open_file_name(
        this, tr("Import Mesh"), tr("Meshes (*.obj *.stl *.ply *.off *.dae *.fbx *.gltf *.glb *.3ds);;All files (*)"),
        dialog_folder());
    if (!path.isEmpty()) import_mesh(path);
  });
  file->addAction(tr("Import &OctoMap..."), this, [this] {
    const QString path =
        options_.prompts.open_file_name(this, tr("Import OctoMap"), tr("OctoMap (*.bt);;All files (*)"), dialog_folder());
    if (!path.isEmpty()) import_octomap(path);
  });
  export_menu_ = file->addMenu(tr("&Export Mission"));
  export_menu_->setToolTipsVisible(true);
  for (const auto& [format, filter, extension] : kExportFormats) {
    const QString name = QString::fromLatin1(scene::export_format_name(format));
    auto* action = export_menu_->addAction(name, this, [this, format, filter, name] {
      const QString path = options_.prompts.save_file_name(this, tr("Export Mission (%1)").arg(name),
                                                           QString::fromLatin1(filter) + ";;All files (*)",
                                                           suggested_export_name(format));
      if (!path.isEmpty()) export_mission(format, path);
    });
    action->setObjectName("export_" + name);
  }
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::build_edit_menu() {
  auto* edit = menuBar()->addMenu(tr("&Edit"));
  undo_action_ = edit->addAction(tr("&Undo"), QKeySequence::Undo, this, &MainWindow::undo);
  undo_action_->setObjectName("undo");
  redo_action_ = edit->addAction(tr("&Redo"), this, &MainWindow::redo);
  redo_action_->setObjectName("redo");
  redo_action_->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
  edit->addSeparator();
  delete_action_ = edit->addAction(tr("&Delete"), QKeySequence::Delete, this, &MainWindow::delete_selection);
  duplicate_action_ = edit->addAction(tr("D&uplicate"), QKeySequence(Qt::CTRL | Qt::Key_D), this,
                                      &MainWindow::duplicate_selection);
  edit->addSeparator();
  edit->addAction(tr("Course &Settings..."), this, &MainWindow::edit_settings);
}

void MainWindow::build_view_menu() {
  auto* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Fit to Course"), QKeySequence(Qt::Key_F), viewport_, &Viewport::fit_to_course);
  view->addAction(tr("Frame &Selection"), QKeySequence(Qt::Key_Period), this, [this] {
    if (!viewport_->frame_selection()) statusBar()->showMessage(tr("Nothing selected to frame"), 5'000);
  })->setObjectName("frame_selection");
  view->addAction(tr("Frame Searc&h"), QKeySequence(Qt::SHIFT | Qt::Key_F), this, [this] {
    if (!viewport_->frame_overlays()) statusBar()->showMessage(tr("No search or path drawn to frame"), 5'000);
  })->setObjectName("frame_search");
  view->addAction(tr("&Top"), QKeySequence(Qt::Key_7), this, [this] { viewport_->set_view(ViewPreset::top); });
  view->addAction(tr("&Side"), QKeySequence(Qt::Key_1), this, [this] { viewport_->set_view(ViewPreset::side); });
  view->addAction(tr("&Iso"), QKeySequence(Qt::Key_5), this, [this] { viewport_->set_view(ViewPreset::iso); });
  view->addSeparator();
  for (auto* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
}

void MainWindow::build_plan_menu() {
  auto* plan_menu = menuBar()->addMenu(tr("&Plan"));
  plan_action_ = plan_menu->addAction(tr("&Plan"), QKeySequence(Qt::CTRL | Qt::Key_R), this, &MainWindow::plan);
  plan_action_->setObjectName("plan");
  cancel_plan_action_ = plan_menu->addAction(tr("&Cancel Planning"), QKeySequence(Qt::Key_Escape | Qt::SHIFT), this,
                                             [this] { plan_worker_->cancel(); });
  cancel_plan_action_->setObjectName("cancel_plan");
  cancel_plan_action_->setEnabled(false);
  plan_menu->addSeparator();
  plan_menu->addAction(tr("&Debug Global Search"), this, &MainWindow::debug_global_search)->setObjectName("debug_global_search");
  plan_menu->addAction(tr("Debug &Local Search"), this, &MainWindow::debug_local_search)->setObjectName("debug_local_search");
  plan_menu->addAction(tr("&Inspect Lattice"), this, &MainWindow::inspect_lattice)->setObjectName("inspect_lattice");
  plan_menu->addAction(tr("Fly and Play &Back"), this, &MainWindow::fly_and_play_back)->setObjectName("fly_and_play_back");
}

void MainWindow::build_tools() {
  auto* tools = menuBar()->addMenu(tr("&Tools"));
  tool_actions_ = new QActionGroup(this);
  const auto tool = [&](const QString& text, QKeySequence key, EditorToolKind kind, const char* name) {
    auto* action = tools->addAction(text, key, this, [this, kind] { set_tool(kind); });
    action->setCheckable(true);
    action->setObjectName(name);
    action->setData(static_cast<int>(kind));
    tool_actions_->addAction(action);
  };
  tool(tr("&Select / Move"), QKeySequence(Qt::Key_S), EditorToolKind::select_move, "tool_select");
  tool(tr("Add &Gate"), QKeySequence(Qt::Key_G), EditorToolKind::add_gate, "tool_gate");
  tool(tr("Add &Box"), QKeySequence(Qt::Key_B), EditorToolKind::add_box, "tool_box");
  tool(tr("Add S&phere"), QKeySequence(Qt::Key_O), EditorToolKind::add_sphere, "tool_sphere");
  tools->addSeparator();
  snap_action_ = tools->addAction(tr("S&nap to Grid and 15° Headings"));
  snap_action_->setObjectName("snap");
  snap_action_->setCheckable(true);
  snap_action_->setShortcut(QKeySequence(Qt::Key_X));

  auto* bar = addToolBar(tr("Tools"));
  bar->setObjectName("tools_toolbar");
  for (auto* action : tool_actions_->actions()) bar->addAction(action);
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Working height ")));
  height_ = new QDoubleSpinBox;
  height_->setObjectName("working_height");
  height_->setRange(-1e5, 1e5);
  height_->setSuffix(" m");
  height_->setValue(document_.course().start.position.z());
  height_->setToolTip(tr("Height at which the add tools place new items"));
  bar->addWidget(height_);
  bar->addSeparator();
  bar->addAction(snap_action_);
  snap_step_ = new QDoubleSpinBox;
  snap_step_->setObjectName("snap_step");
  snap_step_->setRange(0.1, 1000);
  snap_step_->setDecimals(1);
  snap_step_->setValue(Snap{}.step_m);
  snap_step_->setSuffix(" m");
  snap_step_->setToolTip(tr("Grid step of the snap; headings snap to 15 degrees"));
  bar->addWidget(snap_step_);
  bar->addSeparator();
  bar->addAction(plan_action_);
  bar->addAction(cancel_plan_action_);
  set_plan_job({});
}

void MainWindow::debug_global_search() {
  auto* dock = findChild<QDockWidget*>("search_debugger_dock");
  try {
    search_debugger_->set_course(document_.course(), course_dir());
  } catch (const std::exception& e) {
    options_.prompts.show_error(this, tr("Cannot debug the global search"), QString::fromStdString(e.what()));
    return;
  }
  open_dock(*this, dock);
  search_debugger_->search();
  viewport_->frame_overlays();
}

// Start to the first gate; clicks in the view pick tree nodes while the dock is open.
void MainWindow::debug_local_search() {
  auto* dock = findChild<QDockWidget*>("local_search_debugger_dock");
  try {
    local_debugger_->set_course(document_.course(), course_dir());
  } catch (const std::exception& e) {
    options_.prompts.show_error(this, tr("Cannot debug the local search"), QString::fromStdString(e.what()));
    return;
  }
  open_dock(*this, dock);
  viewport_->set_tool(local_debugger_->pick_tool());
  if (!local_debugger_->search()) return;
  // The tree grows between the start and the first gate: frame that, not the whole course.
  const scene::Course& c = document_.course();
  Eigen::AlignedBox3d box(c.start.position, c.start.position);
  box.extend(c.gates.front().position);
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(c.aircraft.min_turn_radius);
  viewport_->frame(Eigen::AlignedBox3d(box.min() - margin, box.max() + margin));
}

// Clicks in the view pick a cell while the dock is open.
void MainWindow::inspect_lattice() {
  auto* dock = findChild<QDockWidget*>("lattice_inspector_dock");
  lattice_inspector_->set_course(document_.course());
  open_dock(*this, dock);
  viewport_->set_tool(lattice_inspector_->pick_tool());
}

// Flies the course as it is now on a worker thread (docs/debugger.md).
void MainWindow::fly_and_play_back() {
  playback_->set_course(document_.course(), course_dir());
  open_dock(*this, playback_dock_);
  showing_plan_ = false;
  playback_->start();
  playback_->set_playing(true);
}

// A flight flown to its end in the playback is a plan of the course it flew: Export Mission writes it.
// The playback stops whenever another course is opened, so the flight is of the current document.
void MainWindow::record_playback_flight() {
  const auto& flight = playback_->snapshot();
  const auto& course = playback_->course();
  if (!flight || !course || flight->flown.trajectory.empty()) return;
  const bool complete = flight->status == planning::runtime::FlightStatus::ok;
  plan_overlays_ = flown_overlays(flight->flown.trajectory, complete);  // drawn once the playback is closed
  plan_.record({*course, scene::flown_states(flight->flown, flight->speed), complete, "Fly and Play Back"},
               document_.generation());
  plan_state_->setText(plan_state_text());
}

// The playback flies a copy of the course: after an edit (or an undo) its flight, trail, sensor and
// emergency circles are of another course, so they go, plan or no plan; Fly Again flies the course as
// it is now. A change that leaves the course as flown (a selection) keeps the playback going.
void MainWindow::follow_course_in_playback() {
  if (playback_->course() && *playback_->course() == document_.course()) return;
  const bool flying = playback_->worker() != nullptr;
  playback_->set_course(document_.course(), course_dir());
  if (flying) show_plan_overlays();
}

void MainWindow::show_tool_overlays(Overlays overlays) {
  showing_plan_ = false;
  viewport_->set_overlays(std::move(overlays));
}

// The plan's path, greyed out once the course changed after it was planned.
void MainWindow::show_plan_overlays() {
  showing_plan_ = true;
  if (plan_.state() != scene::PlanState::out_of_date) {
    viewport_->set_overlays(plan_overlays_);
    return;
  }
  Overlays faded = plan_overlays_;
  for (Polyline& line : faded.polylines) line.rgba = Eigen::Vector4f(0.5f, 0.5f, 0.5f, 1.0f);
  faded.aircraft_position.reset();
  viewport_->set_overlays(std::move(faded));
}

void MainWindow::plan_state_changed() {
  const scene::PlanState state = plan_.state();
  if (state == scene::PlanState::none) plan_overlays_ = {};
  const bool exportable = state != scene::PlanState::none;
  for (QAction* action : export_menu_->actions()) {
    action->setEnabled(exportable);
    action->setToolTip(exportable ? tr("The last plan's flown path") : tr("Plan the course first: the mission follows the flown path"));
  }
  plan_state_->setText(plan_state_text());
  if (showing_plan_ || state != scene::PlanState::current) show_plan_overlays();
}

QString MainWindow::plan_state_text() const {
  switch (plan_.state()) {
    case scene::PlanState::none: return tr("Not planned");
    case scene::PlanState::current: return tr("Plan up to date (%1)").arg(QString::fromStdString(plan_.flight()->origin));
    case scene::PlanState::out_of_date: return tr("Plan out of date: the course changed");
  }
  return {};
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride) return QMainWindow::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  const bool undo = key->matches(QKeySequence::Undo);
  const bool redo = undo_action_ != nullptr && redo_action_->shortcuts().contains(QKeySequence(key->keyCombination()));
  if (!undo && !redo) return QMainWindow::eventFilter(watched, event);
  auto* widget = qobject_cast<QWidget*>(watched);
  if (widget == nullptr || widget->window() != this) return QMainWindow::eventFilter(watched, event);
  // A line edit (or a spin box's) takes undo only while its own text has something to undo.
  QLineEdit* line = qobject_cast<QLineEdit*>(widget);
  if (line == nullptr && qobject_cast<QAbstractSpinBox*>(widget) != nullptr) line = widget->findChild<QLineEdit*>();
  if (line == nullptr) return QMainWindow::eventFilter(watched, event);
  const bool editing = undo ? line->isUndoAvailable() : line->isRedoAvailable();
  if (editing) return QMainWindow::eventFilter(watched, event);
  return true;  // not accepted: the shortcut goes to the window's action
}

void MainWindow::place_window() {
  QSettings settings;
  if (!restoreGeometry(settings.value("window/geometry").toByteArray())) {
    // About 80 % of the screen, centred: room for the view and the docks without covering everything.
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
      const QRect available = screen->availableGeometry();
      const QSize size(available.width() * 4 / 5, available.height() * 4 / 5);
      resize(size);
      move(available.center() - QPoint(size.width() / 2, size.height() / 2));
    }
  }
  if (!restoreState(settings.value("window/state").toByteArray())) {
    resizeDocks({problems_dock_}, {height() / 7}, Qt::Vertical);  // a list of a few lines, not half the window
    resizeDocks({properties_dock_}, {width() / 4}, Qt::Horizontal);
  }
}

void MainWindow::save_layout() {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
}

void MainWindow::moveEvent(QMoveEvent* event) {
  QMainWindow::moveEvent(event);
  if (layout_timer_ != nullptr) layout_timer_->start();
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  if (layout_timer_ != nullptr) layout_timer_->start();
}

QString MainWindow::dialog_folder() const {
  return file_path_.isEmpty() ? QDir::homePath() : QFileInfo(file_path_).absolutePath();
}

QString MainWindow::suggested_export_name(scene::ExportFormat format) const {
  // The course file's name (default.course.json: default.plan), else the course's own name.
  QString base = file_path_.isEmpty() ? QString::fromStdString(document_.course().name) : QFileInfo(file_path_).fileName();
  for (const char* suffix : {".course.json", ".json"}) {
    if (base.endsWith(QLatin1String(suffix))) {
      base.chop(static_cast<int>(qstrlen(suffix)));
      break;
    }
  }
  base.replace(QRegularExpression("[^A-Za-z0-9._-]+"), "-");
  if (base.isEmpty()) base = "mission";
  const auto* known = std::find_if(std::begin(kExportFormats), std::end(kExportFormats),
                                   [format](const ExportFormatUi& f) { return f.format == format; });
  return QDir(dialog_folder()).filePath(base + "." + QString::fromLatin1(known->extension));
}

void MainWindow::update_title() {
  const QString name = file_path_.isEmpty() ? tr("untitled") : QFileInfo(file_path_).fileName();
  setWindowTitle(name + "[*] - Slalom Studio");
  setWindowModified(document_.modified());
}

void MainWindow::update_actions() {
  undo_action_->setEnabled(document_.can_undo());
  redo_action_->setEnabled(document_.can_redo());
  undo_action_->setText(document_.can_undo() ? tr("&Undo %1").arg(QString::fromStdString(document_.undo_name()))
                                             : tr("&Undo"));
  redo_action_->setText(document_.can_redo() ? tr("&Redo %1").arg(QString::fromStdString(document_.redo_name()))
                                             : tr("&Redo"));
  const auto selection = document_.selection();
  const bool removable = selection && selection->kind != scene::ItemRef::Kind::start;
  delete_action_->setEnabled(removable);
  duplicate_action_->setEnabled(removable);
}

bool MainWindow::keep_work() {
  finish_tool();
  if (!document_.modified()) return true;
  const QString name = file_path_.isEmpty() ? tr("The untitled course") : QFileInfo(file_path_).fileName();
  switch (options_.prompts.unsaved_changes(this, name)) {
    case UnsavedChoice::save: return save();
    case UnsavedChoice::discard: return true;
    case UnsavedChoice::cancel: return false;
  }
  return false;
}

void MainWindow::adopt(scene::Course course, const QString& path, bool saved) {
  finish_tool();
  file_path_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  document_.reset(std::move(course), saved);
  viewport_->set_course(&document_.course(), course_dir());
  autosave_->set_course_file(file_path_);
  playback_->set_course(document_.course(), course_dir());  // stops a flight of the old document, even of an equal course
  show_plan_overlays();  // the reset dropped the plan: nothing of the old course stays drawn
  viewport_->fit_to_course();
  height_->setValue(document_.course().start.position.z());
  update_title();
  update_actions();
}

bool MainWindow::new_course() {
  if (!keep_work()) return false;
  autosave_->discard();
  adopt(new_course_value(), {}, true);
  return true;
}

bool MainWindow::open_file(const QString& path) { return keep_work() && load(path); }

bool MainWindow::load(const QString& path) {
  const scene::CourseLoad load = scene::load_course(path.toStdString());
  if (!load.ok()) {
    options_.prompts.show_error(this, tr("Cannot open %1").arg(QFileInfo(path).fileName()),
                                QString::fromStdString(load.message()));
    return false;
  }
  autosave_->discard();
  adopt(*load.course, path, true);
  add_recent(file_path_);
  if (!load.problems.empty()) statusBar()->showMessage(QString::fromStdString(load.message()).trimmed(), 10'000);
  return true;
}

bool MainWindow::save() {
  if (file_path_.isEmpty()) {
    const QString path = options_.prompts.save_file_name(this, tr("Save Course As"), kCourseFilter,
                                                         QDir(dialog_folder()).filePath("untitled.course.json"));
    return !path.isEmpty() && save_as(path);
  }
  return save_as(file_path_);
}

bool MainWindow::save_as(const QString& path) {
  finish_tool();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  const QString new_dir = QFileInfo(absolute).absolutePath();
  const QString old_dir = file_path_.isEmpty() ? QDir::currentPath() : QFileInfo(file_path_).absolutePath();
  const bool rebased = absolute != file_path_ &&
                       scene::rebase_relative_paths(document_, old_dir.toStdString(), new_dir.toStdString(), "Save As");
  try {
    scene::save_course(document_.course(), absolute.toStdString());
  } catch (const scene::CourseSaveError& e) {
    if (rebased) document_.undo();  // the paths still belong to the old folder
    options_.prompts.show_error(this, tr("Cannot save %1").arg(QFileInfo(path).fileName()), e.what());
    return false;
  }
  const bool renamed = absolute != file_path_;
  file_path_ = absolute;
  document_.mark_saved();
  autosave_->set_course_file(file_path_);
  autosave_->discard();
  if (renamed) {
    viewport_->set_course(&document_.course(), course_dir());
    if (playback_->worker() == nullptr) playback_->set_course(document_.course(), course_dir());  // Fly Again's folder
  }
  add_recent(file_path_);
  statusBar()->showMessage(tr("Saved %1").arg(file_path_), 5'000);
  update_title();
  return true;
}

std::string MainWindow::course_dir() const {
  return file_path_.isEmpty() ? std::string() : QFileInfo(file_path_).absolutePath().toStdString();
}

std::string MainWindow::stored_path(const QString& path) const {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (file_path_.isEmpty()) return absolute.toStdString();
  return QDir(QFileInfo(file_path_).absolutePath()).relativeFilePath(absolute).toStdString();
}

// On the ground where the view looks (its centre), inside the world; the world's middle when the view
// looks above the horizon.
Eigen::Vector3d MainWindow::ground_at_view_centre() const {
  const scene::WorldBounds& world = document_.course().world;
  const QPointF centre(viewport_->width() / 2.0, viewport_->height() / 2.0);
  const Eigen::Vector3d middle = (world.min + world.max) / 2.0;
  const auto ground = viewport_->pick_on_plane(centre, world.min.z());
  return inside_world(world, ground.value_or(Eigen::Vector3d(middle.x(), middle.y(), world.min.z())), 0.0);
}

bool MainWindow::import_mesh(const QString& path) {
  finish_tool();
  try {
    scene::load_mesh(path.toStdString());  // only to refuse what the view and the planner could not read
  } catch (const scene::MeshImportError& e) {
    options_.prompts.show_error(this, tr("Cannot import mesh"), e.what());
    return false;
  }
  scene::MeshShape mesh;
  mesh.file = stored_path(path);
  mesh.translate = snapped(ground_at_view_centre(), snap());
  document_.execute(scene::add_obstacle(document_.course(), scene::Obstacle{mesh, true}));
  document_.set_selection(
      scene::ItemRef{scene::ItemRef::Kind::obstacle, static_cast<int>(document_.course().obstacles.size()) - 1});
  return true;
}

bool MainWindow::import_octomap(const QString& path) {
  finish_tool();
  const QString name = QFileInfo(path).fileName();
  scene::OctomapSummary summary;
  try {
    summary = scene::load_octomap_summary(path.toStdString());
  } catch (const scene::OctomapLoadError& e) {
    options_.prompts.show_error(this, tr("Cannot import OctoMap"), e.what());
    return false;
  }
  scene::OctomapRef ref{stored_path(path)};
  ref.translate = octomap_translation(summary, document_.course().world, ground_at_view_centre());
  // The planner's map is built now, so what it cannot use is said at the import, not at the next Plan.
  // The map alone: a broken mesh elsewhere in the course is not the map's problem.
  scene::Course map_only = document_.course();
  map_only.obstacles.clear();
  map_only.octomap = ref;
  std::vector<std::string> warnings;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try {
    warnings = scene::Environment(map_only, course_dir()).warnings();
  } catch (const std::exception& e) {  // OctomapLoadError, or a map too fine for the voxel budget
    QApplication::restoreOverrideCursor();
    options_.prompts.show_error(this, tr("Cannot import OctoMap"),
                                tr("%1 cannot be the course's map: %2").arg(name, QString::fromStdString(e.what())));
    return false;
  }
  QApplication::restoreOverrideCursor();
  map_warnings_ = {ref, document_.course().world, warnings};

  auto settings = scene::settings_of(document_.course());
  settings.octomap = ref;
  document_.execute(std::make_unique<scene::ReplaceSettings>("Import OctoMap", settings));
  update_file_problems();
  // What the map builder or the view could not use is said now, and stays in Problems.
  if (!problems_panel_->file_problems().empty()) {
    QStringList messages;
    for (const std::string& m : problems_panel_->file_problems()) messages << QString::fromStdString(m);
    options_.prompts.show_error(this, tr("OctoMap imported with problems"), messages.join("\n"));
  } else {
    const QString placed = ref.translate.isZero()
                               ? tr("in its own frame")
                               : tr("moved by (%1, %2, %3) m into the view")
                                     .arg(ref.translate.x(), 0, 'f', 2)
                                     .arg(ref.translate.y(), 0, 'f', 2)
                                     .arg(ref.translate.z(), 0, 'f', 2);
    statusBar()->showMessage(tr("Imported %1: %2 occupied leaves at %3 m, %4")
                                 .arg(name)
                                 .arg(summary.occupied_leaves)
                                 .arg(summary.resolution)
                                 .arg(placed),
                             10'000);
  }
  return true;
}

// Problems of the files the course names: what the view could not read, and what building the map
// reported at its import, while the course still uses that map in that world.
void MainWindow::update_file_problems() {
  std::vector<std::string> problems = viewport_->scene_problems();
  const scene::Course& c = document_.course();
  if (map_warnings_ && c.octomap == map_warnings_->map && c.world == map_warnings_->world) {
    problems.insert(problems.end(), map_warnings_->warnings.begin(), map_warnings_->warnings.end());
  }
  problems_panel_->set_file_problems(std::move(problems));
}

bool MainWindow::offer_recovery() {
  const auto recovery = Autosave::find(options_.recovery_dir);
  if (!recovery) return false;
  const QString name = recovery->course_file.isEmpty() ? tr("an untitled course") : recovery->course_file;
  if (!options_.prompts.restore_recovery(this, name, recovery->written)) {
    autosave_->discard();
    return false;
  }
  const scene::CourseLoad load = scene::load_course(recovery->recovery_file.toStdString());
  if (!load.ok()) {
    options_.prompts.show_error(this, tr("Cannot restore"), QString::fromStdString(load.message()));
    return false;
  }
  adopt(*load.course, recovery->course_file, false);
  // The recovery file holds the course, not its history.
  statusBar()->showMessage(tr("Restored unsaved work. The undo history before the crash was not kept."), 20'000);
  return true;
}

void MainWindow::finish_tool() {
  if (tool_ != nullptr) tool_->finish();
}

void MainWindow::restore_tool() { viewport_->set_tool(tool_); }

void MainWindow::undo() {
  finish_tool();
  undo_->stack().undo();
}

void MainWindow::redo() {
  finish_tool();
  undo_->stack().redo();
}

void MainWindow::delete_selection() {
  finish_tool();
  const auto selection = document_.selection();
  if (!selection || selection->kind == scene::ItemRef::Kind::start) return;
  document_.execute(std::make_unique<scene::RemoveItem>(*selection));
}

void MainWindow::duplicate_selection() {
  finish_tool();
  const auto selection = document_.selection();
  if (!selection || selection->kind == scene::ItemRef::Kind::start) return;
  // Beside the original, far enough that a default gate or box does not overlap it.
  document_.execute(scene::duplicate_item(document_.course(), *selection, Eigen::Vector3d(25, 0, 0)));
  document_.set_selection(scene::ItemRef{selection->kind, selection->index + 1});
}

void MainWindow::edit_settings() {
  finish_tool();
  CourseSettingsDialog dialog(scene::settings_of(document_.course()), this);
  if (dialog.exec() != QDialog::Accepted) return;
  const auto settings = dialog.settings();
  if (settings == scene::settings_of(document_.course())) return;
  document_.execute(std::make_unique<scene::ReplaceSettings>("Course settings", settings));
}

void MainWindow::set_tool(EditorToolKind kind) {
  finish_tool();
  switch (kind) {
    case EditorToolKind::select_move: tool_ = select_tool_.get(); break;
    case EditorToolKind::add_gate: tool_ = gate_tool_.get(); break;
    case EditorToolKind::add_box: tool_ = box_tool_.get(); break;
    case EditorToolKind::add_sphere: tool_ = sphere_tool_.get(); break;
  }
  viewport_->set_tool(tool_);
  for (auto* action : tool_actions_->actions()) {
    if (action->data().toInt() == static_cast<int>(kind)) action->setChecked(true);
  }
}

double MainWindow::working_height() const { return height_->value(); }

Snap MainWindow::snap() const { return {snap_action_->isChecked(), snap_step_->value(), Snap{}.heading_deg}; }

void MainWindow::set_snap(Snap snap) {
  snap_action_->setChecked(snap.on);
  snap_step_->setValue(snap.step_m);
}

void MainWindow::set_working_height(double height) { height_->setValue(height); }

void MainWindow::set_plan_job(PlanJob job) {
  plan_job_ = std::move(job);
  plan_action_->setEnabled(static_cast<bool>(plan_job_) && !plan_worker_->running());
  plan_action_->setToolTip(plan_job_ ? tr("Plan and fly the course in a background thread")
                                     : tr("No planner is wired into this build yet"));
}

void MainWindow::plan() {
  if (!plan_job_ || plan_worker_->running()) return;
  finish_tool();
  planning_generation_ = document_.generation();
  playback_->stop();  // its circles would stay over the new plan
  plan_worker_->start(plan_job_, document_.course(), course_dir());
  plan_action_->setEnabled(false);
  cancel_plan_action_->setEnabled(true);
  plan_progress_->setRange(0, 0);
  plan_progress_->show();
  plan_stage_->setText(tr("Planning..."));
}

void MainWindow::plan_finished(bool ok, const QString& message) {
  plan_action_->setEnabled(static_cast<bool>(plan_job_));
  cancel_plan_action_->setEnabled(false);
  plan_progress_->hide();
  plan_stage_->clear();
  auto pending = std::exchange(export_after_plan_, std::nullopt);
  const PlanOutcome& outcome = plan_worker_->outcome();
  if (planning_generation_ != document_.generation()) {  // another course was opened while it planned
    statusBar()->showMessage(tr("The plan of the course closed while planning was dropped"), 10'000);
    return;
  }
  plan_overlays_ = outcome.overlays;  // a failed plan may draw its best partial path
  if (!outcome.flown.empty()) {
    plan_.record({outcome.course, outcome.flown, outcome.ok, "Plan"}, planning_generation_);
  } else {
    plan_.drop();
  }
  show_plan_overlays();
  if (!ok) {
    options_.prompts.show_error(this, tr("Planning failed"), message);
    return;
  }
  statusBar()->showMessage(message, 10'000);
  if (pending) export_mission(pending->first, pending->second);
}

bool MainWindow::export_mission(scene::ExportFormat format, const QString& path) {
  const scene::PlannedFlight* flight = plan_.flight();
  if (flight == nullptr) {
    options_.prompts.show_error(this, tr("Export failed"), tr("Nothing to export: plan the course first."));
    return false;
  }
  QString what = tr("the plan made by %1").arg(QString::fromStdString(flight->origin));
  if (plan_.state() == scene::PlanState::out_of_date) {
    const QString name = QString::fromStdString(document_.course().name);
    switch (options_.prompts.out_of_date_export(
        this, tr("%1 changed after it was planned. Plan it again and export the new flight, or export the old "
                 "plan of %2 gates?")
                  .arg(name)
                  .arg(flight->course.gates.size()))) {
      case OutOfDateExportChoice::plan_again:
        if (!plan_job_ || plan_worker_->running()) return false;
        plan();
        export_after_plan_ = std::pair(format, path);
        return false;
      case OutOfDateExportChoice::export_old_plan: what = tr("the out-of-date plan"); break;
      case OutOfDateExportChoice::cancel: return false;
    }
  }
  try {
    scene::export_mission(flight->course, flight->flown, format, path.toStdString());
  } catch (const std::exception& e) {  // MissionExportError names the file; anything else is a bug worth showing
    options_.prompts.show_error(this, tr("Export failed"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(flight->complete ? tr("Wrote %1 from %2").arg(path, what)
                                            : tr("Wrote %1 from %2 (the flight did not pass every gate)").arg(path, what),
                           10'000);
  return true;
}

QStringList MainWindow::recent_files() const { return QSettings().value("recent_files").toStringList(); }

void MainWindow::add_recent(const QString& path) {
  QStringList files = recent_files();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  QSettings().setValue("recent_files", files);
  rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList files = recent_files();
  for (const QString& path : files) {
    // Two files of one name are told apart by their folders.
    const QString name = QFileInfo(path).fileName();
    const bool shared = std::count_if(files.begin(), files.end(), [&](const QString& f) { return QFileInfo(f).fileName() == name; }) > 1;
    const QString text = shared ? tr("%1 (%2)").arg(name, QDir::toNativeSeparators(QFileInfo(path).absolutePath())) : name;
    recent_menu_->addAction(text, this, [this, path] { open_file(path); })->setToolTip(path);
  }
  recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!keep_work()) {
    event->ignore();
    return;
  }
  plan_worker_->cancel();
  autosave_->discard();
  save_layout();
  event->accept();
}

}  // namespace slalom::ui
