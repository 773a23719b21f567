// What MainWindow shows of a run: a synthetic sequence is generated and run through stages
// 1-2 (core/pipeline), then opened.

#include <gtest/gtest.h>

#include <QAction>
#include <QSignalSpy>
#include <QStatusBar>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <set>
#include <sstream>

#include "core/eval/tracking_eval.h"
#include "core/io/ply.h"
#include "core/io/run_results.h"
#include "core/io/sequence.h"
#include "core/pipeline/run_controller.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/results_sequence.h"
#include "tests/ui/ui_test_util.h"
#include "ui/camera_view.h"
#include "ui/depth_cloud_view.h"
#include "ui/event_list.h"
#include "ui/hand_error_plot.h"
#include "ui/label_document.h"
#include "ui/label_lanes.h"
#include "ui/likelihood_plot.h"
#include "ui/main_window.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

// Pixels of the hand's highlight colour within `area` (the grey images have none).
int highlightPixels(const QImage& image, const QRect& area) {
  const QColor h = handColour();
  int n = 0;
  const QRect r = area.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - h.red()) < 16 && std::abs(c.green() - h.green()) < 16 && c.blue() < 40;
    }
  return n;
}

// The widget rectangle that holds the outline of `t` in `view`.
QRect outlineBounds(const CameraView* view, const CameraOverlay::Track& t) {
  const double scale = double(view->imageRect().width()) / view->image().width();
  const double r = t.ellipse.major * scale + 4;
  const QPointF c = view->toWidget(t.ellipse.center);
  return QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r).toAlignedRect();
}

