#include "ui/main_window.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QTest>
#include <QTableWidget>
#include <QMenu>
#include <QMenuBar>
#include <QApplication>
#include <QLabel>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>
#include <filesystem>

#include "core/io/sequence.h"
#include "core/synth/generator.h"
#include "tests/support/pattern_sequence.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/ui_test_util.h"
#include "ui/camera_view.h"
#include "ui/depth_cloud_view.h"
#include "ui/frame_navigator.h"
#include "ui/hand_error_plot.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::writePatternSequence(dir_.path());  // frames 0 1 2 4 5, no depth for 5
    window_.setErrorDialogsEnabled(false);
    window_.resize(1000, 720);
  }

  QString path() const { return QString::fromStdString(dir_.path()); }

  // Every view shows frame `frame` of the open sequence: the images are the sequence's.
  void expectAllViewsShow(int frame) {
    SCOPED_TRACE(testing::Message() << "frame " << frame);
    const auto seq = window_.sequence();
    ASSERT_TRUE(seq);
    EXPECT_EQ(window_.frameIndex(), seq->indexOf(frame));
    for (int c = 0; c < kNumCameras; ++c) {
      const CameraView* view = window_.cameraView(c);
      EXPECT_EQ(view->frame(), frame);
      const cv::Mat expected = seq->image(c, frame);
      ASSERT_EQ(view->image().width(), expected.cols);
      const cv::Mat shown(view->image().height(), view->image().width(), CV_8UC1,
                          const_cast<uchar*>(view->image().constBits()), view->image().bytesPerLine());
      EXPECT_EQ(cv::countNonZero(shown != expected), 0) << "cam" << c;
    }
    EXPECT_EQ(window_.depthCloudView()->frame(), frame);
    const FrameNavigator* nav = window_.frameNavigator();
    EXPECT_EQ(nav->frame(), frame);
    EXPECT_EQ(nav->slider()->value(), seq->indexOf(frame));
    EXPECT_EQ(nav->spinBox()->value(), frame);
    EXPECT_TRUE(nav->label()->text().startsWith(QString("frame %1").arg(frame, 6, 10, QChar('0'))))
        << nav->label()->text().toStdString();
    EXPECT_TRUE(nav->label()->text().contains(QString::number(seq->timeMs(frame) / 1000.0, 'f', 3) + " s"));
  }

  test::TempDir dir_;
  MainWindow window_;
};

TEST_F(MainWindowTest, OpensASequenceAndShowsItsFirstFrame) {
  QSignalSpy shown(&window_, &MainWindow::frameShown);
  EXPECT_EQ(window_.frameIndex(), -1);
  ASSERT_TRUE(window_.openSequence(path()));
  EXPECT_EQ(shown.count(), 1);
  expectAllViewsShow(0);
  const cv::Mat depth = window_.sequence()->depth(0);
  size_t valid = 0;
  const int stride = window_.depthCloudView()->options().stride;
  for (int v = 0; v < depth.rows; v += stride)
    for (int u = 0; u < depth.cols; u += stride) valid += depth.at<uint16_t>(v, u) != 0;
  EXPECT_EQ(window_.depthCloudView()->cloud().size(), valid);
  EXPECT_TRUE(window_.windowTitle().contains(QString::fromStdString(fs::path(dir_.path()).filename().string())));
  EXPECT_TRUE(window_.statusBar()->currentMessage().isEmpty()) << window_.statusBar()->currentMessage().toStdString();
}

TEST_F(MainWindowTest, SliderSpinBoxKeysAndCallsMoveEveryView) {
  ASSERT_TRUE(window_.openSequence(path()));
  ASSERT_TRUE(test::showAndWait(&window_));
  FrameNavigator* nav = window_.frameNavigator();

  nav->slider()->setValue(2);
  expectAllViewsShow(2);
  // Right from a camera view: the window's shortcut steps, over the dropped frame 3.
  QTest::keyClick(window_.cameraView(1), Qt::Key_Right);
  expectAllViewsShow(4);
  QTest::keyClick(window_.depthCloudView(), Qt::Key_Right);
  expectAllViewsShow(5);
  EXPECT_TRUE(window_.depthCloudView()->cloud().empty());  // frame 5 has no depth
  EXPECT_TRUE(window_.depthCloudView()->message().contains("no depth"));
  QTest::keyClick(window_.cameraView(0), Qt::Key_Right);  // the last frame: stays
  expectAllViewsShow(5);
  QTest::keyClick(window_.cameraView(0), Qt::Key_Left);
  QTest::keyClick(window_.cameraView(0), Qt::Key_Left);
  expectAllViewsShow(2);
  EXPECT_FALSE(window_.depthCloudView()->cloud().empty());

  nav->spinBox()->setValue(1);
  expectAllViewsShow(1);
  window_.setFrameIndex(3);
  expectAllViewsShow(4);
  window_.setFrameIndex(-7);
  expectAllViewsShow(0);
}

