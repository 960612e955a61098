#pragma once

// The seam between the 3D view (renderer, camera, picking) and the editor (tools, selection). The view
// owns GL; the editor never calls GL. Tools receive the view's mouse events first; what they decline
// drives the camera (left-drag orbit, middle/shift-drag pan, wheel zoom).

#include "slalom/scene/course.hpp"
#include "slalom/scene/item_ref.hpp"
#include "slalom/ui/render/camera.hpp"
#include "slalom/ui/render/render_scene.hpp"

#include <Eigen/Core>
#include <QOpenGLWidget>

#include <memory>
#include <optional>
#include <vector>

class QMouseEvent;
class QWheelEvent;
class QKeyEvent;

namespace slalom::ui {

class Viewport;

// Ray and ViewPreset live in camera.hpp, Polyline and Overlays in render_scene.hpp (shared with the
// headless renderer).

// An editing tool (add gate, move, inject obstacle ...). Return true when the event was used.
class ViewportTool {
 public:
  virtual ~ViewportTool() = default;
  virtual bool mouse_press(Viewport&, QMouseEvent*) { return false; }
  virtual bool mouse_move(Viewport&, QMouseEvent*) { return false; }
  virtual bool mouse_release(Viewport&, QMouseEvent*) { return false; }
  virtual bool key_press(Viewport&, QKeyEvent*) { return false; }
};

class Viewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  // The course is not owned; call course_changed() after any change so GPU buffers are rebuilt.
  void set_course(const scene::Course* course, const std::string& course_dir = {});
  void course_changed();
  // The time the course is drawn at: every moving obstacle where its motion has taken it then (the
  // playback's time, as `slalom render --at` draws it). nullopt: where the file puts it (editing).
  void set_scene_time(std::optional<double> t);
  std::optional<double> scene_time() const;
  const scene::Course& drawn_course() const;  // the course as drawn and picked: at the scene time
  void set_selection(std::optional<scene::ItemRef> item);
  void set_highlighted(const std::vector<scene::ItemRef>& items);  // problems panel: drawn in warning colour
  void set_overlays(Overlays overlays);
  // A tool's preview (the item an add tool would place), drawn over the overlays.
  void set_ghost(std::vector<Polyline> lines);
  const std::vector<Polyline>& ghost() const;
  // The overlays' aircraft drawn as this mesh (nose +x, length 1, centred), e.g. assets/meshes/aircraft.obj.
  void set_aircraft_mesh(TriangleMesh mesh);

  void set_tool(ViewportTool* tool);  // not owned; nullptr: camera navigation only

  void fit_to_course();
  void set_view(ViewPreset preset);
  // Keep the view's direction and show the box (grown to a few metres): frame search, frame selection.
  void frame(const Eigen::AlignedBox3d& box);
  bool frame_overlays();   // false: no overlay to frame
  bool frame_selection();  // false: nothing selected
  std::optional<Eigen::AlignedBox3d> overlays_extent() const;
  const Overlays& overlays() const;
  // Files of the course that could not be read or drawn (each message names the file): for the editor.
  const std::vector<std::string>& scene_problems() const;
  std::size_t drawn_voxels() const;  // the course map's occupied leaves the view draws
  const std::vector<Voxel>& voxels() const;  // those leaves, placed in the world
  const Camera& camera() const;
  void set_camera(const Camera& camera);

  Ray pick_ray(const QPointF& widget_pos) const;
  std::optional<scene::ItemRef> pick_item(const QPointF& widget_pos) const;
  // Where the pick ray meets the horizontal plane z = height (nullopt when parallel or behind).
  std::optional<Eigen::Vector3d> pick_on_plane(const QPointF& widget_pos, double height) const;
  // Where a world point appears in widget coordinates (nullopt behind the eye): for tools' handles.
  std::optional<QPointF> project(const Eigen::Vector3d& world) const;

 signals:
  void frame_rendered();
  void scene_problems_changed();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void keyPressEvent(QKeyEvent*) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slalom::ui
