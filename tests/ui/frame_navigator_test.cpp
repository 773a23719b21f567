#include "ui/frame_navigator.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QToolButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>

namespace triact {
namespace {

// Frames 3 and 6..9 dropped.
const std::vector<int> kFrames{0, 1, 2, 4, 5, 10};
const std::vector<double> kTimes{0.0, 71.0, 142.0, 284.0, 355.0, 710.0};

TEST(FrameNavigatorTest, SliderSpinBoxAndLabelStayInStep) {
  FrameNavigator nav;
  nav.setFrames(kFrames, kTimes);
  EXPECT_EQ(nav.index(), 0);
  EXPECT_EQ(nav.slider()->maximum(), 5);
  EXPECT_EQ(nav.spinBox()->minimum(), 0);
  EXPECT_EQ(nav.spinBox()->maximum(), 10);
  QSignalSpy changed(&nav, &FrameNavigator::indexChanged);

  nav.slider()->setValue(3);
  EXPECT_EQ(nav.index(), 3);
  EXPECT_EQ(nav.frame(), 4);
  EXPECT_EQ(nav.spinBox()->value(), 4);
  EXPECT_EQ(nav.label()->text(), "frame 000004   0.284 s   4 / 6");
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.takeFirst().at(0).toInt(), 3);

  nav.spinBox()->setValue(10);
  EXPECT_EQ(nav.index(), 5);
  EXPECT_EQ(nav.slider()->value(), 5);
  EXPECT_EQ(nav.label()->text(), "frame 000010   0.710 s   6 / 6");

