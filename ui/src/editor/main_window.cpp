#include "slalom/ui/editor/main_window.hpp"

#include "slalom/scene/course_io.hpp"
#include "slalom/scene/mesh_import.hpp"
#include "slalom/scene/octomap_io.hpp"
#include "slalom/ui/editor/autosave.hpp"
#include "slalom/ui/editor/course_settings_dialog.hpp"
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

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>

#include <exception>
#include <filesystem>
#include <utility>

namespace slalom::ui {
namespace {

constexpr int kMaxRecentFiles = 8;
constexpr const char* kCourseFilter = "Slalom courses (*.course.json *.json);;All files (*)";
// The formats of `slalom export` (docs/file-formats.md), with their file dialog filters.
constexpr std::pair<scene::ExportFormat, const char*> kExportFormats[] = {
    {scene::ExportFormat::qgc_plan, "QGroundControl plan (*.plan)"},
    {scene::ExportFormat::wpl, "QGC WPL 110 (*.waypoints *.txt)"},
    {scene::ExportFormat::kml, "KML (*.kml)"},
    {scene::ExportFormat::csv, "CSV (*.csv)"},
    {scene::ExportFormat::gltf, "glTF binary (*.glb);;glTF (*.gltf)"}};

QString export_tool_tip(bool flown) {
  return flown ? QObject::tr("The last plan's flown path") : QObject::tr("Plan the course first: the mission follows the flown path");
}

scene::Course new_course_value() {
  scene::Course c;
  c.name = "untitled";
  c.world = {{0, 0, 0}, {660, 660, 300}};
  c.start = {{40, 40, 60}, 0, 0};
  return c;
}

bool is_relative(const std::string& path) { return !path.empty() && std::filesystem::path(path).is_relative(); }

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
  p.open_file_name = [](QWidget* parent, const QString& caption, const QString& filter) {
    return QFileDialog::getOpenFileName(parent, caption, {}, filter);
  };
  p.save_file_name = [](QWidget* parent, const QString& caption, const QString& filter) {
    return QFileDialog::getSaveFileName(parent, caption, {}, filter);
  };
  return p;
}

MainWindow::MainWindow(EditorOptions options, QWidget* parent)
    : QMainWindow(parent),
      options_(std::move(options)),
      document_(new_course_value()),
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
  select_tool_ = std::make_unique<SelectMoveTool>(document_);
  gate_tool_ = std::make_unique<AddTool>(document_, scene::ItemRef::Kind::gate, height, new_gate_at);
  box_tool_ = std::make_unique<AddTool>(document_, scene::ItemRef::Kind::obstacle, height, new_box_at);
  sphere_tool_ = std::make_unique<AddTool>(document_, scene::ItemRef::Kind::obstacle, height, new_sphere_at);

  build_docks();
  build_actions();
  set_tool(EditorToolKind::select_move);

  autosave_ = new Autosave(document_, options_.recovery_dir, options_.autosave_interval_ms, this);
  connect(autosave_, &Autosave::write_failed, this,
          [this](const QString& message) { statusBar()->showMessage(tr("Autosave failed: %1").arg(message)); });
  connect(plan_worker_, &PlanWorker::progress, this, [this](double fraction, const QString& stage) {
    plan_progress_->setRange(0, fraction < 0 ? 0 : 1000);
    if (fraction >= 0) plan_progress_->setValue(static_cast<int>(fraction * 1000));
    plan_stage_->setText(stage);
  });
  connect(plan_worker_, &PlanWorker::finished, this, &MainWindow::plan_finished);

  on_change_ = document_.changed().subscribe([this](const scene::Change&) {
    viewport_->course_changed();
    update_title();
  });
  on_history_ = document_.history().subscribe([this](const scene::HistoryEvent&) {
    update_title();
    update_actions();
  });
  on_selection_ = document_.selection_changed().subscribe([this](const std::optional<scene::ItemRef>& item) {
    viewport_->set_selection(item);
    update_actions();
  });

  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  update_title();
  update_actions();
}

MainWindow::~MainWindow() {
  // Child widgets hold references to the document, a member: they go first, while it is alive.
  viewport_->set_tool(nullptr);
  plan_worker_->cancel();
  qDeleteAll(findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly));
  delete autosave_;
}

