#include "ui/label_lanes.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QUndoStack>

#include "tests/support/baseline_image.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/ui_test_util.h"
#include "ui/label_document.h"

namespace triact {
namespace {

using Segments = std::vector<Segment>;

// QTest::mouseMove sends no buttons in Qt 5: a drag is sent as events of its own.
void sendMouse(QWidget* w, QEvent::Type type, double x, int y, Qt::MouseButtons buttons) {
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent event(type, QPointF(x, y), w->mapToGlobal(QPoint(int(x), y)), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &event);
}

class LabelLanesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    doc_.reset(QString::fromStdString(dir_.path()), Task::defaultTask(),
               {{0, 19, "screw1"}, {20, 39, "transfer"}, {50, 79, "screw2"}});
    lanes_.setDocument(&doc_);
    lanes_.setFrameRange(0, 99);
    lanes_.setPalette(ActionPalette(Task::defaultTask().classNames()), {"0", "1", "2", "3", "4", "5"});
    lanes_.resize(648, lanes_.sizeHint().height());
  }
  int laneY() const { return lanes_.laneRect(0).center().y(); }

  test::TempDir dir_;
  LabelDocument doc_;
  LabelLanes lanes_;
};

TEST_F(LabelLanesTest, DraggingASharedBoundaryIsOneEdit) {
  // 600 px over 99 frames: about 6 px per frame.
  sendMouse(&lanes_, QEvent::MouseButtonPress, lanes_.xOfFrame(20) + 1, laneY(), Qt::LeftButton);
  for (int f = 21; f <= 26; ++f) sendMouse(&lanes_, QEvent::MouseMove, lanes_.xOfFrame(f), laneY(), Qt::LeftButton);
  EXPECT_EQ(doc_.segments()[0].end_frame, 19);  // only a preview while dragging
  sendMouse(&lanes_, QEvent::MouseButtonRelease, lanes_.xOfFrame(26), laneY(), Qt::NoButton);
  EXPECT_EQ(doc_.segments(), (Segments{{0, 25, "screw1"}, {26, 39, "transfer"}, {50, 79, "screw2"}}));
  EXPECT_EQ(doc_.undoStack()->count(), 1);
  ASSERT_TRUE(lanes_.selectedBoundary());
  EXPECT_EQ(lanes_.selectedBoundary()->first, 1);  // transfer's begin
  doc_.undoStack()->undo();
  EXPECT_EQ(doc_.segments()[0].end_frame, 19);
}

TEST_F(LabelLanesTest, AClickSelectsTheSegmentAndShowsItsFrame) {
  QSignalSpy clicked(&lanes_, &LabelLanes::frameClicked);
  QTest::mouseClick(&lanes_, Qt::LeftButton, Qt::NoModifier, QPoint(int(lanes_.xOfFrame(60)), laneY()));
  EXPECT_EQ(lanes_.selectedSegment(), 2);
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 60);
  lanes_.setCurrentFrame(60);
  EXPECT_TRUE(lanes_.setAction("clean"));
  EXPECT_EQ(doc_.segments()[2].action, "clean");
  EXPECT_TRUE(lanes_.mergeWithNext() == false);  // the last segment has no next one
  lanes_.selectSegment(0);
  EXPECT_TRUE(lanes_.mergeWithNext());
  EXPECT_EQ(doc_.segments()[0], (Segment{0, 39, "screw1"}));
  EXPECT_TRUE(lanes_.deleteSegment());
  EXPECT_EQ(doc_.segments(), (Segments{{50, 79, "clean"}}));
}

TEST_F(LabelLanesTest, SplitNudgeAndBoundaryJumps) {
  lanes_.setCurrentFrame(10);
  EXPECT_TRUE(lanes_.splitAtCurrentFrame());
  EXPECT_EQ(doc_.segments()[0], (Segment{0, 9, "screw1"}));
  EXPECT_EQ(doc_.segments()[1], (Segment{10, 19, "screw1"}));
  lanes_.setCurrentFrame(45);  // unlabelled
  EXPECT_FALSE(lanes_.splitAtCurrentFrame());
  // Boundaries are where a segment begins or the frame after one ends.
  EXPECT_EQ(lanes_.boundaryFrom(1), 50);
  EXPECT_EQ(lanes_.boundaryFrom(-1), 40);
  lanes_.selectBoundaryAt(40);  // transfer's end
  QSignalSpy clicked(&lanes_, &LabelLanes::frameClicked);
  EXPECT_TRUE(lanes_.nudgeBoundary(1));
  EXPECT_EQ(doc_.segments()[2], (Segment{20, 40, "transfer"}));
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 41);
  lanes_.clearSelection();
  EXPECT_FALSE(lanes_.nudgeBoundary(1));
}

TEST_F(LabelLanesTest, TheLanesMatchTheBaseline) {
  lanes_.setRecognised({{0, 15, "screw1"}, {16, 45, "transfer"}, {46, 70, "screw2"}, {71, 99, "unknown"}});
  lanes_.setComparison({{0, 30, "clean"}, {31, 99, "plug"}}, "other");
  lanes_.resize(648, lanes_.sizeHint().height());
  lanes_.setCurrentFrame(33);
  lanes_.selectSegment(1);
  ASSERT_TRUE(test::showAndWait(&lanes_));
  const auto result = test::compareWithBaseline(test::grabBgr(&lanes_), TRIACT_SOURCE_DIR "/tests/baselines/label_lanes.png",
                                                TRIACT_RENDER_OUTPUT_DIR);
  EXPECT_TRUE(result.passed) << result.message;
}

}  // namespace
}  // namespace triact
