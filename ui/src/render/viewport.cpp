#include "slalom/ui/render/viewport.hpp"

#include "slalom/scene/commands.hpp"
#include "slalom/scene/course_flight.hpp"
#include "slalom/ui/render/motion_marks.hpp"
#include "slalom/ui/render/picking.hpp"
#include "slalom/ui/render/renderer.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <QtDebug>

#include <algorithm>
#include <cmath>
#include <set>

namespace slalom::ui {

namespace {

constexpr double kOrbitRadPerPx = 0.008;
constexpr double kZoomPerWheelStep = 0.85;  // one 15-degree notch

// The files a course references: when these change, the render scene must be read again.
std::set<std::string> referenced_files(const scene::Course& course) {
  std::set<std::string> files;
  for (const auto& o : course.obstacles) {
    if (const auto* m = std::get_if<scene::MeshShape>(&o.shape)) files.insert(m->file);
  }
  if (course.octomap) files.insert(course.octomap->file);
  return files;
}

bool has_motion(const scene::Course& course) {
  return std::any_of(course.obstacles.begin(), course.obstacles.end(), [](const scene::Obstacle& o) { return o.motion.has_value(); });
}

// What the view draws and picks: the course, with its moving obstacles at the scene time.
scene::Course course_drawn_at(const scene::Course& course, std::optional<double> t) {
  return t && has_motion(course) ? scene::course_at(course, *t) : course;
}

}  // namespace

struct Viewport::Impl {
  const scene::Course* course = nullptr;
  std::string course_dir;
  RenderScene scene;  // a copy of *course with what it references, read when the references change
  std::set<std::string> scene_files;
  std::optional<double> scene_time;
  bool drew_marks = false;  // the renderer's overlays hold motion marks
  std::optional<scene::ItemRef> selection;
  std::vector<scene::ItemRef> highlighted;
  Overlays overlays;
  std::vector<Polyline> ghost;
  std::optional<TriangleMesh> aircraft_mesh;
  bool aircraft_dirty = false;
  Camera camera;
  std::optional<ViewPreset> fitted;  // the preset the camera still shows untouched: refit on resize
  ViewportTool* tool = nullptr;
  std::unique_ptr<Renderer> renderer;
  // What the renderer has not seen yet; applied in paintGL, where the context is current.
  bool scene_dirty = true, course_dirty = true, overlays_dirty = true, decorations_dirty = true;
  QPointF last_mouse;
  bool navigating = false;
};

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent), impl_(std::make_unique<Impl>()) {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  // Not forward-compatible, so wide lines (paths, labels) stay available as in the EGL context.
  format.setOption(QSurfaceFormat::DeprecatedFunctions);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  setFormat(format);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 150);
}

Viewport::~Viewport() {
  if (impl_->renderer) {
    makeCurrent();
    impl_->renderer.reset();
    doneCurrent();
  }
}

void Viewport::set_course(const scene::Course* course, const std::string& course_dir) {
  impl_->course = course;
  impl_->course_dir = course_dir;
  impl_->scene = course ? make_render_scene(course_drawn_at(*course, impl_->scene_time), course_dir) : RenderScene{};
  impl_->scene_files = course ? referenced_files(*course) : std::set<std::string>{};
  impl_->scene_dirty = true;
  fit_to_course();
  emit scene_problems_changed();
}

const std::vector<std::string>& Viewport::scene_problems() const { return impl_->scene.problems; }

std::size_t Viewport::drawn_voxels() const { return impl_->scene.voxels.size(); }

const std::vector<Voxel>& Viewport::voxels() const { return impl_->scene.voxels; }

void Viewport::course_changed() {
  if (!impl_->course) return;
  const scene::Course& c = *impl_->course;
  if (referenced_files(c) != impl_->scene_files) {
    set_course(impl_->course, impl_->course_dir);
    return;
  }
  // The map's leaves are placed in the world and clipped to it: moved, or in another world, it is read again.
  if (c.octomap != impl_->scene.course.octomap || (c.octomap && !(c.world == impl_->scene.course.world))) {
    impl_->scene = make_render_scene(c, impl_->course_dir);
    impl_->scene_dirty = true;
    update();
    emit scene_problems_changed();
    return;
  }
  impl_->scene.course = course_drawn_at(c, impl_->scene_time);
  impl_->course_dirty = true;
  update();
}

