#include "slalom/ui/editor/tools.hpp"

#include "slalom/ui/render/motion_marks.hpp"

#include <QKeyEvent>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace slalom::ui {
namespace {

double* yaw_of(scene::ItemValue& value) {
  if (auto* gate = std::get_if<scene::Gate>(&value)) return &gate->yaw_deg;
  if (auto* start = std::get_if<scene::StartPose>(&value)) return &start->yaw_deg;
  return nullptr;
}

std::optional<Eigen::Vector3d> meet_plane(const Ray& ray, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const double denom = ray.direction.dot(normal);
  if (std::abs(denom) < 1e-9) return std::nullopt;
  const double t = (point - ray.origin).dot(normal) / denom;
  if (t <= 0) return std::nullopt;
  return ray.origin + t * ray.direction;
}

constexpr double kCentimetre = 0.01;
const Eigen::Vector4f kGhost(0.55f, 0.9f, 1.0f, 1.0f);

double round_to(double value, double step) { return std::round(value / step) * step; }

std::vector<Eigen::Vector3f> circle(const Eigen::Vector3d& centre, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                                    double radius) {
  constexpr int kSegments = 48;
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSegments;
    points.push_back((centre + radius * (std::cos(a) * u + std::sin(a) * v)).cast<float>());
  }
  return points;
}

}  // namespace

Eigen::Vector3d snapped(const Eigen::Vector3d& point, const Snap& snap) {
  const double step = snap.on && snap.step_m > 0 ? snap.step_m : kCentimetre;
  return point.unaryExpr([step](double x) { return round_to(x, step); });
}

double snapped_heading(double yaw_deg, const Snap& snap) {
  if (!snap.on || snap.heading_deg <= 0) return yaw_deg;
  return std::remainder(round_to(yaw_deg, snap.heading_deg), 360.0);
}

Eigen::Vector3d inside_world(const scene::WorldBounds& world, const Eigen::Vector3d& point, double margin) {
  Eigen::Vector3d p = point;
  for (int i = 0; i < 3; ++i) {
    const double lo = world.min[i] + margin, hi = world.max[i] - margin;
    p[i] = lo <= hi ? std::clamp(p[i], lo, hi) : (world.min[i] + world.max[i]) / 2.0;
  }
  return p;
}

std::vector<Polyline> outline_of(const scene::ItemValue& value, const Eigen::Vector4f& rgba) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  std::vector<Polyline> lines;
  if (const auto* gate = std::get_if<scene::Gate>(&value)) {
    const double yaw = gate->yaw_deg * std::numbers::pi / 180.0;
    const Eigen::Vector3d side(-std::sin(yaw), std::cos(yaw), 0.0);  // the ring faces the gate's heading
    lines.push_back({circle(gate->position, side, z, gate->radius), rgba});
    const Eigen::Vector3d ahead(std::cos(yaw), std::sin(yaw), 0.0);
    lines.push_back({{gate->position.cast<float>(), (gate->position + 1.5 * gate->radius * ahead).cast<float>()}, rgba});
  } else if (const auto* obstacle = std::get_if<scene::Obstacle>(&value)) {
    if (const auto* box = std::get_if<scene::BoxShape>(&obstacle->shape)) {
      const Eigen::AlignedBox3d b(box->min, box->max);
      const auto c = [&](int i) { return b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)).cast<float>().eval(); };
      lines.push_back({{c(0), c(1), c(3), c(2), c(0), c(4), c(5), c(7), c(6), c(4)}, rgba});
      for (const auto& [a, e] : {std::pair{1, 5}, std::pair{3, 7}, std::pair{2, 6}}) lines.push_back({{c(a), c(e)}, rgba});
    } else if (const auto* sphere = std::get_if<scene::SphereShape>(&obstacle->shape)) {
      lines.push_back({circle(sphere->center, x, y, sphere->radius), rgba});
      lines.push_back({circle(sphere->center, x, z, sphere->radius), rgba});
      lines.push_back({circle(sphere->center, y, z, sphere->radius), rgba});
    }
  }
  return lines;
}

