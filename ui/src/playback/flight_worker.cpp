#include "slalom/ui/playback/flight_worker.hpp"

#include <chrono>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace slalom::ui {

FlightWorker::FlightWorker(MakeSession make) : thread_([this, make = std::move(make)] { run(make); }) {}

FlightWorker::~FlightWorker() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void FlightWorker::set_target_time(double t) {
  {
    const std::lock_guard lock(mutex_);
    target_ = t;
  }
  wake_.notify_all();
}

void FlightWorker::inject(const InjectedShape& shape) {
  const std::lock_guard lock(mutex_);
  if (session_ != nullptr) {
    session_->inject(shape);  // the world's own queue: the runtime takes it in at its next sensing
  } else {
    pending_.push_back(shape);
  }
}

void FlightWorker::inject(const InjectedTraffic& traffic) {
  const std::lock_guard lock(mutex_);
  if (session_ != nullptr) {
    session_->inject(traffic);
  } else {
    pending_traffic_.push_back(traffic);
  }
}

std::optional<FlightSnapshot> FlightWorker::snapshot() const {
  const std::lock_guard lock(mutex_);
  return snapshot_;
}

std::string FlightWorker::error() const {
  const std::lock_guard lock(mutex_);
  return error_;
}

void FlightWorker::publish(const FlightSession& session) {
  FlightSnapshot s = session.snapshot();  // copied outside the lock
  const std::lock_guard lock(mutex_);
  snapshot_ = std::move(s);
}

void FlightWorker::run(MakeSession make) {
  // Lower this thread's priority (on Linux a nice value is per thread): on a busy machine the scheduler
  // then runs the GUI thread first, so planning delays the flight, never the event loop.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), getpriority(PRIO_PROCESS, 0) + 5);
  std::unique_ptr<FlightSession> session;
  try {
    session = make();
  } catch (const std::exception& e) {
    const std::lock_guard lock(mutex_);
    error_ = e.what();
  }
  if (!session) {
    ready_ = finished_ = true;
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    session_ = session.get();
    for (const InjectedShape& s : pending_) session->inject(s);
    pending_.clear();
    for (const InjectedTraffic& t : pending_traffic_) session->inject(t);
    pending_traffic_.clear();
  }
  publish(*session);
  ready_ = true;
  auto last_publish = std::chrono::steady_clock::now();
  while (true) {
    {
      std::unique_lock lock(mutex_);
      if (!stop_ && (session->finished() || session->time() >= target_)) {
        lock.unlock();
        publish(*session);
        if (session->finished()) finished_ = true;  // after the last publish: finished() means final
        lock.lock();
        wake_.wait(lock, [&] { return stop_ || (!session->finished() && session->time() < target_); });
      }
      if (stop_) break;
    }
    session->step();
    const auto now = std::chrono::steady_clock::now();
    if (now - last_publish >= std::chrono::milliseconds(15)) {
      publish(*session);
      last_publish = now;
    }
  }
  const std::lock_guard lock(mutex_);
  session_ = nullptr;
}

}  // namespace slalom::ui
