#include "ui/camera_view.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <opencv2/imgproc.hpp>

#include "tests/ui/ui_test_util.h"

namespace triact {
namespace {

cv::Mat testImage(int width, int height, unsigned seed) {
  cv::Mat im(height, width, CV_8UC1);
  cv::RNG(seed).fill(im, cv::RNG::UNIFORM, 0, 256);
  return im;
}

TEST(CameraViewTest, CaptionNamesTheCameraAndTheFrame) {
  CameraView view("cam2");
  EXPECT_EQ(view.caption(), "cam2");
  view.setImage(testImage(16, 12, 1), 42);
  EXPECT_EQ(view.frame(), 42);
  EXPECT_EQ(view.caption(), "cam2  frame 000042");
  EXPECT_TRUE(view.message().isEmpty());
}

TEST(CameraViewTest, ImageIsScaledToFitKeepingItsAspectRatio) {
  CameraView view("cam0");
  view.setImage(testImage(160, 120, 2), 0);
  for (const QSize size : {QSize(400, 400), QSize(900, 200), QSize(200, 900), QSize(321, 263)}) {
    view.resize(size);
    const QRect r = view.imageRect();
    SCOPED_TRACE(testing::Message() << size.width() << "x" << size.height());
    EXPECT_NEAR(double(r.width()) / r.height(), 160.0 / 120.0, 0.02);
    EXPECT_TRUE(view.rect().contains(r));
    // It fills the free space in one direction: within the margins of the widget's width or height.
    EXPECT_TRUE(r.width() >= size.width() - 10 || r.bottom() >= size.height() - 10);
    // Centred horizontally.
    EXPECT_LE(std::abs(r.left() - (size.width() - 1 - r.right())), 1);
  }
}

TEST(CameraViewTest, ShowsThePixelsOfTheImage) {
  // Four flat quadrants, so that sampling the screen is immune to the scaling's interpolation.
  cv::Mat im(120, 160, CV_8UC1, cv::Scalar(0));
  im(cv::Rect(80, 0, 80, 60)).setTo(80);
  im(cv::Rect(0, 60, 80, 60)).setTo(160);
  im(cv::Rect(80, 60, 80, 60)).setTo(240);
  CameraView view("cam1");
  view.resize(340, 280);
  view.setImage(im, 3);
  const QImage shown = view.grab().toImage();
  const QRect r = view.imageRect();
  const auto grey = [&](double fx, double fy) {
    return qGray(shown.pixel(r.left() + int(fx * r.width()), r.top() + int(fy * r.height())));
  };
  EXPECT_NEAR(grey(0.25, 0.25), 0, 2);
  EXPECT_NEAR(grey(0.75, 0.25), 80, 2);
  EXPECT_NEAR(grey(0.25, 0.75), 160, 2);
  EXPECT_NEAR(grey(0.75, 0.75), 240, 2);
}

TEST(CameraViewTest, KeepsItsOwnCopyOfTheImage) {
  cv::Mat im = testImage(32, 24, 3);
  CameraView view("cam0");
  view.setImage(im, 0);
  const int before = qGray(view.image().pixel(5, 7));
  EXPECT_EQ(before, im.at<uint8_t>(7, 5));
  im.setTo(before == 0 ? 255 : 0);
  EXPECT_EQ(qGray(view.image().pixel(5, 7)), before);
}

TEST(CameraViewTest, MessageReplacesTheImage) {
  CameraView view("cam0");
  view.setImage(testImage(32, 24, 4), 1);
  view.setMessage("cam0/000001.png: cannot be decoded", 1);
  EXPECT_TRUE(view.image().isNull());
  EXPECT_TRUE(view.imageRect().isEmpty());
  EXPECT_EQ(view.message(), "cam0/000001.png: cannot be decoded");
  EXPECT_EQ(view.caption(), "cam0  frame 000001");

  view.setImage(cv::Mat(24, 32, CV_16UC1, cv::Scalar(7)), 2);  // not what a sequence gives
  EXPECT_TRUE(view.image().isNull());
  EXPECT_FALSE(view.message().isEmpty());
}

// Pixels within 16 of `colour` in every channel.
int pixelsNear(const QImage& image, const QColor& colour) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - colour.red()) < 16 && std::abs(c.green() - colour.green()) < 16 &&
           std::abs(c.blue() - colour.blue()) < 16;
    }
  return n;
}