Eigen::Vector3d SelectMoveTool::Drag::anchor() const {
  if (waypoint) return std::get<scene::Obstacle>(start).motion->waypoints[*waypoint];
  return scene::item_anchor(start);
}

std::optional<Eigen::Vector3d> SelectMoveTool::on_drag_plane(const Viewport& view, const QPointF& pos,
                                                            const Drag& drag) const {
  const Eigen::Vector3d anchor = drag.anchor();
  if (drag.mode == Mode::height) return meet_plane(view.pick_ray(pos), anchor, drag.plane_normal);
  return view.pick_on_plane(pos, anchor.z());
}

std::optional<std::size_t> SelectMoveTool::handle_at(const Viewport& view, const QPointF& pos) const {
  const std::vector<Eigen::Vector3d> handles = waypoint_handles(document_.course(), document_.selection());
  std::optional<std::size_t> best;
  double best_px = kHandlePx;
  for (std::size_t k = 0; k < handles.size(); ++k) {
    const auto at = view.project(handles[k]);
    if (!at) continue;
    const double px = std::hypot(at->x() - pos.x(), at->y() - pos.y());
    if (px <= best_px) best_px = px, best = k;
  }
  return best;
}

bool SelectMoveTool::mouse_press(Viewport& view, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  finish();
  const std::optional<std::size_t> waypoint = handle_at(view, event->position());
  const auto hit = waypoint ? document_.selection() : view.pick_item(event->position());
  document_.set_selection(hit);
  if (!hit) return false;

  scene::ItemValue start = scene::item_value(document_.course(), *hit);
  Mode mode = Mode::plane;
  if (event->modifiers() & Qt::ShiftModifier) mode = Mode::height;
  if (!waypoint && (event->modifiers() & Qt::ControlModifier) && yaw_of(start) != nullptr) mode = Mode::yaw;
  Eigen::Vector3d facing = -view.pick_ray(event->position()).direction;
  facing.z() = 0;
  if (facing.norm() < 1e-6) facing = Eigen::Vector3d::UnitX();  // looking straight down: any vertical plane
  Drag drag{*hit, start, mode, event->position(), Eigen::Vector3d::Zero(), facing.normalized(), waypoint};
  if (mode != Mode::yaw) {
    const auto grab = on_drag_plane(view, event->position(), drag);
    if (!grab) return true;  // selected, but the plane is edge-on: nothing to drag
    drag.grab = *grab;
  }
  drag_ = drag;
  document_.begin_transaction(mode == Mode::yaw ? "Rotate" : waypoint ? "Move waypoint" : "Move");
  return true;
}

bool SelectMoveTool::mouse_move(Viewport& view, QMouseEvent* event) {
  if (!drag_) return false;
  scene::ItemValue value = drag_->start;
  if (drag_->mode == Mode::yaw) {
    double* yaw = yaw_of(value);
    const double turned = *yaw - (event->position().x() - drag_->press.x()) * kYawDegPerPixel;
    *yaw = snapped_heading(std::remainder(turned, 360.0), snap());
  } else {
    const auto now = on_drag_plane(view, event->position(), *drag_);
    if (!now) return true;
    Eigen::Vector3d delta = *now - drag_->grab;
    if (drag_->mode == Mode::plane) delta.z() = 0;
    if (drag_->mode == Mode::height) delta.head<2>().setZero();
    // The anchor lands on the grid (or the centimetre) in the directions it moves.
    const Eigen::Vector3d from = drag_->anchor();
    Eigen::Vector3d to = snapped(from + delta, snap());
    for (int i = 0; i < 3; ++i) {
      if (delta[i] == 0.0) to[i] = from[i];
    }
    if (drag_->waypoint) {
      std::get<scene::Obstacle>(value).motion->waypoints[*drag_->waypoint] = to;
    } else {
      value = scene::translated(value, to - from);
    }
  }
  document_.execute(std::make_unique<scene::ReplaceItem>(drag_->waypoint ? "Move waypoint" : "Move", drag_->item, value, true));
  return true;
}

