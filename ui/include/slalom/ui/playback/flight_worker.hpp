#pragma once

// Runs a FlightSession on its own thread, so planning never blocks the GUI: the view sets how far the
// simulated flight may run and reads the latest snapshot. No Qt.

#include "slalom/ui/playback/flight_session.hpp"

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace slalom::ui {

class FlightWorker {
 public:
  using MakeSession = std::function<std::unique_ptr<FlightSession>()>;

  // `make` runs on the worker thread (loading the environment and planning the first route take time);
  // what it throws becomes error(). The flight waits at time 0 until set_target_time().
  explicit FlightWorker(MakeSession make);
  ~FlightWorker();  // stops the flight after its current step and joins
  FlightWorker(const FlightWorker&) = delete;
  FlightWorker& operator=(const FlightWorker&) = delete;

  // The runtime steps while its simulated time is below `t`.
  void set_target_time(double t);
  // Queued for the session (or for when it exists): sensed like the course's unknown obstacles.
  void inject(const InjectedShape& shape);
  void inject(const InjectedTraffic& traffic);  // the same for a moving obstacle

  // The latest published state; nullopt until the session is made. Published at most every 15 ms of
  // wall time while stepping, and whenever the flight waits or ends.
  std::optional<FlightSnapshot> snapshot() const;
  bool ready() const { return ready_; }       // the session exists (or failed: see error())
  bool finished() const { return finished_; }
  std::string error() const;

 private:
  void run(MakeSession make);
  void publish(const FlightSession& session);

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  double target_ = 0.0;
  bool stop_ = false;
  std::vector<InjectedShape> pending_;  // injected before the session existed
  std::vector<InjectedTraffic> pending_traffic_;
  std::optional<FlightSnapshot> snapshot_;
  std::string error_;
  std::atomic<bool> ready_{false};
  std::atomic<bool> finished_{false};
  FlightSession* session_ = nullptr;  // the worker thread's session, for inject()
  std::thread thread_;
};

}  // namespace slalom::ui