TEST_F(MainWindowTest, HelpShortcutsListsEveryActionWithAKey) {
  const auto list = window_.shortcutList();
  auto has = [&](const QString& action, const QString& key) {
    for (const auto& [a, k] : list)
      if (a == action && k == key) return true;
    return false;
  };
  EXPECT_TRUE(has("View > Play / pause", "Space"));
  EXPECT_TRUE(has("View > Next frame", "Right"));
  EXPECT_TRUE(has("Run > Run pipeline", "Ctrl+R"));
  EXPECT_TRUE(has("Help > Shortcuts", "F1"));
  // Every action of every menu that has a key is listed, and no key twice.
  int with_keys = 0;
  QStringList keys;
  for (QAction* m : window_.menuBar()->actions())
    for (QAction* a : m->menu()->actions())
      if (!a->isSeparator() && !a->shortcut().isEmpty()) ++with_keys, keys << a->shortcut().toString();
  EXPECT_EQ(static_cast<int>(list.size()), with_keys);
  EXPECT_EQ(keys.removeDuplicates(), 0) << keys.join(' ').toStdString();
  // Help > Shortcuts (F1, as listed above) opens the dialog with the same rows.
  for (QAction* m : window_.menuBar()->actions())
    for (QAction* a : m->menu()->actions())
      if (a->shortcut() == QKeySequence(Qt::Key_F1)) a->trigger();
  auto* table = window_.findChild<QTableWidget*>("shortcutsTable");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->rowCount(), static_cast<int>(list.size()));
  table->window()->close();
}

TEST_F(MainWindowTest, OverlaySwitchesAreRememberedForTheNextWindow) {
  QAction* tracks = window_.overlayAction(OverlayKind::kTracks);
  ASSERT_TRUE(tracks->isChecked());
  tracks->setChecked(false);
  {
    MainWindow next;
    EXPECT_FALSE(next.overlayAction(OverlayKind::kTracks)->isChecked());
    EXPECT_FALSE(next.cameraView(0)->overlayVisible(OverlayKind::kTracks));
    EXPECT_TRUE(next.overlayAction(OverlayKind::kHand)->isChecked());
  }
  tracks->setChecked(true);  // as the other tests expect
  MainWindow last;
  EXPECT_TRUE(last.overlayAction(OverlayKind::kTracks)->isChecked());
}

TEST_F(MainWindowTest, ASequenceWithoutResultsHasNoPlotAndNoTracks) {
  ASSERT_TRUE(window_.openSequence(path()));
  EXPECT_FALSE(window_.results());
  EXPECT_FALSE(window_.handErrorPlot()->isVisibleTo(&window_));
  EXPECT_TRUE(window_.cameraView(0)->overlay().tracks.empty());
  // The pattern sequence has a task.yaml: its action locations are shown.
  EXPECT_EQ(window_.cameraView(0)->overlay().actions.size(), window_.sequence()->task().actions.size());
}

TEST_F(MainWindowTest, ABrokenSequenceIsReportedAndTheOpenOneKept) {
  ASSERT_TRUE(window_.openSequence(path()));
  window_.setFrameIndex(2);
  const auto open = window_.sequence();

  test::TempDir broken;
  test::writePatternSequence(broken.path(), {0, 1});
  fs::remove(broken.file("rig.yaml"));
  QSignalSpy errors(&window_, &MainWindow::errorReported);
  EXPECT_FALSE(window_.openSequence(QString::fromStdString(broken.path())));
  ASSERT_EQ(errors.count(), 1);
  const QString message = errors.at(0).at(1).toString();
  EXPECT_TRUE(message.contains(QString::fromStdString(broken.file("rig.yaml")))) << message.toStdString();
  EXPECT_TRUE(message.contains("missing")) << message.toStdString();
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("rig.yaml"));
  EXPECT_EQ(window_.sequence(), open);
  expectAllViewsShow(2);

  EXPECT_FALSE(window_.openSequence(QString::fromStdString(broken.file("no such folder"))));
  EXPECT_EQ(errors.count(), 2);
}

