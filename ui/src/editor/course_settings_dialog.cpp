#include "slalom/ui/editor/course_settings_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QVBoxLayout>

#include <cmath>

namespace slalom::ui {
namespace {

QWidget* row_of(std::initializer_list<QWidget*> widgets) {
  auto* row = new QWidget;
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  for (auto* w : widgets) layout->addWidget(w);
  return row;
}

// A spin box keeps a value exactly only if nobody touched it: read back the original in that case.
double read(const QDoubleSpinBox* box, double original) {
  const double scale = std::pow(10.0, box->decimals());
  return std::round(original * scale) / scale == box->value() ? original : box->value();
}

}  // namespace

CourseSettingsDialog::CourseSettingsDialog(const scene::CourseSettings& s, QWidget* parent)
    : QDialog(parent), initial_(s) {
  setWindowTitle(tr("Course Settings"));
  setObjectName("course_settings");
  auto* layout = new QVBoxLayout(this);

  auto* general = new QFormLayout;
  name_ = new QLineEdit(QString::fromStdString(s.name));
  name_->setObjectName("name");
  general->addRow(tr("Name"), name_);
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    world_min_[i] = number(QString("world.min.") + axes[i], s.world.min[i], -1e6, 1e6);
    world_max_[i] = number(QString("world.max.") + axes[i], s.world.max[i], -1e6, 1e6);
  }
  general->addRow(tr("World min (m)"), row_of({world_min_[0], world_min_[1], world_min_[2]}));
  general->addRow(tr("World max (m)"), row_of({world_max_[0], world_max_[1], world_max_[2]}));
  align_tolerance_ = number("align_tolerance_deg", s.align_tolerance_deg, 0, 90);
  general->addRow(tr("Gate alignment tolerance (deg)"), align_tolerance_);
  octomap_ = new QLineEdit(s.octomap ? QString::fromStdString(s.octomap->file) : QString());
  octomap_->setObjectName("octomap.file");
  octomap_->setPlaceholderText(tr("none"));
  general->addRow(tr("OctoMap file"), octomap_);
  layout->addLayout(general);

  auto* aircraft = new QGroupBox(tr("Aircraft"));
  auto* a = new QFormLayout(aircraft);
  model_ = new QComboBox;
  model_->setObjectName("aircraft.model");
  model_->addItems({"point-mass", "f16"});
  model_->setCurrentText(QString::fromStdString(s.aircraft.model));
  model_->setToolTip(tr("The dynamics Plan flies: point-mass (the limits below) or f16, the paper's 1/100 "
                        "low-fidelity F-16, whose turn radii and climb are measured from the model; the limits "
                        "below then serve the editor's flyability checks"));
  a->addRow(tr("Model"), model_);
  speed_ = number("aircraft.speed", s.aircraft.speed, 0.01, 1000);
  a->addRow(tr("Speed (m/s)"), speed_);
  turn_radius_ = number("aircraft.min_turn_radius", s.aircraft.min_turn_radius, 0.01, 1e5);
  a->addRow(tr("Min turn radius (m)"), turn_radius_);
  vertical_turn_radius_ = number("aircraft.min_vertical_turn_radius", s.aircraft.min_vertical_turn_radius, 0.01, 1e5);
  a->addRow(tr("Min vertical turn radius (m)"), vertical_turn_radius_);
  max_climb_ = number("aircraft.max_climb_deg", s.aircraft.max_climb_deg, 0.1, 89.9);
  a->addRow(tr("Max climb (deg)"), max_climb_);
  sensor_range_ = number("aircraft.sensor_range", s.aircraft.sensor_range, 0, 1e5);
  a->addRow(tr("Sensor range (m)"), sensor_range_);
  layout->addWidget(aircraft);

  auto* home = new QGroupBox(tr("Home (for mission export)"));
  auto* h = new QFormLayout(home);
  has_home_ = new QCheckBox(tr("Anchor the course on the Earth"));
  has_home_->setObjectName("home");
  has_home_->setChecked(s.home.has_value());
  h->addRow(has_home_);
  const scene::GeoHome g = s.home.value_or(scene::GeoHome{});
  lat_ = number("home.lat", g.lat, -90, 90);
  lat_->setDecimals(7);
  lon_ = number("home.lon", g.lon, -180, 180);
  lon_->setDecimals(7);
  alt_ = number("home.alt", g.alt, -1000, 1e5);
  h->addRow(tr("Latitude (deg)"), lat_);
  h->addRow(tr("Longitude (deg)"), lon_);
  h->addRow(tr("Altitude (m AMSL)"), alt_);
  for (auto* w : {lat_, lon_, alt_}) {
    w->setEnabled(has_home_->isChecked());
    connect(has_home_, &QCheckBox::toggled, w, &QWidget::setEnabled);
  }
  layout->addWidget(home);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

QDoubleSpinBox* CourseSettingsDialog::number(const QString& name, double value, double min, double max) {
  auto* box = new QDoubleSpinBox;
  box->setObjectName(name);
  box->setRange(min, max);
  box->setDecimals(4);
  box->setValue(value);
  return box;
}

scene::CourseSettings CourseSettingsDialog::settings() const {
  const auto& i = initial_;
  scene::CourseSettings s;
  s.name = name_->text().toStdString();
  for (int k = 0; k < 3; ++k) {
    s.world.min[k] = read(world_min_[k], i.world.min[k]);
    s.world.max[k] = read(world_max_[k], i.world.max[k]);
  }
  s.aircraft.model = model_->currentText().toStdString();
  s.aircraft.speed = read(speed_, i.aircraft.speed);
  s.aircraft.min_turn_radius = read(turn_radius_, i.aircraft.min_turn_radius);
  s.aircraft.min_vertical_turn_radius = read(vertical_turn_radius_, i.aircraft.min_vertical_turn_radius);
  s.aircraft.max_climb_deg = read(max_climb_, i.aircraft.max_climb_deg);
  s.aircraft.sensor_range = read(sensor_range_, i.aircraft.sensor_range);
  s.align_tolerance_deg = read(align_tolerance_, i.align_tolerance_deg);
  if (has_home_->isChecked()) {
    const scene::GeoHome g = i.home.value_or(scene::GeoHome{});
    s.home = scene::GeoHome{read(lat_, g.lat), read(lon_, g.lon), read(alt_, g.alt)};
  }
  const QString octomap = octomap_->text().trimmed();
  if (!octomap.isEmpty()) s.octomap = scene::OctomapRef{octomap.toStdString()};
  return s;
}

}  // namespace slalom::ui
