#include "slalom/ui/editor/click_tool.hpp"

#include <QMouseEvent>

namespace slalom::ui {

bool ClickTool::mouse_press(Viewport& view, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier)) return false;
  return click_(view, event->position());
}

}  // namespace slalom::ui
