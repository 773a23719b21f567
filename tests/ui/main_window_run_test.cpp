// Running the pipeline from MainWindow (Run > Run pipeline): a synthetic sequence without
// results is opened, run in the worker thread, and its results written and shown; a run
// can be cancelled and then writes nothing.

#include <gtest/gtest.h>

#include <QAction>
#include <QDoubleSpinBox>
#include <QProgressBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QToolButton>
#include <filesystem>
#include <iostream>

#include "core/io/run_results.h"
#include "core/io/sequence.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/results_sequence.h"
#include "tests/ui/ui_test_util.h"
#include "ui/camera_view.h"
#include "ui/hand_error_plot.h"
#include "ui/main_window.h"
#include "ui/options_panel.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

// A run of the small sequence takes a few seconds; a slow machine under load gets more.
constexpr int kRunTimeoutMs = 180000;

class MainWindowRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.setErrorDialogsEnabled(false);
    window_.resize(1200, 800);
  }

  test::TempDir dir_;
  MainWindow window_;
};

TEST_F(MainWindowRunTest, RunPipelineWritesTheResultsAndShowsThem) {
  test::writeSmallSequence(dir_.path());
  ASSERT_TRUE(window_.openSequence(QString::fromStdString(dir_.path())));
  ASSERT_TRUE(test::showAndWait(&window_));
  EXPECT_FALSE(window_.results());
  EXPECT_FALSE(window_.handErrorPlot()->isVisibleTo(&window_));
  EXPECT_EQ(window_.runAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_R));
  EXPECT_FALSE(window_.cancelRunAction()->isEnabled());
  window_.setFrameIndex(5);

  // An option edited in the Options panel is what the run uses (and writes to options.yaml).
  qobject_cast<QDoubleSpinBox*>(window_.optionsPanel()->field("hand-sigma"))->setValue(41.5);
  EXPECT_DOUBLE_EQ(window_.pipelineOptions().tracker.hand_sigma_mm, 41.5);

  QSignalSpy finished(&window_, &MainWindow::runFinished);
  QSignalSpy errors(&window_, &MainWindow::errorReported);
  // The results so far are shown while the run goes, after every frame here.
  window_.setPartialResultsInterval(0);
  QSignalSpy partial(&window_, &MainWindow::partialResultsShown);
  int hand_rows_seen = -1;
  QObject::connect(&window_, &MainWindow::partialResultsShown, [&](int rows) {
    if (hand_rows_seen < 0) hand_rows_seen = rows;
    EXPECT_EQ(window_.results() ? static_cast<int>(window_.results()->hand.size()) : -1, rows);
  });
  QTest::keyClick(&window_, Qt::Key_R, Qt::ControlModifier);
  ASSERT_TRUE(window_.isRunning());
  EXPECT_TRUE(window_.runProgressBar()->isVisible());
  EXPECT_TRUE(window_.cancelRunButton()->isVisible());
  EXPECT_TRUE(window_.cancelRunAction()->isEnabled());
  EXPECT_FALSE(window_.runAction()->isEnabled());
  // The GUI thread is free while the worker runs: the window still steps frames.
  window_.nextFrameAction()->trigger();
  EXPECT_EQ(window_.frameIndex(), 6);

  ASSERT_TRUE(finished.count() > 0 || finished.wait(kRunTimeoutMs));
  EXPECT_EQ(finished.at(0).at(0).toString(), "finished");
  EXPECT_GE(partial.count(), 2);
  EXPECT_GE(hand_rows_seen, 1);  // the first shown held the first frame or so, not the whole run
  EXPECT_LT(hand_rows_seen, static_cast<int>(window_.sequence()->numFrames()));
  EXPECT_EQ(errors.count(), 0) << (errors.isEmpty() ? "" : errors.at(0).at(1).toString().toStdString());
  EXPECT_FALSE(window_.isRunning());
  EXPECT_FALSE(window_.runProgressBar()->isVisible());
  EXPECT_FALSE(window_.cancelRunButton()->isVisible());
  EXPECT_TRUE(window_.runAction()->isEnabled());
  EXPECT_TRUE(window_.statusBar()->currentMessage().startsWith("Run finished"))
      << window_.statusBar()->currentMessage().toStdString();
  EXPECT_TRUE(fs::exists(dir_.file("triact/tracks.csv")));
  EXPECT_TRUE(fs::exists(dir_.file("triact/hand.csv")));
  EXPECT_NE(test::readText(dir_.file("triact/options.yaml")).find("hand_sigma_mm: 41.5"), std::string::npos);

  // The results are loaded and shown on the frame that was shown, with the hand's trace (for
  // the events of a palm left behind).
  ASSERT_TRUE(window_.results());
  EXPECT_EQ(window_.results()->hand.size(), readRunResults(dir_.file("triact")).hand.size());
  EXPECT_EQ(window_.results()->hand_trace.size(), window_.results()->hand.size() - 1);
  EXPECT_TRUE(window_.handErrorPlot()->isVisible());
  EXPECT_FALSE(window_.handErrorPlot()->points().empty());
  EXPECT_EQ(window_.frameIndex(), 6);
  const int frame = window_.sequence()->frames()[6];
  EXPECT_EQ(window_.handErrorPlot()->currentFrame(), frame);
  const auto [first, last] = window_.results()->tracksAt(frame);
  ASSERT_NE(first, last);
  EXPECT_FALSE(window_.cameraView(0)->overlay().tracks.empty());
}

