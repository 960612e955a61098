#include "slalom/ui/editor/property_panel.hpp"

#include "slalom/ui/editor/tools.hpp"
#include "slalom/ui/render/motion_marks.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <memory>

namespace slalom::ui {
namespace {

using scene::ItemValue;

scene::Gate& gate(ItemValue& v) { return std::get<scene::Gate>(v); }
const scene::Gate& gate(const ItemValue& v) { return std::get<scene::Gate>(v); }
scene::StartPose& start(ItemValue& v) { return std::get<scene::StartPose>(v); }
const scene::StartPose& start(const ItemValue& v) { return std::get<scene::StartPose>(v); }
scene::Obstacle& obstacle(ItemValue& v) { return std::get<scene::Obstacle>(v); }
const scene::Obstacle& obstacle(const ItemValue& v) { return std::get<scene::Obstacle>(v); }
template <class Shape>
Shape& shape(ItemValue& v) {
  return std::get<Shape>(obstacle(v).shape);
}
template <class Shape>
const Shape& shape(const ItemValue& v) {
  return std::get<Shape>(obstacle(v).shape);
}
scene::ObstacleMotion& motion(ItemValue& v) { return *obstacle(v).motion; }
const scene::ObstacleMotion& motion(const ItemValue& v) { return *obstacle(v).motion; }

// A waypoint `distance` metres on from `from` along x (back along x where the world ends first), inside
// the world: where a new motion or an added waypoint goes, for the user to drag or type from there.
Eigen::Vector3d next_waypoint(const scene::WorldBounds& world, const Eigen::Vector3d& from, double distance) {
  const Eigen::Vector3d ahead = from + Eigen::Vector3d(distance, 0, 0);
  return inside_world(world, world.contains(ahead) ? ahead : Eigen::Vector3d(from - Eigen::Vector3d(distance, 0, 0)), 0.0);
}

constexpr double kNewWaypointM = 50.0;
constexpr double kNewMotionSpeedMps = 1.5;

}  // namespace

PropertyPanel::PropertyPanel(scene::CourseDocument& document, QWidget* parent)
    : QWidget(parent), document_(document), form_(new QFormLayout), title_(new QLabel) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(title_);
  layout->addLayout(form_);
  layout->addStretch();
  on_selection_ = document_.selection_changed().subscribe([this](const auto&) { rebuild(); });
  on_change_ = document_.changed().subscribe([this](const scene::Change& change) {
    if (!shown_) return;
    if (change.kind == scene::Change::Kind::item_changed && change.item != shown_) return;
    if (change.kind == scene::Change::Kind::settings_changed) return;
    reload();
  });
  rebuild();
}

PropertyPanel::~PropertyPanel() = default;

