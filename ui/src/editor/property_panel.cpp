#include "slalom/ui/editor/property_panel.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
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
  }
  reload();
}

void PropertyPanel::reload() {
  if (shown_ != document_.selection() || !scene::item_exists(document_.course(), *shown_)) {
    rebuild();
    return;
  }
  loading_ = true;
  for (const auto& field : fields_) field.load();
  loading_ = false;
}

void PropertyPanel::commit(const QString& what, const std::function<void(scene::ItemValue&)>& edit) {
  if (loading_ || !shown_) return;
  auto value = scene::item_value(document_.course(), *shown_);
  const auto before = value;
  edit(value);
  if (value == before) return;
  document_.execute(std::make_unique<scene::ReplaceItem>(tr("Set %1").arg(what).toStdString(), *shown_, value));
}

void PropertyPanel::add_number(const QString& name, const QString& label,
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
    commit(label, [&](scene::ItemValue& v) { set(v, box->value()); });
  });
  fields_.push_back({box, [this, box, dirty, get] {
                       *dirty = false;
                       box->setValue(get(scene::item_value(document_.course(), *shown_)));
                     }});
  form_->addRow(label, box);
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
    commit(label, [&](scene::ItemValue& v) { set(v, edit->text().toStdString()); });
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
    commit(label, [&](scene::ItemValue& v) { set(v, on); });
  });
  fields_.push_back({check, [this, check, get] { check->setChecked(get(scene::item_value(document_.course(), *shown_))); }});
  form_->addRow(label, check);
}

}  // namespace slalom::ui
