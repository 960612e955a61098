#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QImage>
#include <QWidget>

#include "slalom/scene/course.hpp"
#include "slalom/ui/editor/click_tool.hpp"
#include "slalom/ui/debugger/lattice_inspector.hpp"

#include <functional>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;

namespace slalom::ui {

// The lattice inspector dock: the course's lattice under a switchable vertical policy; pick a cell (by
// index or by clicking in the view, at the cell's height) and a parent direction to see the allowed next
// moves, the cell size, the turning circles and the connections around it, and a slice of the
// cost-to-go table for that parent as a heat map (in the view and as an image in the dock).
class LatticeInspectorDock : public QWidget {
  Q_OBJECT

 public:
  using ShowOverlays = std::function<void(Overlays)>;
  explicit LatticeInspectorDock(ShowOverlays show, QWidget* parent = nullptr);

  void set_course(const scene::Course& course);
  void set_policy(planning::VerticalPolicy policy);
  void set_parent(planning::Direction26 parent);
  void set_cell(const Eigen::Vector3i& cell);
  void set_slice(bool shown, int normal_axis = 2, int level = 0);

  ViewportTool* pick_tool() { return &pick_tool_; }
  const LatticeInspector* inspector() const { return inspector_ ? &*inspector_ : nullptr; }
  const std::optional<CostSlice>& slice() const { return slice_; }
  const QImage& heat_map() const { return heat_map_; }
  QString info_text() const;

 private:
  void refresh();

  ShowOverlays show_;
  std::optional<LatticeInspector> inspector_;
  std::optional<CostSlice> slice_;
  QImage heat_map_;
  ClickTool pick_tool_;

  QComboBox* policy_box_;
  QComboBox* parent_box_;
  QSpinBox* cell_[3];
  QCheckBox* slice_box_;
  QComboBox* plane_box_;
  QSpinBox* level_box_;
  QLabel* info_;
  QLabel* image_;
};

// The slice as an image, `cell_px` pixels per cell, blue (cheap) to red; unreachable cells dark grey.
// Row 0 at the top is the largest b, so the image reads like the top view.
QImage cost_slice_image(const CostSlice& slice, int cell_px);

}  // namespace slalom::ui
