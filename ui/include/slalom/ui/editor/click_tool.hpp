#pragma once

#include "slalom/ui/render/viewport.hpp"

#include <QPointF>

#include <functional>

namespace slalom::ui {

// A tool for one left click (without Shift, which still pans): the playback's inject tool and the local
// debugger's node picking. `click` returns whether it used the click; unused clicks drive the camera.
class ClickTool final : public ViewportTool {
 public:
  using Click = std::function<bool(Viewport& view, const QPointF& widget_pos)>;
  explicit ClickTool(Click click) : click_(std::move(click)) {}

  bool mouse_press(Viewport& view, QMouseEvent* event) override;

 private:
  Click click_;
};

}  // namespace slalom::ui
