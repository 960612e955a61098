#include "slalom/ui/editor/click_tool.hpp"

#include <QMouseEvent>

namespace slalom::ui {

bool ClickTool::mouse_press(Viewport& view, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier)) return false;
  return click_(view, event->position());
}

bool ClickTool::mouse_move(Viewport& view, QMouseEvent* event) {
  if (hover_ && event->buttons() == Qt::NoButton) hover_(view, event->position());
  return false;  // the camera still gets drags
}

}  // namespace slalom::ui