void Viewport::set_scene_time(std::optional<double> t) {
  if (t == impl_->scene_time) return;
  impl_->scene_time = t;
  if (!impl_->course || !has_motion(*impl_->course)) return;
  impl_->scene.course = course_drawn_at(*impl_->course, t);
  impl_->course_dirty = true;
  update();
}

std::optional<double> Viewport::scene_time() const { return impl_->scene_time; }

const scene::Course& Viewport::drawn_course() const { return impl_->scene.course; }

void Viewport::set_selection(std::optional<scene::ItemRef> item) {
  impl_->selection = item;
  impl_->decorations_dirty = true;
  update();
}

void Viewport::set_highlighted(const std::vector<scene::ItemRef>& items) {
  impl_->highlighted = items;
  impl_->decorations_dirty = true;
  update();
}

void Viewport::set_overlays(Overlays overlays) {
  impl_->overlays = std::move(overlays);
  impl_->overlays_dirty = true;
  update();
}

void Viewport::set_ghost(std::vector<Polyline> lines) {
  if (lines.empty() && impl_->ghost.empty()) return;
  impl_->ghost = std::move(lines);
  impl_->overlays_dirty = true;
  update();
}

const std::vector<Polyline>& Viewport::ghost() const { return impl_->ghost; }

void Viewport::set_aircraft_mesh(TriangleMesh mesh) {
  impl_->aircraft_mesh = std::move(mesh);
  impl_->aircraft_dirty = true;
  update();
}

void Viewport::set_tool(ViewportTool* tool) { impl_->tool = tool; }

void Viewport::fit_to_course() { set_view(ViewPreset::iso); }

void Viewport::set_view(ViewPreset preset) {
  const double aspect = static_cast<double>(std::max(1, width())) / std::max(1, height());
  impl_->camera = fit_camera(course_extent(impl_->scene.course), preset, aspect);
  impl_->fitted = preset;
  update();
}

void Viewport::frame(const Eigen::AlignedBox3d& box) {
  constexpr double kMinFramedSize = 10.0;  // a single node or a small gate still fills a sensible part of the view
  Eigen::AlignedBox3d grown = box;
  const Eigen::Vector3d half = (box.sizes().cwiseMax(kMinFramedSize) - box.sizes()) / 2.0;
  grown.min() -= half;
  grown.max() += half;
  const double aspect = static_cast<double>(std::max(1, width())) / std::max(1, height());
  impl_->camera = framed(impl_->camera, grown, aspect);
  impl_->fitted.reset();
  update();
}

std::optional<Eigen::AlignedBox3d> Viewport::overlays_extent() const {
  const Overlays& o = impl_->overlays;
  Eigen::AlignedBox3d box;
  for (const Polyline& line : o.polylines)
    for (const auto& p : line.points) box.extend(p.cast<double>());
  for (const auto& p : o.segments) box.extend(p.cast<double>());
  for (const auto& p : o.points) box.extend(p.cast<double>());
  if (o.aircraft_position) box.extend(*o.aircraft_position);
  if (box.isEmpty()) return std::nullopt;
  return box;
}

const Overlays& Viewport::overlays() const { return impl_->overlays; }

bool Viewport::frame_overlays() {
  const auto box = overlays_extent();
  if (!box) return false;
  frame(*box);
  return true;
}

bool Viewport::frame_selection() {
  if (!impl_->selection || !scene::item_exists(impl_->scene.course, *impl_->selection)) return false;
  frame(item_extent(impl_->scene, *impl_->selection));
  return true;
}

const Camera& Viewport::camera() const { return impl_->camera; }

void Viewport::set_camera(const Camera& camera) {
  impl_->camera = camera;
  impl_->fitted.reset();
  update();
}

Ray Viewport::pick_ray(const QPointF& widget_pos) const {
  return impl_->camera.ray(widget_pos.x(), widget_pos.y(), {std::max(1, width()), std::max(1, height())});
}

std::optional<scene::ItemRef> Viewport::pick_item(const QPointF& widget_pos) const {
  const auto hit = pick(impl_->scene, pick_ray(widget_pos));
  return hit ? std::optional(hit->item) : std::nullopt;
}

std::optional<Eigen::Vector3d> Viewport::pick_on_plane(const QPointF& widget_pos, double height) const {
  const Ray ray = pick_ray(widget_pos);
  const auto t = intersect_plane_z(ray, height);
  return t ? std::optional<Eigen::Vector3d>(ray.origin + *t * ray.direction) : std::nullopt;
}

