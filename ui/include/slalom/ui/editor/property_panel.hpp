#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QWidget>

#include "slalom/scene/document.hpp"

#include <functional>
#include <vector>

class QDoubleSpinBox;
class QFormLayout;
class QLabel;

namespace slalom::ui {

// Exact values of the selected item (a dock's content). Editing one field changes only that field of
// the item, as one undoable step; fields that were not touched keep their full precision.
// Field widgets are named "<kind>.<field>" (gate.radius, box.max.z, sphere.known ...) for tests and
// style sheets. A box or sphere that moves shows its motion too: speed, loop and each waypoint
// (sphere.motion.speed, box.motion.waypoints[1].x ...), with buttons that add and remove waypoints.
class PropertyPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PropertyPanel(scene::CourseDocument& document, QWidget* parent = nullptr);
  ~PropertyPanel() override;

 private:
  struct Field {
    QWidget* widget;
    std::function<void()> load;  // course -> widget
  };
  void rebuild();
  void reload();
  void add_motion(const QString& kind);
  // What decides which fields are shown: the item, whether it moves and its number of waypoints.
  int layout_signature() const;
  QDoubleSpinBox* add_number(const QString& name, const QString& label, std::function<double(const scene::ItemValue&)> get,
                  std::function<void(scene::ItemValue&, double)> set);
  void add_vector(const QString& name, const QString& label, std::function<Eigen::Vector3d(const scene::ItemValue&)> get,
                  std::function<void(scene::ItemValue&, const Eigen::Vector3d&)> set);
  void add_text(const QString& name, const QString& label, std::function<std::string(const scene::ItemValue&)> get,
                std::function<void(scene::ItemValue&, const std::string&)> set);
  void add_flag(const QString& name, const QString& label, std::function<bool(const scene::ItemValue&)> get,
                std::function<void(scene::ItemValue&, bool)> set);
  void commit(const QString& step, const std::function<void(scene::ItemValue&)>& edit);  // step: the undo name

  scene::CourseDocument& document_;
  QFormLayout* form_;
  QLabel* title_;
  std::vector<Field> fields_;
  std::optional<scene::ItemRef> shown_;
  int shown_signature_ = -1;
  bool loading_ = false;
  scene::Notifier<scene::Change>::Subscription on_change_;
  scene::Notifier<std::optional<scene::ItemRef>>::Subscription on_selection_;
};

}  // namespace slalom::ui
