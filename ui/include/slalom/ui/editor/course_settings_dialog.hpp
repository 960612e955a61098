#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QDialog>

#include "slalom/scene/commands.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace slalom::ui {

// World bounds, aircraft limits, alignment tolerance, home location, OctoMap file and course name.
// Fields are named after the course file's keys (world.min.x, aircraft.min_turn_radius, home.lat ...).
class CourseSettingsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit CourseSettingsDialog(const scene::CourseSettings& settings, QWidget* parent = nullptr);
  scene::CourseSettings settings() const;

 private:
  QDoubleSpinBox* number(const QString& name, double value, double min, double max);

  scene::CourseSettings initial_;
  QLineEdit* name_;
  QDoubleSpinBox* world_min_[3];
  QDoubleSpinBox* world_max_[3];
  QComboBox* model_;
  QDoubleSpinBox* speed_;
  QDoubleSpinBox* turn_radius_;
  QDoubleSpinBox* vertical_turn_radius_;
  QDoubleSpinBox* max_climb_;
  QDoubleSpinBox* sensor_range_;
  QDoubleSpinBox* align_tolerance_;
  QCheckBox* has_home_;
  QDoubleSpinBox* lat_;
  QDoubleSpinBox* lon_;
  QDoubleSpinBox* alt_;
  QLineEdit* octomap_;
};

}  // namespace slalom::ui