TEST(CameraViewTest, DrawsItsOverlayKindsUntilEachIsSwitchedOff) {
  CameraView view("cam0");
  view.resize(340, 280);
  view.setImage(cv::Mat(120, 160, CV_8UC1, cv::Scalar(90)), 0);
  CameraOverlay overlay;
  CameraOverlay::Track hand, other;
  hand.ellipse.center = Eigen::Vector2d(50, 60);
  hand.ellipse.major = 20;
  hand.ellipse.minor = 12;
  hand.track_id = 1;
  hand.hand = true;
  other = hand;
  other.ellipse.center = Eigen::Vector2d(120, 50);
  other.track_id = 6;  // a magenta, far from the action markers' orange
  other.hand = false;
  overlay.tracks = {hand, other};
  overlay.has_wrist = true;
  overlay.wrist = Eigen::Vector2d(52, 70);
  overlay.actions = {{Eigen::Vector2d(100, 100), "plug", QColor(255, 150, 60)}};
  view.setOverlay(overlay);
  const QColor track = trackColour(6), action(255, 150, 60);

  const int with_hand = pixelsNear(view.grab().toImage(), handColour());
  EXPECT_GT(with_hand, 100);  // outline, id and wrist cross
  EXPECT_GT(pixelsNear(view.grab().toImage(), track), 30);
  EXPECT_GT(pixelsNear(view.grab().toImage(), action), 10);

  // Without the hand's kind its track is drawn as any other track: in its own colour.
  view.setOverlayVisible(OverlayKind::kHand, false);
  EXPECT_EQ(pixelsNear(view.grab().toImage(), handColour()), 0);
  EXPECT_GT(pixelsNear(view.grab().toImage(), trackColour(1)), 30);
  // Without tracks only the hand's highlight is left.
  view.setOverlayVisible(OverlayKind::kHand, true);
  view.setOverlayVisible(OverlayKind::kTracks, false);
  EXPECT_EQ(pixelsNear(view.grab().toImage(), track), 0);
  EXPECT_EQ(pixelsNear(view.grab().toImage(), handColour()), with_hand);
  view.setOverlayVisible(OverlayKind::kActions, false);
  EXPECT_EQ(pixelsNear(view.grab().toImage(), action), 0);

  // A message takes the overlay with the image.
  view.setMessage("gone", 1);
  EXPECT_TRUE(view.overlay().empty());
}

}  // namespace
}  // namespace triact

