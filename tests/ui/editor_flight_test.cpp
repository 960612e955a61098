// Plan with the two-phase runtime in the editor (under xvfb-run): the flight drawn, Cancel, File > Export
// Mission from the flown path, and the aircraft model as an undoable course setting.
#include "editor_test_support.hpp"

#include <QAction>
#include <QComboBox>
#include <QDialog>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include "slalom/scene/course_io.hpp"
#include "slalom/ui/editor/flight_plan_job.hpp"

namespace slalom::ui {
namespace {

using test::EditorWindowTest;

const QString kDefault = QStringLiteral(SLALOM_SOURCE_DIR "/assets/courses/default.course.json");
constexpr int kFlightTimeoutMs = 180'000;  // a hang guard: the default course flies in about a second

QAction* action(MainWindow& w, const QString& name) {
  auto* a = w.findChild<QAction*>(name);
  EXPECT_NE(a, nullptr) << name.toStdString();
  return a;
}

// Pixels within a few levels of `rgb` (the flown path is drawn unlit, in one colour).
int pixels_near(const QImage& image, QColor rgb) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - rgb.red()) <= 6 && std::abs(c.green() - rgb.green()) <= 6 && std::abs(c.blue() - rgb.blue()) <= 6) ++n;
    }
  }
  return n;
}

const QColor kFlownColour(77, 255, 115);  // flight_plan_job.cpp: (0.3, 1.0, 0.45)

class EditorFlightTest : public EditorWindowTest {
 protected:
  void SetUp() override {
    EditorWindowTest::SetUp();
    ASSERT_TRUE(window_->open_file(kDefault));
    window_->set_plan_job(flight_plan_job());
  }

  void plan_and_wait() {
    MainWindow& w = *window_;
    ASSERT_TRUE(action(w, "plan")->isEnabled());
    action(w, "plan")->trigger();
    ASSERT_TRUE(w.plan_worker().running());
    ASSERT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }, kFlightTimeoutMs));
  }
};

TEST_F(EditorFlightTest, PlanFliesTheDefaultCourseThroughEveryGateAndDrawsTheFlight) {
  MainWindow& w = *window_;
  const int before = pixels_near(w.viewport().grabFramebuffer(), kFlownColour);
  plan_and_wait();
  const PlanOutcome& outcome = w.plan_worker().outcome();
  EXPECT_TRUE(outcome.ok) << outcome.message;
  EXPECT_TRUE(answers_->errors.isEmpty()) << answers_->errors.join("\n").toStdString();
  EXPECT_TRUE(outcome.message.find("6/6 gates") != std::string::npos) << outcome.message;

  // The global path, then the flown trajectory, which passes through every gate's disc.
  ASSERT_EQ(outcome.overlays.polylines.size(), 2u);
  const auto& flown = outcome.overlays.polylines[1].points;
  ASSERT_GE(flown.size(), 100u);
  for (const auto& gate : outcome.course.gates) {
    double nearest = 1e18;
    for (const auto& p : flown) nearest = std::min(nearest, (p.cast<double>() - gate.position).norm());
    EXPECT_LT(nearest, gate.radius) << "gate " << gate.id;
  }
  EXPECT_EQ(outcome.flown.size(), flown.size());
  ASSERT_TRUE(outcome.overlays.aircraft_position.has_value());
  EXPECT_LT((*outcome.overlays.aircraft_position - outcome.flown.back().position).norm(), 1e-9);

  // And it is on screen.
  EXPECT_GT(pixels_near(w.viewport().grabFramebuffer(), kFlownColour), before + 200);
}

TEST_F(EditorFlightTest, CancelStopsTheFlightAndTheWindowStaysResponsive) {
  MainWindow& w = *window_;
  QString stage;
  QObject::connect(&w.plan_worker(), &PlanWorker::progress, [&](double, const QString& s) { stage = s; });
  action(w, "plan")->trigger();
  ASSERT_TRUE(w.plan_worker().running());
  // Progress reaching the GUI thread while the job runs: the event loop is not blocked.
  ASSERT_TRUE(test::wait_until([&] { return !stage.isEmpty(); }));
  w.document().execute(scene::add_gate(w.document().course(), scene::Gate{"G7", {300, 300, 80}, 0, 0, 10}));
  EXPECT_EQ(w.document().course().gates.size(), 7u) << "editing while planning";
  ASSERT_TRUE(action(w, "cancel_plan")->isEnabled());
  action(w, "cancel_plan")->trigger();
  ASSERT_TRUE(test::wait_until([&] { return !w.plan_worker().running(); }, kFlightTimeoutMs));
  ASSERT_EQ(answers_->errors.size(), 1);
  EXPECT_TRUE(answers_->errors[0].contains("planning cancelled")) << answers_->errors[0].toStdString();
  EXPECT_FALSE(w.plan_worker().outcome().ok);
  EXPECT_TRUE(w.plan_worker().outcome().flown.empty());
  EXPECT_FALSE(action(w, "export_qgc-plan")->isEnabled()) << "a cancelled plan has no flight to export";
  EXPECT_EQ(w.plan_worker().outcome().course.gates.size(), 6u) << "the course as it was when Plan started";
  EXPECT_FALSE(action(w, "cancel_plan")->isEnabled());
  const auto& partial = w.plan_worker().outcome().overlays.polylines;
  const std::size_t cancelled_samples = partial.size() == 2 ? partial[1].points.size() : 0;

  // The cancelled flight stopped early: the whole flight of the same course is longer.
  w.undo();
  ASSERT_EQ(w.document().course(), w.plan_worker().outcome().course);
  plan_and_wait();
  ASSERT_TRUE(w.plan_worker().outcome().ok) << w.plan_worker().outcome().message;
  EXPECT_LT(cancelled_samples, w.plan_worker().outcome().flown.size() / 2);
  EXPECT_TRUE(action(w, "export_qgc-plan")->isEnabled());
}

