#include "slalom/ui/editor/flight_plan_job.hpp"
#include "slalom/ui/editor/main_window.hpp"
#include "slalom/ui/playback/playback_dock.hpp"
#include "slalom/ui/render/viewport.hpp"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QPixmap>
#include <QSettings>
#include <QThread>

#include "slalom_version.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <malloc.h>

namespace {

// Pumps events for `ms` milliseconds (the playback's timer, the view's frames).
void pump(int ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
}

// --screenshot: the window as a user sees it, at --size, with --dock opened (docs/images, README).
int screenshot(slalom::ui::MainWindow& window, const QString& file, const QString& size, const QString& dock,
               const QString& map) {
  const QStringList wh = size.split('x');
  if (wh.size() != 2 || wh[0].toInt() < 200 || wh[1].toInt() < 200) {
    std::fprintf(stderr, "slalom-studio: --size: expected WIDTHxHEIGHT, got '%s'\n", qPrintable(size));
    return 2;
  }
  window.resize(wh[0].toInt(), wh[1].toInt());
  pump(300);
  // As File > Import OctoMap does it, then framed: a building's floor is a speck in a 600 m world.
  if (!map.isEmpty()) {
    if (!window.import_octomap(map)) return 1;
    Eigen::AlignedBox3d box;
    for (const auto& v : window.viewport().voxels()) box.extend(v.center.cast<double>());
    if (!box.isEmpty()) window.viewport().frame(box);
    pump(300);
  }
  const QString action = dock == "global"      ? "debug_global_search"
                         : dock == "local"     ? "debug_local_search"
                         : dock == "inspector" ? "inspect_lattice"
                         : dock == "playback"  ? "fly_and_play_back"
                         : dock == "plan"      ? "plan"
                                               : QString();
  if (!dock.isEmpty() && action.isEmpty()) {
    std::fprintf(stderr, "slalom-studio: --dock: one of global, local, inspector, playback, plan\n");
    return 2;
  }
  if (!action.isEmpty()) window.findChild<QAction*>(action)->trigger();
  if (dock == "playback") {
    window.playback().set_speed(20);
    pump(15000);
    window.playback().set_playing(false);
  } else if (dock == "plan") {
    while (window.plan_worker().running()) pump(100);
  }
  pump(800);
  if (!window.grab().save(file)) {
    std::fprintf(stderr, "slalom-studio: cannot write '%s'\n", qPrintable(file));
    return 1;
  }
  return 0;
}

// Qt aborts when it finds no window system, and under the offscreen and minimal platforms the 3D view
// (a QOpenGLWidget) crashes in Qt 6.4: a user gets a sentence instead. Empty when the studio can open.
std::string missing_window_system() {
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  const std::string name = platform ? platform : "";
  if (name.rfind("offscreen", 0) == 0 || name.rfind("minimal", 0) == 0)
    return "the Qt platform '" + name + "' has no OpenGL windows for the 3D view; unset QT_QPA_PLATFORM";
  const bool x11 = name.empty() || name.rfind("xcb", 0) == 0;
  if (x11 && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    return "no display (DISPLAY is not set); run it on a desktop or under xvfb-run";
  return "";
}

}  // namespace

// slalom-studio [COURSE]: the course editor. A course named on the command line is opened; a recovery
// left by a session that did not end cleanly is offered back first.
int main(int argc, char** argv) {
  // Answered before QApplication, which needs a display.
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0) {
      std::printf("slalom-studio %s%s%s%s\n", SLALOM_VERSION, *SLALOM_GIT_REVISION ? " (git " : "", SLALOM_GIT_REVISION,
                  *SLALOM_GIT_REVISION ? ")" : "");
      return 0;
    }
  }
  // Mesa's llvmpipe allocates and frees large buffers every frame; without this glibc returns them to the
  // kernel each time and the page faults cost about as much as drawing (docs/benchmarks.md, Render).
  mallopt(M_MMAP_THRESHOLD, 128 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  if (const std::string why = missing_window_system(); !why.empty()) {
    std::fprintf(stderr, "slalom-studio: %s (`slalom render` draws courses without one)\n", why.c_str());
    return 2;
  }
  QApplication app(argc, argv);
  if (QOpenGLContext probe; !probe.create()) {
    std::fprintf(stderr, "slalom-studio: this display offers no OpenGL context for the 3D view\n");
    return 2;
  }
  QApplication::setOrganizationName("Slalom Studio");
  QApplication::setApplicationName("slalom-studio");
  QApplication::setApplicationDisplayName("Slalom Studio");

  QCommandLineParser parser;
  parser.setApplicationDescription("Design air slalom courses and watch the two-phase planner fly them.");
  parser.addHelpOption();
  parser.addOption(QCommandLineOption("version", "Print the version and the git revision, then exit."));
  parser.addPositionalArgument("course", "A *.course.json file to open.", "[COURSE]");
  const QCommandLineOption shot("screenshot", "Write the window to FILE (PNG) and quit.", "FILE");
  const QCommandLineOption size("size", "With --screenshot: the window's size.", "WxH", "1600x1000");
  const QCommandLineOption dock("dock", "With --screenshot: open global, local, inspector, playback or plan.", "NAME");
  const QCommandLineOption map("import-octomap", "With --screenshot: import this OctoMap (.bt) first and frame it.", "FILE");
  parser.addOptions({shot, size, dock, map});
  parser.process(app);

  // A screenshot leaves the user's settings (window layout, recent files) alone.
  if (parser.isSet(shot)) QApplication::setApplicationName("slalom-studio-screenshot");
  if (parser.isSet(shot)) QSettings().clear();
  slalom::ui::MainWindow window;
  window.set_plan_job(slalom::ui::flight_plan_job());
  window.show();
  const bool recovered = !parser.isSet(shot) && window.offer_recovery();
  if (!recovered && !parser.positionalArguments().isEmpty()) window.open_file(parser.positionalArguments().front());
  if (parser.isSet(shot)) return screenshot(window, parser.value(shot), parser.value(size), parser.value(dock),
                                           parser.value(map));
  return app.exec();
}
