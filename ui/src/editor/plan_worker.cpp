#include "slalom/ui/editor/plan_worker.hpp"

#include <QMetaObject>
#include <QThread>

#include <exception>

namespace slalom::ui {

PlanWorker::PlanWorker(QObject* parent) : QObject(parent) {}

PlanWorker::~PlanWorker() {
  if (!thread_) return;
  cancel();
  thread_->wait();
}

bool PlanWorker::start(PlanJob job, scene::Course course, std::string course_dir) {
  if (running()) return false;
  cancel_ = false;
  // Progress and the outcome cross back to this object's thread as queued calls; they are dropped
  // when the worker is destroyed first.
  thread_.reset(QThread::create([this, job = std::move(job), course = std::move(course), dir = std::move(course_dir)] {
    const PlanProgress report = [this](double fraction, const std::string& stage) {
      QMetaObject::invokeMethod(
          this, [this, fraction, stage = QString::fromStdString(stage)] { emit progress(fraction, stage); },
          Qt::QueuedConnection);
    };
    planning::StopCondition stop;
    stop.cancel = &cancel_;
    PlanOutcome outcome;
    try {
      outcome = job(course, dir, stop, report);
    } catch (const std::exception& e) {
      outcome.ok = false;
      outcome.message = std::string("planning failed: ") + e.what();
    } catch (...) {
      outcome.ok = false;
      outcome.message = "planning failed: unknown error";
    }
    if (cancel_ && !outcome.ok && outcome.message.empty()) outcome.message = "planning cancelled";
    outcome.course = course;
    QMetaObject::invokeMethod(this, [this, outcome = std::move(outcome)]() mutable { done(std::move(outcome)); },
                              Qt::QueuedConnection);
  }));
  thread_->start(QThread::LowPriority);  // the GUI thread first: the window stays responsive on a loaded machine
  return true;
}

void PlanWorker::cancel() { cancel_ = true; }

void PlanWorker::done(PlanOutcome outcome) {
  thread_->wait();
  thread_.reset();
  outcome_ = std::move(outcome);
  emit finished(outcome_.ok, QString::fromStdString(outcome_.message));
}

}  // namespace slalom::ui