void PropertyPanel::rebuild() {
  // Deferred deletion: rebuild() may run inside a signal of one of these widgets.
  while (form_->rowCount() > 0) {
    const auto row = form_->takeRow(0);
    for (auto* item : {row.labelItem, row.fieldItem}) {
      if (item == nullptr) continue;
      if (auto* widget = item->widget()) {
        widget->blockSignals(true);
        widget->hide();
        widget->deleteLater();
      }
      delete item;
    }
  }
  fields_.clear();
  shown_ = document_.selection();
  if (!shown_) {
    title_->setText(tr("Nothing selected"));
    return;
  }
  const auto value = scene::item_value(document_.course(), *shown_);
  title_->setText(QString::fromStdString(scene::item_label(document_.course(), *shown_)));
  using V = Eigen::Vector3d;
  if (std::holds_alternative<scene::StartPose>(value)) {
    add_vector("start.position", tr("Position"), [](const ItemValue& v) { return start(v).position; },
               [](ItemValue& v, const V& p) { start(v).position = p; });
    add_number("start.yaw_deg", tr("Yaw (deg)"), [](const ItemValue& v) { return start(v).yaw_deg; },
               [](ItemValue& v, double x) { start(v).yaw_deg = x; });
    add_number("start.pitch_deg", tr("Pitch (deg)"), [](const ItemValue& v) { return start(v).pitch_deg; },
               [](ItemValue& v, double x) { start(v).pitch_deg = x; });
  } else if (std::holds_alternative<scene::Gate>(value)) {
    add_text("gate.id", tr("Id"), [](const ItemValue& v) { return gate(v).id; },
             [](ItemValue& v, const std::string& s) { gate(v).id = s; });
    add_vector("gate.position", tr("Position"), [](const ItemValue& v) { return gate(v).position; },
               [](ItemValue& v, const V& p) { gate(v).position = p; });
    add_number("gate.yaw_deg", tr("Yaw (deg)"), [](const ItemValue& v) { return gate(v).yaw_deg; },
               [](ItemValue& v, double x) { gate(v).yaw_deg = x; });
    add_number("gate.pitch_deg", tr("Pitch (deg)"), [](const ItemValue& v) { return gate(v).pitch_deg; },
               [](ItemValue& v, double x) { gate(v).pitch_deg = x; });
    add_number("gate.radius", tr("Radius"), [](const ItemValue& v) { return gate(v).radius; },
               [](ItemValue& v, double x) { gate(v).radius = x; });
  } else {
    const auto& o = obstacle(value);
    if (std::holds_alternative<scene::BoxShape>(o.shape)) {
      using B = scene::BoxShape;
      add_vector("box.min", tr("Min"), [](const ItemValue& v) { return shape<B>(v).min; },
                 [](ItemValue& v, const V& p) { shape<B>(v).min = p; });
      add_vector("box.max", tr("Max"), [](const ItemValue& v) { return shape<B>(v).max; },
                 [](ItemValue& v, const V& p) { shape<B>(v).max = p; });
    } else if (std::holds_alternative<scene::SphereShape>(o.shape)) {
      using S = scene::SphereShape;
      add_vector("sphere.center", tr("Centre"), [](const ItemValue& v) { return shape<S>(v).center; },
                 [](ItemValue& v, const V& p) { shape<S>(v).center = p; });
      add_number("sphere.radius", tr("Radius"), [](const ItemValue& v) { return shape<S>(v).radius; },
                 [](ItemValue& v, double x) { shape<S>(v).radius = x; });
    } else {
      using M = scene::MeshShape;
      add_text("mesh.file", tr("File"), [](const ItemValue& v) { return shape<M>(v).file; },
               [](ItemValue& v, const std::string& s) { shape<M>(v).file = s; });
      add_vector("mesh.translate", tr("Translate"), [](const ItemValue& v) { return shape<M>(v).translate; },
                 [](ItemValue& v, const V& p) { shape<M>(v).translate = p; });
      add_vector("mesh.rotate_deg", tr("Rotate (deg)"), [](const ItemValue& v) { return shape<M>(v).rotate_deg; },
                 [](ItemValue& v, const V& p) { shape<M>(v).rotate_deg = p; });
      add_number("mesh.scale", tr("Scale"), [](const ItemValue& v) { return shape<M>(v).scale; },
                 [](ItemValue& v, double x) { shape<M>(v).scale = x; });
    }
    const QString kind = std::holds_alternative<scene::BoxShape>(o.shape)      ? "box"
                         : std::holds_alternative<scene::SphereShape>(o.shape) ? "sphere"
                                                                               : "mesh";
    add_flag(kind + ".known", tr("Known at take-off"), [](const ItemValue& v) { return obstacle(v).known; },
             [](ItemValue& v, bool b) { obstacle(v).known = b; });
    if (kind != "mesh") add_motion(kind);
  }
  shown_signature_ = layout_signature();
  reload();
}

int PropertyPanel::layout_signature() const {
  if (!shown_ || !scene::item_exists(document_.course(), *shown_)) return -1;
  const auto value = scene::item_value(document_.course(), *shown_);
  const auto* o = std::get_if<scene::Obstacle>(&value);
  return o == nullptr || !o->motion ? 0 : 1 + static_cast<int>(o->motion->waypoints.size());
}

// The motion of a box or sphere: "Moves" gives it one (a waypoint 50 m on) or takes it away; speed,
// loop and the waypoints follow, each edit one undoable step like any other field.
void PropertyPanel::add_motion(const QString& kind) {
  // The world when the edit is made: Course Settings may have changed it since the rows were built.
  const auto world = [this] { return document_.course().world; };
  add_flag(kind + ".moving", tr("Moves"), [](const ItemValue& v) { return obstacle(v).motion.has_value(); },
           [world](ItemValue& v, bool on) {
             if (on == obstacle(v).motion.has_value()) return;
             if (!on) {
               obstacle(v).motion.reset();
               return;
             }
             obstacle(v).motion = scene::ObstacleMotion{
                 {next_waypoint(world(), obstacle_centre(obstacle(v)), kNewWaypointM)}, kNewMotionSpeedMps, false};
           });
  const auto value = scene::item_value(document_.course(), *shown_);
  const auto& o = std::get<scene::Obstacle>(value);
  if (!o.motion) return;
  QDoubleSpinBox* speed = add_number(kind + ".motion.speed", tr("Speed (m/s)"), [](const ItemValue& v) { return motion(v).speed; },
                                     [](ItemValue& v, double x) { motion(v).speed = x; });
  speed->setRange(0.01, 1000.0);  // course-format.md: speed > 0
  add_flag(kind + ".motion.loop", tr("Loop"), [](const ItemValue& v) { return motion(v).loop; },
           [](ItemValue& v, bool b) { motion(v).loop = b; });
  for (std::size_t k = 0; k < o.motion->waypoints.size(); ++k) {
    add_vector(QStringLiteral("%1.motion.waypoints[%2]").arg(kind).arg(k), tr("Waypoint %1").arg(k + 1),
               [k](const ItemValue& v) { return motion(v).waypoints.at(k); },
               [k](ItemValue& v, const Eigen::Vector3d& p) { motion(v).waypoints.at(k) = p; });
  }
  auto* buttons = new QWidget;
  auto* row = new QHBoxLayout(buttons);
  row->setContentsMargins(0, 0, 0, 0);
  auto* add = new QPushButton(tr("Add Waypoint"));
  add->setObjectName(kind + ".motion.add_waypoint");
  auto* remove = new QPushButton(tr("Remove Last"));
  remove->setObjectName(kind + ".motion.remove_waypoint");
  remove->setEnabled(o.motion->waypoints.size() > 1);  // a motion needs at least one waypoint
  row->addWidget(add);
  row->addWidget(remove);
  connect(add, &QPushButton::clicked, this, [this, world] {
    commit(tr("Add waypoint"), [&](ItemValue& v) {
      auto& w = motion(v).waypoints;
      w.push_back(next_waypoint(world(), w.back(), kNewWaypointM));
    });
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    commit(tr("Remove waypoint"), [](ItemValue& v) {
      if (motion(v).waypoints.size() > 1) motion(v).waypoints.pop_back();
    });
  });
  form_->addRow(QString(), buttons);
}