int lineCount(const std::string& path) {
  const std::string text = test::readText(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

class MainWindowResultsTest : public ::testing::Test {
 protected:
  // Generating and running the sequence takes a few seconds: once for the suite.
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    test::writeResultsSequence(dir_->path());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    window_.setErrorDialogsEnabled(false);
    window_.resize(1200, 800);
  }
  QString path() const { return QString::fromStdString(dir_->path()); }

  // The index of the first frame whose hand track projects into every camera.
  int handFrameIndex() {
    const auto& frames = window_.sequence()->frames();
    for (size_t i = 0; i < frames.size(); ++i) {
      window_.setFrameIndex(static_cast<int>(i));
      bool all = true;
      for (int c = 0; c < kNumCameras; ++c) {
        const auto& tracks = window_.cameraView(c)->overlay().tracks;
        all = all && std::any_of(tracks.begin(), tracks.end(), [](const auto& t) { return t.hand; });
      }
      if (all) return static_cast<int>(i);
    }
    return -1;
  }

  static test::TempDir* dir_;
  MainWindow window_;
};

test::TempDir* MainWindowResultsTest::dir_ = nullptr;

TEST_F(MainWindowResultsTest, TheHandsTrackIsHighlightedInEveryCameraUntilSwitchedOff) {
  ASSERT_TRUE(window_.openSequence(path()));
  ASSERT_TRUE(window_.results());
  EXPECT_FALSE(window_.results()->hasRecognition());  // no model: stages 1-2
  ASSERT_TRUE(test::showAndWait(&window_));
  const int index = handFrameIndex();
  ASSERT_GE(index, 0) << "no frame with the hand's track in every camera";

  for (int c = 0; c < kNumCameras; ++c) {
    SCOPED_TRACE(testing::Message() << "cam" << c);
    CameraView* view = window_.cameraView(c);
    const auto& overlay = view->overlay();
    EXPECT_TRUE(overlay.has_wrist);
    EXPECT_EQ(overlay.ground_truth.size(), 3u);  // wrist, fingertip, forearm
    EXPECT_EQ(overlay.actions.size(), window_.sequence()->task().actions.size());
    const auto hand = std::find_if(overlay.tracks.begin(), overlay.tracks.end(), [](const auto& t) { return t.hand; });
    ASSERT_NE(hand, overlay.tracks.end());
    // The overlay's outline is the reprojected ellipsoid: its centre lies near the
    // projection of the track's centre.
    const int frame = window_.sequence()->frames()[index];
    const auto [first, last] = window_.results()->tracksAt(frame);
    const auto record = std::find_if(first, last, [&](const TrackRecord& t) { return t.track_id == hand->track_id; });
    ASSERT_NE(record, last);
    const Eigen::Vector2d centre = window_.sequence()->rig().cam(c).project(record->ellipsoid.center);
    EXPECT_LT((hand->ellipse.center - centre).norm(), 0.5 * hand->ellipse.major);
    EXPECT_GT(highlightPixels(view->grab().toImage(), outlineBounds(view, *hand)), 20);
  }

  // H switches the hand's highlight (and its wrist cross) off in every camera, and on again.
  QAction* hand = window_.overlayAction(OverlayKind::kHand);
  ASSERT_TRUE(hand->isChecked());
  QTest::keyClick(window_.cameraView(0), Qt::Key_H);
  EXPECT_FALSE(hand->isChecked());
  for (int c = 0; c < kNumCameras; ++c) {
    EXPECT_FALSE(window_.cameraView(c)->overlayVisible(OverlayKind::kHand));
    const QImage shown = window_.cameraView(c)->grab().toImage();
    EXPECT_EQ(highlightPixels(shown, shown.rect()), 0) << "cam" << c;
  }
  QTest::keyClick(window_.cameraView(0), Qt::Key_H);
  EXPECT_TRUE(hand->isChecked());
  EXPECT_GT(highlightPixels(window_.cameraView(1)->grab().toImage(), window_.cameraView(1)->rect()), 20);
}

TEST_F(MainWindowResultsTest, EachOverlayKindSwitchesByItsShortcut) {
  ASSERT_TRUE(window_.openSequence(path()));
  ASSERT_TRUE(test::showAndWait(&window_));
  const std::pair<OverlayKind, Qt::Key> kinds[] = {{OverlayKind::kTracks, Qt::Key_T},
                                                   {OverlayKind::kHand, Qt::Key_H},
                                                   {OverlayKind::kGroundTruth, Qt::Key_G},
                                                   {OverlayKind::kActions, Qt::Key_A}};
  for (const auto& [kind, key] : kinds) {
    SCOPED_TRACE(testing::Message() << "key " << QKeySequence(key).toString().toStdString());
    QAction* action = window_.overlayAction(kind);
    ASSERT_TRUE(action->isCheckable());
    EXPECT_EQ(action->shortcut(), QKeySequence(key));
    ASSERT_TRUE(action->isChecked());
    QTest::keyClick(window_.cameraView(2), key);
    EXPECT_FALSE(action->isChecked());
    for (int c = 0; c < kNumCameras; ++c) EXPECT_FALSE(window_.cameraView(c)->overlayVisible(kind));
    // Off, a kind draws nothing: the picture is the one of the image with the other kinds.
    QTest::keyClick(window_.cameraView(2), key);
    EXPECT_TRUE(action->isChecked());
    for (int c = 0; c < kNumCameras; ++c) EXPECT_TRUE(window_.cameraView(c)->overlayVisible(kind));
  }
}

TEST_F(MainWindowResultsTest, ThePlotHasAPointPerHandRowAndAClickShowsThatFrame) {
  ASSERT_TRUE(window_.openSequence(path()));
  ASSERT_TRUE(test::showAndWait(&window_));
  HandErrorPlot* plot = window_.handErrorPlot();
  ASSERT_TRUE(plot->isVisible());
  const int rows = lineCount(dir_->file("triact/hand.csv")) - 1;  // less the header
  ASSERT_GT(rows, 0);
  EXPECT_EQ(static_cast<int>(plot->points().size()), rows);  // every frame has a ground-truth wrist
  double sum = 0.0;
  for (const HandRecord& h : window_.results()->hand)
    sum += (h.wrist - window_.sequence()->groundTruth().at(h.frame).wrist).norm();
  EXPECT_NEAR(plot->meanError(), sum / rows, 1e-9);
  EXPECT_DOUBLE_EQ(plot->threshold(), 100.0);
  EXPECT_FALSE(plot->hasActions());  // no recognition.csv
  EXPECT_TRUE(window_.likelihoodPlot()->isHidden());  // nor its plot

  const auto& frames = window_.sequence()->frames();
  for (int index : {7, 2, static_cast<int>(frames.size()) - 1}) {
    const QPoint at(static_cast<int>(std::lround(plot->xOfFrame(frames[index]))), plot->plotRect().center().y());
    QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, at);
    EXPECT_EQ(window_.frameIndex(), index);
    EXPECT_EQ(plot->currentFrame(), frames[index]);
    EXPECT_EQ(window_.cameraView(0)->frame(), frames[index]);
  }
}

