// Scrubbing speed of the workbench window (issue: workbench window): frames shown per second
// (wall clock: the X server's software OpenGL renders in a process of its own) while
// stepping through a 640x480 sequence with a run's results and every overlay on. Each step
// shows the frame in every view and runs the event loop once, which paints them. Needs a
// display with GLX: run it under xvfb-run (bench/README.md).

#include <QVTKOpenGLStereoWidget.h>
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <filesystem>
#include <memory>
#include <random>

#include "core/io/sequence.h"
#include "core/pipeline/run_controller.h"
#include "core/synth/generator.h"
#include "ui/camera_view.h"
#include "ui/frame_navigator.h"
#include "ui/depth_cloud_view.h"
#include "ui/frame_prefetcher.h"
#include "ui/main_window.h"

namespace {

// A 640x480 sequence of 80 frames with stages 1-2's results, made once.
const std::string& scrubSequence() {
  static QTemporaryDir dir;
  static const std::string path = [] {
    const std::string p = dir.path().toStdString() + "/seq";
    triact::synth::SynthOptions o;
    o.frames = 80;
    o.seed = 2;
    triact::synth::generateSequence(p, o);
    const triact::PipelineOptions options;
    triact::RunController controller(triact::Sequence::open(p), options, triact::HandSelection{}, nullptr);
    triact::writeRunResult(p + "/triact", controller.run(), options, p);
    return p;
  }();
  return path;
}

// Shows frame `index` and lets the event loop paint what changed, as it does between two
// frames of playback or two moves of the slider (the 3D view at most 15 times a second).
void showAndPaint(triact::MainWindow& window, int index) {
  window.setFrameIndex(index);
  QApplication::processEvents();
}

std::unique_ptr<triact::MainWindow> openWindow() {
  auto window = std::make_unique<triact::MainWindow>();
  window->setErrorDialogsEnabled(false);
  window->resize(1280, 900);
  window->show();
  window->openSequence(QString::fromStdString(scrubSequence()));
  QApplication::processEvents();
  return window;
}

// Forward through the sequence with the slider held down (a drag), one frame per step (the
// prefetcher loads ahead), from a cold cache on every pass: 80 frames are more than the
// cache holds. While dragging, the 3D view follows at its render rate (15 Hz).
void BM_ScrubForward(benchmark::State& state) {
  auto window = openWindow();
  window->frameNavigator()->slider()->setSliderDown(true);
  const int n = static_cast<int>(window->sequence()->numFrames());
  int i = 0;
  for (auto _ : state) {
    showAndPaint(*window, i);
    i = (i + 1) % n;
  }
  state.SetItemsProcessed(state.iterations());  // items/s: frames shown per second
}
BENCHMARK(BM_ScrubForward)->Unit(benchmark::kMillisecond)->MinTime(4.0)->UseRealTime();

// Jumps to random frames (dragging the slider fast, far): nothing is prefetched usefully.
void BM_ScrubRandom(benchmark::State& state) {
  auto window = openWindow();
  window->frameNavigator()->slider()->setSliderDown(true);
  const int n = static_cast<int>(window->sequence()->numFrames());
  std::mt19937 rng(7);
  for (auto _ : state) showAndPaint(*window, static_cast<int>(rng() % n));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScrubRandom)->Unit(benchmark::kMillisecond)->MinTime(4.0)->UseRealTime();

// Back and forth over the first 12 frames: what the cache holds, nothing decoded.
void scrubBackAndForth(benchmark::State& state, triact::MainWindow& window) {
  int i = 0, step = 1;
  for (auto _ : state) {
    showAndPaint(window, i);
    if (i + step < 0 || i + step >= 12) step = -step;
    i += step;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ScrubCached(benchmark::State& state) {
  auto window = openWindow();
  scrubBackAndForth(state, *window);
}
BENCHMARK(BM_ScrubCached)->Unit(benchmark::kMillisecond)->MinTime(4.0)->UseRealTime();

// The same without the 3D view on screen (hidden): what the rest of the window costs.
void BM_ScrubCachedWithout3D(benchmark::State& state) {
  auto window = openWindow();
  window->depthCloudView()->hide();
  scrubBackAndForth(state, *window);
}
BENCHMARK(BM_ScrubCachedWithout3D)->Unit(benchmark::kMillisecond)->MinTime(4.0)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  scrubSequence();  // made before any timing
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
