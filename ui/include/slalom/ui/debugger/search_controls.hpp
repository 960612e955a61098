#pragma once

// Qt first: moc 6.4 cannot parse <compare> as the first standard header it reads.
#include <QWidget>

#include <cstddef>

class QPushButton;
class QSlider;
class QSpinBox;
class QTimer;

namespace slalom::ui {

class TracePlayer;

// The replay controls the search debuggers share, over a trace player their dock lends them: Reset,
// Step Back, Step, Step xN, Run/Pause at a speed (expansions per second, up to 50 ticks a second) and a
// timeline slider over the trace's events. Every move of the cursor emits moved(), for the dock to
// redraw; running stops at the end of the trace.
class SearchControls : public QWidget {
  Q_OBJECT

 public:
  SearchControls(int step_count, int expansions_per_second, QWidget* parent = nullptr);

  // The trace to replay, at its own cursor; nullptr: none (the controls do nothing). Pauses. The player
  // must outlive its use here: the dock sets nullptr or another player before it destroys this one.
  void set_player(TracePlayer* player);

  void step(int expansions);       // forwards by whole expansions
  void step_back(int expansions);  // backwards by whole expansions
  void reset();                    // pauses, cursor to the start of the trace
  void seek(std::size_t cursor);   // cursor to an event index
  void set_running(bool running);  // plays at the speed's expansions per second
  void set_speed(int expansions_per_second);
  bool running() const;

 signals:
  void moved();

 private:
  void after_move();

  TracePlayer* player_ = nullptr;
  QSpinBox* step_count_;
  QSpinBox* speed_;
  QPushButton* run_button_;
  QSlider* timeline_;
  QTimer* timer_;
};

}  // namespace slalom::ui
