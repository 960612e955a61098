#include "slalom/ui/playback/playback_timeline.hpp"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace slalom::ui {

namespace {

constexpr int kMargin = 6;

QColor colour(const Eigen::Vector4f& rgba) { return QColor::fromRgbF(rgba[0], rgba[1], rgba[2], rgba[3]); }

}  // namespace

PlaybackTimeline::PlaybackTimeline(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(24);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void PlaybackTimeline::set_span(double start, double end, double available) {
  start_ = start;
  end_ = std::max(end, start + 1e-6);
  available_ = available;
  update();
}

void PlaybackTimeline::set_time(double t) {
  time_ = t;
  update();
}

void PlaybackTimeline::set_sensing_times(std::vector<double> times) {
  sensing_ = std::move(times);
  update();
}

void PlaybackTimeline::set_markers(std::vector<PlaybackMarker> markers) {
  markers_ = std::move(markers);
  update();
}

double PlaybackTimeline::x_at(double t) const {
  return kMargin + (t - start_) / (end_ - start_) * std::max(1, width() - 2 * kMargin);
}

double PlaybackTimeline::time_at(double x) const {
  const double s = (x - kMargin) / std::max(1, width() - 2 * kMargin);
  return start_ + std::clamp(s, 0.0, 1.0) * (end_ - start_);
}

void PlaybackTimeline::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const int mid = height() / 2;
  p.fillRect(kMargin, mid - 3, width() - 2 * kMargin, 6, QColor(70, 72, 80));
  p.fillRect(QRectF(kMargin, mid - 3, x_at(std::min(available_, end_)) - kMargin, 6), QColor(60, 150, 90));
  for (const PlaybackMarker& m : markers_) {
    p.setPen(QPen(colour(m.rgba), 2));
    p.drawLine(QPointF(x_at(m.t), 2), QPointF(x_at(m.t), height() - 2));
  }
  p.setPen(QPen(QColor(230, 80, 230), 2));
  for (const double t : sensing_) p.drawLine(QPointF(x_at(t), 0), QPointF(x_at(t), mid - 4));
  p.setPen(QPen(Qt::white, 2));
  p.drawLine(QPointF(x_at(time_), 0), QPointF(x_at(time_), height()));
}

void PlaybackTimeline::mousePressEvent(QMouseEvent* e) { emit seek_requested(time_at(e->position().x())); }

void PlaybackTimeline::mouseMoveEvent(QMouseEvent* e) {
  if (e->buttons() & Qt::LeftButton) emit seek_requested(time_at(e->position().x()));
}

}  // namespace slalom::ui
