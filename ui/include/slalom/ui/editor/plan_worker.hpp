#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QObject>
#include <QString>

#include "slalom/planning/aircraft_state.hpp"
#include "slalom/planning/stop_condition.hpp"
#include "slalom/scene/course.hpp"
#include "slalom/ui/render/viewport.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class QThread;

namespace slalom::ui {

struct PlanOutcome {
  bool ok = false;
  std::string message;  // what was planned, or why it failed: shown to the user
  Overlays overlays;    // the global path, the flown trajectory ...: drawn over the course
  std::vector<planning::AircraftState> flown;  // the flown path, when the job flew the course (Export Mission)
  scene::Course course;  // the course as it was planned (set by PlanWorker)
};

// Called from the worker thread: fraction done in [0, 1] (negative when unknown) and the current stage.
using PlanProgress = std::function<void(double fraction, const std::string& stage)>;

// What Plan runs. It must honour `stop` (its cancel flag is the Cancel button) and may throw; an
// exception becomes a failed outcome with its message.
using PlanJob = std::function<PlanOutcome(const scene::Course& course, const std::string& course_dir,
                                          const planning::StopCondition& stop, const PlanProgress& progress)>;

// Runs one PlanJob at a time in a thread of its own; signals arrive in the thread that owns the worker.
class PlanWorker : public QObject {
  Q_OBJECT
 public:
  explicit PlanWorker(QObject* parent = nullptr);
  ~PlanWorker() override;  // cancels a running job and waits for it

  // The job gets its own copy of the course. False when a job is already running.
  bool start(PlanJob job, scene::Course course, std::string course_dir);
  void cancel();
  bool running() const { return thread_ != nullptr; }
  const PlanOutcome& outcome() const { return outcome_; }  // the last finished job's

 signals:
  void progress(double fraction, const QString& stage);
  void finished(bool ok, const QString& message);

 private:
  void done(PlanOutcome outcome);

  std::unique_ptr<QThread> thread_;
  std::atomic<bool> cancel_{false};
  PlanOutcome outcome_;
};

}  // namespace slalom::ui
