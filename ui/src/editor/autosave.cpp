#include "slalom/ui/editor/autosave.hpp"

#include "slalom/scene/course_io.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

namespace slalom::ui {
namespace {

QString owner_file(const QString& dir) { return QDir(dir).filePath("recovery.json"); }

}  // namespace

Autosave::Autosave(scene::CourseDocument& document, QString dir, int interval_ms, QObject* parent)
    : QObject(parent), document_(document), dir_(std::move(dir)) {
  on_change_ = document_.changed().subscribe([this](const scene::Change&) { unwritten_ = true; });
  connect(&timer_, &QTimer::timeout, this, &Autosave::write_now);
  timer_.start(interval_ms);
}

Autosave::~Autosave() = default;

QString Autosave::recovery_file(const QString& dir) { return QDir(dir).filePath("recovery.course.json"); }

void Autosave::write_now() {
  if (!document_.modified()) {
    discard();
    return;
  }
  if (!unwritten_ && QFileInfo::exists(recovery_file(dir_))) return;
  try {
    QDir().mkpath(dir_);
    scene::save_course(document_.course(), recovery_file(dir_).toStdString());
    QFile owner(owner_file(dir_));
    if (!owner.open(QIODevice::WriteOnly | QIODevice::Truncate)) throw scene::CourseSaveError(owner.fileName().toStdString() + ": cannot write");
    owner.write(QJsonDocument(QJsonObject{{"course_file", course_file_}}).toJson());
    unwritten_ = false;
  } catch (const scene::CourseSaveError& e) {
    emit write_failed(QString::fromStdString(e.what()));
  }
}

void Autosave::discard() {
  QFile::remove(recovery_file(dir_));
  QFile::remove(owner_file(dir_));
  unwritten_ = true;
}

std::optional<Autosave::Recovery> Autosave::find(const QString& dir) {
  const QFileInfo recovery(recovery_file(dir));
  if (!recovery.exists()) return std::nullopt;
  QFile owner(owner_file(dir));
  QString course_file;
  if (owner.open(QIODevice::ReadOnly)) course_file = QJsonDocument::fromJson(owner.readAll()).object()["course_file"].toString();
  const QFileInfo saved(course_file);
  if (!course_file.isEmpty() && saved.exists() && saved.lastModified() > recovery.lastModified()) return std::nullopt;
  return Recovery{recovery.absoluteFilePath(), course_file, recovery.lastModified()};
}

}  // namespace slalom::ui
