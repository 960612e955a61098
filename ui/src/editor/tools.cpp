#include "slalom/ui/editor/tools.hpp"

#include <QKeyEvent>
#include <QMouseEvent>

#include <cmath>
#include <numbers>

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

}  // namespace

std::optional<Eigen::Vector3d> SelectMoveTool::on_drag_plane(const Viewport& view, const QPointF& pos,
                                                            const Drag& drag) const {
  const Eigen::Vector3d anchor = scene::item_anchor(drag.start);
  if (drag.mode == Mode::height) return meet_plane(view.pick_ray(pos), anchor, drag.plane_normal);
  return view.pick_on_plane(pos, anchor.z());
}

bool SelectMoveTool::mouse_press(Viewport& view, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  finish();
  const auto hit = view.pick_item(event->position());
  document_.set_selection(hit);
  if (!hit) return false;

  scene::ItemValue start = scene::item_value(document_.course(), *hit);
  Mode mode = Mode::plane;
  if (event->modifiers() & Qt::ShiftModifier) mode = Mode::height;
  if ((event->modifiers() & Qt::ControlModifier) && yaw_of(start) != nullptr) mode = Mode::yaw;
  Eigen::Vector3d facing = -view.pick_ray(event->position()).direction;
  facing.z() = 0;
  if (facing.norm() < 1e-6) facing = Eigen::Vector3d::UnitX();  // looking straight down: any vertical plane
  Drag drag{*hit, start, mode, event->position(), Eigen::Vector3d::Zero(), facing.normalized()};
  if (mode != Mode::yaw) {
    const auto grab = on_drag_plane(view, event->position(), drag);
    if (!grab) return true;  // selected, but the plane is edge-on: nothing to drag
    drag.grab = *grab;
  }
  drag_ = drag;
  document_.begin_transaction(mode == Mode::yaw ? "Rotate" : "Move");
  return true;
}

bool SelectMoveTool::mouse_move(Viewport& view, QMouseEvent* event) {
  if (!drag_) return false;
  scene::ItemValue value = drag_->start;
  if (drag_->mode == Mode::yaw) {
    double* yaw = yaw_of(value);
    const double turned = *yaw - (event->position().x() - drag_->press.x()) * kYawDegPerPixel;
    *yaw = std::remainder(turned, 360.0);
  } else {
    const auto now = on_drag_plane(view, event->position(), *drag_);
    if (!now) return true;
    Eigen::Vector3d delta = *now - drag_->grab;
    if (drag_->mode == Mode::plane) delta.z() = 0;
    if (drag_->mode == Mode::height) delta.head<2>().setZero();
    value = scene::translated(value, delta);
  }
  document_.execute(std::make_unique<scene::ReplaceItem>("Move", drag_->item, value, true));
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

bool AddTool::mouse_press(Viewport& view, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return false;
  const auto point = view.pick_on_plane(event->position(), working_height_());
  if (!point) return true;
  document_.execute(make_(document_.course(), *point));
  const auto& c = document_.course();
  const int count = kind_ == scene::ItemRef::Kind::gate ? static_cast<int>(c.gates.size())
                                                         : static_cast<int>(c.obstacles.size());
  document_.set_selection(scene::ItemRef{kind_, count - 1});
  return true;
}

std::unique_ptr<scene::Command> new_gate_at(const scene::Course& course, const Eigen::Vector3d& point) {
  const Eigen::Vector3d previous = course.gates.empty() ? course.start.position : course.gates.back().position;
  const Eigen::Vector2d away = (point - previous).head<2>();
  scene::Gate gate;
  gate.position = point;
  gate.yaw_deg = away.norm() > 1e-9 ? std::atan2(away.y(), away.x()) * 180.0 / std::numbers::pi : 0.0;
  return scene::add_gate(course, gate);
}

std::unique_ptr<scene::Command> new_box_at(const scene::Course& course, const Eigen::Vector3d& point) {
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(10.0);
  return scene::add_obstacle(course, scene::Obstacle{scene::BoxShape{point - half, point + half}, true});
}

std::unique_ptr<scene::Command> new_sphere_at(const scene::Course& course, const Eigen::Vector3d& point) {
  return scene::add_obstacle(course, scene::Obstacle{scene::SphereShape{point, 10.0}, true});
}

}  // namespace slalom::ui
