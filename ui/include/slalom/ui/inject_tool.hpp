#pragma once

#include "slalom/ui/viewport.hpp"

#include <Eigen/Core>

#include <functional>
#include <optional>

namespace slalom::ui {

// The playback's inject tool: a left click drops an obstacle where the pick ray meets the horizontal
// plane at the aircraft's height. Shift+click and the other buttons still drive the camera.
class InjectTool final : public ViewportTool {
 public:
  using Height = std::function<std::optional<double>()>;  // nullopt: nothing flies, the click is declined
  using Drop = std::function<void(const Eigen::Vector3d& centre)>;
  InjectTool(Height height, Drop drop) : height_(std::move(height)), drop_(std::move(drop)) {}

  bool mouse_press(Viewport& view, QMouseEvent* event) override;

 private:
  Height height_;
  Drop drop_;
};

}  // namespace slalom::ui
