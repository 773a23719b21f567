#include "ui/likelihood_plot.h"

#include <gtest/gtest.h>

#include <QSignalSpy>

#include "tests/ui/ui_test_util.h"

namespace triact {
namespace {

// Pixels in [x0, x1) x [y0, y1) whose strongest channel is `channel` (0 red, 1 green,
// 2 blue) by a margin: antialiased curves are blended with the background, so their hue is
// what can be checked, not their exact colour.
int pixelsOf(const QImage& image, int channel, int x0, int x1, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const QColor c = image.pixelColor(x, y);
      const int v[3] = {c.red(), c.green(), c.blue()};
      n += v[channel] > v[(channel + 1) % 3] + 50 && v[channel] > v[(channel + 2) % 3] + 50;
    }
  return n;
}

TEST(LikelihoodPlotTest, EachClassIsACurveInItsColourOverTheModeStrip) {
  LikelihoodPlot plot;
  plot.resize(648, plot.sizeHint().height());
  plot.setFrameRange(0, 99);
  const std::vector<std::string> classes = {"unknown", "transfer", "screw1"};
  std::vector<LikelihoodPlot::Row> rows;
  for (int f = 0; f < 100; ++f)
    rows.push_back({f, f < 30, f < 50 ? std::vector<double>{0.1, 0.0, 0.9} : std::vector<double>{0.1, 0.9, 0.0}});
  plot.setRecognition(rows, classes);
  plot.setTrackCounts({{0, 2}, {50, 6}, {99, 4}});
  EXPECT_EQ(plot.maxTrackCount(), 6);
  EXPECT_DOUBLE_EQ(plot.safetyFraction(), 0.3);
  ASSERT_TRUE(test::showAndWait(&plot));
  const QImage image = plot.grab().toImage();
  const QRect r = plot.plotRect();
  const int left_half = static_cast<int>(plot.xOfFrame(45)), right_half = static_cast<int>(plot.xOfFrame(55));
  // screw1 (red) high on the left, transfer (blue) high on the right, near the top.
  EXPECT_GT(pixelsOf(image, 0, r.left() + 2, left_half, r.top(), r.top() + 20), 20);
  EXPECT_EQ(pixelsOf(image, 0, right_half, r.right(), r.top(), r.top() + 20), 0);
  EXPECT_GT(pixelsOf(image, 2, right_half, r.right() - 60, r.top(), r.top() + 20), 20);
  // The mode strip: red (safety) under the first 30 frames, green after.
  const int strip_y = r.bottom() + 5;
  EXPECT_GT(pixelsOf(image, 0, int(plot.xOfFrame(2)), int(plot.xOfFrame(28)), strip_y, strip_y + 2), 10);
  EXPECT_GT(pixelsOf(image, 1, int(plot.xOfFrame(40)), int(plot.xOfFrame(90)), strip_y, strip_y + 2), 10);

  QSignalSpy clicked(&plot, &LikelihoodPlot::frameClicked);
  QTest::mouseClick(&plot, Qt::LeftButton, Qt::NoModifier, QPoint(int(std::lround(plot.xOfFrame(70))), r.center().y()));
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 70);
}

}  // namespace
}  // namespace triact
