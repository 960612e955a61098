#include "slalom/ui/playback/injected_traffic.hpp"

#include <type_traits>

namespace slalom::ui {

Eigen::Vector3d InjectedTraffic::from() const {
  if (const auto* s = std::get_if<scene::SphereShape>(&shape)) return s->center;
  const auto& b = std::get<scene::BoxShape>(shape);
  return (b.min + b.max) / 2.0;
}

planning::ObstacleMotion InjectedTraffic::motion() const {
  const Eigen::Vector3d a = from();
  const Eigen::Vector3d d = to - a;
  // Had it been moving since t = 0 it would have started this far back along its heading.
  const Eigen::Vector3d before = d.norm() > 0.0 ? Eigen::Vector3d(a - d.normalized() * speed_mps * appears_at_s) : a;
  return planning::ObstacleMotion(before, {a, to}, speed_mps, false);
}

planning::MovingObstacle InjectedTraffic::as_traffic(std::size_t id) const {
  planning::MovingShape moving;
  if (const auto* s = std::get_if<scene::SphereShape>(&shape)) {
    moving = planning::MovingShape::sphere(s->radius);
  } else {
    const auto& b = std::get<scene::BoxShape>(shape);
    moving = planning::MovingShape::box((b.max - b.min) / 2.0);
  }
  return {id, moving, motion(), false};
}

InjectedShape InjectedTraffic::shape_at(double t) const {
  const Eigen::Vector3d shift = t > appears_at_s ? Eigen::Vector3d(motion().position_at(t) - from()) : Eigen::Vector3d::Zero();
  InjectedShape moved = shape;
  std::visit(
      [&](auto& s) {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, scene::SphereShape>) {
          s.center += shift;
        } else {
          s.min += shift;
          s.max += shift;
        }
      },
      moved);
  return moved;
}

}  // namespace slalom::ui
