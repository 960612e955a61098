#pragma once

// The flight's world with obstacles the user drops while the aircraft flies (the playback's inject
// tool). They are unknown: the runtime senses them like the course's own unknown obstacles. No Qt.

#include "slalom/scene/analytic_space.hpp"
#include "slalom/scene/sensed_environment.hpp"

#include "slalom/planning/runtime/sensed_world.hpp"

#include <mutex>
#include <variant>
#include <vector>

namespace slalom::ui {

using InjectedShape = std::variant<scene::BoxShape, scene::SphereShape>;

struct InjectedObstacle {
  InjectedShape shape;
  bool sensed = false;
};

// Distance from p to the shape, 0 inside.
double distance(const InjectedShape& shape, const Eigen::Vector3d& p);

// A SensedWorld over a course's environment plus injected obstacles. inject() and injected() may be
// called from any thread while the runtime's thread calls sense() and known(): injections wait in a
// queue that sense() takes in, so the map the planners read only changes inside sense(), as the
// runtime expects.
class InjectableWorld final : public planning::runtime::SensedWorld {
 public:
  explicit InjectableWorld(scene::Environment environment);

  void inject(const InjectedShape& shape);
  // Every injected obstacle so far (queued ones as not sensed), in injection order.
  std::vector<InjectedObstacle> injected() const;

  bool sense(const Eigen::Vector3d& position, double range) override;
  const planning::SpaceQuery& known() const override { return known_; }
  const scene::Environment& environment() const { return environment_.environment(); }

 private:
  // The environment's map and the sensed injected shapes: free where both are free.
  class Known final : public planning::SpaceQuery {
   public:
    Known(const planning::SpaceQuery& environment, const scene::AnalyticSpace& injected)
        : environment_(&environment), injected_(&injected) {}
    bool point_free(const Eigen::Vector3d& p) const override;
    double clearance(const Eigen::Vector3d& p, double max_distance) const override;
    bool segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const override;

   private:
    const planning::SpaceQuery* environment_;
    const scene::AnalyticSpace* injected_;
  };

  scene::SensedEnvironment environment_;
  scene::AnalyticSpace sensed_shapes_;
  Known known_;
  std::vector<InjectedObstacle> obstacles_;  // owned by the runtime's thread (sense())
  mutable std::mutex mutex_;                 // guards queue_ and obstacles_'s sensed flags for injected()
  std::vector<InjectedShape> queue_;
};

}  // namespace slalom::ui