std::optional<QPointF> Viewport::project(const Eigen::Vector3d& world) const {
  const auto p = impl_->camera.project(world, {std::max(1, width()), std::max(1, height())});
  return p ? std::optional(QPointF(p->x(), p->y())) : std::nullopt;
}

void Viewport::initializeGL() {
  try {
    impl_->renderer = std::make_unique<Renderer>();
  } catch (const std::exception& e) {
    qWarning("Viewport: %s", e.what());
    return;
  }
  impl_->scene_dirty = impl_->overlays_dirty = impl_->decorations_dirty = true;
  impl_->aircraft_dirty = impl_->aircraft_mesh.has_value();
  // The context can go away before the widget (re-parenting): free GL objects while it is still current.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    impl_->renderer.reset();
    doneCurrent();
  });
}

// A course framed before the widget had its final size (set_course on a hidden widget) is framed again.
void Viewport::resizeGL(int, int) {
  if (impl_->fitted) set_view(*impl_->fitted);
}

void Viewport::paintGL() {
  Impl& v = *impl_;
  if (!v.renderer) return;
  if (v.scene_dirty) {
    v.renderer->set_scene(v.scene);
  } else if (v.course_dirty) {
    v.renderer->set_course(v.scene.course);
  }
  // Over the tool's overlays: the moving obstacles' paths and the selected one's waypoint handles (of the
  // course as edited, not as drawn at the scene time), then the tool's ghost.
  // A course without moving obstacles uploads the overlays as they are, and only when they changed (a
  // search tree of 100,000 segments is not copied for a selection).
  if (v.overlays_dirty || v.course_dirty || v.scene_dirty || v.decorations_dirty) {
    const MotionMarks marks = v.course ? motion_marks(*v.course, v.selection) : MotionMarks{};
    const bool has_marks = !marks.paths.empty() || !marks.handles.empty();
    if (!has_marks && v.ghost.empty() && (v.overlays_dirty || v.drew_marks)) {
      v.renderer->set_overlays(v.overlays);
    } else if (has_marks || v.overlays_dirty || v.drew_marks) {
      Overlays drawn = with_marks(v.overlays, marks);
      drawn.polylines.insert(drawn.polylines.end(), v.ghost.begin(), v.ghost.end());
      v.renderer->set_overlays(drawn);
    }
    v.drew_marks = has_marks;
  }
  if (v.aircraft_dirty) v.renderer->set_aircraft_mesh(*v.aircraft_mesh);
  v.aircraft_dirty = false;
  if (v.decorations_dirty) {
    v.renderer->set_selection(v.selection);
    v.renderer->set_highlighted(v.highlighted);
  }
  v.scene_dirty = v.course_dirty = v.overlays_dirty = v.decorations_dirty = false;
  const qreal dpr = devicePixelRatioF();
  v.renderer->render(v.camera, {std::max(1, static_cast<int>(std::lround(width() * dpr))),
                                std::max(1, static_cast<int>(std::lround(height() * dpr)))});
  emit frame_rendered();
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  if (impl_->tool && impl_->tool->mouse_press(*this, event)) return;
  impl_->last_mouse = event->position();
  impl_->navigating = true;
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  if (impl_->tool && impl_->tool->mouse_move(*this, event)) return;
  if (!impl_->navigating) return;
  const QPointF d = event->position() - impl_->last_mouse;
  impl_->last_mouse = event->position();
  const bool pan = (event->buttons() & Qt::MiddleButton) ||
                   ((event->buttons() & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
  if (pan) {
    impl_->camera.pan(d.x(), d.y(), {std::max(1, width()), std::max(1, height())});
  } else if (event->buttons() & Qt::LeftButton) {
    impl_->camera.orbit(-d.x() * kOrbitRadPerPx, d.y() * kOrbitRadPerPx);
  } else {
    return;
  }
  impl_->fitted.reset();
  update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
  impl_->navigating = false;
  if (impl_->tool) impl_->tool->mouse_release(*this, event);
}

void Viewport::wheelEvent(QWheelEvent* event) {
  impl_->camera.zoom_at(std::pow(kZoomPerWheelStep, event->angleDelta().y() / 120.0), event->position().x(),
                        event->position().y(), {std::max(1, width()), std::max(1, height())});
  impl_->fitted.reset();
  update();
}

void Viewport::keyPressEvent(QKeyEvent* event) {
  if (impl_->tool && impl_->tool->key_press(*this, event)) return;
  if (event->key() == Qt::Key_F) {
    fit_to_course();
    return;
  }
  QOpenGLWidget::keyPressEvent(event);
}

}  // namespace slalom::ui