namespace triact {
namespace {

TEST(CameraViewTest, AClickOnAnOutlinePicksItsTrackTheSmallestWhenNested) {
  CameraView view("cam0");
  view.setImage(testImage(160, 120, 4), 0);
  view.resize(340, 280);
  CameraOverlay overlay;
  CameraOverlay::Track big, small;
  big.track_id = 3;
  big.ellipse.center = {80, 60};
  big.ellipse.major = 40;
  big.ellipse.minor = 20;
  small.track_id = 7;
  small.ellipse.center = {90, 60};
  small.ellipse.major = 8;
  small.ellipse.minor = 8;
  overlay.tracks = {big, small};
  view.setOverlay(overlay);
  EXPECT_EQ(view.trackAt(view.toWidget({60, 60})), 3);
  EXPECT_EQ(view.trackAt(view.toWidget({90, 62})), 7);    // inside both: the smaller
  EXPECT_EQ(view.trackAt(view.toWidget({80, 90})), -1);   // below the big one (minor axis 20)
  EXPECT_EQ(view.trackAt(view.toWidget({125, 60})), -1);  // beyond its major axis
  const Eigen::Vector2d back = view.toImage(view.toWidget({33.0, 71.0}));
  EXPECT_NEAR(back.x(), 33.0, 1e-9);
  EXPECT_NEAR(back.y(), 71.0, 1e-9);

  QSignalSpy clicked(&view, &CameraView::trackClicked);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.toWidget({60, 60}).toPoint());
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, view.toWidget({5, 5}).toPoint());
  ASSERT_EQ(clicked.count(), 2);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 3);
  EXPECT_EQ(clicked.at(1).at(0).toInt(), -1);
  // Hidden tracks are not picked.
  view.setOverlayVisible(OverlayKind::kTracks, false);
  EXPECT_EQ(view.trackAt(view.toWidget({60, 60})), -1);
  view.setOverlayVisible(OverlayKind::kTracks, true);

  // The selected track gets a white dashed outline just outside its own.
  view.setSelectedTrack(3);
  const QImage image = view.grab().toImage();
  const QPointF edge = view.toWidget({80, 60 - 20}) + QPointF(0, -4 * 1.0);
  int white = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -12; dx <= 12; ++dx) {
      const QColor c = image.pixelColor(int(edge.x()) + dx, int(edge.y()) + dy);
      white += c.red() > 235 && c.green() > 235 && c.blue() > 235;
    }
  EXPECT_GT(white, 3);
}

}  // namespace
}  // namespace triact

namespace triact {
namespace {

TEST(CameraViewTest, QuarterTurnsShowTheImageTurnedWithItsOverlays) {
  // A view turned by k quarter turns shows what an upright view shows of the image turned
  // so: the same pixels on screen, and the same mapping of image points.
  const cv::Mat image = testImage(64, 48, 7);
  CameraOverlay overlay;
  CameraOverlay::Track track;
  track.track_id = 3;
  track.ellipse.center = Eigen::Vector2d(20.0, 10.0);
  track.ellipse.major = 9.0;
  track.ellipse.minor = 4.0;
  track.ellipse.angle = 0.4;
  overlay.tracks.push_back(track);
  for (int k = 1; k < 4; ++k) {
    SCOPED_TRACE(k);
    cv::Mat turned;
    cv::rotate(image, turned, k == 1 ? cv::ROTATE_90_COUNTERCLOCKWISE : k == 2 ? cv::ROTATE_180 : cv::ROTATE_90_CLOCKWISE);
    CameraView upright("cam0"), view("cam0");
    for (CameraView* v : {&upright, &view}) v->resize(300, 300);
    upright.setImage(turned, 5);
    view.setImage(image, 5);
    view.setQuarterTurns(k);
    EXPECT_EQ(view.quarterTurns(), k);
    EXPECT_EQ(view.imageRect(), upright.imageRect());
    const QImage a = view.grab().toImage(), b = upright.grab().toImage();
    const QRect r = view.imageRect().adjusted(2, 2, -2, -2);
    int differing = 0;
    for (int y = r.top(); y <= r.bottom(); y += 3)
      for (int x = r.left(); x <= r.right(); x += 3) differing += a.pixel(x, y) != b.pixel(x, y);
    EXPECT_EQ(differing, 0);
    // An image point and back; the image's top-left corner where the turned image has it.
    const Eigen::Vector2d p(13.0, 31.0);
    EXPECT_LT((view.toImage(view.toWidget(p)) - p).norm(), 1e-9);
    const QPointF corner = view.toWidget(Eigen::Vector2d(0.0, 0.0));
    const QRect ir = view.imageRect();
    EXPECT_EQ(corner.x() > ir.center().x(), k == 2 || k == 3);
    EXPECT_EQ(corner.y() > ir.center().y(), k == 1 || k == 2);
    // The track is picked where it is drawn.
    view.setOverlay(overlay);
    EXPECT_EQ(view.trackAt(view.toWidget(track.ellipse.center)), 3);
  }
  CameraView view("cam0");
  view.setQuarterTurns(-1);
  EXPECT_EQ(view.quarterTurns(), 3);
}

}  // namespace
}  // namespace triact
