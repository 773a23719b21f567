#include "ui/camera_overlay.h"

#include <gtest/gtest.h>

#include <set>

#include "core/io/run_results.h"
#include "core/io/sequence.h"
#include "tests/support/temp_dir.h"
#include "tests/support/tiny_sequence.h"

namespace triact {
namespace {

TrackRecord track(int frame, int id, const Eigen::Vector3d& centre) {
  TrackRecord t;
  t.frame = frame;
  t.track_id = id;
  t.ellipsoid.center = centre;
  t.ellipsoid.axes = Eigen::Vector3d(100, 60, 50);
  return t;
}

class CameraOverlayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::writeTinySequence(dir_.path());  // frames 0-4, f = 80 px, task and ground truth
    sequence_ = Sequence::open(dir_.path());
    results_.tracks = {track(1, 2, {0, 0, 2500}), track(1, 5, {0, 0, -100})};  // 5: behind the rig
    HandRecord h;
    h.frame = 1;
    h.track_id = 2;
    h.wrist = Eigen::Vector3d(12.5, 90.25, 2510.0);
    results_.hand = {h};
  }

  test::TempDir dir_;
  std::shared_ptr<const Sequence> sequence_;
  RunResults results_;
};

TEST_F(CameraOverlayTest, TracksAreReprojectedAndTheHandsTrackMarked) {
  for (int c = 0; c < kNumCameras; ++c) {
    SCOPED_TRACE(testing::Message() << "cam" << c);
    const Camera& cam = sequence_->rig().cam(c);
    const CameraOverlay o = makeCameraOverlay(*sequence_, &results_, c, 1);
    ASSERT_EQ(o.tracks.size(), 1u);  // the one behind the rig is left out
    EXPECT_EQ(o.tracks[0].track_id, 2);
    EXPECT_TRUE(o.tracks[0].hand);
    EXPECT_LT((o.tracks[0].ellipse.center - cam.project({0, 0, 2500})).norm(), 0.1);
    // a = 100 mm at 2.5 m and f = 80 px: 3.2 px; b = 60 mm: 1.9 px.
    EXPECT_NEAR(o.tracks[0].ellipse.major, 3.2, 0.1);
    EXPECT_NEAR(o.tracks[0].ellipse.minor, 1.92, 0.1);
    ASSERT_TRUE(o.has_wrist);
    EXPECT_LT((o.wrist - cam.project(results_.hand[0].wrist)).norm(), 1e-9);
    ASSERT_EQ(o.ground_truth.size(), 3u);
    EXPECT_EQ(o.ground_truth[0].label, "wrist");
    ASSERT_EQ(o.actions.size(), Task::defaultTask().actions.size());
    EXPECT_EQ(o.actions[0].label, "screw1");
    EXPECT_LT((o.actions[0].pixel - cam.project(Task::defaultTask().actions[0].location)).norm(), 1e-9);
  }
}

TEST_F(CameraOverlayTest, AFrameWithoutResultsOrWithoutARunHasNoTracks) {
  const CameraOverlay none = makeCameraOverlay(*sequence_, &results_, 0, 3);
  EXPECT_TRUE(none.tracks.empty());
  EXPECT_FALSE(none.has_wrist);
  EXPECT_EQ(none.ground_truth.size(), 3u);  // the sequence's own points stay
  const CameraOverlay no_run = makeCameraOverlay(*sequence_, nullptr, 0, 1);
  EXPECT_TRUE(no_run.tracks.empty());
  EXPECT_FALSE(no_run.has_wrist);
  EXPECT_FALSE(no_run.empty());
}

TEST(CameraOverlayColourTest, EveryTrackHasItsOwnColourAndNoneIsTheHighlight) {
  std::set<QRgb> colours;
  for (int id = 0; id < 24; ++id) {
    const QColor c = trackColour(id);
    EXPECT_NE(c, handColour());
    EXPECT_GT(std::min({c.red(), c.green(), c.blue()}), 40) << id;  // never the highlight's pure yellow
    colours.insert(c.rgb());
  }
  EXPECT_EQ(colours.size(), 24u);
}

}  // namespace
}  // namespace triact
