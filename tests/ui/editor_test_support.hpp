#pragma once

// Shared by the widget tests: one QApplication for the test executable, isolated settings, a main
// window whose prompts are answered by the test, and mouse input addressed by world position.

#include <QApplication>
#include <QCoreApplication>
#include <QMouseEvent>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "slalom/ui/editor/main_window.hpp"
#include "slalom/ui/render/viewport.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <thread>

namespace slalom::ui::test {

inline QApplication& app() {
  static int argc = 1;
  static char name[] = "slalom_ui_tests";
  static char* argv[] = {name, nullptr};
  // Whoever made the application, the editor tests' settings and data stay out of the user's.
  QStandardPaths::setTestModeEnabled(true);  // QSettings and data folders under ~/.qttest
  QCoreApplication::setOrganizationName("slalom-editor-tests");
  QCoreApplication::setApplicationName("slalom-editor-tests");
  if (auto* existing = qobject_cast<QApplication*>(QCoreApplication::instance())) return *existing;
  // Never destroyed: a QApplication destroyed by exit handlers runs after Qt Gui's own statics are gone.
  static auto* instance = new QApplication(argc, argv);
  return *instance;
}

// Pumps events until `done` or a generous timeout (a hang guard, not a performance assertion).
inline bool wait_until(const std::function<bool()>& done, int timeout_ms = 10'000) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// What the window asked and what the test answers.
struct Answers {
  UnsavedChoice unsaved = UnsavedChoice::cancel;
  bool restore = true;
  QString open_name;
  QString save_name;
  int unsaved_asked = 0;
  int restore_asked = 0;
  QStringList errors;  // "title: message"
};

inline EditorPrompts answered_by(const std::shared_ptr<Answers>& a) {
  EditorPrompts p;
  p.unsaved_changes = [a](QWidget*, const QString&) {
    ++a->unsaved_asked;
    return a->unsaved;
  };
  p.restore_recovery = [a](QWidget*, const QString&, const QDateTime&) {
    ++a->restore_asked;
    return a->restore;
  };
  p.show_error = [a](QWidget*, const QString& title, const QString& message) { a->errors << title + ": " + message; };
  p.open_file_name = [a](QWidget*, const QString&, const QString&) { return a->open_name; };
  p.save_file_name = [a](QWidget*, const QString&, const QString&) { return a->save_name; };
  return p;
}

// A shown main window with answered prompts, its own recovery folder and empty settings.
class EditorWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    app();
    QSettings().clear();
    ASSERT_TRUE(dir_.isValid());
    window_ = make_window();
  }
  void TearDown() override { window_.reset(); }

  std::unique_ptr<MainWindow> make_window() {
    EditorOptions options;
    options.prompts = answered_by(answers_);
    options.recovery_dir = dir_.filePath("recovery");
    options.autosave_interval_ms = 60'000;  // tests write the recovery explicitly
    auto window = std::make_unique<MainWindow>(std::move(options));
    window->resize(1000, 700);
    window->show();
    EXPECT_TRUE(wait_until([&] { return window->viewport().isVisible() && window->viewport().width() > 100; }));
    QCoreApplication::processEvents();
    return window;
  }

  QString path(const QString& name) const { return dir_.filePath(name); }

  QTemporaryDir dir_;
  std::shared_ptr<Answers> answers_ = std::make_shared<Answers>();
  std::unique_ptr<MainWindow> window_;
};

// The widget point whose pick ray meets `world` (found through pick_on_plane at world's height, so it
// holds for any camera the view has). Newton steps on the plane mapping, from the view's centre.
inline std::optional<QPointF> screen_point_of(const Viewport& view, const Eigen::Vector3d& world) {
  QPointF p(view.width() / 2.0, view.height() / 2.0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const auto at = view.pick_on_plane(p, world.z());
    const auto dx = view.pick_on_plane(p + QPointF(1, 0), world.z());
    const auto dy = view.pick_on_plane(p + QPointF(0, 1), world.z());
    if (!at || !dx || !dy) return std::nullopt;
    const Eigen::Vector2d error = (world - *at).head<2>();
    if (error.norm() < 1e-6) break;
    Eigen::Matrix2d jacobian;
    jacobian.col(0) = (*dx - *at).head<2>();
    jacobian.col(1) = (*dy - *at).head<2>();
    if (std::abs(jacobian.determinant()) < 1e-12) return std::nullopt;
    const Eigen::Vector2d step = jacobian.inverse() * error;
    p += QPointF(step.x(), step.y());
  }
  if (p.x() < 0 || p.y() < 0 || p.x() >= view.width() || p.y() >= view.height()) return std::nullopt;
  return p;
}

inline void send_mouse(QWidget& widget, QEvent::Type type, const QPointF& pos, Qt::MouseButton button,
                       Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent event(type, pos, widget.mapToGlobal(pos), button, buttons, modifiers);
  QApplication::sendEvent(&widget, &event);
}

// Presses the left button where `world` is drawn; false when the view does not show it.
inline bool press_at(Viewport& view, const Eigen::Vector3d& world) {
  const auto at = view.project(world);
  if (!at) return false;
  send_mouse(view, QEvent::MouseButtonPress, *at, Qt::LeftButton, Qt::LeftButton);
  return true;
}

// A shown 640 x 480 view of `course` (which must outlive it) from the top, its clicks going to `tool`.
inline std::unique_ptr<Viewport> top_view(const scene::Course& course, ViewportTool* tool) {
  auto view = std::make_unique<Viewport>();
  view->set_course(&course);
  view->resize(640, 480);
  view->show();
  view->set_view(ViewPreset::top);
  view->set_tool(tool);
  return view;
}

inline void click(QWidget& widget, const QPointF& pos) {
  send_mouse(widget, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
  send_mouse(widget, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);
}

// Press at `from`, move in steps to `to`, release there.
inline void drag(QWidget& widget, const QPointF& from, const QPointF& to, Qt::KeyboardModifiers modifiers = Qt::NoModifier,
                 int steps = 8) {
  send_mouse(widget, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, modifiers);
  for (int i = 1; i <= steps; ++i) {
    const QPointF p = from + (to - from) * (static_cast<double>(i) / steps);
    send_mouse(widget, QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton, modifiers);
  }
  send_mouse(widget, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, modifiers);
}

}  // namespace slalom::ui::test