void MainWindow::build_docks() {
  const auto dock = [this](QWidget* content, const QString& title, const char* name, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };
  property_panel_ = new PropertyPanel(document_);
  gate_list_ = new GateList(document_);
  problems_panel_ = new ProblemsPanel(document_);
  dock(property_panel_, tr("Properties"), "properties_dock", Qt::RightDockWidgetArea);
  dock(gate_list_, tr("Gates"), "gates_dock", Qt::RightDockWidgetArea);
  dock(problems_panel_, tr("Problems"), "problems_dock", Qt::BottomDockWidgetArea);
  connect(problems_panel_, &ProblemsPanel::highlighted, this,
          [this](const std::vector<scene::ItemRef>& items) { viewport_->set_highlighted(items); });
  viewport_->set_highlighted({});

  plan_progress_ = new QProgressBar;
  plan_progress_->setMaximumWidth(200);
  plan_progress_->hide();
  plan_stage_ = new QLabel;
  statusBar()->addPermanentWidget(plan_stage_);
  statusBar()->addPermanentWidget(plan_progress_);
}

void MainWindow::build_actions() {
  auto* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] { new_course(); });
  file->addAction(tr("&Open..."), QKeySequence::Open, this, [this] {
    if (!keep_work()) return;
    const QString path = options_.prompts.open_file_name(this, tr("Open Course"), kCourseFilter);
    if (!path.isEmpty()) load(path);
  });
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  rebuild_recent_menu();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { save(); });
  file->addAction(tr("Save &As..."), QKeySequence::SaveAs, this, [this] {
    const QString path = options_.prompts.save_file_name(this, tr("Save Course As"), kCourseFilter);
    if (!path.isEmpty()) save_as(path);
  });
  file->addSeparator();
  file->addAction(tr("Import &Mesh..."), this, [this] {
    const QString path = options_.prompts.open_file_name(
        this, tr("Import Mesh"), tr("Meshes (*.obj *.stl *.ply *.off *.dae *.fbx *.gltf *.glb *.3ds);;All files (*)"));
    if (!path.isEmpty()) import_mesh(path);
  });
  file->addAction(tr("Import &OctoMap..."), this, [this] {
    const QString path = options_.prompts.open_file_name(this, tr("Import OctoMap"), tr("OctoMap (*.bt);;All files (*)"));
    if (!path.isEmpty()) import_octomap(path);
  });
  export_menu_ = file->addMenu(tr("&Export Mission"));
  export_menu_->setToolTipsVisible(true);
  for (const auto& [format, filter] : kExportFormats) {
    const QString name = QString::fromLatin1(scene::export_format_name(format));
    auto* action = export_menu_->addAction(name, this, [this, format, filter, name] {
      const QString path = options_.prompts.save_file_name(this, tr("Export Mission (%1)").arg(name),
                                                           QString::fromLatin1(filter) + ";;All files (*)");
      if (!path.isEmpty()) export_mission(format, path);
    });
    action->setObjectName("export_" + name);
    action->setEnabled(false);
    action->setToolTip(export_tool_tip(false));
  }
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  auto* edit = menuBar()->addMenu(tr("&Edit"));
  undo_action_ = edit->addAction(tr("&Undo"), QKeySequence::Undo, this, &MainWindow::undo);
  redo_action_ = edit->addAction(tr("&Redo"), QKeySequence::Redo, this, &MainWindow::redo);
  edit->addSeparator();
  delete_action_ = edit->addAction(tr("&Delete"), QKeySequence::Delete, this, &MainWindow::delete_selection);
  duplicate_action_ = edit->addAction(tr("D&uplicate"), QKeySequence(Qt::CTRL | Qt::Key_D), this,
                                      &MainWindow::duplicate_selection);
  edit->addSeparator();
  edit->addAction(tr("Course &Settings..."), this, &MainWindow::edit_settings);

  auto* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Fit to Course"), QKeySequence(Qt::Key_F), viewport_, &Viewport::fit_to_course);
  view->addAction(tr("&Top"), QKeySequence(Qt::Key_7), this, [this] { viewport_->set_view(ViewPreset::top); });
  view->addAction(tr("&Side"), QKeySequence(Qt::Key_1), this, [this] { viewport_->set_view(ViewPreset::side); });
  view->addAction(tr("&Iso"), QKeySequence(Qt::Key_5), this, [this] { viewport_->set_view(ViewPreset::iso); });
  view->addSeparator();
  for (auto* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

  auto* plan_menu = menuBar()->addMenu(tr("&Plan"));
  plan_action_ = plan_menu->addAction(tr("&Plan"), QKeySequence(Qt::CTRL | Qt::Key_R), this, &MainWindow::plan);
  plan_action_->setObjectName("plan");
  cancel_plan_action_ = plan_menu->addAction(tr("&Cancel Planning"), QKeySequence(Qt::Key_Escape | Qt::SHIFT), this,
                                             [this] { plan_worker_->cancel(); });
  cancel_plan_action_->setObjectName("cancel_plan");
  cancel_plan_action_->setEnabled(false);
  plan_menu->addSeparator();
  // The search debugger (docs/debugger.md): made on first use, searches the course as it is now.
  plan_menu->addAction(tr("&Debug Global Search"), this, [this] {
    auto* dock = findChild<QDockWidget*>("search_debugger_dock");
    if (dock == nullptr) {
      dock = new QDockWidget(tr("Global Search Debugger"), this);
      dock->setObjectName("search_debugger_dock");
      dock->setWidget(new SearchDebugger([this](Overlays o) { viewport_->set_overlays(std::move(o)); }));
      addDockWidget(Qt::BottomDockWidgetArea, dock);
    }
    auto* debugger = static_cast<SearchDebugger*>(dock->widget());
    try {
      debugger->set_course(document_.course(), course_dir());
    } catch (const std::exception& e) {
      statusBar()->showMessage(tr("Cannot debug the search: %1").arg(e.what()));
      return;
    }
    dock->show();
    debugger->search();
  })->setObjectName("debug_global_search");
  // The local best-first debugger: start to the first gate; clicks in the view pick tree nodes while it is open.
  plan_menu->addAction(tr("Debug &Local Search"), this, [this] {
    auto* dock = findChild<QDockWidget*>("local_search_debugger_dock");
    if (dock == nullptr) {
      dock = new QDockWidget(tr("Local Search Debugger"), this);
      dock->setObjectName("local_search_debugger_dock");
      dock->setWidget(new LocalSearchDebugger([this](Overlays o) { viewport_->set_overlays(std::move(o)); }));
      addDockWidget(Qt::BottomDockWidgetArea, dock);
      connect(dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (!visible) viewport_->set_tool(tool_);
      });
    }
    auto* debugger = static_cast<LocalSearchDebugger*>(dock->widget());
    try {
      debugger->set_course(document_.course(), course_dir());
    } catch (const std::exception& e) {
      statusBar()->showMessage(tr("Cannot debug the local search: %1").arg(e.what()));
      return;
    }
    dock->show();
    viewport_->set_tool(debugger->pick_tool());
    debugger->search();
  })->setObjectName("debug_local_search");
  // The lattice inspector: clicks in the view pick a cell while it is open.
  plan_menu->addAction(tr("&Inspect Lattice"), this, [this] {
    auto* dock = findChild<QDockWidget*>("lattice_inspector_dock");
    if (dock == nullptr) {
      dock = new QDockWidget(tr("Lattice Inspector"), this);
      dock->setObjectName("lattice_inspector_dock");
      dock->setWidget(new LatticeInspectorDock([this](Overlays o) { viewport_->set_overlays(std::move(o)); }));
      addDockWidget(Qt::RightDockWidgetArea, dock);
      connect(dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (!visible) viewport_->set_tool(tool_);
      });
    }
    auto* inspector = static_cast<LatticeInspectorDock*>(dock->widget());
    inspector->set_course(document_.course());
    dock->show();
    viewport_->set_tool(inspector->pick_tool());
  })->setObjectName("inspect_lattice");
  // Playback with obstacle injection (docs/debugger.md): flies the course as it is now on a worker thread.
  plan_menu->addAction(tr("Fly and Play &Back"), this, [this] {
    auto* dock = findChild<QDockWidget*>("playback_dock");
    if (dock == nullptr) {
      dock = new QDockWidget(tr("Playback"), this);
      dock->setObjectName("playback_dock");
      dock->setWidget(new PlaybackDock(viewport_, [this] { viewport_->set_tool(tool_); }));
      addDockWidget(Qt::BottomDockWidgetArea, dock);
    }
    auto* playback = static_cast<PlaybackDock*>(dock->widget());
    playback->set_course(document_.course(), course_dir());
    dock->show();
    playback->start();
    playback->set_playing(true);
  })->setObjectName("fly_and_play_back");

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
  bar->addAction(plan_action_);
  bar->addAction(cancel_plan_action_);
  set_plan_job({});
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
    case UnsavedChoice::save: {
      if (!file_path_.isEmpty()) return save();
      const QString path = options_.prompts.save_file_name(this, tr("Save Course As"), kCourseFilter);
      return !path.isEmpty() && save_as(path);
    }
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
  viewport_->set_overlays({});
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
    const QString path = options_.prompts.save_file_name(this, tr("Save Course As"), kCourseFilter);
    return !path.isEmpty() && save_as(path);
  }
  return save_as(file_path_);
}