TEST_F(MainWindowResultsTest, RecognisedActionsAndTheLabelsAreLanesOverThePlot) {
  // Stage 3's files as writeRecognitionResult writes them, for a copy of the run.
  test::TempDir copy;
  fs::copy(dir_->path(), copy.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const auto seq = Sequence::open(copy.path());
  const std::vector<std::string> classes = seq->task().classNames();
  std::vector<RecognitionFrame> frames;
  for (int f : seq->frames()) {
    RecognitionFrame r;
    r.frame = f;
    // Safety mode over the first half (unknown motion of track 1), then a known action.
    r.safety = f < seq->frames()[6];
    r.action = r.safety ? "unknown" : classes[2];
    r.track_id = 1;
    r.likelihood.assign(classes.size(), 1.0 / classes.size());
    frames.push_back(r);
  }
  writeRecognitionResult(copy.file("triact"), classes, frames, 2, SegmentTask{});

  ASSERT_TRUE(window_.openSequence(QString::fromStdString(copy.path())));
  ASSERT_TRUE(window_.results());
  ASSERT_TRUE(window_.results()->hasRecognition());
  // The run's segments (segments.csv, as triact eval scores them) in the lanes, over the
  // labels; the plot below them draws no bands of its own.
  const auto segments = readRunResults(copy.file("triact")).segments;
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(window_.labelLanes()->recognised(), segments);
  EXPECT_EQ(segments[0].action, "unknown");
  EXPECT_EQ(segments[1].action, classes[2]);
  EXPECT_EQ(segments[1].end_frame, seq->frames().back());
  EXPECT_FALSE(window_.handErrorPlot()->hasActions());
  // Fig. 7 under the error plot: a row per frame of recognition.csv, and the track counts.
  const LikelihoodPlot* likelihoods = window_.likelihoodPlot();
  EXPECT_FALSE(likelihoods->isHidden());
  EXPECT_EQ(likelihoods->rows().size(), seq->frames().size());
  EXPECT_NEAR(likelihoods->safetyFraction(), 6.0 / seq->frames().size(), 1e-9);
  EXPECT_GT(likelihoods->maxTrackCount(), 0);
  EXPECT_EQ(window_.labelDocument()->segments(), seq->labels());
}

TEST_F(MainWindowResultsTest, ABrokenResultsFileIsReportedAndTheSequenceStaysOpen) {
  test::TempDir copy;
  fs::copy(dir_->path(), copy.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const int broken_line = lineCount(copy.file("triact/hand.csv")) + 1;
  test::writeText(copy.file("triact/hand.csv"), test::readText(copy.file("triact/hand.csv")) + "99,1,x,0,0,0\n");
  QSignalSpy errors(&window_, &MainWindow::errorReported);
  ASSERT_TRUE(window_.openSequence(QString::fromStdString(copy.path())));
  ASSERT_EQ(errors.count(), 1);
  const QString message = errors.at(0).at(1).toString();
  EXPECT_TRUE(message.contains(QString("hand.csv:%1:").arg(broken_line))) << message.toStdString();
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("hand.csv")) << window_.statusBar()->currentMessage().toStdString();
  EXPECT_FALSE(window_.results());
  EXPECT_FALSE(window_.handErrorPlot()->isVisibleTo(&window_));
  EXPECT_EQ(window_.frameIndex(), 0);
  EXPECT_FALSE(window_.cameraView(0)->image().isNull());
  EXPECT_TRUE(window_.cameraView(0)->overlay().tracks.empty());

  // Opening the good sequence again brings the results back.
  ASSERT_TRUE(window_.openSequence(path()));
  EXPECT_TRUE(window_.results());
  EXPECT_TRUE(window_.handErrorPlot()->isVisibleTo(&window_));
}

TEST_F(MainWindowResultsTest, AClickOnAnEventShowsItsFrameAndNAndPStepThroughTheEvents) {
  // A copy whose hand is marked re-initialised in two frames: events there for sure.
  test::TempDir copy;
  fs::copy(dir_->path(), copy.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const auto seq = Sequence::open(copy.path());
  const std::set<int> marked = {seq->frames()[3], seq->frames()[8]};
  std::istringstream in(test::readText(copy.file("triact/hand.csv")));
  std::string line, text;
  std::getline(in, line);
  text = line + "\n";
  while (std::getline(in, line)) {
    if (marked.count(std::stoi(line.substr(0, line.find(','))))) line.back() = '1';
    text += line + "\n";
  }
  test::writeText(copy.file("triact/hand.csv"), text);

  ASSERT_TRUE(window_.openSequence(QString::fromStdString(copy.path())));
  ASSERT_TRUE(test::showAndWait(&window_));
  window_.waitForBackgroundWork();  // the list is complete
  EventList* list = window_.eventList();
  ASSERT_TRUE(list->isVisible());
  const std::vector<TrackingEvent> events = list->events();
  ASSERT_EQ(list->count(), static_cast<int>(events.size()));
  {  // from the start (the events come after the frame is shown), the current line is the frame's
    const int shown = window_.cameraView(0)->frame();
    int expected = -1;
    for (int i = 0; i < static_cast<int>(events.size()); ++i)
      if (events[i].frame <= shown) expected = i;
    EXPECT_EQ(list->currentRow(), expected) << "frame " << shown;
  }
  for (int frame : marked)
    EXPECT_TRUE(std::any_of(events.begin(), events.end(), [&](const TrackingEvent& e) {
      return e.frame == frame && e.kind == TrackingEventKind::kReinit;
    })) << "no re-initialisation event at frame " << frame;

  // A click on an event shows its frame.
  for (int i : {static_cast<int>(events.size()) - 1, 0}) {
    list->scrollToItem(list->item(i));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, list->visualItemRect(list->item(i)).center());
    EXPECT_EQ(window_.cameraView(0)->frame(), events[i].frame) << "event " << i;
    EXPECT_EQ(window_.handErrorPlot()->currentFrame(), events[i].frame);
  }

  // N steps to each later event's frame in turn, P back; nothing beyond the last or first.
  std::vector<int> frames;
  for (const TrackingEvent& e : events)
    if (e.frame > seq->frames().front() && (frames.empty() || frames.back() != e.frame)) frames.push_back(e.frame);
  ASSERT_GE(frames.size(), 2u);
  EXPECT_EQ(window_.nextEventAction()->shortcut(), QKeySequence(Qt::Key_N));
  EXPECT_EQ(window_.previousEventAction()->shortcut(), QKeySequence(Qt::Key_P));
  window_.setFrameIndex(0);
  for (int frame : frames) {
    QTest::keyClick(window_.cameraView(1), Qt::Key_N);
    EXPECT_EQ(window_.cameraView(0)->frame(), frame);
  }
  QTest::keyClick(window_.cameraView(1), Qt::Key_N);
  EXPECT_EQ(window_.cameraView(0)->frame(), frames.back());
  for (int k = static_cast<int>(frames.size()) - 2; k >= 0; --k) {
    QTest::keyClick(window_.cameraView(1), Qt::Key_P);
    EXPECT_EQ(window_.cameraView(0)->frame(), frames[k]);
  }
  EXPECT_EQ(list->currentRow() >= 0 ? list->events()[list->currentRow()].frame : -1, frames.front());

  // The current line follows the frame shown: the last event at or before it.
  for (int index = 0; index < static_cast<int>(seq->numFrames()); ++index) {
    const int frame = seq->frames()[index], before = list->currentRow();
    window_.setFrameIndex(index);
    int expected = -1;
    for (int i = 0; i < static_cast<int>(events.size()); ++i)
      if (events[i].frame <= frame) expected = i;
    if (before >= 0 && events[before].frame == frame) expected = before;  // already on this frame: kept
    EXPECT_EQ(list->currentRow(), expected) << "frame " << frame;
  }
  // A click on an event keeps it current, also beside others of its frame.
  const int last = static_cast<int>(events.size()) - 1;
  int first_of_frame = last;
  while (first_of_frame > 0 && events[first_of_frame - 1].frame == events[last].frame) --first_of_frame;
  list->scrollToItem(list->item(first_of_frame));
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier,
                    list->visualItemRect(list->item(first_of_frame)).center());
  EXPECT_EQ(window_.cameraView(0)->frame(), events[first_of_frame].frame);
  EXPECT_EQ(list->currentRow(), first_of_frame);
}

