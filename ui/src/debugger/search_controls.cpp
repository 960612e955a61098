#include "slalom/ui/debugger/search_controls.hpp"

#include "slalom/ui/debugger/trace_player.hpp"

#include <QHBoxLayout>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace slalom::ui {

SearchControls::SearchControls(int step_count, int expansions_per_second, QWidget* parent)
    : QWidget(parent), timer_(new QTimer(this)) {
  auto* reset_button = new QPushButton(tr("Reset"));
  auto* back_button = new QPushButton(tr("Step Back"));
  auto* step_button = new QPushButton(tr("Step"));
  auto* step_n_button = new QPushButton(tr("Step xN"));
  run_button_ = new QPushButton(tr("Run"));
  run_button_->setCheckable(true);
  step_count_ = new QSpinBox;
  step_count_->setRange(1, 1000000);
  step_count_->setValue(step_count);
  speed_ = new QSpinBox;
  speed_->setRange(1, 100000);
  speed_->setValue(expansions_per_second);
  speed_->setSuffix(tr(" exp/s"));
  timeline_ = new QSlider(Qt::Horizontal);
  timeline_->setRange(0, 0);

  auto* buttons = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{reset_button, back_button, step_button, step_n_button, step_count_, run_button_, speed_})
    buttons->addWidget(w);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(buttons);
  layout->addWidget(timeline_);

  connect(reset_button, &QPushButton::clicked, this, &SearchControls::reset);
  connect(back_button, &QPushButton::clicked, this, [this] { step_back(1); });
  connect(step_button, &QPushButton::clicked, this, [this] { step(1); });
  connect(step_n_button, &QPushButton::clicked, this, [this] { step(step_count_->value()); });
  connect(run_button_, &QPushButton::toggled, this, &SearchControls::set_running);
  connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
    if (player_ && static_cast<std::size_t>(v) != player_->cursor()) seek(static_cast<std::size_t>(v));
  });
  // The timer ticks at up to 50 Hz and advances as many expansions as the speed asks for.
  timer_->setInterval(20);
  connect(timer_, &QTimer::timeout, this, [this] {
    step(std::max(1, static_cast<int>(std::lround(speed_->value() * timer_->interval() / 1000.0))));
    if (!player_ || player_->at_end()) set_running(false);
  });
}

void SearchControls::set_player(TracePlayer* player) {
  set_running(false);
  player_ = player;
  const QSignalBlocker block(timeline_);  // the player's cursor is not a seek request
  timeline_->setRange(0, player_ ? static_cast<int>(player_->size()) : 0);
  timeline_->setValue(player_ ? static_cast<int>(player_->cursor()) : 0);
}

void SearchControls::step(int expansions) {
  if (!player_) return;
  step_expansions(*player_, expansions);
  after_move();
}

void SearchControls::step_back(int expansions) {
  if (!player_) return;
  step_back_expansions(*player_, expansions);
  after_move();
}

void SearchControls::reset() {
  set_running(false);
  seek(0);
}

void SearchControls::seek(std::size_t cursor) {
  if (!player_) return;
  player_->seek(cursor);
  after_move();
}

void SearchControls::set_running(bool running) {
  if (running && player_ && !player_->at_end())
    timer_->start();
  else
    timer_->stop();
  if (run_button_->isChecked() != timer_->isActive()) run_button_->setChecked(timer_->isActive());
  run_button_->setText(timer_->isActive() ? tr("Pause") : tr("Run"));
}

void SearchControls::set_speed(int expansions_per_second) { speed_->setValue(expansions_per_second); }

bool SearchControls::running() const { return timer_->isActive(); }

void SearchControls::after_move() {
  {
    const QSignalBlocker block(timeline_);
    timeline_->setValue(static_cast<int>(player_->cursor()));
  }
  emit moved();
}

}  // namespace slalom::ui
