#pragma once

#include "slalom/scene/document.hpp"
#include "slalom/ui/render/viewport.hpp"

#include <Eigen/Core>
#include <QPointF>

#include <functional>
#include <memory>
#include <optional>

namespace slalom::ui {

// A viewport tool that edits the document. finish() ends an edit in progress (a drag) as a step, so
// undo, delete or open never meet a half-done transaction.
class EditorTool : public ViewportTool {
 public:
  virtual void finish() {}
};

// Left click picks an item and selects it (empty space clears the selection and leaves the camera the
// drag); dragging moves it on the horizontal plane at its height, shift-drag changes its height,
// ctrl-drag turns a gate or the start about the vertical. A whole drag is one undo step; Esc cancels it.
class SelectMoveTool : public EditorTool {
 public:
  explicit SelectMoveTool(scene::CourseDocument& document) : document_(document) {}
  bool mouse_press(Viewport& view, QMouseEvent* event) override;
  bool mouse_move(Viewport& view, QMouseEvent* event) override;
  bool mouse_release(Viewport& view, QMouseEvent* event) override;
  bool key_press(Viewport& view, QKeyEvent* event) override;
  void finish() override;

  static constexpr double kYawDegPerPixel = 0.5;

 private:
  enum class Mode { plane, height, yaw };
  struct Drag {
    scene::ItemRef item;
    scene::ItemValue start;
    Mode mode;
    QPointF press;
    Eigen::Vector3d grab;          // where the pick ray met the drag plane at the press
    Eigen::Vector3d plane_normal;  // height mode: the vertical plane through the item facing the camera
  };
  std::optional<Eigen::Vector3d> on_drag_plane(const Viewport& view, const QPointF& pos, const Drag& drag) const;

  scene::CourseDocument& document_;
  std::optional<Drag> drag_;
};

// Left click adds an item where the pick ray meets the working height, and selects it.
class AddTool : public EditorTool {
 public:
  using Make = std::function<std::unique_ptr<scene::Command>(const scene::Course&, const Eigen::Vector3d& point)>;
  AddTool(scene::CourseDocument& document, scene::ItemRef::Kind kind, std::function<double()> working_height, Make make)
      : document_(document), kind_(kind), working_height_(std::move(working_height)), make_(std::move(make)) {}
  bool mouse_press(Viewport& view, QMouseEvent* event) override;

 private:
  scene::CourseDocument& document_;
  scene::ItemRef::Kind kind_;
  std::function<double()> working_height_;
  Make make_;
};

// What the add tools add: a gate facing away from the previous gate (or the start), a 20 m box, a 10 m
// sphere, each centred on the clicked point.
std::unique_ptr<scene::Command> new_gate_at(const scene::Course& course, const Eigen::Vector3d& point);
std::unique_ptr<scene::Command> new_box_at(const scene::Course& course, const Eigen::Vector3d& point);
std::unique_ptr<scene::Command> new_sphere_at(const scene::Course& course, const Eigen::Vector3d& point);

}  // namespace slalom::ui
