// triact-gui [SEQ]: the workbench window, opening sequence folder SEQ when given.

#include <QVTKOpenGLStereoWidget.h>

#include <QApplication>
#include <QStringList>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <cstring>

#include "app/cli/recognition_commands.h"
#include "app/cli/tracking_commands.h"
#include "core/util/error.h"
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
    "  -h, --help          show this help and exit\n"
    "  --frame N           show frame number N (the nearest frame that exists)\n"
    "  --references        show the References panel (the model's reference trajectories)\n"
    "  --screenshot FILE   save a picture of the window as PNG and exit\n"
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
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("triact-gui");
  QApplication::setOrganizationName("triact");  // QSettings: ~/.config/triact/triact-gui.conf

  // QApplication has taken its own options out of the arguments.
  QStringList args = QApplication::arguments();
  args.removeFirst();
  QString sequence, screenshot;
  int frame = -1;
  bool references = false;
  for (int i = 0; i < args.size(); ++i) {
    const bool has_value = i + 1 < args.size();
    if (args[i] == "--references") {
      references = true;
    } else if (args[i] == "--screenshot" && has_value) {
      screenshot = args[++i];
    } else if (args[i] == "--frame" && has_value) {
      bool ok = false;
      frame = args[++i].toInt(&ok);
      if (!ok || frame < 0) {
        std::fprintf(stderr, "triact-gui: --frame expects a frame number, not '%s'\n", qPrintable(args[i]));
        return 1;
      }
    } else if (!args[i].startsWith('-') && sequence.isEmpty()) {
      sequence = args[i];
    } else {
      std::fprintf(stderr, "triact-gui: unexpected argument '%s' (see --help)\n", qPrintable(args[i]));
      return 1;
    }
  }

  triact::MainWindow window;
  // Run > Run pipeline uses the built-in model where it fits, as `triact run` does.
  window.setModelDir(QString::fromStdString(triact::cli::defaultModelDir()));
  // ... and the built-in wrist model.
  try {
    triact::PipelineOptions options = window.pipelineOptions();
    triact::cli::setWristModel(options, "");
    window.setPipelineOptions(options);
  } catch (const triact::Error& e) {
    std::fprintf(stderr, "triact-gui: warning: %s; the wrist estimate is not corrected\n", e.what());
  }
  window.resize(1280, 900);
  // A screenshot shows the default layout, not the one a person left.
  if (screenshot.isEmpty()) window.restoreLayout();
  if (references) window.setReferencesVisible(true);
  window.show();
  if (!screenshot.isEmpty()) window.setErrorDialogsEnabled(false);
  if (!sequence.isEmpty() && window.openSequence(sequence) && frame >= 0) window.showFrameNumber(frame);
  if (!screenshot.isEmpty()) {
    int status = 0;
    QObject::connect(&window, &triact::MainWindow::errorReported, [&](const QString&, const QString& message) {
      std::fprintf(stderr, "triact-gui: %s\n", qPrintable(message));
      status = 1;
    });
    // Give the views a moment to paint (the 3D view renders on the first paint).
    QTimer::singleShot(700, [&] {
      window.waitForBackgroundWork();  // the events list complete, as a person sees it a moment later
      if (!window.exportScreenshot(&window, screenshot)) status = 1;
      QApplication::exit(status);
    });
  }
  return app.exec();
}
