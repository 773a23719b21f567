// The reference trajectories in MainWindow as a user works with them: a track picked in a
// camera view and marked as the hand, a reference recorded from a track over a labelled
// segment, undone and redone, and the model retrained from a project, after which the
// recogniser's scores are shown beside the old ones.

#include <gtest/gtest.h>

#include <QAction>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QUndoStack>
#include <filesystem>

#include "core/io/run_results.h"
#include "core/io/sequence.h"
#include "core/synth/generator.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/results_sequence.h"
#include "tests/ui/ui_test_util.h"
#include "ui/agreement_view.h"
#include "ui/camera_view.h"
#include "ui/depth_cloud_view.h"
#include "ui/label_document.h"
#include "ui/label_lanes.h"
#include "ui/main_window.h"
#include "ui/model_document.h"
#include "ui/references_panel.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

constexpr int kTimeoutMs = 240000;

TEST(MainWindowReferencesTest, APickedTrackBecomesTheHandOfTheNextRun) {
  test::TempDir dir;
  test::writeResultsSequence(dir.path());
  MainWindow window;
  window.setErrorDialogsEnabled(false);
  window.resize(1200, 800);
  ASSERT_TRUE(window.openSequence(QString::fromStdString(dir.path())));
  window.setFrameIndex(8);  // frame 0 has only the hand's seed; tracks are born with motion
  ASSERT_TRUE(test::showAndWait(&window));
  // Pick the track farthest from where the hand began, by its outline in cam0.
  CameraView* view = window.cameraView(0);
  const Eigen::Vector3d old_hand = window.results()->hand.front().wrist;
  auto firstCentre = [&](int id) {
    for (const auto& r : window.results()->tracks)
      if (r.track_id == id) return r.ellipsoid.center;
    return Eigen::Vector3d(Eigen::Vector3d::Zero());
  };
  const CameraOverlay::Track* pick = nullptr;
  for (const auto& t : view->overlay().tracks)
    if (!t.hand && view->trackAt(view->toWidget(t.ellipse.center)) == t.track_id &&
        (!pick || (firstCentre(t.track_id) - old_hand).norm() > (firstCentre(pick->track_id) - old_hand).norm()))
      pick = &t;
  ASSERT_NE(pick, nullptr);
  const int id = pick->track_id;
  const Eigen::Vector3d picked = firstCentre(id);
  ASSERT_GT((picked - old_hand).norm(), 300.0);  // else the test could not tell the runs apart
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, view->toWidget(pick->ellipse.center).toPoint());
  EXPECT_EQ(window.selectedTrack(), id);
  EXPECT_EQ(window.cameraView(2)->selectedTrack(), id);  // every view shows the pick
  int white = 0;
  for (const auto& g : window.depthCloudView()->ellipsoids()) white += g.track_id == id && g.colour == QColor(Qt::white);
  EXPECT_EQ(white, 1);  // the 3D view too

  QSignalSpy finished(&window, &MainWindow::runFinished);
  QTest::keyClick(&window, Qt::Key_H, Qt::ControlModifier);
  ASSERT_TRUE(finished.count() > 0 || finished.wait(kTimeoutMs));
  EXPECT_EQ(finished.at(0).at(0).toString(), "finished");
  // The new run's hand starts where the picked track was.
  const RunResults run = readRunResults(dir.file("triact"));
  ASSERT_FALSE(run.hand.empty());
  EXPECT_LT((run.hand.front().wrist - picked).norm(), 150.0);
}