TEST_F(EditorFlightTest, ExportMissionWritesEveryFormatFromTheFlownPath) {
  MainWindow& w = *window_;
  for (const char* name : {"qgc-plan", "wpl", "kml", "csv", "gltf"}) {
    EXPECT_FALSE(action(w, QString("export_") + name)->isEnabled()) << name << " before any plan";
  }
  EXPECT_FALSE(w.export_mission(scene::ExportFormat::csv, path("early.csv")));
  ASSERT_EQ(answers_->errors.size(), 1);
  EXPECT_TRUE(answers_->errors[0].contains("plan the course first"));

  plan_and_wait();
  ASSERT_TRUE(w.plan_worker().outcome().ok) << w.plan_worker().outcome().message;
  const std::pair<const char*, QString> files[] = {{"qgc-plan", "mission.plan"}, {"wpl", "mission.waypoints"},
                                                   {"kml", "flight.kml"},        {"csv", "mission.csv"},
                                                   {"gltf", "scene.glb"}};
  for (const auto& [name, file] : files) {
    answers_->save_name = path(file);
    QAction* a = action(w, QString("export_") + name);
    ASSERT_TRUE(a->isEnabled()) << name;
    a->trigger();
    QFile f(path(file));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << name;
    const QByteArray bytes = f.readAll();
    EXPECT_GT(bytes.size(), 100) << name;
    if (QString(name) == "qgc-plan") {
      QJsonParseError error;
      const QJsonDocument plan = QJsonDocument::fromJson(bytes, &error);
      ASSERT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
      EXPECT_EQ(plan.object()["fileType"].toString(), "Plan");
      // A take-off-to-landing mission has at least the start, the six gates and the end.
      EXPECT_GE(plan.object()["mission"].toObject()["items"].toArray().size(), 8);
    } else if (QString(name) == "wpl") {
      EXPECT_TRUE(bytes.startsWith("QGC WPL 110"));
    } else if (QString(name) == "kml") {
      EXPECT_TRUE(bytes.contains("<kml"));
    } else if (QString(name) == "gltf") {
      EXPECT_TRUE(bytes.startsWith("glTF"));
    }
  }
  EXPECT_EQ(answers_->errors.size(), 1) << answers_->errors.join("\n").toStdString();

  // A file that cannot be written: the exporter's message in a dialog, nothing else happens.
  answers_->save_name = path("no-such-folder/mission.plan");
  action(w, "export_qgc-plan")->trigger();
  ASSERT_EQ(answers_->errors.size(), 2);
  EXPECT_TRUE(answers_->errors[1].startsWith("Export failed")) << answers_->errors[1].toStdString();
  EXPECT_TRUE(answers_->errors[1].contains("mission.plan")) << answers_->errors[1].toStdString();
}

// Answers the modal Course Settings dialog once it is shown: `edit` changes it, then OK.
void answer_settings_dialog(const std::function<void(QDialog&)>& edit) {
  QTimer::singleShot(0, [edit] {
    auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    ASSERT_NE(dialog, nullptr);
    edit(*dialog);
    dialog->accept();
  });
}

TEST_F(EditorFlightTest, AircraftModelIsAnUndoableCourseSettingSavedInTheFile) {
  MainWindow& w = *window_;
  ASSERT_EQ(w.document().course().aircraft.model, "point-mass");
  const scene::Course before = w.document().course();
  answer_settings_dialog([](QDialog& dialog) {
    auto* model = dialog.findChild<QComboBox*>("aircraft.model");
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->currentText(), "point-mass");
    ASSERT_GE(model->findText("f16"), 0);
    model->setCurrentText("f16");
  });
  w.edit_settings();
  EXPECT_EQ(w.document().course().aircraft.model, "f16");
  EXPECT_TRUE(w.document().modified());
  scene::Course expected = before;
  expected.aircraft.model = "f16";
  EXPECT_EQ(w.document().course(), expected) << "only the model changed";

  w.undo();
  EXPECT_EQ(w.document().course(), before);
  w.redo();
  EXPECT_EQ(w.document().course().aircraft.model, "f16");

  ASSERT_TRUE(w.save_as(path("f16.course.json")));
  QFile f(path("f16.course.json"));
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(QJsonDocument::fromJson(f.readAll()).object()["aircraft"].toObject()["model"].toString(), "f16");
  const scene::CourseLoad reloaded = scene::load_course(path("f16.course.json").toStdString());
  ASSERT_TRUE(reloaded.ok()) << reloaded.message();
  EXPECT_EQ(reloaded.course->aircraft.model, "f16");

  // The dialog opens on the saved choice, and choosing it again is no step.
  answer_settings_dialog([](QDialog& dialog) {
    EXPECT_EQ(dialog.findChild<QComboBox*>("aircraft.model")->currentText(), "f16");
  });
  const bool could_undo = w.document().can_undo();
  w.edit_settings();
  EXPECT_FALSE(w.document().modified());
  EXPECT_EQ(w.document().can_undo(), could_undo);
}

}  // namespace
}  // namespace slalom::ui
