// The main window as a person sees it, compared with tests/baselines/main_window.png, and
// cam0's view with a run's overlays, compared with tests/baselines/camera_view_overlays.png.

#include <gtest/gtest.h>

#include <QApplication>
#include <iostream>

#include "tests/support/baseline_image.h"
#include "tests/support/pattern_sequence.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/results_sequence.h"
#include "tests/ui/ui_test_util.h"
#include "ui/camera_view.h"
#include "ui/main_window.h"

namespace triact {
namespace {

TEST(MainWindowRenderTest, FrameTwoOfThePatternSequenceMatchesTheBaseline) {
  test::TempDir dir;
  test::writePatternSequence(dir.path());
  MainWindow window;
  window.setErrorDialogsEnabled(false);
  // A fixed size: the layout, and so the picture, depends on it.
  window.setFixedSize(1024, 720);
  ASSERT_TRUE(window.openSequence(QString::fromStdString(dir.path())));
  window.setFrameIndex(2);
  ASSERT_TRUE(test::showAndWait(&window));

  const cv::Mat picture = test::toBgr(window.picture());
  const test::ImageComparison result = test::compareWithBaseline(
      picture, TRIACT_SOURCE_DIR "/tests/baselines/main_window.png", TRIACT_RENDER_OUTPUT_DIR);
  ASSERT_TRUE(result.passed) << result.message;
  std::cout << result.message << "\n";
}

TEST(MainWindowRenderTest, OverlaysOfARunMatchTheBaseline) {
  test::TempDir dir;
  test::writeResultsSequence(dir.path());
  MainWindow window;
  window.setErrorDialogsEnabled(false);
  // Large (within Xvfb's 1280x1024), so that a person can tell the overlays apart.
  window.setFixedSize(1260, 1000);
  ASSERT_TRUE(window.openSequence(QString::fromStdString(dir.path())));
  window.setFrameIndex(8);
  ASSERT_TRUE(test::showAndWait(&window));

  const cv::Mat picture = test::grabBgr(window.cameraView(0));
  const test::ImageComparison result = test::compareWithBaseline(
      picture, TRIACT_SOURCE_DIR "/tests/baselines/camera_view_overlays.png", TRIACT_RENDER_OUTPUT_DIR);
  ASSERT_TRUE(result.passed) << result.message;
  std::cout << result.message << "\n";
}

}  // namespace
}  // namespace triact
