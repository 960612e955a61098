#include "slalom/ui/debugger/lattice_inspector_dock.hpp"

#include "slalom/ui/debugger/trace_player_overlays.hpp"
#include "slalom/ui/render/viewport.hpp"

#include "slalom/scene/course_flight.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace slalom::ui {

using planning::Direction26;
using planning::VerticalPolicy;

namespace {

constexpr VerticalPolicy kPolicies[] = {VerticalPolicy::successive, VerticalPolicy::alternating, VerticalPolicy::looping};

QString direction_name(Direction26 d) { return QStringLiteral("(%1, %2, %3)").arg(d.dx()).arg(d.dy()).arg(d.dz()); }

}  // namespace

QImage cost_slice_image(const CostSlice& slice, int cell_px) {
  const int n = 2 * slice.radius + 1;
  QImage image(n * cell_px, n * cell_px, QImage::Format_RGB32);
  for (int b = -slice.radius; b <= slice.radius; ++b)
    for (int a = -slice.radius; a <= slice.radius; ++a) {
      const double c = slice.at(a, b);
      QColor colour(60, 60, 64);
      if (std::isfinite(c)) {
        const Eigen::Vector4f h = heat_colour(slice.max_finite > 0 ? static_cast<float>(c / slice.max_finite) : 0.0f);
        colour = QColor::fromRgbF(h[0], h[1], h[2]);
      }
      const int x0 = (a + slice.radius) * cell_px, y0 = (slice.radius - b) * cell_px;
      for (int y = y0; y < y0 + cell_px; ++y)
        for (int x = x0; x < x0 + cell_px; ++x) image.setPixelColor(x, y, colour);
    }
  return image;
}

LatticeInspectorDock::LatticeInspectorDock(ShowOverlays show, QWidget* parent)
    : QWidget(parent), show_(std::move(show)), pick_tool_([this](Viewport& view, const QPointF& at) {
        if (!inspector_) return false;
        const auto point = view.pick_on_plane(at, inspector_->geometry().centre(inspector_->cell()).z());
        if (!point) return false;
        inspector_->set_cell_at(*point);
        set_cell(inspector_->cell());
        return true;
      }) {
  policy_box_ = new QComboBox;
  for (const VerticalPolicy p : kPolicies) policy_box_->addItem(QString::fromUtf8(to_string(p).data()));
  parent_box_ = new QComboBox;
  for (const Direction26 d : Direction26::all()) parent_box_->addItem(tr("parent %1").arg(direction_name(d)), d.index());
  parent_box_->setCurrentIndex(parent_box_->findData(Direction26(1, 0, 0).index()));
  auto* cells = new QHBoxLayout;
  for (int axis = 0; axis < 3; ++axis) {
    cell_[axis] = new QSpinBox;
    cell_[axis]->setPrefix(QString("ijk"[axis]) + " ");
    cells->addWidget(cell_[axis]);
    connect(cell_[axis], &QSpinBox::valueChanged, this, [this] {
      if (inspector_) set_cell({cell_[0]->value(), cell_[1]->value(), cell_[2]->value()});
    });
  }
  slice_box_ = new QCheckBox(tr("cost-to-go slice"));
  plane_box_ = new QComboBox;
  plane_box_->addItems({tr("x-y plane (dz)"), tr("y-z plane (dx)"), tr("z-x plane (dy)")});
  level_box_ = new QSpinBox;
  level_box_->setPrefix(tr("at "));
  info_ = new QLabel;
  info_->setWordWrap(true);
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  image_ = new QLabel;

  auto* top = new QHBoxLayout;
  top->addWidget(policy_box_);
  top->addWidget(parent_box_);
  top->addLayout(cells);
  auto* slice_row = new QHBoxLayout;
  slice_row->addWidget(slice_box_);
  slice_row->addWidget(plane_box_);
  slice_row->addWidget(level_box_);
  slice_row->addStretch();
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(slice_row);
  layout->addWidget(info_);
  layout->addWidget(image_);

  connect(policy_box_, &QComboBox::currentIndexChanged, this, [this](int i) { set_policy(kPolicies[std::max(0, i)]); });
  connect(parent_box_, &QComboBox::currentIndexChanged, this,
          [this] { set_parent(Direction26::from_index(parent_box_->currentData().toInt())); });
  connect(slice_box_, &QCheckBox::toggled, this, [this] { refresh(); });
  connect(plane_box_, &QComboBox::currentIndexChanged, this, [this] { refresh(); });
  connect(level_box_, &QSpinBox::valueChanged, this, [this] { refresh(); });
}