TEST_F(MainWindowTest, TheErrorDialogNamesTheFileAndTheProblem) {
  test::TempDir broken;
  test::writePatternSequence(broken.path(), {0, 1});
  fs::remove(broken.file("cam2/000001.png"));
  window_.setErrorDialogsEnabled(true);
  // The message box is modal: read and close it from the event loop that it runs.
  QString text;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      text = box->text();
      box->accept();
    }
  });
  poll.start(20);
  EXPECT_FALSE(window_.openSequence(QString::fromStdString(broken.path())));
  poll.stop();
  EXPECT_TRUE(text.contains("cam2")) << text.toStdString();
  EXPECT_TRUE(text.contains("000001")) << text.toStdString();
}

TEST_F(MainWindowTest, AnUnreadableImageIsShownInTheStatusBar) {
  // Opening reads no image: a broken one is found when its frame is shown (or prefetched,
  // which fails quietly and leaves the report to the showing).
  test::writeText(dir_.file("cam1/000002.png"), "this is not a PNG");
  test::writeText(dir_.file("depth/cam0/000002.png"), "nor this");
  ASSERT_TRUE(window_.openSequence(path()));
  QSignalSpy shown(&window_, &MainWindow::frameShown);
  window_.setFrameIndex(2);
  EXPECT_EQ(shown.count(), 1);
  EXPECT_EQ(window_.frameIndex(), 2);
  const QString status = window_.statusBar()->currentMessage();
  EXPECT_TRUE(status.contains("cam1/000002.png")) << status.toStdString();
  EXPECT_TRUE(status.contains("depth/cam0/000002.png")) << status.toStdString();
  EXPECT_TRUE(window_.cameraView(1)->image().isNull());
  EXPECT_TRUE(window_.cameraView(1)->message().contains("000002.png"));
  EXPECT_EQ(window_.cameraView(1)->frame(), 2);
  EXPECT_FALSE(window_.cameraView(0)->image().isNull());
  EXPECT_EQ(window_.cameraView(0)->frame(), 2);
  EXPECT_TRUE(window_.depthCloudView()->message().contains("000002.png"));

  window_.setFrameIndex(1);
  expectAllViewsShow(1);
  EXPECT_TRUE(window_.statusBar()->currentMessage().isEmpty());
}

}  // namespace
}  // namespace triact