TEST(MainWindowReferencesTest, ARecordedReferenceIsKeptByRetrainingAndTheScoresAreShownBesideTheOldOnes) {
  test::TempDir dir;
  const std::string seq = dir.file("seq");
  // One whole cycle at quarter size (as the CLI's training test): every state has a segment.
  synth::SynthOptions o;
  o.seed = 5;
  o.frames = 330;
  o.width = 320;
  o.height = 240;
  o.focal_px = 400.0;
  o.interruptions = 0;
  synth::generateSequence(seq, o);
  {
    const PipelineOptions options;
    RunController controller(Sequence::open(seq), options, HandSelection{}, nullptr);
    writeRunResult(seq + "/triact", controller.run(), options, seq);
  }
  MainWindow window;
  window.setErrorDialogsEnabled(false);
  window.resize(1200, 800);
  // The reference recorded below is another track's: with the actions' reach on, the states
  // it could win for are those where the hand is away from the action's location, and there
  // they weigh too little to change the output (so this test could not see the reference).
  // Retrain recognises with the window's options, as Run pipeline does (it used the defaults,
  // and then this test fails).
  PipelineOptions options = window.pipelineOptions();
  options.recognition.reach_softness_mm = 0.0;
  // The run above tracked with the defaults; training with these says so (retrainNotes).
  options.tracker.hand_sigma_mm = 50.0;
  window.setPipelineOptions(options);
  ASSERT_TRUE(window.openSequence(QString::fromStdString(seq)));
  Project project;
  project.sequences = {seq};
  project.model = dir.file("model");
  ASSERT_TRUE(window.saveProject(QString::fromStdString(dir.file("project.json"))));  // a new project
  ASSERT_TRUE(window.openProject(QString::fromStdString(dir.file("project.json"))));
  EXPECT_EQ(window.project().sequences, project.sequences);
  EXPECT_FALSE(window.modelDocument()->isLoaded());  // the folder is empty yet

  QSignalSpy retrained(&window, &MainWindow::retrainFinished);
  QSignalSpy errors(&window, &MainWindow::errorReported);
  ASSERT_TRUE(window.retrain());
  ASSERT_TRUE(retrained.count() > 0 || retrained.wait(kTimeoutMs));
  ASSERT_EQ(retrained.at(0).at(0).toString(), "finished")
      << (errors.isEmpty() ? "" : errors.at(0).at(1).toString().toStdString());
  ASSERT_TRUE(window.modelDocument()->isLoaded());
  EXPECT_TRUE(fs::exists(dir.file("model/model.json")));
  ASSERT_FALSE(window.retrainNotes().isEmpty());
  EXPECT_TRUE(window.retrainNotes().front().contains("tracker.hand_sigma_mm: 45 (now 50)"))
      << window.retrainNotes().front().toStdString();
  EXPECT_TRUE(window.statusBar()->currentMessage().contains("note"))
      << window.statusBar()->currentMessage().toStdString();
  ASSERT_TRUE(window.agreementView()->hasScore());
  EXPECT_FALSE(window.agreementView()->hasPrevious());
  const std::string first = test::readText(seq + "/triact/recognition.csv");
  const size_t references = window.modelDocument()->model().references.size();

  // Record a track other than the hand over the first whole working action.
  const RunResults& results = *window.results();
  const auto& labels = window.labelDocument()->segments();
  int segment = -1;
  for (size_t i = 1; i + 1 < labels.size() && segment < 0; ++i)
    if (labels[i].action != "transfer" && labels[i].action != "unknown") segment = static_cast<int>(i);
  ASSERT_GE(segment, 0);
  std::map<int, int> counts;  // track -> frames in the segment
  for (const auto& r : results.tracks)
    if (r.frame >= labels[segment].begin_frame && r.frame <= labels[segment].end_frame) ++counts[r.track_id];
  int other = -1;
  const int hand = results.handAt(labels[segment].begin_frame)->track_id;
  for (const auto& [id, n] : counts)
    if (id != hand && n >= 10 && (other < 0 || n > counts[other])) other = id;
  ASSERT_GE(other, 0);
  window.showFrameNumber(labels[segment].begin_frame);
  window.labelLanes()->selectSegment(segment);
  window.selectTrack(other);
  ASSERT_TRUE(window.recordReference());
  ModelDocument* model = window.modelDocument();
  ASSERT_EQ(model->model().references.size(), references + 1);
  EXPECT_TRUE(model->model().references.back().recorded);
  EXPECT_EQ(model->stateName(static_cast<int>(references)).toStdString(), labels[segment].action);
  EXPECT_EQ(window.referencesPanel()->table()->rowCount(), static_cast<int>(references + 1));
  EXPECT_EQ(window.referencesPanel()->selectedReference(), static_cast<int>(references));
  model->undoStack()->undo();
  EXPECT_EQ(model->model().references.size(), references);
  model->undoStack()->redo();
  ASSERT_EQ(model->model().references.size(), references + 1);

  errors.clear();
  ASSERT_TRUE(window.retrain());
  ASSERT_TRUE(retrained.count() > 1 || retrained.wait(kTimeoutMs));
  ASSERT_EQ(retrained.at(1).at(0).toString(), "finished")
      << (errors.isEmpty() ? "" : errors.at(0).at(1).toString().toStdString());
  // The recorded reference survived the retraining and is in the saved model.
  int recorded = 0;
  for (const auto& r : window.modelDocument()->model().references) recorded += r.recorded;
  EXPECT_EQ(recorded, 1);
  EXPECT_NE(test::readText(dir.file("model/references.json")).find("\"recorded\": true"), std::string::npos);
  // The recogniser saw the new reference, and the old scores stand beside the new ones.
  EXPECT_NE(test::readText(seq + "/triact/recognition.csv"), first);
  EXPECT_TRUE(window.agreementView()->hasPrevious());
  EXPECT_TRUE(window.agreementView()->table()->item(0, 2)->text().contains("was") ||
              window.agreementView()->table()->item(1, 2)->text().contains("was"));
}

}  // namespace
}  // namespace triact
