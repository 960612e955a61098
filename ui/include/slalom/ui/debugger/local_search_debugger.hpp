#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QWidget>

#include "slalom/scene/course.hpp"
#include "slalom/scene/environment.hpp"
#include "slalom/ui/editor/click_tool.hpp"
#include "slalom/ui/debugger/local_search_recording.hpp"
#include "slalom/ui/render/render_scene.hpp"

#include "slalom/planning/aircraft_model.hpp"
#include "slalom/planning/primitive_table.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>

class QComboBox;
class QLabel;
class QSpinBox;

namespace slalom::ui {

class SearchControls;

// The local best-first debugger: searches from the course's start to its first gate once with a trace
// (over the known obstacles, the course aircraft's primitives) and replays it like the global dock:
// step, step xN, back, run/pause at a speed, reset, a timeline slider. The motion tree is drawn as
// primitive curves coloured by depth, h or reference length; h1, h2 or euclidean is switched by searching
// again; a node is picked (by number or with a ray from the view) for its state, primitive and values.
class LocalSearchDebugger : public QWidget {
  Q_OBJECT

 public:
  using ShowOverlays = std::function<void(Overlays)>;
  explicit LocalSearchDebugger(ShowOverlays show, QWidget* parent = nullptr);
  ~LocalSearchDebugger() override;

  // Forgets the search; builds the known map and the primitive table. Throws what scene::Environment
  // and scene::make_aircraft_model throw.
  void set_course(const scene::Course& course, const std::string& course_dir);
  bool search();  // with the chosen heuristic; false with a message when there is no course or gate
  void set_heuristic(planning::LocalHeuristic heuristic);
  void set_colour_by(LocalColourBy by);
  void select_node(std::uint32_t node);  // TracePlayer::kNoNode: none
  void pick(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);  // selects the nearest node

  // A click in the view picks the node nearest to the click's ray.
  ViewportTool* pick_tool() { return &pick_tool_; }

  // Step, back, run, seek: over the recording's player; the dock redraws after every move.
  SearchControls& controls() { return *controls_; }
  const LocalSearchRecording* recording() const { return recording_.get(); }
  std::uint32_t selected() const { return selected_; }
  QString status_text() const;
  QString node_text() const;

 private:
  void refresh();
  planning::LocalHeuristic heuristic() const;
  LocalColourBy colour_by() const;

  ShowOverlays show_;
  std::optional<scene::Course> course_;
  std::unique_ptr<scene::Environment> environment_;
  std::unique_ptr<planning::AircraftModel> model_;  // the recording's shots fly it
  std::optional<planning::PrimitiveTable> table_;
  std::unique_ptr<LocalSearchRecording> recording_;
  std::uint32_t selected_ = TracePlayer::kNoNode;
  ClickTool pick_tool_;

  QComboBox* heuristic_box_;
  QComboBox* colour_box_;
  QSpinBox* node_box_;
  SearchControls* controls_;
  QLabel* status_;
  QLabel* node_;
  QLabel* legend_;
};

}  // namespace slalom::ui