namespace triact {
namespace {

TEST(MainWindowRecentTest, OpenedSequencesAreOfferedAgainMostRecentFirst) {
  QSettings().remove("recent/sequences");
  test::TempDir a, b;
  test::writePatternSequence(a.path());
  test::writePatternSequence(b.path());
  MainWindow window;
  window.setErrorDialogsEnabled(false);
  EXPECT_FALSE(window.recentMenu()->isEnabled());
  ASSERT_TRUE(window.openSequence(QString::fromStdString(a.path())));
  ASSERT_TRUE(window.openSequence(QString::fromStdString(b.path())));
  const QStringList recent = window.recentSequences();
  ASSERT_EQ(recent.size(), 2);
  EXPECT_TRUE(recent[0].endsWith(QString::fromStdString(fs::path(b.path()).filename().string())));
  ASSERT_EQ(window.recentMenu()->actions().size(), 2);
  // A new window offers them too; choosing one opens it.
  MainWindow again;
  again.setErrorDialogsEnabled(false);
  ASSERT_EQ(again.recentMenu()->actions().size(), 2);
  again.recentMenu()->actions()[1]->trigger();
  ASSERT_TRUE(again.sequence());
  EXPECT_EQ(fs::path(again.sequence()->path()).filename(), fs::path(a.path()).filename());
  EXPECT_EQ(again.recentSequences()[0], recent[1]);  // now the most recent
}

TEST(MainWindowEnlargeTest, OneCameraEnlargedByKeyOrDoubleClickAndAllThreeBack) {
  test::TempDir dir;
  test::writePatternSequence(dir.path());
  MainWindow window;
  window.setErrorDialogsEnabled(false);
  window.resize(1200, 800);
  ASSERT_TRUE(window.openSequence(QString::fromStdString(dir.path())));
  ASSERT_TRUE(test::showAndWait(&window));
  const int side_by_side = window.cameraView(1)->width();
  QTest::keyClick(&window, Qt::Key_2, Qt::ControlModifier);
  EXPECT_EQ(window.enlargedCamera(), 1);
  EXPECT_FALSE(window.cameraView(0)->isVisible());
  EXPECT_FALSE(window.cameraView(2)->isVisible());
  QApplication::processEvents();
  EXPECT_GT(window.cameraView(1)->width(), 2 * side_by_side);
  QTest::mouseDClick(window.cameraView(1), Qt::LeftButton);  // back to all three
  EXPECT_EQ(window.enlargedCamera(), -1);
  EXPECT_TRUE(window.cameraView(0)->isVisible());
  QTest::mouseDClick(window.cameraView(2), Qt::LeftButton);
  EXPECT_EQ(window.enlargedCamera(), 2);
  QTest::keyClick(&window, Qt::Key_0, Qt::ControlModifier);
  EXPECT_EQ(window.enlargedCamera(), -1);
  EXPECT_TRUE(window.cameraView(2)->isVisible() && window.cameraView(0)->isVisible());
}

TEST(MainWindowScrubTest, WhileTheSliderIsDraggedThe3DViewFollowsAtItsRenderRate) {
  test::TempDir dir;
  test::writePatternSequence(dir.path());  // frames 0 1 2 4 5
  MainWindow window;
  window.setErrorDialogsEnabled(false);
  window.resize(1000, 700);
  ASSERT_TRUE(window.openSequence(QString::fromStdString(dir.path())));
  ASSERT_TRUE(test::showAndWait(&window));
  window.depthCloudView()->setMinRenderInterval(400);
  window.depthCloudView()->renderNow();  // it has just rendered: the next is due in 400 ms
  window.frameNavigator()->slider()->setSliderDown(true);
  window.setFrameIndex(1);
  window.setFrameIndex(2);
  // The cameras follow every frame; the 3D view waits for its next render.
  EXPECT_EQ(window.cameraView(0)->frame(), 2);
  EXPECT_EQ(window.depthCloudView()->frame(), 0);
  EXPECT_TRUE(QTest::qWaitFor([&] { return window.depthCloudView()->frame() == 2; }, 3000));
  // Not dragging: every view at once.
  window.frameNavigator()->slider()->setSliderDown(false);
  window.depthCloudView()->renderNow();
  window.setFrameIndex(3);
  EXPECT_EQ(window.depthCloudView()->frame(), 4);
}

}  // namespace
}  // namespace triact

namespace triact {
namespace {

TEST(MainWindowUprightTest, UprightCamerasTurnTheViewsOfARigUpsideDownOrOnItsSide) {
  QSettings().remove("view/upright");
  test::TempDir dir;
  auto write = [&](const std::string& name, double roll, bool up) {
    synth::SynthOptions o;
    o.frames = 2;
    o.width = 320;
    o.height = 240;
    o.roll_deg = roll;
    o.write_up = up;
    synth::generateSequence(dir.file(name), o);
    return QString::fromStdString(dir.file(name));
  };
  MainWindow window;
  ASSERT_TRUE(window.openSequence(write("down", 180.0, true)));
  QAction* upright = window.uprightAction();
  ASSERT_TRUE(upright);
  EXPECT_FALSE(upright->isChecked());  // off by default: the images as recorded
  EXPECT_EQ(window.cameraView(0)->quarterTurns(), 0);
  upright->trigger();
  for (int c = 0; c < 3; ++c) EXPECT_EQ(window.cameraView(c)->quarterTurns(), 2) << c;
  EXPECT_TRUE(QSettings().value("view/upright").toBool());  // kept for the next window
  // Rolled a quarter turn (content clockwise), up estimated from the scene: turned back.
  ASSERT_TRUE(window.openSequence(write("side", 90.0, false)));
  for (int c = 0; c < 3; ++c) EXPECT_EQ(window.cameraView(c)->quarterTurns(), 1) << c;
  ASSERT_TRUE(window.openSequence(write("level", 0.0, true)));
  EXPECT_EQ(window.cameraView(0)->quarterTurns(), 0);
  ASSERT_TRUE(window.openSequence(write("down2", 180.0, true)));
  upright->trigger();
  EXPECT_EQ(window.cameraView(0)->quarterTurns(), 0);
  QSettings().remove("view/upright");
}

}  // namespace
}  // namespace triact
