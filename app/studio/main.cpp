#include "slalom/ui/editor/flight_plan_job.hpp"
#include "slalom/ui/editor/main_window.hpp"

#include <QApplication>
#include <QCommandLineParser>

#include <malloc.h>

// slalom-studio [COURSE]: the course editor. A course named on the command line is opened; a recovery
// left by a session that did not end cleanly is offered back first.
int main(int argc, char** argv) {
  // Mesa's llvmpipe allocates and frees large buffers every frame; without this glibc returns them to the
  // kernel each time and the page faults cost about as much as drawing (docs/benchmarks.md, Render).
  mallopt(M_MMAP_THRESHOLD, 128 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Slalom Studio");
  QApplication::setApplicationName("slalom-studio");
  QApplication::setApplicationDisplayName("Slalom Studio");

  QCommandLineParser parser;
  parser.setApplicationDescription("Design air slalom courses and watch the two-phase planner fly them.");
  parser.addHelpOption();
  parser.addPositionalArgument("course", "A *.course.json file to open.", "[COURSE]");
  parser.process(app);

  slalom::ui::MainWindow window;
  window.set_plan_job(slalom::ui::flight_plan_job());
  window.show();
  if (!window.offer_recovery() && !parser.positionalArguments().isEmpty()) {
    window.open_file(parser.positionalArguments().front());
  }
  return app.exec();
}
