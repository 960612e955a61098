#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QDateTime>
#include <QMainWindow>
#include <QString>

#include "slalom/scene/document.hpp"
#include "slalom/scene/document_plan.hpp"
#include "slalom/scene/mission_export.hpp"
#include "slalom/ui/editor/plan_worker.hpp"
#include "slalom/ui/editor/tools.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

class QAction;
class QActionGroup;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProgressBar;
class QTimer;

namespace slalom::ui {

class Autosave;
class EditorTool;
class GateList;
class LatticeInspectorDock;
class LocalSearchDebugger;
class PlaybackDock;
class SearchDebugger;
class ProblemsPanel;
class PropertyPanel;
class UndoAdapter;
class Viewport;

enum class UnsavedChoice { save, discard, cancel };
// Export Mission with a plan made before the last edit.
enum class OutOfDateExportChoice { plan_again, export_old_plan, cancel };

// Every question the window asks the user, so that tests can answer them. dialogs() asks with message
// boxes and file dialogs.
struct EditorPrompts {
  std::function<UnsavedChoice(QWidget* parent, const QString& course_name)> unsaved_changes;
  std::function<bool(QWidget* parent, const QString& course_name, const QDateTime& written)> restore_recovery;
  std::function<void(QWidget* parent, const QString& title, const QString& message)> show_error;
  // `start`: the folder (open) or the suggested file (save) the dialog opens at. "": cancelled.
  std::function<QString(QWidget* parent, const QString& caption, const QString& filter, const QString& start)> open_file_name;
  std::function<QString(QWidget* parent, const QString& caption, const QString& filter, const QString& start)> save_file_name;
  std::function<OutOfDateExportChoice(QWidget* parent, const QString& message)> out_of_date_export;
  static EditorPrompts dialogs();
};

struct EditorOptions {
  EditorPrompts prompts = EditorPrompts::dialogs();
  QString recovery_dir;  // empty: the application's local data folder
  int autosave_interval_ms = 30'000;
};

enum class EditorToolKind { select_move, add_gate, add_box, add_sphere };

// Slalom Studio's window: the 3D view, the docks (properties, gates, problems), the menus and the
// toolbar. It owns the document; every edit goes through its undo history.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(EditorOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  scene::CourseDocument& document() { return document_; }
  Viewport& viewport() { return *viewport_; }
  PropertyPanel& property_panel() { return *property_panel_; }
  GateList& gate_list() { return *gate_list_; }
  ProblemsPanel& problems_panel() { return *problems_panel_; }
  UndoAdapter& undo_adapter() { return *undo_; }
  const scene::DocumentPlan& document_plan() const { return plan_; }
  QString plan_state_text() const;  // the status bar's plan label
  SearchDebugger& search_debugger() { return *search_debugger_; }
  LocalSearchDebugger& local_search_debugger() { return *local_debugger_; }
  LatticeInspectorDock& lattice_inspector() { return *lattice_inspector_; }
  PlaybackDock& playback() { return *playback_; }
  QString file_path() const { return file_path_; }
  QStringList recent_files() const;

  // File operations. Each returns false when nothing happened (cancelled, or an error was shown); the
  // current work is then untouched. The unsaved-changes prompt comes first where work would be lost.
  bool new_course();
  bool open_file(const QString& path);
  bool save();
  bool save_as(const QString& path);
  bool import_mesh(const QString& path);
  bool import_octomap(const QString& path);
  // At start: a recovery newer than its saved file is offered back (restore_recovery prompt).
  bool offer_recovery();

  void undo();
  void redo();
  void delete_selection();
  void duplicate_selection();
  void edit_settings();

  void set_tool(EditorToolKind kind);
  double working_height() const;
  void set_working_height(double height);
  Snap snap() const;
  void set_snap(Snap snap);

  // The planner behind Plan; without one the action is disabled.
  void set_plan_job(PlanJob job);
  void plan();
  PlanWorker& plan_worker() { return *plan_worker_; }

  // File > Export Mission: the last plan's flown path (for the course as it was planned) in a
  // `slalom export` format. Enabled once a plan has flown; an error is shown and false returned.
  // With a plan made before the last edit, the out_of_date_export prompt decides: plan again and then
  // export, export the old plan (the status bar says so), or nothing.
  bool export_mission(scene::ExportFormat format, const QString& path);

