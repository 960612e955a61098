#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QDateTime>
#include <QMainWindow>
#include <QString>

#include "slalom/scene/document.hpp"
#include "slalom/scene/mission_export.hpp"
#include "slalom/ui/editor/plan_worker.hpp"

#include <functional>
#include <memory>

class QAction;
class QActionGroup;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProgressBar;

namespace slalom::ui {

class Autosave;
class EditorTool;
class GateList;
class ProblemsPanel;
class PropertyPanel;
class UndoAdapter;
class Viewport;

enum class UnsavedChoice { save, discard, cancel };

// Every question the window asks the user, so that tests can answer them. dialogs() asks with message
// boxes and file dialogs.
struct EditorPrompts {
  std::function<UnsavedChoice(QWidget* parent, const QString& course_name)> unsaved_changes;
  std::function<bool(QWidget* parent, const QString& course_name, const QDateTime& written)> restore_recovery;
  std::function<void(QWidget* parent, const QString& title, const QString& message)> show_error;
  std::function<QString(QWidget* parent, const QString& caption, const QString& filter)> open_file_name;  // "": cancelled
  std::function<QString(QWidget* parent, const QString& caption, const QString& filter)> save_file_name;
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

  // The planner behind Plan; without one the action is disabled.
  void set_plan_job(PlanJob job);
  void plan();
  PlanWorker& plan_worker() { return *plan_worker_; }

  // File > Export Mission: the last plan's flown path (for the course as it was planned) in a
  // `slalom export` format. Enabled once a plan has flown; an error is shown and false returned.
  bool export_mission(scene::ExportFormat format, const QString& path);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void build_actions();
  void build_docks();
  void update_title();
  void update_actions();
  bool keep_work();  // the unsaved-changes prompt; false: cancelled
  bool load(const QString& path);  // open without asking
  void add_recent(const QString& path);
  void rebuild_recent_menu();
  void adopt(scene::Course course, const QString& path, bool saved);
  std::string course_dir() const;
  std::string stored_path(const QString& path) const;  // relative to the course file when there is one
  bool rebase_paths(const QString& new_dir);  // true: a step was pushed
  void finish_tool();
  void plan_finished(bool ok, const QString& message);

  EditorOptions options_;
  scene::CourseDocument document_;
  std::unique_ptr<UndoAdapter> undo_;
  Viewport* viewport_;
  PropertyPanel* property_panel_ = nullptr;
  GateList* gate_list_ = nullptr;
  ProblemsPanel* problems_panel_ = nullptr;
  Autosave* autosave_ = nullptr;
  PlanWorker* plan_worker_;
  PlanJob plan_job_;
  QString file_path_;

  std::unique_ptr<EditorTool> select_tool_, gate_tool_, box_tool_, sphere_tool_;
  EditorTool* tool_ = nullptr;
  QActionGroup* tool_actions_ = nullptr;
  QDoubleSpinBox* height_ = nullptr;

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

  scene::Notifier<scene::Change>::Subscription on_change_;
  scene::Notifier<scene::HistoryEvent>::Subscription on_history_;
  scene::Notifier<std::optional<scene::ItemRef>>::Subscription on_selection_;
};

}  // namespace slalom::ui