TEST_F(MainWindowRunTest, ACancelledRunWritesNothingAndTheWindowStaysUsable) {
  test::writeSmallSequence(dir_.path(), 30);
  ASSERT_TRUE(window_.openSequence(QString::fromStdString(dir_.path())));
  ASSERT_TRUE(test::showAndWait(&window_));

  QSignalSpy finished(&window_, &MainWindow::runFinished);
  QSignalSpy errors(&window_, &MainWindow::errorReported);
  window_.runAction()->trigger();
  ASSERT_TRUE(window_.isRunning());
  QTest::keyClick(&window_, Qt::Key_Escape);
  ASSERT_TRUE(finished.count() > 0 || finished.wait(kRunTimeoutMs));
  EXPECT_EQ(finished.at(0).at(0).toString(), "cancelled");
  EXPECT_EQ(errors.count(), 0);
  EXPECT_EQ(window_.statusBar()->currentMessage(), "Run cancelled");
  EXPECT_FALSE(fs::exists(dir_.file("triact/tracks.csv")));
  EXPECT_FALSE(fs::exists(dir_.file("triact/hand.csv")));
  EXPECT_FALSE(window_.results());

  // Usable: the frames still step, and the next run can start (and be cancelled again).
  EXPECT_FALSE(window_.isRunning());
  EXPECT_FALSE(window_.runProgressBar()->isVisible());
  EXPECT_FALSE(window_.cancelRunAction()->isEnabled());
  window_.nextFrameAction()->trigger();
  EXPECT_EQ(window_.frameIndex(), 1);
  EXPECT_EQ(window_.cameraView(0)->frame(), window_.sequence()->frames()[1]);
  ASSERT_TRUE(window_.runPipeline());
  ASSERT_TRUE(window_.cancelRunButton()->isVisible());
  QTest::mouseClick(window_.cancelRunButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.wait(kRunTimeoutMs));
  EXPECT_EQ(finished.at(1).at(0).toString(), "cancelled");
  EXPECT_FALSE(fs::exists(dir_.file("triact/tracks.csv")));
}

TEST_F(MainWindowRunTest, RunningWithoutASequenceOrWithABrokenModelIsReported) {
  QSignalSpy errors(&window_, &MainWindow::errorReported);
  EXPECT_FALSE(window_.runPipeline());
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors.at(0).at(1).toString().contains("no sequence")) << errors.at(0).at(1).toString().toStdString();

  test::writeSmallSequence(dir_.path(), 4);
  ASSERT_TRUE(window_.openSequence(QString::fromStdString(dir_.path())));
  window_.setModelDir(QString::fromStdString(dir_.file("no-model")));
  EXPECT_FALSE(window_.runPipeline());
  ASSERT_EQ(errors.count(), 2);
  EXPECT_TRUE(errors.at(1).at(0).toString().contains("no-model")) << errors.at(1).at(0).toString().toStdString();
  EXPECT_FALSE(window_.isRunning());
  EXPECT_TRUE(window_.runAction()->isEnabled());
}

TEST_F(MainWindowRunTest, AFailingRunIsReportedAndWritesNothing) {
  // Without groundtruth.csv the hand cannot be chosen automatically: the worker's run throws.
  test::writeSmallSequence(dir_.path(), 4);
  fs::remove(dir_.file("groundtruth.csv"));
  ASSERT_TRUE(window_.openSequence(QString::fromStdString(dir_.path())));
  QSignalSpy finished(&window_, &MainWindow::runFinished);
  QSignalSpy errors(&window_, &MainWindow::errorReported);
  ASSERT_TRUE(window_.runPipeline());
  ASSERT_TRUE(finished.wait(kRunTimeoutMs));
  EXPECT_EQ(finished.at(0).at(0).toString(), "failed");
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors.at(0).at(1).toString().contains("groundtruth.csv")) << errors.at(0).at(1).toString().toStdString();
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("groundtruth.csv"));
  EXPECT_FALSE(fs::exists(dir_.file("triact")));
  EXPECT_FALSE(window_.isRunning());
  EXPECT_TRUE(window_.runAction()->isEnabled());
}

TEST_F(MainWindowRunTest, TheBuiltInModelRunsStageThreeWhereTheTaskFits) {
  const std::string model = std::string(TRIACT_SOURCE_DIR) + "/resources/model";
  if (!fs::exists(model + "/model.json")) GTEST_SKIP() << "no built-in model in resources/model";
  test::writeSmallSequence(dir_.path());
  ASSERT_TRUE(window_.openSequence(QString::fromStdString(dir_.path())));
  window_.setModelDir(QString::fromStdString(model));
  QSignalSpy finished(&window_, &MainWindow::runFinished);
  ASSERT_TRUE(window_.runPipeline());
  ASSERT_TRUE(finished.wait(kRunTimeoutMs));
  EXPECT_EQ(finished.at(0).at(0).toString(), "finished");
  ASSERT_TRUE(window_.results());
  const bool fits = modelFitsSequence(loadModel(model), *window_.sequence());
  std::cout << "the built-in model " << (fits ? "fits" : "does not fit") << " the synthetic task\n";
  EXPECT_EQ(window_.results()->hasRecognition(), fits);
  EXPECT_EQ(fs::exists(dir_.file("triact/recognition.csv")), fits);
}

}  // namespace
}  // namespace triact