  nav.setIndex(1);
  EXPECT_EQ(nav.slider()->value(), 1);
  EXPECT_EQ(nav.spinBox()->value(), 1);
  EXPECT_EQ(changed.count(), 2);
}

TEST(FrameNavigatorTest, SpinBoxArrowsStepOverDroppedFrames) {
  FrameNavigator nav;
  nav.setFrames(kFrames, kTimes);
  nav.setIndex(2);  // frame 2
  nav.spinBox()->stepUp();
  EXPECT_EQ(nav.frame(), 4);
  EXPECT_EQ(nav.spinBox()->value(), 4);
  nav.spinBox()->stepBy(2);
  EXPECT_EQ(nav.frame(), 10);
  nav.spinBox()->stepDown();
  EXPECT_EQ(nav.frame(), 5);
  // The Up key of a focused spin box goes the same way.
  QTest::keyClick(nav.spinBox(), Qt::Key_Up);
  EXPECT_EQ(nav.frame(), 10);
}

TEST(FrameNavigatorTest, ATypedDroppedFrameSnapsToTheNearestFrame) {
  FrameNavigator nav;
  nav.setFrames(kFrames, kTimes);
  EXPECT_EQ(nav.nearestIndex(8), 5);  // 10 is nearer than 5
  EXPECT_EQ(nav.nearestIndex(7), 4);  // 5 is nearer than 10
  EXPECT_EQ(nav.nearestIndex(3), 2);  // a tie goes to the earlier frame
  EXPECT_EQ(nav.nearestIndex(-5), 0);
  EXPECT_EQ(nav.nearestIndex(99), 5);

  nav.spinBox()->setValue(8);
  EXPECT_EQ(nav.frame(), 10);
  EXPECT_EQ(nav.spinBox()->value(), 10);
  // Snapping back onto the current frame still shows the frame that is there.
  nav.setIndex(2);
  nav.spinBox()->setValue(3);
  EXPECT_EQ(nav.frame(), 2);
  EXPECT_EQ(nav.spinBox()->value(), 2);
}

TEST(FrameNavigatorTest, StepsAreClampedAndOnlyChangesAreSignalled) {
  FrameNavigator nav;
  nav.setFrames(kFrames, kTimes);
  QSignalSpy changed(&nav, &FrameNavigator::indexChanged);
  nav.step(-1);
  EXPECT_EQ(nav.index(), 0);
  EXPECT_EQ(changed.count(), 0);
  nav.step(100);
  EXPECT_EQ(nav.index(), 5);
  nav.step(1);
  nav.setIndex(5);
  EXPECT_EQ(changed.count(), 1);
  // New frames select the first without a signal: whoever sets them shows it.
  nav.setFrames({7, 8}, {1.0, 2.0});
  EXPECT_EQ(nav.index(), 0);
  EXPECT_EQ(changed.count(), 1);
}

TEST(FrameNavigatorTest, NoFramesDisableTheControls) {
  FrameNavigator nav;
  EXPECT_EQ(nav.index(), -1);
  EXPECT_EQ(nav.frame(), -1);
  EXPECT_FALSE(nav.slider()->isEnabled());
  EXPECT_FALSE(nav.spinBox()->isEnabled());
  nav.setIndex(3);
  EXPECT_EQ(nav.index(), -1);
  nav.setFrames(kFrames, kTimes);
  EXPECT_TRUE(nav.slider()->isEnabled());
  nav.clear();
  EXPECT_EQ(nav.count(), 0);
  EXPECT_EQ(nav.label()->text(), "no frames");
}

TEST(FrameNavigatorTest, PlaysThroughTheFramesAtTheirTimesAndStopsAtTheEnd) {
  FrameNavigator nav;
  nav.setFrames(kFrames, kTimes);  // 710 ms from the first frame to the last
  nav.setSpeed(4.0);
  EXPECT_DOUBLE_EQ(nav.speed(), 4.0);
  EXPECT_EQ(nav.speedBox()->currentText(), "4x");
  QSignalSpy playing(&nav, &FrameNavigator::playingChanged);
  QSignalSpy changed(&nav, &FrameNavigator::indexChanged);
  QElapsedTimer clock;
  clock.start();
  nav.playButton()->click();
  EXPECT_TRUE(nav.isPlaying());
  QTRY_VERIFY_WITH_TIMEOUT(!nav.isPlaying(), 5000);
  const qint64 elapsed = clock.elapsed();
  EXPECT_EQ(nav.index(), 5);
  EXPECT_EQ(changed.count(), 5);  // every frame shown on the way
  EXPECT_EQ(playing.count(), 2);  // started, stopped at the end
  EXPECT_FALSE(nav.playButton()->isChecked());
  EXPECT_GE(elapsed, 150);  // 710 ms at 4x is 178 ms (lower bounds only: a busy machine is late, never early)
  // At a quarter of the speed the same frames take 2.84 s (at 1x they would take 0.71 s).
  nav.setIndex(0);
  nav.setSpeed(0.25);
  clock.restart();
  nav.setPlaying(true);
  QTRY_VERIFY_WITH_TIMEOUT(!nav.isPlaying(), 15000);
  EXPECT_GE(clock.elapsed(), 2500);
  EXPECT_EQ(nav.index(), 5);
  // At the end, play starts again from the first frame; pause stops where it is.
  nav.setSpeed(0.1);
  nav.setPlaying(true);
  EXPECT_EQ(nav.index(), 0);
  nav.setPlaying(false);
  QTest::qWait(200);
  EXPECT_EQ(nav.index(), 0);
  // Speeds snap to those offered.
  nav.setSpeed(3.0);
  EXPECT_DOUBLE_EQ(nav.speed(), 4.0);
  nav.setSpeed(0.3);
  EXPECT_DOUBLE_EQ(nav.speed(), 0.25);
}

TEST(FrameNavigatorTest, StepsBySecondsAndJumpsToTheEnds) {
  FrameNavigator nav;
  nav.setFrames(kFrames, kTimes);
  nav.stepSeconds(0.3);  // 300 ms: frame 4 at 284 ms is nearest
  EXPECT_EQ(nav.frame(), 4);
  nav.stepSeconds(1.0);  // 1284 ms: beyond the last frame, which is nearest
  EXPECT_EQ(nav.frame(), 10);
  nav.stepSeconds(-0.5);  // 210 ms: frame 2 (142 ms) is 68 ms away, frame 4 (284 ms) 74
  EXPECT_EQ(nav.frame(), 2);
  nav.toLast();
  EXPECT_EQ(nav.index(), 5);
  nav.toFirst();
  EXPECT_EQ(nav.index(), 0);
}

}  // namespace
}  // namespace triact
