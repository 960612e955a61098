#pragma once

#include "slalom/scene/document.hpp"
#include "slalom/ui/render/viewport.hpp"

#include <Eigen/Core>
#include <QPointF>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace slalom::ui {

// Where placed and moved items land: on a grid of `step_m` and at headings in steps of `heading_deg`
// when on, else to the centimetre, so saved coordinates stay readable.
struct Snap {
  bool on = false;
  double step_m = 5.0;
  double heading_deg = 15.0;
};
Eigen::Vector3d snapped(const Eigen::Vector3d& point, const Snap& snap);
double snapped_heading(double yaw_deg, const Snap& snap);  // unchanged when off
// The point moved inside the world by at least `margin` from each face (the middle when it is narrower).
Eigen::Vector3d inside_world(const scene::WorldBounds& world, const Eigen::Vector3d& point, double margin);

// A viewport tool that edits the document. finish() ends an edit in progress (a drag) as a step, so
// undo, delete or open never meet a half-done transaction.
class EditorTool : public ViewportTool {
 public:
  virtual void finish() {}
};

// Left click picks an item and selects it (empty space clears the selection and leaves the camera the
// drag); dragging moves it on the horizontal plane at its height, shift-drag changes its height,
// ctrl-drag turns a gate or the start about the vertical. A selected moving obstacle's waypoint handles
// (motion_marks.hpp) come first: a press within kHandlePx of one drags that waypoint the same ways.
// A whole drag is one undo step; Esc cancels it.
class SelectMoveTool : public EditorTool {
 public:
  SelectMoveTool(scene::CourseDocument& document, std::function<Snap()> snap = {})
      : document_(document), snap_(std::move(snap)) {}
  bool mouse_press(Viewport& view, QMouseEvent* event) override;
  bool mouse_move(Viewport& view, QMouseEvent* event) override;
  bool mouse_release(Viewport& view, QMouseEvent* event) override;
  bool key_press(Viewport& view, QKeyEvent* event) override;
  void finish() override;

  static constexpr double kYawDegPerPixel = 0.5;
  static constexpr double kHandlePx = 10.0;

 private:
  enum class Mode { plane, height, yaw };
  struct Drag {
    scene::ItemRef item;
    scene::ItemValue start;
    Mode mode;
    QPointF press;
    Eigen::Vector3d grab;          // where the pick ray met the drag plane at the press
    Eigen::Vector3d plane_normal;  // height mode: the vertical plane through the item facing the camera
    std::optional<std::size_t> waypoint = std::nullopt;  // the motion waypoint dragged, else the item
    Eigen::Vector3d anchor() const;  // the point that lands on the grid: the item's anchor or the waypoint
  };
  // The selected moving obstacle's waypoint drawn nearest `pos`, within kHandlePx.
  std::optional<std::size_t> handle_at(const Viewport& view, const QPointF& pos) const;
  std::optional<Eigen::Vector3d> on_drag_plane(const Viewport& view, const QPointF& pos, const Drag& drag) const;

  Snap snap() const { return snap_ ? snap_() : Snap{}; }

  scene::CourseDocument& document_;
  std::function<Snap()> snap_;
  std::optional<Drag> drag_;
};

// Left click adds an item where the pick ray meets the working height (snapped, kept inside the world),
// and selects it. Before the click a ghost of the item follows the cursor.
class AddTool : public EditorTool {
 public:
  using Make = std::function<std::unique_ptr<scene::Command>(const scene::Course&, const Eigen::Vector3d& point,
                                                             const Snap& snap)>;
  AddTool(scene::CourseDocument& document, scene::ItemRef::Kind kind, std::function<double()> working_height, Make make,
          std::function<Snap()> snap = {})
      : document_(document), kind_(kind), working_height_(std::move(working_height)), make_(std::move(make)),
        snap_(std::move(snap)) {}
  bool mouse_press(Viewport& view, QMouseEvent* event) override;
  bool mouse_move(Viewport& view, QMouseEvent* event) override;
  void finish() override;
  void deactivate(Viewport& view);  // the tool is put away: its ghost goes

  // Where a click at `pos` adds the item; nullopt when the ray misses the working plane.
  std::optional<Eigen::Vector3d> placement(const Viewport& view, const QPointF& pos) const;

 private:
  std::unique_ptr<scene::Command> command_at(const Eigen::Vector3d& point) const;

  scene::CourseDocument& document_;
  scene::ItemRef::Kind kind_;
  std::function<double()> working_height_;
  Make make_;
  std::function<Snap()> snap_;
  Viewport* ghost_view_ = nullptr;  // the view showing the ghost
};

// Outlines of an item (a gate's ring, a box's edges, a sphere's three great circles) in `rgba`.
std::vector<Polyline> outline_of(const scene::ItemValue& value, const Eigen::Vector4f& rgba);

// What the add tools add: a gate facing away from the previous gate (or the start), a 20 m box, a 10 m
// sphere, each centred on the clicked point.
std::unique_ptr<scene::Command> new_gate_at(const scene::Course& course, const Eigen::Vector3d& point, const Snap& snap);
std::unique_ptr<scene::Command> new_box_at(const scene::Course& course, const Eigen::Vector3d& point, const Snap& snap);
std::unique_ptr<scene::Command> new_sphere_at(const scene::Course& course, const Eigen::Vector3d& point, const Snap& snap);

}  // namespace slalom::ui