  // The debuggers and the playback, as Plan's menu starts them (docs/debugger.md).
  void debug_global_search();
  void debug_local_search();
  void inspect_lattice();
  void fly_and_play_back();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void moveEvent(QMoveEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void build_docks();
  QDockWidget* add_dock(QWidget* content, const QString& title, const char* name, Qt::DockWidgetArea area,
                        QDockWidget* tab_with = nullptr, bool scroll = false);
  void build_file_menu();
  void build_edit_menu();
  void build_view_menu();
  void build_plan_menu();
  void build_tools();
  void place_window();
  void save_layout();
  void show_tool_overlays(Overlays overlays);  // a debugger's or the playback's drawing
  void show_plan_overlays();
  void plan_state_changed();
  QString dialog_folder() const;
  QString suggested_export_name(scene::ExportFormat format) const;
  void update_title();
  void update_actions();
  bool keep_work();  // the unsaved-changes prompt; false: cancelled
  bool load(const QString& path);  // open without asking
  void add_recent(const QString& path);
  void rebuild_recent_menu();
  void adopt(scene::Course course, const QString& path, bool saved);
  std::string course_dir() const;
  std::string stored_path(const QString& path) const;  // relative to the course file when there is one
  void finish_tool();
  void restore_tool();
  void plan_finished(bool ok, const QString& message);
  void record_playback_flight();
  Eigen::Vector3d ground_at_view_centre() const;
  void update_file_problems();
  void follow_course_in_playback();

  EditorOptions options_;
  scene::CourseDocument document_;
  scene::DocumentPlan plan_;
  std::uint64_t planning_generation_ = 0;  // the document generation Plan started from
  std::optional<std::pair<scene::ExportFormat, QString>> export_after_plan_;
  Overlays plan_overlays_;
  // What building the map reported when it was imported, for that map in that world.
  struct MapWarnings {
    scene::OctomapRef map;
    scene::WorldBounds world;
    std::vector<std::string> warnings;
  };
  std::optional<MapWarnings> map_warnings_;
  bool showing_plan_ = false;  // the view shows plan_overlays_, not a debugger's
  std::unique_ptr<UndoAdapter> undo_;
  Viewport* viewport_;
  PropertyPanel* property_panel_ = nullptr;
  GateList* gate_list_ = nullptr;
  ProblemsPanel* problems_panel_ = nullptr;
  SearchDebugger* search_debugger_ = nullptr;
  LocalSearchDebugger* local_debugger_ = nullptr;
  LatticeInspectorDock* lattice_inspector_ = nullptr;
  PlaybackDock* playback_ = nullptr;
  QDockWidget* properties_dock_ = nullptr;
  QDockWidget* problems_dock_ = nullptr;
  QDockWidget* playback_dock_ = nullptr;
  QTimer* layout_timer_ = nullptr;  // saves geometry and docks soon after they change (a crash keeps them)
  Autosave* autosave_ = nullptr;
  PlanWorker* plan_worker_;
  PlanJob plan_job_;
  QString file_path_;

  std::unique_ptr<EditorTool> select_tool_, gate_tool_, box_tool_, sphere_tool_;
  EditorTool* tool_ = nullptr;
  QActionGroup* tool_actions_ = nullptr;
  QDoubleSpinBox* height_ = nullptr;
  QAction* snap_action_ = nullptr;
  QDoubleSpinBox* snap_step_ = nullptr;

  QAction* undo_action_ = nullptr;
  QAction* redo_action_ = nullptr;
  QAction* delete_action_ = nullptr;
  QAction* duplicate_action_ = nullptr;
  QAction* plan_action_ = nullptr;
  QAction* cancel_plan_action_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* export_menu_ = nullptr;
  QProgressBar* plan_progress_ = nullptr;
  QLabel* plan_stage_ = nullptr;
  QLabel* plan_state_ = nullptr;

  scene::Notifier<scene::Change>::Subscription on_change_;
  scene::Notifier<scene::HistoryEvent>::Subscription on_history_;
  scene::Notifier<std::optional<scene::ItemRef>>::Subscription on_selection_;
  scene::Notifier<scene::PlanState>::Subscription on_plan_state_;
};

}  // namespace slalom::ui
