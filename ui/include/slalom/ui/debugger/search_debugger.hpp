#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QWidget>

#include "slalom/planning/global_planner.hpp"
#include "slalom/scene/course.hpp"
#include "slalom/scene/environment.hpp"
#include "slalom/ui/render/render_scene.hpp"
#include "slalom/ui/debugger/trace_player.hpp"
#include "slalom/ui/debugger/trace_player_overlays.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>

class QComboBox;
class QLabel;
class QTableWidget;

namespace slalom::ui {

class SearchControls;
class TableOneChart;

// The request the global planner gets for a course: its world, start and gates (normals from yaw and
// pitch), the known obstacles of `space`.
planning::GlobalPlanRequest global_request(const scene::Course& course, const planning::SpaceQuery& space,
                                           planning::GlobalHeuristicKind heuristic);

// The global A* debugger: searches the course once with a trace, then replays it under the user's
// control (step, step xN, back, run/pause at a speed, reset, a timeline slider) and shows the replayed
// open/closed sets, the current node and the path through `show` (the viewport's overlays). "Compare"
// runs the query with each heuristic and fills a Table I and its chart, row by row.
class SearchDebugger : public QWidget {
  Q_OBJECT

 public:
  using ShowOverlays = std::function<void(Overlays)>;
  explicit SearchDebugger(ShowOverlays show, QWidget* parent = nullptr);
  ~SearchDebugger() override;

  // Forgets the trace; the next search uses this course. Throws what scene::Environment throws.
  void set_course(const scene::Course& course, const std::string& course_dir);
  // Searches the current course with the chosen heuristic, recording the trace; false with a message
  // in the status line when there is no course or it cannot be planned.
  bool search();
  void compare();  // fills table() with one row per heuristic

  // Step, back, run, seek: over the trace's player; the dock redraws after every move.
  SearchControls& controls() { return *controls_; }
  const TracePlayer* player() const { return player_ ? &*player_ : nullptr; }
  const planning::GlobalSearch& global_search() const { return search_; }
  QTableWidget* table() const { return table_; }
  TableOneChart* chart() const { return chart_; }
  QString status_text() const;
  QString node_text() const;

 private:
  void refresh();
  planning::GlobalHeuristicKind heuristic() const;

  ShowOverlays show_;
  std::optional<scene::Course> course_;
  std::unique_ptr<scene::Environment> environment_;
  planning::GlobalPlanner planner_;  // caches the cost-to-go table between searches
  std::unique_ptr<planning::GlobalPlanContext> context_;
  planning::GlobalSearch search_;
  std::optional<TracePlayer> player_;
  std::vector<Eigen::Vector3f> positions_;
  double search_ms_ = 0.0;

  QComboBox* heuristic_box_;
  QComboBox* colour_box_;
  SearchControls* controls_;
  QLabel* status_;
  QLabel* node_;
  QLabel* legend_;
  QTableWidget* table_;
  TableOneChart* chart_;
};

}  // namespace slalom::ui
