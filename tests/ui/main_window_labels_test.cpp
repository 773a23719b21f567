// Labelling a sequence in MainWindow as a user does: keys while playing, a boundary fixed
// with the mouse, undo and redo, save and reopen, a crash and its recovery file, ELAN
// export and import, pre-labelling from a run and the agreement with it.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTableWidget>
#include <filesystem>
#include <memory>

#include "core/io/labels.h"
#include "core/io/run_results.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/results_sequence.h"
#include "tests/ui/ui_test_util.h"
#include "ui/agreement_view.h"
#include "ui/frame_navigator.h"
#include "ui/label_document.h"
#include "ui/label_lanes.h"
#include "ui/main_window.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

using Segments = std::vector<Segment>;

class MainWindowLabelsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = new test::TempDir;
    test::writeSmallSequence(source_->path(), 40);
  }
  static void TearDownTestSuite() { delete source_; }

  // A fresh copy of the sequence per test, without labels.
  void SetUp() override {
    fs::copy(source_->path(), dir_.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    fs::remove(dir_.file("labels.csv"));
    window_ = makeWindow();
  }
  std::unique_ptr<MainWindow> makeWindow() {
    auto w = std::make_unique<MainWindow>();
    w->setErrorDialogsEnabled(false);
    w->setQuestionHandler([this](const QString& title, const QString&, QMessageBox::StandardButtons) {
      questions_ << title;
      return answer_;
    });
    w->resize(1100, 820);
    return w;
  }
  bool open(MainWindow& w) { return w.openSequence(QString::fromStdString(dir_.path())); }
  void key(Qt::Key k, Qt::KeyboardModifiers m = Qt::NoModifier) { QTest::keyClick(window_.get(), k, m); }

  static test::TempDir* source_;
  test::TempDir dir_;
  std::unique_ptr<MainWindow> window_;
  QStringList questions_;
  QMessageBox::StandardButton answer_ = QMessageBox::Discard;
};
test::TempDir* MainWindowLabelsTest::source_ = nullptr;

TEST_F(MainWindowLabelsTest, LabelsFromScratchWithKeysWhilePlaying) {
  ASSERT_TRUE(open(*window_));
  ASSERT_TRUE(test::showAndWait(window_.get()));
  LabelDocument* doc = window_->labelDocument();
  EXPECT_TRUE(doc->segments().empty());
  FrameNavigator* nav = window_->frameNavigator();
  nav->setSpeed(2.0);
  key(Qt::Key_2);  // screw1 from frame 0
  EXPECT_TRUE(doc->isLiveOpen());
  key(Qt::Key_Space);
  ASSERT_TRUE(QTest::qWaitFor([&] { return nav->index() >= 10; }, 20000));
  key(Qt::Key_1);  // transfer from here on
  ASSERT_TRUE(QTest::qWaitFor([&] { return nav->index() >= 20; }, 20000));
  key(Qt::Key_E);  // ends it
  key(Qt::Key_Space);
  const int stopped = nav->frame();
  ASSERT_EQ(doc->segments().size(), 2u);
  const Segment a = doc->segments()[0], b = doc->segments()[1];
  EXPECT_EQ(a.action, "screw1");
  EXPECT_EQ(a.begin_frame, 0);
  EXPECT_GE(a.end_frame, 9);
  EXPECT_EQ(b.action, "transfer");
  EXPECT_EQ(b.begin_frame, a.end_frame + 1);
  EXPECT_GE(b.end_frame, 19);
  EXPECT_LE(b.end_frame, stopped);
  EXPECT_FALSE(doc->isLiveOpen());
  EXPECT_TRUE(window_->isWindowModified());
  // Two key presses, two edits.
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(doc->segments().size(), 1u);
  // Undoing the second key gives back the first segment as it was when the key came.
  EXPECT_EQ(doc->segments()[0].end_frame, a.end_frame + 1);
}

