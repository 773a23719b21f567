#include "ui/depth_cloud_view.h"

#include <gtest/gtest.h>
#include <QVTKOpenGLWindow.h>
#include <vtkCamera.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <Eigen/Geometry>
#include <QSignalSpy>

#include "core/util/error.h"
#include "tests/support/pattern_sequence.h"
#include "tests/ui/ui_test_util.h"

namespace triact {
namespace {

Eigen::Vector3d toEigen(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// cam0 of the pattern rig, turned and moved so that "along cam0's view" is not the world z axis.
Camera turnedCamera() {
  Camera cam = test::patternRig().cam(0);
  cam.R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
  cam.t = Eigen::Vector3d(50.0, -80.0, 200.0);
  return cam;
}

TEST(DepthCloudViewTest, ShowsTheDepthMapAsWorldPoints) {
  const Camera cam = turnedCamera();
  const cv::Mat depth = test::patternDepth(cam, 2);
  DepthCloudView view;
  view.setOptions({1});
  view.setCamera(cam);
  view.setDepth(depth, 2);
  EXPECT_EQ(view.frame(), 2);
  EXPECT_TRUE(view.message().isEmpty());
  ASSERT_EQ(view.cloud().size(), static_cast<size_t>(cv::countNonZero(depth)));
  vtkPolyData* data = view.polyData();
  ASSERT_EQ(data->GetNumberOfPoints(), static_cast<vtkIdType>(view.cloud().size()));
  EXPECT_EQ(data->GetNumberOfVerts(), data->GetNumberOfPoints());
  ASSERT_NE(data->GetPointData()->GetScalars(), nullptr);
  // The first point is pixel (0, 0), which has depth in the pattern.
  const Eigen::Vector3d expected = cam.backProject(Eigen::Vector2d(0, 0), depth.at<uint16_t>(0, 0));
  EXPECT_LT((toEigen(data->GetPoint(0)) - expected).norm(), 2e-3);
  EXPECT_DOUBLE_EQ(data->GetPointData()->GetScalars()->GetTuple1(0), depth.at<uint16_t>(0, 0));
  double lo, hi;
  cv::minMaxLoc(depth, nullptr, &hi);
  cv::minMaxLoc(depth, &lo, nullptr, nullptr, nullptr, depth > 0);
  EXPECT_DOUBLE_EQ(view.colorMinDepth(), lo);
  EXPECT_DOUBLE_EQ(view.colorMaxDepth(), hi);

  view.setOptions({4});
  view.setDepth(depth, 2);
  EXPECT_LT(view.cloud().size(), static_cast<size_t>(cv::countNonZero(depth)) / 10);
}

TEST(DepthCloudViewTest, DefaultViewLooksAlongTheCameraAndSeesTheWholeCloud) {
  const Camera cam = turnedCamera();
  DepthCloudView view;
  view.setCamera(cam);
  view.setDepth(test::patternDepth(cam, 0), 0);
  vtkCamera* vc = view.renderer()->GetActiveCamera();
  const Eigen::Vector3d forward = cam.R.row(2).transpose();
  const Eigen::Vector3d down = cam.R.row(1).transpose();
  EXPECT_GT(toEigen(vc->GetDirectionOfProjection()).dot(forward), 1.0 - 1e-9);
  EXPECT_GT(toEigen(vc->GetViewUp()).dot(-down), 1.0 - 1e-9);
  // The focal point is the middle of the cloud, and the cloud lies in front of the camera.
  double bounds[6];
  view.polyData()->GetBounds(bounds);
  const Eigen::Vector3d middle((bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2);
  EXPECT_LT((toEigen(vc->GetFocalPoint()) - middle).norm(), 1e-6);
  EXPECT_GT((middle - toEigen(vc->GetPosition())).dot(forward), 0.0);
  // The view angle is cam0's vertical field of view.
  EXPECT_NEAR(vc->GetViewAngle(), 2.0 * std::atan(0.5 * cam.height / cam.fy()) * 180.0 / M_PI, 1e-9);
}

TEST(DepthCloudViewTest, LaterFramesKeepTheColoursAndTheUsersViewUntilReset) {
  const Camera cam = test::patternRig().cam(0);
  DepthCloudView view;
  view.setCamera(cam);
  view.setDepth(test::patternDepth(cam, 0), 0);
  const double lo = view.colorMinDepth(), hi = view.colorMaxDepth();
  vtkCamera* vc = view.renderer()->GetActiveCamera();
  const Eigen::Vector3d default_direction = toEigen(vc->GetDirectionOfProjection());
  vc->Azimuth(30.0);  // what a drag with the mouse does
  const Eigen::Vector3d turned = toEigen(vc->GetDirectionOfProjection());

  cv::Mat farther = test::patternDepth(cam, 1);
  farther.setTo(5000, farther > 0);
  view.setDepth(farther, 1);
  EXPECT_DOUBLE_EQ(view.colorMinDepth(), lo);
  EXPECT_DOUBLE_EQ(view.colorMaxDepth(), hi);
  EXPECT_LT((toEigen(vc->GetDirectionOfProjection()) - turned).norm(), 1e-9);

  view.resetView();
  EXPECT_LT((toEigen(vc->GetDirectionOfProjection()) - default_direction).norm(), 1e-9);

  // A new camera (a new sequence) starts afresh.
  view.setCamera(cam);
  view.setDepth(farther, 0);
  EXPECT_DOUBLE_EQ(view.colorMinDepth(), 5000.0);
}

TEST(DepthCloudViewTest, AFrameWithoutDepthSaysSo) {
  const Camera cam = test::patternRig().cam(0);
  DepthCloudView view;
  EXPECT_FALSE(view.message().isEmpty());  // nothing open yet
  view.setCamera(cam);
  view.setDepth(test::patternDepth(cam, 0), 0);
  view.setDepth(cv::Mat(), 5);
  EXPECT_TRUE(view.cloud().empty());
  EXPECT_EQ(view.polyData()->GetNumberOfPoints(), 0);
  EXPECT_EQ(view.frame(), 5);
  EXPECT_TRUE(view.message().contains("000005")) << view.message().toStdString();
}

TEST(DepthCloudViewTest, AMapOfTheWrongSizeIsAnError) {
  DepthCloudView view;
  view.setCamera(test::patternRig().cam(0));
  EXPECT_THROW(view.setDepth(cv::Mat::zeros(10, 10, CV_16UC1), 0), Error);
  EXPECT_THROW(view.setOptions({0}), Error);
  EXPECT_EQ(view.options().stride, DepthCloudOptions().stride);
}

TEST(DepthCloudViewTest, RendersTheCloudInDepthColours) {
  const Camera cam = test::patternRig().cam(0);
  DepthCloudView view;
  view.resize(400, 300);
  ASSERT_TRUE(test::showAndWait(&view));
  view.setCamera(cam);
  view.setDepth(test::patternDepth(cam, 2), 2);
  const cv::Mat shown = test::toBgr(view.picture());
  ASSERT_EQ(shown.cols, 400);
  ASSERT_EQ(shown.rows, 300);
  // The lookup table runs from red (near) to blue (far) at full saturation; the background
  // and the text are grey. Count strongly coloured pixels of each end.
  int reddish = 0, bluish = 0, coloured = 0;
  for (int y = 0; y < shown.rows; ++y) {
    for (int x = 0; x < shown.cols; ++x) {
      const cv::Vec3b p = shown.at<cv::Vec3b>(y, x);
      const int b = p[0], g = p[1], r = p[2];
      if (std::max({b, g, r}) - std::min({b, g, r}) > 100) ++coloured;
      if (r > 180 && b < 80) ++reddish;
      if (b > 180 && r < 80) ++bluish;
    }
  }
  EXPECT_GT(coloured, shown.rows * shown.cols / 6) << "the cloud should cover much of the view";
  EXPECT_GT(reddish, 500);
  EXPECT_GT(bluish, 500);
}

}  // namespace
}  // namespace triact

namespace triact {
namespace {

TEST(DepthCloudViewTest, EllipsoidsMarkersAndFrustaAreDrawnWhereTheyAre) {
  DepthCloudView view;
  view.setCamera(test::patternRig().cam(0));
  SceneOverlay scene;
  SceneOverlay::Glyph g;
  g.ellipsoid.center = Eigen::Vector3d(100, -50, 2500);
  g.ellipsoid.axes = Eigen::Vector3d(80, 40, 20);
  g.ellipsoid.theta = 0.0;
  g.colour = QColor(255, 0, 0);
  scene.ellipsoids = {g};
  scene.markers = {{Eigen::Vector3d(0, 0, 2000), QColor(0, 255, 0)}, {Eigen::Vector3d(10, 0, 2000), QColor(0, 0, 255)}};
  view.setScene(scene);
  EXPECT_EQ(view.numEllipsoids(), 1);
  EXPECT_EQ(view.numMarkers(), 2);
  view.setRig(test::patternRig());
  vtkPolyData* frusta = view.frustaData();
  EXPECT_EQ(frusta->GetNumberOfLines(), 3 * 8);  // per camera: 4 edges from the centre, 4 sides
  // The first frustum's apex is cam0's centre.
  EXPECT_LT((toEigen(frusta->GetPoint(0)) - test::patternRig().cam(0).center()).norm(), 1e-6);
}

TEST(DepthCloudViewTest, AClickPicksTheCloudPointUnderItAndTwoPicksAreMeasured) {
  const Camera cam = test::patternRig().cam(0);
  const cv::Mat depth = test::patternDepth(cam, 2);
  DepthCloudView view;
  view.resize(400, 300);
  view.setOptions({2});
  view.setCamera(cam);
  view.setDepth(depth, 2);
  ASSERT_TRUE(test::showAndWait(&view));
  view.resetView();
  // The default view looks along cam0: the widget's centre shows about the image's centre.
  const auto centre = view.pointAt(QPoint(200, 150));
  ASSERT_TRUE(centre.has_value());
  EXPECT_LT((cam.project(*centre) - Eigen::Vector2d(cam.width / 2.0, cam.height / 2.0)).norm(), 0.2 * cam.width);
  // VTK's own world-to-display puts the picked point within a few pixels of the click.
  vtkRenderer* renderer = view.renderer();
  renderer->SetWorldPoint(centre->x(), centre->y(), centre->z(), 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  const double ratio = view.devicePixelRatioF();
  EXPECT_NEAR(d[0] / ratio, 200.0, 6.0);
  EXPECT_NEAR((renderer->GetSize()[1] - d[1]) / ratio, 150.0, 6.0);

  QSignalSpy picked(&view, &DepthCloudView::pointPicked);
  // The view is a native OpenGL window inside the widget: the click goes to that window.
  QTest::mouseClick(view.embeddedOpenGLWindow(), Qt::LeftButton, Qt::NoModifier, QPoint(200, 150));
  ASSERT_EQ(picked.count(), 1);
  ASSERT_EQ(view.picks().size(), 1u);
  EXPECT_LT((view.picks()[0] - *centre).norm(), 1e-6);
  const auto other = view.pointAt(QPoint(260, 150));
  ASSERT_TRUE(other.has_value());
  view.pick(*other);
  EXPECT_NEAR(view.pickedDistance(), (*other - *centre).norm(), 1e-9);
  EXPECT_GT(view.pickedDistance(), 1.0);
  view.pick(*centre);  // a third pick starts a new pair
  EXPECT_EQ(view.picks().size(), 1u);
  EXPECT_DOUBLE_EQ(view.pickedDistance(), 0.0);
}

TEST(DepthCloudViewTest, AClickOnAnEllipsoidSelectsItsTrack) {
  const Camera cam = test::patternRig().cam(0);
  DepthCloudView view;
  view.resize(400, 300);
  view.setCamera(cam);
  view.setDepth(test::patternDepth(cam, 2), 2);
  ASSERT_TRUE(test::showAndWait(&view));
  view.resetView();
  // Two tracks in front of the cloud, on cam0's axis: a big one and a small one before it.
  const Eigen::Vector3d ahead = cam.backProject(Eigen::Vector2d(cam.width / 2.0, cam.height / 2.0), 1500.0);
  SceneOverlay scene;
  SceneOverlay::Glyph big, small;
  big.ellipsoid.center = ahead;
  big.ellipsoid.axes = Eigen::Vector3d(200, 150, 100);
  big.ellipsoid.reference = cam.R;
  big.track_id = 3;
  small = big;
  small.ellipsoid.axes = Eigen::Vector3d(40, 40, 40);
  small.track_id = 9;
  scene.ellipsoids = {big, small};
  view.setScene(scene);
  view.renderNow();
  vtkRenderer* renderer = view.renderer();
  renderer->SetWorldPoint(ahead.x(), ahead.y(), ahead.z(), 1.0);
  renderer->WorldToDisplay();
  const double ratio = view.devicePixelRatioF();
  const QPoint centre(int(renderer->GetDisplayPoint()[0] / ratio),
                      int((renderer->GetSize()[1] - renderer->GetDisplayPoint()[1]) / ratio));
  // 100 mm to the side: outside the small one (40 mm), inside the big one (200 mm).
  const Eigen::Vector3d side = ahead + cam.R.row(0).transpose() * 100.0;
  renderer->SetWorldPoint(side.x(), side.y(), side.z(), 1.0);
  renderer->WorldToDisplay();
  const QPoint beside(int(renderer->GetDisplayPoint()[0] / ratio),
                      int((renderer->GetSize()[1] - renderer->GetDisplayPoint()[1]) / ratio));
  ASSERT_GT((beside - centre).manhattanLength(), 3);
  EXPECT_EQ(view.trackAt(centre), 9);   // the small one, inside both
  EXPECT_EQ(view.trackAt(beside), 3);   // only the big one
  EXPECT_EQ(view.trackAt(QPoint(2, 2)), -1);
  QSignalSpy clicked(&view, &DepthCloudView::trackClicked);
  QTest::mouseClick(view.embeddedOpenGLWindow(), Qt::LeftButton, Qt::NoModifier, beside);
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toInt(), 3);
}

}  // namespace
}  // namespace triact
