#pragma once

// Qt first: moc 6.4 cannot parse <compare> (item_ref.hpp) as the first standard header it reads.
#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

#include "slalom/scene/document.hpp"

#include <optional>

namespace slalom::ui {

// Keeps a recovery copy of a document with unsaved changes: every `interval_ms` it writes the course to
// `<dir>/recovery.course.json` (and which file it belongs to beside it), and removes it once there is
// nothing unsaved. A recovery file still there at start means the last session did not end cleanly.
class Autosave : public QObject {
  Q_OBJECT
 public:
  Autosave(scene::CourseDocument& document, QString dir, int interval_ms, QObject* parent = nullptr);
  ~Autosave() override;

  void set_course_file(const QString& path) { course_file_ = path; }  // empty: untitled
  void write_now();  // what the timer does: write when there are new unsaved changes, else discard
  void discard();    // removes the recovery file

  struct Recovery {
    QString recovery_file;
    QString course_file;  // the saved file it belongs to; empty for an untitled course
    QDateTime written;
  };
  // A recovery in `dir` newer than the file it belongs to (or belonging to an untitled course).
  static std::optional<Recovery> find(const QString& dir);
  static QString recovery_file(const QString& dir);

 signals:
  void write_failed(const QString& message);

 private:
  scene::CourseDocument& document_;
  QString dir_;
  QString course_file_;
  QTimer timer_;
  bool unwritten_ = false;  // changes since the last write
  scene::Notifier<scene::Change>::Subscription on_change_;
};

}  // namespace slalom::ui
