#include "ui/hand_error_plot.h"

#include <gtest/gtest.h>

#include <QSignalSpy>

#include "tests/ui/ui_test_util.h"

namespace triact {
namespace {

TEST(HandErrorPlotTest, FramesMapToXAndBack) {
  HandErrorPlot plot;
  plot.resize(640, plot.sizeHint().height());
  plot.setFrameRange(10, 110);
  EXPECT_DOUBLE_EQ(plot.xOfFrame(10), plot.plotRect().left());
  EXPECT_DOUBLE_EQ(plot.xOfFrame(110), plot.plotRect().left() + plot.plotRect().width());
  for (int f : {10, 11, 57, 109, 110}) EXPECT_EQ(plot.frameAtX(plot.xOfFrame(f)), f);
  EXPECT_EQ(plot.frameAtX(-50), 10);  // clamped
  EXPECT_EQ(plot.frameAtX(5000), 110);
}

TEST(HandErrorPlotTest, MeanThresholdAndAClick) {
  HandErrorPlot plot;
  plot.resize(640, plot.sizeHint().height());
  plot.setFrameRange(0, 40);
  plot.setErrors({{0, 20.0}, {1, 40.0}, {5, 150.0}});
  EXPECT_EQ(plot.points().size(), 3u);
  EXPECT_DOUBLE_EQ(plot.meanError(), 70.0);
  EXPECT_DOUBLE_EQ(plot.threshold(), 100.0);
  plot.setThreshold(50.0);
  EXPECT_DOUBLE_EQ(plot.threshold(), 50.0);

  QSignalSpy clicked(&plot, &HandErrorPlot::frameClicked);
  QTest::mouseClick(&plot, Qt::LeftButton, Qt::NoModifier,
                    QPoint(static_cast<int>(std::lround(plot.xOfFrame(30))), plot.plotRect().center().y()));
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 30);
  QTest::mouseClick(&plot, Qt::RightButton, Qt::NoModifier, QPoint(100, 40));
  EXPECT_EQ(clicked.count(), 1);  // only the left button
}

TEST(HandErrorPlotTest, ActionBandsAreDrawnInTheirColoursBelowThePlot) {
  HandErrorPlot plot;
  const int plain = plot.sizeHint().height();
  plot.setFrameRange(0, 99);
  const std::vector<std::string> classes{"unknown", "transfer", "screw1", "clean"};
  plot.setActions({{0, 49, "screw1"}, {50, 99, "clean"}}, {{0, 59, "screw1"}, {60, 99, "transfer"}}, classes);
  EXPECT_TRUE(plot.hasActions());
  EXPECT_GT(plot.sizeHint().height(), plain);
  EXPECT_NE(plot.actionColour("screw1"), plot.actionColour("clean"));
  plot.resize(640, plot.sizeHint().height());
  const QImage shown = plot.grab().toImage();
  const int x_early = static_cast<int>(plot.xOfFrame(20)), x_late = static_cast<int>(plot.xOfFrame(80));
  // The rows lie below the frame labels: find them by colour down the column of frame 20.
  int screw_rows = 0, clean_rows = 0, transfer_rows = 0;
  for (int y = plot.plotRect().bottom() + 1; y < shown.height(); ++y) {
    screw_rows += shown.pixel(x_early, y) == plot.actionColour("screw1").rgb();
    clean_rows += shown.pixel(x_late, y) == plot.actionColour("clean").rgb();
    transfer_rows += shown.pixel(x_late, y) == plot.actionColour("transfer").rgb();
  }
  EXPECT_GT(screw_rows, 15);  // both rows at frame 20
  EXPECT_GT(clean_rows, 5);   // the run's row at frame 80
  EXPECT_GT(transfer_rows, 5);
  plot.clear();
  EXPECT_FALSE(plot.hasActions());
  EXPECT_TRUE(plot.points().empty());
}

}  // namespace
}  // namespace triact
