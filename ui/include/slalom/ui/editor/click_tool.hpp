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
  using Hover = std::function<void(Viewport& view, const QPointF& widget_pos)>;  // e.g. a preview under the cursor
  explicit ClickTool(Click click, Hover hover = {}) : click_(std::move(click)), hover_(std::move(hover)) {}

  bool mouse_press(Viewport& view, QMouseEvent* event) override;
  bool mouse_move(Viewport& view, QMouseEvent* event) override;

 private:
  Click click_;
  Hover hover_;
};

}  // namespace slalom::ui