void LatticeInspectorDock::set_course(const scene::Course& course) {
  inspector_.emplace(course.world.min, course.world.max, scene::aircraft_limits(course.aircraft));
  inspector_->set_policy(kPolicies[std::max(0, policy_box_->currentIndex())]);
  inspector_->set_parent(Direction26::from_index(parent_box_->currentData().toInt()));
  inspector_->set_cell_at(course.start.position);
  refresh();
}

void LatticeInspectorDock::set_policy(VerticalPolicy policy) {
  {
    const QSignalBlocker block(policy_box_);
    policy_box_->setCurrentIndex(static_cast<int>(std::find(std::begin(kPolicies), std::end(kPolicies), policy) - std::begin(kPolicies)));
  }
  if (inspector_) inspector_->set_policy(policy);
  refresh();
}

void LatticeInspectorDock::set_parent(Direction26 parent) {
  {
    const QSignalBlocker block(parent_box_);
    parent_box_->setCurrentIndex(parent_box_->findData(parent.index()));
  }
  if (inspector_) inspector_->set_parent(parent);
  refresh();
}

void LatticeInspectorDock::set_cell(const Eigen::Vector3i& cell) {
  if (inspector_) inspector_->set_cell(cell);
  refresh();
}

void LatticeInspectorDock::set_slice(bool shown, int normal_axis, int level) {
  const QSignalBlocker a(slice_box_), b(plane_box_), c(level_box_);
  slice_box_->setChecked(shown);
  plane_box_->setCurrentIndex(normal_axis == 2 ? 0 : normal_axis == 0 ? 1 : 2);
  level_box_->setValue(level);
  refresh();
}

QString LatticeInspectorDock::info_text() const { return info_->text(); }

void LatticeInspectorDock::refresh() {
  if (!inspector_) {
    info_->setText(tr("No course."));
    return;
  }
  const planning::LatticeGeometry& g = inspector_->geometry();
  for (int axis = 0; axis < 3; ++axis) {
    const QSignalBlocker block(cell_[axis]);
    cell_[axis]->setRange(0, g.counts[axis] - 1);
    cell_[axis]->setValue(inspector_->cell()[axis]);
  }
  QStringList moves;
  for (const Direction26 d : inspector_->allowed()) moves << direction_name(d);
  info_->setText(tr("%1 policy | cell %2 of %3 x %4 x %5 cells of %6 x %7 x %8 m | turning circle 1.5 Sx = %9 m | "
                    "after %10: %11 moves: %12")
                     .arg(to_string(inspector_->policy()).data())
                     .arg(QStringLiteral("(%1, %2, %3)").arg(inspector_->cell().x()).arg(inspector_->cell().y()).arg(inspector_->cell().z()))
                     .arg(g.counts.x())
                     .arg(g.counts.y())
                     .arg(g.counts.z())
                     .arg(g.cell_size.x(), 0, 'f', 2)
                     .arg(g.cell_size.y(), 0, 'f', 2)
                     .arg(g.cell_size.z(), 0, 'f', 2)
                     .arg(inspector_->turning_radius(), 0, 'f', 2)
                     .arg(direction_name(inspector_->parent()))
                     .arg(moves.size())
                     .arg(moves.isEmpty() ? tr("none (a vertical parent has no successors under this policy)") : moves.join(" ")));
  slice_.reset();
  if (slice_box_->isChecked()) {
    const int axis = plane_box_->currentIndex() == 0 ? 2 : plane_box_->currentIndex() == 1 ? 0 : 1;
    slice_ = inspector_->slice(axis, level_box_->value());
    {
      const QSignalBlocker block(level_box_);
      level_box_->setRange(-slice_->radius, slice_->radius);
    }
    heat_map_ = cost_slice_image(*slice_, 16);
    image_->setPixmap(QPixmap::fromImage(heat_map_));
    image_->setToolTip(tr("cost-to-go from the cell with parent %1, cheapest arrival; blue 0 ... red %2 m")
                           .arg(direction_name(inspector_->parent()))
                           .arg(slice_->max_finite, 0, 'f', 1));
  } else {
    heat_map_ = {};
    image_->clear();
  }
  if (show_) show_(inspector_->overlays(slice_ ? &*slice_ : nullptr));
}

}  // namespace slalom::ui
