#include "ui/frame_navigator.h"

#include <gtest/gtest.h>

#include <QLabel>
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

}  // namespace
}  // namespace triact
