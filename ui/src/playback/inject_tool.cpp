#include "slalom/ui/inject_tool.hpp"

#include <QMouseEvent>

namespace slalom::ui {

bool InjectTool::mouse_press(Viewport& view, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier)) return false;
  const std::optional<double> height = height_();
  if (!height) return false;
  const auto point = view.pick_on_plane(event->position(), *height);
  if (!point) return false;
  drop_(*point);
  return true;
}

}  // namespace slalom::ui