bool SelectMoveTool::mouse_release(Viewport& view, QMouseEvent* event) {
  if (!drag_ || event->button() != Qt::LeftButton) return false;
  mouse_move(view, event);
  finish();
  return true;
}

bool SelectMoveTool::key_press(Viewport&, QKeyEvent* event) {
  if (!drag_ || event->key() != Qt::Key_Escape) return false;
  drag_.reset();
  document_.cancel_transaction();
  return true;
}

void SelectMoveTool::finish() {
  if (!drag_) return;
  drag_.reset();
  document_.commit_transaction();
}

std::optional<Eigen::Vector3d> AddTool::placement(const Viewport& view, const QPointF& pos) const {
  const auto point = view.pick_on_plane(pos, working_height_());
  if (!point) return std::nullopt;
  const scene::WorldBounds& world = document_.course().world;
  return snapped(inside_world(world, *point, 0.0), snap_ ? snap_() : Snap{});
}

std::unique_ptr<scene::Command> AddTool::command_at(const Eigen::Vector3d& point) const {
  return make_(document_.course(), point, snap_ ? snap_() : Snap{});
}

bool AddTool::mouse_press(Viewport& view, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  const auto point = placement(view, event->position());
  if (!point) return true;
  document_.execute(command_at(*point));
  const auto& c = document_.course();
  const int count = kind_ == scene::ItemRef::Kind::gate ? static_cast<int>(c.gates.size())
                                                         : static_cast<int>(c.obstacles.size());
  document_.set_selection(scene::ItemRef{kind_, count - 1});
  return true;
}

// The ghost: the item the click would add, applied to a copy of the course.
bool AddTool::mouse_move(Viewport& view, QMouseEvent* event) {
  const auto point = placement(view, event->position());
  ghost_view_ = &view;
  if (!point) {
    view.set_ghost({});
    return false;
  }
  scene::Course preview = document_.course();
  const auto changes = command_at(*point)->apply(preview);
  std::vector<Polyline> ghost;
  for (const scene::Change& change : changes) {
    if (change.kind == scene::Change::Kind::item_added && change.item) ghost = outline_of(scene::item_value(preview, *change.item), kGhost);
  }
  view.set_ghost(std::move(ghost));
  return false;  // the camera may still use the move (a drag)
}

void AddTool::finish() {
  if (ghost_view_ != nullptr) deactivate(*ghost_view_);
}

void AddTool::deactivate(Viewport& view) {
  view.set_ghost({});
  ghost_view_ = nullptr;
}

std::unique_ptr<scene::Command> new_gate_at(const scene::Course& course, const Eigen::Vector3d& point, const Snap& snap) {
  const Eigen::Vector3d previous = course.gates.empty() ? course.start.position : course.gates.back().position;
  const Eigen::Vector2d away = (point - previous).head<2>();
  scene::Gate gate;
  gate.position = point;
  gate.yaw_deg = away.norm() > 1e-9 ? std::atan2(away.y(), away.x()) * 180.0 / std::numbers::pi : 0.0;
  gate.yaw_deg = snap.on ? snapped_heading(gate.yaw_deg, snap) : std::round(gate.yaw_deg * 100.0) / 100.0;
  // The whole ring inside the world.
  gate.position = snapped(inside_world(course.world, point, gate.radius), snap);
  if (!course.world.contains(gate.position)) gate.position = inside_world(course.world, point, gate.radius);
  return scene::add_gate(course, gate);
}

std::unique_ptr<scene::Command> new_box_at(const scene::Course& course, const Eigen::Vector3d& point, const Snap& snap) {
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(10.0);
  const Eigen::Vector3d centre = snapped(inside_world(course.world, point, 0.0), snap);
  return scene::add_obstacle(course, scene::Obstacle{scene::BoxShape{centre - half, centre + half}, true});
}

std::unique_ptr<scene::Command> new_sphere_at(const scene::Course& course, const Eigen::Vector3d& point, const Snap& snap) {
  const Eigen::Vector3d centre = snapped(inside_world(course.world, point, 0.0), snap);
  return scene::add_obstacle(course, scene::Obstacle{scene::SphereShape{centre, 10.0}, true});
}

}  // namespace slalom::ui