bool MainWindow::save_as(const QString& path) {
  finish_tool();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  const QString new_dir = QFileInfo(absolute).absolutePath();
  const bool rebased = absolute != file_path_ && rebase_paths(new_dir);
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
  if (renamed) viewport_->set_course(&document_.course(), course_dir());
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

// Files named relative to the old folder keep naming the same files from the new one.
bool MainWindow::rebase_paths(const QString& new_dir) {
  const QDir from(file_path_.isEmpty() ? QDir::currentPath() : QFileInfo(file_path_).absolutePath());
  const QDir to(new_dir);
  const auto rebased = [&](const std::string& file) {
    return to.relativeFilePath(from.absoluteFilePath(QString::fromStdString(file))).toStdString();
  };
  const scene::Course& c = document_.course();
  document_.begin_transaction("Save As");
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const auto* mesh = std::get_if<scene::MeshShape>(&c.obstacles[i].shape);
    if (mesh == nullptr || !is_relative(mesh->file)) continue;
    scene::Obstacle moved = c.obstacles[i];
    std::get<scene::MeshShape>(moved.shape).file = rebased(mesh->file);
    if (moved == c.obstacles[i]) continue;
    document_.execute(std::make_unique<scene::ReplaceItem>(
        "Save As", scene::ItemRef{scene::ItemRef::Kind::obstacle, static_cast<int>(i)}, moved));
  }
  if (c.octomap && is_relative(c.octomap->file)) {
    auto settings = scene::settings_of(c);
    settings.octomap->file = rebased(c.octomap->file);
    if (settings != scene::settings_of(c)) document_.execute(std::make_unique<scene::ReplaceSettings>("Save As", settings));
  }
  return document_.commit_transaction();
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
  document_.execute(scene::add_obstacle(document_.course(), scene::Obstacle{mesh, true}));
  document_.set_selection(
      scene::ItemRef{scene::ItemRef::Kind::obstacle, static_cast<int>(document_.course().obstacles.size()) - 1});
  return true;
}