TEST_F(MainWindowLabelsTest, ABoundaryFixedWithTheMouseIsUndoneRedoneSavedAndReopened) {
  writeLabels(dir_.file("labels.csv"), {{0, 9, "screw1"}, {10, 29, "transfer"}, {30, 39, "screw2"}});
  ASSERT_TRUE(open(*window_));
  ASSERT_TRUE(test::showAndWait(window_.get()));
  LabelLanes* lanes = window_->labelLanes();
  const int y = lanes->laneRect(0).center().y();
  auto send = [&](QEvent::Type type, double x, Qt::MouseButtons buttons) {
    QMouseEvent e(type, QPointF(x, y), lanes->mapToGlobal(QPoint(int(x), y)),
                  type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(lanes, &e);
  };
  send(QEvent::MouseButtonPress, lanes->xOfFrame(10), Qt::LeftButton);
  for (int f = 11; f <= 14; ++f) send(QEvent::MouseMove, lanes->xOfFrame(f), Qt::LeftButton);
  send(QEvent::MouseButtonRelease, lanes->xOfFrame(14), Qt::NoButton);
  const Segments fixed = {{0, 13, "screw1"}, {14, 29, "transfer"}, {30, 39, "screw2"}};
  EXPECT_EQ(window_->labelDocument()->segments(), fixed);
  EXPECT_EQ(window_->frameNavigator()->frame(), 14);  // the view follows the boundary
  // Nudged one more frame by key.
  key(Qt::Key_BracketRight);
  EXPECT_EQ(window_->labelDocument()->segments()[1].begin_frame, 15);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(window_->labelDocument()->segments(), fixed);
  key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(window_->labelDocument()->segments()[0].end_frame, 9);
  key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(window_->labelDocument()->segments(), fixed);
  key(Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(window_->isWindowModified());
  EXPECT_EQ(readLabels(dir_.file("labels.csv"), Task::defaultTask()), fixed);
  EXPECT_EQ(readLabels(dir_.file("labels.csv.bak"), Task::defaultTask())[0].end_frame, 9);

  auto again = makeWindow();
  ASSERT_TRUE(open(*again));
  EXPECT_EQ(again->labelDocument()->segments(), fixed);
  EXPECT_TRUE(questions_.isEmpty());  // nothing unsaved, nothing to recover
}

TEST_F(MainWindowLabelsTest, LabelsOfAProcessThatDiedAreRecovered) {
  ASSERT_TRUE(open(*window_));
  window_->labelDocument()->setAutosaveInterval(20);
  window_->labelDocument()->press("plug", 0);
  window_->labelDocument()->finish(12);
  const Segments edited = window_->labelDocument()->segments();
  const QString recovery = window_->labelDocument()->recoveryPath();
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(recovery); }, 3000));
  window_.reset();  // gone without closing: as when the process is killed
  EXPECT_TRUE(QFile::exists(recovery));
  EXPECT_FALSE(fs::exists(dir_.file("labels.csv")));

  answer_ = QMessageBox::Yes;
  window_ = makeWindow();
  ASSERT_TRUE(open(*window_));
  ASSERT_EQ(questions_.size(), 1);
  EXPECT_EQ(questions_[0], "Recover labels");
  EXPECT_EQ(window_->labelDocument()->segments(), edited);
  EXPECT_TRUE(window_->labelDocument()->isModified());  // recovered, not yet saved

  // Closing asks about the unsaved labels; Cancel keeps the window open.
  answer_ = QMessageBox::Cancel;
  ASSERT_TRUE(test::showAndWait(window_.get()));
  EXPECT_FALSE(window_->close());
  EXPECT_EQ(questions_.back(), "Unsaved labels");
  answer_ = QMessageBox::Save;
  EXPECT_TRUE(window_->close());
  EXPECT_EQ(readLabels(dir_.file("labels.csv"), Task::defaultTask()), edited);
  EXPECT_FALSE(QFile::exists(recovery));
}

TEST_F(MainWindowLabelsTest, ElanExportImportsBackUnchangedAndABrokenFileChangesNothing) {
  const Segments labels = {{0, 6, "screw1"}, {7, 19, "transfer"}, {20, 33, "clean"}, {36, 39, "unknown"}};
  writeLabels(dir_.file("labels.csv"), labels);
  ASSERT_TRUE(open(*window_));
  const QString eaf = QString::fromStdString(dir_.file("out.eaf"));
  ASSERT_TRUE(window_->exportLabels(eaf));
  window_->labelDocument()->apply({{0, 39, "plug"}}, "overwrite");
  ASSERT_TRUE(window_->importLabels(eaf));
  EXPECT_EQ(window_->labelDocument()->segments(), labels);

  QSignalSpy errors(window_.get(), &MainWindow::errorReported);
  test::writeText(dir_.file("broken.eaf"), "<ANNOTATION_DOCUMENT><TIER TIER_ID=\"x\">\n<ANNOTATION/>\n</TIER></ANNOTATION_DOCUMENT>");
  EXPECT_FALSE(window_->importLabels(QString::fromStdString(dir_.file("broken.eaf"))));
  ASSERT_EQ(errors.count(), 1);
  EXPECT_TRUE(errors.at(0).at(1).toString().contains("broken.eaf:2"));
  EXPECT_EQ(window_->labelDocument()->segments(), labels);
  // CSV both ways too.
  ASSERT_TRUE(window_->exportLabels(QString::fromStdString(dir_.file("out.csv"))));
  EXPECT_EQ(readLabels(dir_.file("out.csv"), Task::defaultTask()), labels);
}

TEST_F(MainWindowLabelsTest, PreLabelsFromTheRunAndScoresTheAgreementAsTheLabelsChange) {
  // A run's results with recognised segments (as stage 3 writes them).
  test::writeResultsSequence(dir_.path(), 12);
  const Segments run = {{0, 5, "screw1"}, {6, 11, "transfer"}};
  writeLabels(dir_.file("triact/segments.csv"), run);
  std::string recognition = "frame,mode,action,track_id";
  const auto classes = Task::defaultTask().classNames();
  for (const auto& c : classes) recognition += ",p_" + c;
  for (int f = 0; f < 12; ++f) {
    recognition += "\n" + std::to_string(f) + ",regular," + labelAt(run, f) + ",1";
    for (const auto& c : classes) recognition += c == labelAt(run, f) ? ",0.9" : ",0.02";
  }
  test::writeText(dir_.file("triact/recognition.csv"), recognition + "\n");
  fs::remove(dir_.file("labels.csv"));
  ASSERT_TRUE(open(*window_));
  AgreementView* agreement = window_->agreementView();
  EXPECT_FALSE(agreement->hasScore());
  ASSERT_TRUE(window_->takeRecognisedSegments());
  EXPECT_EQ(window_->labelDocument()->segments(), run);
  ASSERT_TRUE(agreement->hasScore());
  EXPECT_DOUBLE_EQ(agreement->score().frameAccuracy(), 1.0);
  // The user corrects a segment: the scores follow.
  window_->labelDocument()->apply({{0, 5, "screw1"}, {6, 11, "clean"}}, "fix");
  EXPECT_DOUBLE_EQ(agreement->score().frameAccuracy(), 0.5);
  EXPECT_EQ(agreement->score().per_class.at("clean").substitutions, 1);
  EXPECT_TRUE(agreement->summary()->text().contains("50.0 %"));
}

}  // namespace
}  // namespace triact
