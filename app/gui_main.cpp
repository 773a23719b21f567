// triact-gui [SEQ]: the workbench window, opening sequence folder SEQ when given.

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QStringList>
#include <QSurfaceFormat>
#include <cstdio>
#include <cstring>

#include "ui/main_window.h"

namespace {

constexpr const char* kUsage =
    "usage: triact-gui [SEQ]\n"
    "\n"
    "Shows a Triact sequence: the three camera images of a frame and cam0's depth as a\n"
    "point cloud. SEQ is a sequence folder (rig.yaml, cam0/, cam1/, cam2/, ...); without\n"
    "it, open one with File > Open.\n"
    "\n"
    "options:\n"
    "  -h, --help   show this help and exit\n"
    "  Qt's own options (e.g. -platform, -style) are accepted too.\n";

}  // namespace

int main(int argc, char** argv) {
  // Before QApplication, which needs a display: --help must work without one.
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  // VTK renders into Qt's OpenGL context, which takes its format from the default at the
  // time QApplication is created.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("triact-gui");

  // QApplication has taken its own options out of the arguments.
  QStringList args = QApplication::arguments();
  args.removeFirst();
  for (int i = 0; i < args.size(); ++i) {
    if (i > 0 || args[i].startsWith('-')) {
      std::fprintf(stderr, "triact-gui: unexpected argument '%s'\n\n%s", qPrintable(args[i]), kUsage);
      return 2;
    }
  }

  triact::MainWindow window;
  window.resize(1280, 900);
  window.show();
  if (!args.isEmpty()) window.openSequence(args.front());
  return app.exec();
}
