#pragma once

#include <QWidget>

#include "slalom/ui/playback/playback.hpp"

#include <vector>

namespace slalom::ui {

// The playback's time slider: the flight's span, the part flown so far, a tick per planning call
// (coloured by kind: detours after sensing, gate refinements, replans, emergencies), a short magenta
// tick where an unknown obstacle was sensed, and the cursor.
// Clicking or dragging asks for a time.
class PlaybackTimeline : public QWidget {
  Q_OBJECT

 public:
  explicit PlaybackTimeline(QWidget* parent = nullptr);

  // [start, end] is the span drawn; times after `available` are not flown yet (drawn dim).
  void set_span(double start, double end, double available);
  void set_time(double t);
  void set_markers(std::vector<PlaybackMarker> markers);
  void set_sensing_times(std::vector<double> times);  // drawn as short ticks above the bar
  double time() const { return time_; }
  const std::vector<PlaybackMarker>& markers() const { return markers_; }
  const std::vector<double>& sensing_times() const { return sensing_; }
  // The time at a widget x coordinate, clamped to the span.
  double time_at(double x) const;

  QSize sizeHint() const override { return {400, 28}; }

 signals:
  void seek_requested(double t);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;

 private:
  double x_at(double t) const;

  double start_ = 0.0, end_ = 1.0, available_ = 0.0, time_ = 0.0;
  std::vector<PlaybackMarker> markers_;
  std::vector<double> sensing_;
};

}  // namespace slalom::ui