bool MainWindow::import_octomap(const QString& path) {
  finish_tool();
  try {
    scene::load_octomap_summary(path.toStdString());
  } catch (const scene::OctomapLoadError& e) {
    options_.prompts.show_error(this, tr("Cannot import OctoMap"), e.what());
    return false;
  }
  auto settings = scene::settings_of(document_.course());
  settings.octomap = scene::OctomapRef{stored_path(path)};
  document_.execute(std::make_unique<scene::ReplaceSettings>("Import OctoMap", settings));
  return true;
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
  return true;
}

void MainWindow::finish_tool() {
  if (tool_ != nullptr) tool_->finish();
}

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
  viewport_->set_overlays(plan_worker_->outcome().overlays);  // a failed plan may draw its best partial path
  const bool flown = !plan_worker_->outcome().flown.empty();
  for (QAction* action : export_menu_->actions()) {
    action->setEnabled(flown);
    action->setToolTip(export_tool_tip(flown));
  }
  if (ok) {
    statusBar()->showMessage(message, 10'000);
  } else {
    options_.prompts.show_error(this, tr("Planning failed"), message);
  }
}

bool MainWindow::export_mission(scene::ExportFormat format, const QString& path) {
  const PlanOutcome& plan = plan_worker_->outcome();
  if (plan.flown.empty()) {
    options_.prompts.show_error(this, tr("Export failed"), tr("Nothing to export: plan the course first."));
    return false;
  }
  try {
    scene::export_mission(plan.course, plan.flown, format, path.toStdString());
  } catch (const std::exception& e) {  // MissionExportError names the file; anything else is a bug worth showing
    options_.prompts.show_error(this, tr("Export failed"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(plan.ok ? tr("Wrote %1").arg(path)
                                   : tr("Wrote %1 (the flight did not pass every gate)").arg(path),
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
  for (const QString& path : recent_files()) {
    recent_menu_->addAction(QFileInfo(path).fileName(), this, [this, path] { open_file(path); })->setToolTip(path);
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
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  event->accept();
}

}  // namespace slalom::ui