TEST_F(MainWindowResultsTest, WhereCam0DidNotSeeTheTrueHandIsAnEventAddedInTheBackground) {
  // A copy with a wall right in front of cam0 in the last 4 frames of its ground-truth depth
  // (the 12 frames' first 3 have the hand hidden already; the one before the wall does not).
  test::TempDir copy;
  fs::copy(dir_->path(), copy.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const auto seq = Sequence::open(copy.path());
  ASSERT_EQ(seq->numFrames(), 12u);
  ASSERT_EQ(seq->numDepthFrames(), 12u);
  const auto before = handHiddenInCam0(seq->groundTruth(), seq->rig().cam(0), [&](int f) { return seq->depth(f); });
  ASSERT_FALSE(before.at(seq->frames()[7]));
  for (int i = 8; i < 12; ++i) {
    const int frame = seq->frames()[i];
    cv::Mat wall(seq->depth(frame).size(), CV_16U, cv::Scalar(300));
    ASSERT_TRUE(cv::imwrite(seq->depthPath(frame), wall));
  }
  ASSERT_TRUE(window_.openSequence(QString::fromStdString(copy.path())));
  ASSERT_TRUE(test::showAndWait(&window_));
  window_.waitForBackgroundWork();
  const std::vector<TrackingEvent> events = window_.eventList()->events();
  const auto hidden = std::find_if(events.begin(), events.end(), [&](const TrackingEvent& e) {
    return e.kind == TrackingEventKind::kHandHidden && e.frame >= seq->frames()[7];
  });
  ASSERT_NE(hidden, events.end());
  EXPECT_EQ(hidden->frame, seq->frames()[8]);
  EXPECT_NE(hidden->text.find(", 4 frames"), std::string::npos) << hidden->text;
  EXPECT_TRUE(std::is_sorted(events.begin(), events.end(),
                             [](const TrackingEvent& a, const TrackingEvent& b) { return a.frame < b.frame; }));
  EXPECT_EQ(window_.eventList()->count(), static_cast<int>(events.size()));
  // The original, without the wall, has no such run there.
  ASSERT_TRUE(window_.openSequence(path()));
  window_.waitForBackgroundWork();
  for (const TrackingEvent& e : window_.eventList()->events()) {
    if (e.kind == TrackingEventKind::kHandHidden) {
      EXPECT_LT(e.frame, seq->frames()[8]) << e.text;
    }
  }
}

TEST_F(MainWindowResultsTest, ExportsAViewAsPngTheCloudAsPlyAndAVideoWithOverlays) {
  ASSERT_TRUE(window_.openSequence(path()));
  ASSERT_TRUE(test::showAndWait(&window_));
  window_.setFrameIndex(4);
  test::TempDir out;
  ASSERT_TRUE(window_.exportScreenshot(window_.cameraView(1), QString::fromStdString(out.file("cam1.png"))));
  const QImage png(QString::fromStdString(out.file("cam1.png")));
  EXPECT_EQ(png.size(), window_.cameraView(1)->size());

  // The 3D view's tracks: the frame's ellipsoids, and markers for the rest.
  EXPECT_EQ(window_.depthCloudView()->numEllipsoids(),
            static_cast<int>(window_.results()->tracksAt(window_.sequence()->frames()[4]).second -
                             window_.results()->tracksAt(window_.sequence()->frames()[4]).first));
  EXPECT_GT(window_.depthCloudView()->numMarkers(), 0);

  ASSERT_TRUE(window_.exportPointCloud(QString::fromStdString(out.file("cloud.ply"))));
  const PlyCloud ply = readPly(out.file("cloud.ply"));
  EXPECT_EQ(ply.positions.size(), window_.depthCloudView()->cloud().size());
  EXPECT_EQ(ply.colours.size(), ply.positions.size());
  EXPECT_LT((ply.positions[0] - window_.depthCloudView()->cloud().points[0]).norm(), 1e-3);

  const auto& frames = window_.sequence()->frames();
  ASSERT_TRUE(window_.exportVideo(QString::fromStdString(out.file("cam0.avi")), 0, frames[2], frames[6]));
  EXPECT_EQ(window_.frameIndex(), 4);  // the frame shown before comes back
  cv::VideoCapture video(out.file("cam0.avi"));
  ASSERT_TRUE(video.isOpened());
  int n = 0, cols = 0;
  cv::Mat image;
  while (video.read(image)) {
    ++n;
    cols = image.cols;
  }
  EXPECT_EQ(n, 5);
  EXPECT_EQ(cols, window_.cameraView(0)->width() & ~1);
}

TEST_F(MainWindowResultsTest, StageOneOfTheFrameShownOnDemandOverTheCamerasAndIn3D) {
  ASSERT_TRUE(window_.openSequence(path()));
  ASSERT_TRUE(test::showAndWait(&window_));
  window_.setFrameIndex(6);
  EXPECT_TRUE(window_.cameraView(0)->overlay().flow.empty());  // off by default: it costs a stage 1 per frame
  QTest::keyClick(&window_, Qt::Key_F);
  const SceneFlowFrame* flow = window_.sceneFlowAt(6);
  ASSERT_NE(flow, nullptr);
  int moving = 0;
  for (const ScenePoint& p : flow->points) moving += p.moving;
  ASSERT_GT(moving, 0);
  EXPECT_EQ(static_cast<int>(window_.cameraView(0)->overlay().flow.size()), moving);
  EXPECT_GT(window_.cameraView(2)->overlay().flow.size(), 0u);

  const size_t depth_points = window_.depthCloudView()->cloud().size();
  QTest::keyClick(&window_, Qt::Key_2, Qt::AltModifier);
  EXPECT_EQ(window_.cloudColours(), MainWindow::CloudColours::kSpeed);
  EXPECT_EQ(window_.depthCloudView()->cloud().size(), flow->points.size());
  QTest::keyClick(&window_, Qt::Key_3, Qt::AltModifier);
  EXPECT_EQ(window_.cloudColours(), MainWindow::CloudColours::kCluster);
  EXPECT_EQ(window_.depthCloudView()->cloud().size(), flow->points.size());
  QTest::keyClick(&window_, Qt::Key_1, Qt::AltModifier);
  EXPECT_EQ(window_.depthCloudView()->cloud().size(), depth_points);  // the depth map again
  QTest::keyClick(&window_, Qt::Key_F);
  EXPECT_TRUE(window_.cameraView(0)->overlay().flow.empty());
}

}  // namespace
}  // namespace triact