void PropertyPanel::reload() {
  if (shown_ != document_.selection() || !scene::item_exists(document_.course(), *shown_) ||
      layout_signature() != shown_signature_) {
    rebuild();
    return;
  }
  loading_ = true;
  for (const auto& field : fields_) field.load();
  loading_ = false;
}

void PropertyPanel::commit(const QString& step, const std::function<void(scene::ItemValue&)>& edit) {
  if (loading_ || !shown_) return;
  auto value = scene::item_value(document_.course(), *shown_);
  const auto before = value;
  edit(value);
  if (value == before) return;
  document_.execute(std::make_unique<scene::ReplaceItem>(step.toStdString(), *shown_, value));
}

QDoubleSpinBox* PropertyPanel::add_number(const QString& name, const QString& label,
                               std::function<double(const scene::ItemValue&)> get,
                               std::function<void(scene::ItemValue&, double)> set) {
  auto* box = new QDoubleSpinBox;
  box->setObjectName(name);
  box->setRange(-1e7, 1e7);
  box->setDecimals(4);
  box->setKeyboardTracking(false);
  // Commit only what the user changed: a field merely left keeps its unrounded value.
  auto dirty = std::make_shared<bool>(false);
  connect(box, &QDoubleSpinBox::valueChanged, this, [this, dirty] {
    if (!loading_) *dirty = true;
  });
  connect(box, &QDoubleSpinBox::editingFinished, this, [this, box, dirty, label, set] {
    if (!*dirty) return;
    *dirty = false;
    commit(tr("Set %1").arg(label), [&](scene::ItemValue& v) { set(v, box->value()); });
  });
  fields_.push_back({box, [this, box, dirty, get] {
                       *dirty = false;
                       box->setValue(get(scene::item_value(document_.course(), *shown_)));
                     }});
  form_->addRow(label, box);
  return box;
}

void PropertyPanel::add_vector(const QString& name, const QString& label,
                               std::function<Eigen::Vector3d(const scene::ItemValue&)> get,
                               std::function<void(scene::ItemValue&, const Eigen::Vector3d&)> set) {
  const char* axes[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    add_number(name + "." + axes[axis], label + " " + axes[axis],
               [get, axis](const scene::ItemValue& v) { return get(v)[axis]; },
               [get, set, axis](scene::ItemValue& v, double x) {
                 Eigen::Vector3d p = get(v);
                 p[axis] = x;
                 set(v, p);
               });
  }
}

void PropertyPanel::add_text(const QString& name, const QString& label,
                             std::function<std::string(const scene::ItemValue&)> get,
                             std::function<void(scene::ItemValue&, const std::string&)> set) {
  auto* edit = new QLineEdit;
  edit->setObjectName(name);
  connect(edit, &QLineEdit::editingFinished, this, [this, edit, label, set] {
    commit(tr("Set %1").arg(label), [&](scene::ItemValue& v) { set(v, edit->text().toStdString()); });
  });
  fields_.push_back(
      {edit, [this, edit, get] { edit->setText(QString::fromStdString(get(scene::item_value(document_.course(), *shown_)))); }});
  form_->addRow(label, edit);
}

void PropertyPanel::add_flag(const QString& name, const QString& label,
                             std::function<bool(const scene::ItemValue&)> get,
                             std::function<void(scene::ItemValue&, bool)> set) {
  auto* check = new QCheckBox;
  check->setObjectName(name);
  connect(check, &QCheckBox::toggled, this, [this, label, set](bool on) {
    commit(tr("Set %1").arg(label), [&](scene::ItemValue& v) { set(v, on); });
  });
  fields_.push_back({check, [this, check, get] { check->setChecked(get(scene::item_value(document_.course(), *shown_))); }});
  form_->addRow(label, check);
}

}  // namespace slalom::ui
