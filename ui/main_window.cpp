#include "ui/main_window.h"

#include <cmath>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QProgressBar>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QStringList>
#include <QTabWidget>
#include <QTableWidget>
#include <QThreadPool>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>
#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

#include "core/eval/tracking_eval.h"
#include "core/eval/tracking_events.h"
#include "core/io/eaf.h"
#include "core/io/ply.h"
#include "core/io/run_results.h"
#include "core/io/sequence.h"
#include "core/pipeline/scene_up.h"
#include "ui/agreement_view.h"
#include "ui/camera_view.h"
#include "ui/depth_cloud_view.h"
#include "ui/event_list.h"
#include "ui/frame_navigator.h"
#include "ui/frame_prefetcher.h"
#include "ui/hand_error_plot.h"
#include "ui/label_document.h"
#include "ui/label_lanes.h"
#include "ui/likelihood_plot.h"
#include "ui/model_document.h"
#include "ui/options_panel.h"
#include "ui/pipeline_thread.h"
#include "ui/references_panel.h"
#include "ui/retrain_thread.h"

namespace triact {
namespace {

// Where a run's results lie in a sequence folder (sequence-format.md, "What Triact writes").
constexpr const char* kResultsFolder = "triact";

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Triact"));
  background_ = new QThreadPool(this);
  background_->setMaxThreadCount(1);

  auto* cameras = new QWidget;
  auto* camera_row = new QHBoxLayout(cameras);
  camera_row->setContentsMargins(0, 0, 0, 0);
  camera_row->setSpacing(4);
  for (int c = 0; c < kNumCameras; ++c) {
    camera_views_[c] = new CameraView(QString("cam%1").arg(c));
    camera_views_[c]->setObjectName(QString("cameraView%1").arg(c));
    camera_row->addWidget(camera_views_[c]);
  }
  depth_view_ = new DepthCloudView;
  depth_view_->setObjectName("depthCloudView");

  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(cameras);
  splitter->addWidget(depth_view_);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  splitter->setChildrenCollapsible(false);

  navigator_ = new FrameNavigator;
  prefetcher_ = new FramePrefetcher(this);
  pending_3d_ = new QTimer(this);
  pending_3d_->setSingleShot(true);
  connect(pending_3d_, &QTimer::timeout, this, [this] {
    if (!sequence_ || pending_3d_index_ < 0 || pending_3d_index_ >= static_cast<int>(sequence_->numFrames())) return;
    QStringList errors;
    show3D(pending_3d_index_, &errors);
    pending_3d_index_ = -1;
    if (!errors.isEmpty()) statusBar()->showMessage(errors.join("; "));
  });
  plot_ = new HandErrorPlot;
  plot_->setObjectName("handErrorPlot");
  likelihood_plot_ = new LikelihoodPlot;
  likelihood_plot_->setObjectName("likelihoodPlot");
  likelihood_plot_->hide();
  events_ = new EventList;
  events_->setObjectName("eventList");
  // Under the timeline: the label lanes over the hand's error plot, on one x axis; beside
  // them the run's events and the agreement of the run with the labels, as tabs.
  labels_ = new LabelDocument(this);
  lanes_ = new LabelLanes;
  lanes_->setObjectName("labelLanes");
  lanes_->setDocument(labels_);
  agreement_ = new AgreementView;
  agreement_->setObjectName("agreementView");
  auto* side = new QTabWidget;
  side->setObjectName("resultsTabs");
  side->addTab(events_, tr("Events"));
  side->addTab(agreement_, tr("Agreement"));
  side->setFixedWidth(340);
  results_row_ = side;
  results_row_->hide();  // until a sequence with results is open
  plot_->hide();
  labels_row_ = new QWidget;
  labels_row_->setObjectName("timelinePanel");
  auto* column = new QVBoxLayout;
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  column->addWidget(lanes_);
  column->addWidget(plot_);
  column->addWidget(likelihood_plot_);
  column->addStretch(1);  // the lanes and the plot stay together when the tabs are taller
  auto* labels_layout = new QHBoxLayout(labels_row_);
  labels_layout->setContentsMargins(0, 0, 0, 0);
  labels_layout->addLayout(column, 1);
  labels_layout->addWidget(results_row_);
  labels_row_->hide();  // until a sequence is open
  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 0);
  layout->addWidget(splitter, 1);
  layout->addWidget(navigator_);
  layout->addWidget(labels_row_);
  setCentralWidget(central);

  connect(navigator_, &FrameNavigator::indexChanged, this, &MainWindow::showFrame);
  connect(plot_, &HandErrorPlot::frameClicked, this, &MainWindow::showFrameNumber);
  connect(likelihood_plot_, &LikelihoodPlot::frameClicked, this, &MainWindow::showFrameNumber);
  connect(events_, &EventList::frameClicked, this, &MainWindow::showFrameNumber);
  connect(lanes_, &LabelLanes::frameClicked, this, &MainWindow::showFrameNumber);
  connect(lanes_, &LabelLanes::editRefused, this, [this](const QString& why) { statusBar()->showMessage(why, 5000); });
  connect(labels_, &LabelDocument::changed, this, &MainWindow::labelsChanged);
  connect(labels_, &LabelDocument::modifiedChanged, this, &QWidget::setWindowModified);
  connect(depth_view_, &DepthCloudView::trackClicked, this, &MainWindow::selectTrack);
  for (int c = 0; c < kNumCameras; ++c) {
    connect(camera_views_[c], &CameraView::trackClicked, this, &MainWindow::selectTrack);
    connect(camera_views_[c], &CameraView::doubleClicked, this,
            [this, c] { setEnlargedCamera(enlarged_camera_ == c ? -1 : c); });
  }

  // The model's reference trajectories, in a dock at the right (View > References).
  model_doc_ = new ModelDocument(this);
  references_ = new ReferencesPanel(model_doc_);
  references_->setObjectName("referencesPanel");
  auto* dock = new QDockWidget(tr("References"), this);
  dock->setObjectName("referencesDock");
  dock->setWidget(references_);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  dock->hide();
  connect(references_, &ReferencesPanel::recordRequested, this, &MainWindow::recordReference);
  connect(references_, &ReferencesPanel::retrainRequested, this, &MainWindow::retrain);
  connect(references_, &ReferencesPanel::saveRequested, this, &MainWindow::saveModel);
  connect(references_, &ReferencesPanel::previewRequested, this, &MainWindow::previewReference);
  connect(references_, &ReferencesPanel::editRefused, this, [this](const QString& why) { statusBar()->showMessage(why, 5000); });
  connect(model_doc_, &ModelDocument::changed, this, [this] {
    if (previewed_reference_ >= static_cast<int>(model_doc_->model().references.size())) previewed_reference_ = -1;
    if (sequence_) updatePolylines(sequence_->frames()[navigator_->index()]);
  });
  // The run's options (View > Options), the same fields as `triact run`'s flags.
  options_panel_ = new OptionsPanel;
  options_panel_->setObjectName("optionsPanel");
  auto* options_dock = new QDockWidget(tr("Options"), this);
  options_dock->setObjectName("optionsDock");
  options_dock->setWidget(options_panel_);
  addDockWidget(Qt::RightDockWidgetArea, options_dock);
  options_dock->hide();
  connect(options_panel_, &OptionsPanel::optionsChanged, this,
          [this](const PipelineOptions& options) {
            pipeline_options_ = options;
            flow_frame_ = -1;  // stage 1 of the frame shown is computed again with them
          });
  connect(dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible && !model_doc_->isLoaded() && !model_dir_.isEmpty()) ensureModel();
  });
  createMenus();

  // A run's progress and its Cancel button, at the right of the status bar while it goes.
  // They join the status bar only then: hidden there, they would still make it taller.
  run_progress_ = new QProgressBar(this);
  run_progress_->setObjectName("runProgressBar");
  run_progress_->setMaximumWidth(240);
  run_progress_->hide();
  cancel_button_ = new QToolButton(this);
  cancel_button_->setObjectName("cancelRunButton");
  cancel_button_->setDefaultAction(cancel_run_);
  cancel_button_->hide();
  statusBar()->showMessage(tr("File > Open a sequence folder"));
}

// The worker must have stopped before the window it reports to is gone. The labels'
// recovery file stays: a window that goes without closeEvent has not asked the user.
MainWindow::~MainWindow() {
  if (hidden_cancelled_) *hidden_cancelled_ = true;
  background_->clear();
  background_->waitForDone();  // its task reports to this window
  delete run_thread_;
  delete retrain_thread_;
}

QMessageBox::StandardButton MainWindow::ask(const QString& title, const QString& text,
                                            QMessageBox::StandardButtons buttons) {
  if (ask_) return ask_(title, text, buttons);
  return QMessageBox::question(this, title, text, buttons);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmLabelsSaved()) {
    event->ignore();
    return;
  }
  if (keep_layout_) {
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
  }
  event->accept();
}

void MainWindow::restoreLayout() {
  keep_layout_ = true;
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
}

void MainWindow::setReferencesVisible(bool visible) { findChild<QDockWidget*>("referencesDock")->setVisible(visible); }

bool MainWindow::confirmLabelsSaved() {
  if (!labels_->isModified()) return true;
  const auto answer = ask(tr("Unsaved labels"),
                          tr("The labels of %1 have changes that are not saved. Save them?")
                              .arg(QDir::toNativeSeparators(labels_->labelsPath())),
                          QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save) return saveLabels();
  if (answer == QMessageBox::Discard) {
    labels_->discardRecovery();
    return true;
  }
  return false;
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open sequence..."), this, &MainWindow::openWithDialog);
  open->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  recent_menu_->setObjectName("recentMenu");
  updateRecentMenu();
  QAction* open_project = file->addAction(tr("Open &project..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(), tr("Triact project (*.json)"));
    if (!path.isEmpty()) openProject(path);
  });
  open_project->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_O);
  QAction* save_project = file->addAction(tr("Save project &as..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save project"), QString(), tr("Triact project (*.json)"));
    if (!path.isEmpty()) saveProject(path);
  });
  save_project->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_S);
  file->addSeparator();
  QMenu* exports = file->addMenu(tr("&Export"));
  exports->addAction(tr("&Window as PNG..."), this, [this] {
    const QString path = askSavePath(tr("Export the window"), tr("PNG (*.png)"));
    if (!path.isEmpty()) exportScreenshot(this, path);
  })->setShortcut(Qt::CTRL | Qt::Key_E);
  for (int c = 0; c < kNumCameras; ++c)
    exports->addAction(tr("cam%1 view as PNG...").arg(c), this, [this, c] {
      const QString path = askSavePath(tr("Export cam%1's view").arg(c), tr("PNG (*.png)"));
      if (!path.isEmpty()) exportScreenshot(camera_views_[c], path);
    });
  exports->addAction(tr("&3D view as PNG..."), this, [this] {
    const QString path = askSavePath(tr("Export the 3D view"), tr("PNG (*.png)"));
    if (!path.isEmpty()) exportScreenshot(depth_view_, path);
  })->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_E);
  exports->addAction(tr("&Point cloud as PLY..."), this, [this] {
    const QString path = askSavePath(tr("Export the point cloud"), tr("PLY (*.ply)"));
    if (!path.isEmpty()) exportPointCloud(path);
  })->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_P);
  exports->addAction(tr("&Video of a camera view..."), this, &MainWindow::exportVideoWithDialog)
      ->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_V);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  // Window-wide shortcuts, so Left/Right step frames wherever the focus is (a spin box
  // being edited keeps them for its cursor).
  previous_frame_ = view->addAction(tr("&Previous frame"), navigator_, [this] { navigator_->step(-1); });
  previous_frame_->setShortcut(Qt::Key_Left);
  next_frame_ = view->addAction(tr("&Next frame"), navigator_, [this] { navigator_->step(1); });
  next_frame_->setShortcut(Qt::Key_Right);
  QAction* play = view->addAction(tr("&Play / pause"), navigator_, [this] { navigator_->togglePlaying(); });
  play->setShortcut(Qt::Key_Space);
  QAction* back_second = view->addAction(tr("Back one second"), navigator_, [this] { navigator_->stepSeconds(-1.0); });
  back_second->setShortcut(Qt::SHIFT + Qt::Key_Left);
  QAction* on_second = view->addAction(tr("On one second"), navigator_, [this] { navigator_->stepSeconds(1.0); });
  on_second->setShortcut(Qt::SHIFT + Qt::Key_Right);
  QAction* first = view->addAction(tr("First frame"), navigator_, [this] { navigator_->toFirst(); });
  first->setShortcut(Qt::Key_Home);
  QAction* last = view->addAction(tr("Last frame"), navigator_, [this] { navigator_->toLast(); });
  last->setShortcut(Qt::Key_End);
  previous_event_ = view->addAction(tr("Previous &event"), this, [this] { stepEvent(-1); });
  previous_event_->setShortcut(Qt::Key_P);
  next_event_ = view->addAction(tr("Ne&xt event"), this, [this] { stepEvent(1); });
  next_event_->setShortcut(Qt::Key_N);
  view->addSeparator();
  for (int c = 0; c < kNumCameras; ++c)
    view->addAction(tr("Enlarge cam%1").arg(c), this, [this, c] { setEnlargedCamera(c); })
        ->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + c)));
  view->addAction(tr("All cameras"), this, [this] { setEnlargedCamera(-1); })->setShortcut(Qt::CTRL | Qt::Key_0);
  QAction* reset = view->addAction(tr("&Reset 3D view"), depth_view_, &DepthCloudView::resetView);
  reset->setShortcut(Qt::Key_R);
  QAction* references = findChild<QDockWidget*>("referencesDock")->toggleViewAction();
  references->setText(tr("Re&ferences"));
  references->setShortcut(Qt::Key_F3);
  view->addAction(references);
  QAction* options = findChild<QDockWidget*>("optionsDock")->toggleViewAction();
  options->setText(tr("Run &options"));
  options->setShortcut(Qt::Key_F4);
  view->addAction(options);

  // Stage 1 of the frame shown, on demand.
  upright_action_ = view->addAction(tr("&Upright cameras"));
  upright_action_->setCheckable(true);
  upright_action_->setShortcut(Qt::Key_U);
  upright_action_->setToolTip(tr("Turn each camera view by the quarter turn that puts the world's up at its top"));
  upright_action_->setChecked(QSettings().value("view/upright", false).toBool());
  connect(upright_action_, &QAction::toggled, this, [this](bool on) {
    QSettings().setValue("view/upright", on);
    applyUprightCameras();
  });
  flow_points_action_ = view->addAction(tr("&Moving points (stage 1)"));
  flow_points_action_->setCheckable(true);
  flow_points_action_->setShortcut(Qt::Key_F);
  connect(flow_points_action_, &QAction::toggled, this, &MainWindow::setFlowPointsShown);
  QMenu* colours = view->addMenu(tr("3D &colours"));
  auto* colour_group = new QActionGroup(this);
  const struct {
    const char* text;
    CloudColours colours;
  } modes[] = {{"By &depth (depth map)", CloudColours::kDepth},
               {"By &speed (stage 1's points)", CloudColours::kSpeed},
               {"By &cluster (stage 1's objects)", CloudColours::kCluster}};
  for (int k = 0; k < 3; ++k) {
    QAction* a = colours->addAction(tr(modes[k].text));
    a->setCheckable(true);
    a->setChecked(k == 0);
    a->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_1 + k)));
    colour_group->addAction(a);
    const CloudColours mode = modes[k].colours;
    connect(a, &QAction::triggered, this, [this, mode] { setCloudColours(mode); });
  }

  // The overlays, each on its own; how they were left is remembered.
  view->addSeparator();
  const struct {
    OverlayKind kind;
    const char* text;
    Qt::Key key;
    const char* setting;
  } overlays[] = {{OverlayKind::kTracks, "&Tracks", Qt::Key_T, "overlays/tracks"},
                  {OverlayKind::kHand, "&Hand", Qt::Key_H, "overlays/hand"},
                  {OverlayKind::kGroundTruth, "&Ground truth", Qt::Key_G, "overlays/ground_truth"},
                  {OverlayKind::kActions, "&Action locations", Qt::Key_A, "overlays/actions"}};
  QSettings settings;
  for (const auto& o : overlays) {
    QAction* action = view->addAction(tr(o.text));
    action->setCheckable(true);
    action->setShortcut(o.key);
    action->setChecked(settings.value(o.setting, true).toBool());
    const OverlayKind kind = o.kind;
    const QString key = o.setting;
    connect(action, &QAction::toggled, this, [this, kind, key](bool on) {
      setOverlayVisible(kind, on);
      QSettings().setValue(key, on);
    });
    overlay_actions_[static_cast<int>(kind)] = action;
    setOverlayVisible(kind, action->isChecked());
  }

  createLabelsMenu(menuBar()->addMenu(tr("&Labels")));

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run_ = run->addAction(tr("Run &pipeline"), this, [this] { runPipeline(); });
  run_->setShortcut(Qt::CTRL | Qt::Key_R);
  cancel_run_ = run->addAction(tr("&Cancel run"), this, &MainWindow::cancelRun);
  cancel_run_->setShortcut(Qt::Key_Escape);
  cancel_run_->setEnabled(false);
  run->addSeparator();
  QAction* hand = run->addAction(tr("Use selected track as the &hand"), this, &MainWindow::useSelectedTrackAsHand);
  hand->setShortcut(Qt::CTRL | Qt::Key_H);
  QAction* record = run->addAction(tr("Record &reference from selected track"), this, &MainWindow::recordReference);
  record->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_R);
  QAction* retrain = run->addAction(tr("Re&train and recognise"), this, &MainWindow::retrain);
  retrain->setShortcut(Qt::CTRL | Qt::Key_T);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* shortcuts = help->addAction(tr("&Shortcuts"), this, [this] { showShortcuts(); });
  shortcuts->setShortcut(Qt::Key_F1);
}

void MainWindow::createLabelsMenu(QMenu* labels) {
  labels_menu_ = labels;
  // "Label <class>" actions for the open task's classes go first (setLabelClasses).
  label_keys_end_ = labels->addAction(tr("&End segment"), this, [this] {
    if (sequence_) labels_->finish(sequence_->frames()[navigator_->index()]);
  });
  label_keys_end_->setShortcut(Qt::Key_E);
  labels->addSeparator();
  labels->addAction(tr("&Split at current frame"), lanes_, &LabelLanes::splitAtCurrentFrame)->setShortcut(Qt::Key_S);
  labels->addAction(tr("&Merge with next segment"), lanes_, &LabelLanes::mergeWithNext)->setShortcut(Qt::Key_M);
  labels->addAction(tr("&Delete segment"), lanes_, &LabelLanes::deleteSegment)->setShortcut(QKeySequence::Delete);
  labels->addAction(tr("Nudge boundary earlier"), lanes_, [this] { lanes_->nudgeBoundary(-1); })
      ->setShortcut(Qt::Key_BracketLeft);
  labels->addAction(tr("Nudge boundary later"), lanes_, [this] { lanes_->nudgeBoundary(1); })
      ->setShortcut(Qt::Key_BracketRight);
  const auto jump = [this](int direction) {
    const int frame = lanes_->boundaryFrom(direction);
    if (frame < 0) return;
    showFrameNumber(frame);
    lanes_->selectBoundaryAt(frame);
  };
  labels->addAction(tr("Previous boundary"), lanes_, [jump] { jump(-1); })->setShortcut(Qt::CTRL | Qt::Key_Left);
  labels->addAction(tr("Next boundary"), lanes_, [jump] { jump(1); })->setShortcut(Qt::CTRL | Qt::Key_Right);
  labels->addSeparator();
  undo_ = labels_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = labels_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo_->setShortcut(QKeySequence::Redo);
  labels->addAction(undo_);
  labels->addAction(redo_);
  labels->addSeparator();
  labels->addAction(tr("&Take the run's segments"), this, [this] { takeRecognisedSegments(); });
  labels->addAction(tr("&Compare with labels file..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Compare with labels"), QString(),
                                                      tr("Labels (*.csv *.eaf);;All files (*)"));
    if (!path.isEmpty()) loadComparison(path);
  });
  labels->addAction(tr("&Import labels..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import labels"), QString(),
                                                      tr("ELAN (*.eaf);;Labels CSV (*.csv);;All files (*)"));
    if (!path.isEmpty()) importLabels(path);
  });
  labels->addAction(tr("E&xport labels..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export labels"), QString(),
                                                      tr("ELAN (*.eaf);;Labels CSV (*.csv)"));
    if (!path.isEmpty()) exportLabels(path);
  });
  QAction* save = labels->addAction(tr("Sa&ve labels"), this, [this] { saveLabels(); });
  save->setShortcut(QKeySequence::Save);
}

QString MainWindow::labelKey(int class_index) {
  // unknown 0, transfer 1, the task's actions 2..9 (classNames() order).
  return class_index >= 0 && class_index <= 9 ? QString::number(class_index) : QString();
}

void MainWindow::setLabelClasses(const std::vector<std::string>& classes) {
  for (auto& [name, action] : label_actions_) delete action;
  label_actions_.clear();
  std::vector<QString> keys;
  for (int i = 0; i < static_cast<int>(classes.size()); ++i) {
    const std::string name = classes[i];
    auto* action = new QAction(tr("Label %1").arg(QString::fromStdString(name)), this);
    const QString key = labelKey(i);
    if (!key.isEmpty()) action->setShortcut(QKeySequence(key));
    connect(action, &QAction::triggered, this, [this, name] {
      if (sequence_) labels_->press(name, sequence_->frames()[navigator_->index()]);
    });
    labels_menu_->insertAction(label_keys_end_, action);
    label_actions_[name] = action;
    keys.push_back(key);
  }
  lanes_->setPalette(ActionPalette(classes), keys);
}

QAction* MainWindow::labelAction(const std::string& action) const {
  auto it = label_actions_.find(action);
  return it == label_actions_.end() ? nullptr : it->second;
}

void MainWindow::labelsChanged() {
  if (!sequence_) return;
  const std::vector<Segment> recognised = results_ ? results_->segments : std::vector<Segment>{};
  const auto classes = results_ && results_->hasRecognition() ? results_->classes : sequence_->task().classNames();
  agreement_->setSegments(labels_->segments(), recognised, classes, times_);
}

std::vector<Segment> MainWindow::readLabelsFile(const QString& path, QString* tier_note) const {
  const std::string file = QDir::cleanPath(path).toStdString();
  if (!path.endsWith(".eaf", Qt::CaseInsensitive)) return readLabels(file, sequence_->task());
  const auto tiers = readEaf(file, FrameClock(sequence_->frames(), frame_times_), sequence_->task());
  auto it = std::find_if(tiers.begin(), tiers.end(), [](const EafTier& t) { return t.name == "labels"; });
  if (it == tiers.end()) it = tiers.begin();
  if (tier_note && tiers.size() > 1)
    *tier_note = tr(" (tier '%1' of %2)").arg(QString::fromStdString(it->name)).arg(tiers.size());
  return it->segments;
}

bool MainWindow::saveLabels() {
  if (!sequence_) return false;
  try {
    labels_->save();
  } catch (const std::exception& e) {
    reportError(tr("Cannot save the labels"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(labels_->labelsPath())), 5000);
  return true;
}

bool MainWindow::importLabels(const QString& path) {
  if (!sequence_) return false;
  QString note;
  std::vector<Segment> segments;
  try {
    segments = readLabelsFile(path, &note);
  } catch (const std::exception& e) {
    reportError(tr("Cannot import %1").arg(QDir::toNativeSeparators(path)), QString::fromStdString(e.what()));
    return false;
  }
  const QString name = QFileInfo(path).fileName();
  if (!labels_->apply(segments, tr("Import %1").arg(name)))
    statusBar()->showMessage(tr("%1 holds the labels as they are: nothing changed").arg(name), 5000);
  else
    statusBar()->showMessage(tr("Imported %1 segments from %2%3").arg(segments.size()).arg(name, note), 5000);
  return true;
}

bool MainWindow::exportLabels(const QString& path) {
  if (!sequence_) return false;
  try {
    const std::string file = QDir::cleanPath(path).toStdString();
    if (path.endsWith(".eaf", Qt::CaseInsensitive)) {
      std::vector<EafTier> tiers = {{"labels", labels_->segments()}};
      if (results_ && !results_->segments.empty()) tiers.push_back({"run", results_->segments});
      if (lanes_->hasComparison()) tiers.push_back({"comparison", lanes_->comparison()});
      writeEaf(file, tiers, FrameClock(sequence_->frames(), frame_times_), sequence_->task());
    } else {
      writeLabels(file, labels_->segments());
    }
  } catch (const std::exception& e) {
    reportError(tr("Cannot export to %1").arg(QDir::toNativeSeparators(path)), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Exported the labels to %1").arg(QDir::toNativeSeparators(path)), 5000);
  return true;
}

bool MainWindow::loadComparison(const QString& path) {
  if (!sequence_) return false;
  try {
    lanes_->setComparison(readLabelsFile(path, nullptr), QFileInfo(path).completeBaseName());
  } catch (const std::exception& e) {
    reportError(tr("Cannot read %1").arg(QDir::toNativeSeparators(path)), QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool MainWindow::takeRecognisedSegments() {
  if (!sequence_ || !results_ || results_->segments.empty()) {
    reportError(tr("No recognised segments"), tr("run the pipeline with a recognition model first (Run > Run pipeline)"));
    return false;
  }
  labels_->apply(results_->segments, tr("Take the run's segments"));
  return true;
}

QStringList MainWindow::recentSequences() const { return QSettings().value("recent/sequences").toStringList(); }

void MainWindow::rememberRecent(const QString& path) {
  QStringList recent = recentSequences();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 8) recent.removeLast();
  QSettings().setValue("recent/sequences", recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = recentSequences();
  for (int i = 0; i < recent.size(); ++i) {
    const QString path = recent[i];
    recent_menu_->addAction(QString("&%1 %2").arg(i + 1).arg(QDir::toNativeSeparators(path)), this,
                            [this, path] { openSequence(path); });
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

std::vector<std::pair<QString, QString>> MainWindow::shortcutList() const {
  std::vector<std::pair<QString, QString>> out;
  for (QAction* menu_action : menuBar()->actions()) {
    QMenu* menu = menu_action->menu();
    if (!menu) continue;
    for (QAction* a : menu->actions()) {
      if (a->isSeparator() || a->shortcut().isEmpty()) continue;
      out.emplace_back(menu->title().remove('&') + " > " + a->text().remove('&'),
                       a->shortcut().toString(QKeySequence::NativeText));
    }
  }
  return out;
}

void MainWindow::showShortcuts() {
  auto* dialog = new QDialog(this);
  dialog->setObjectName("shortcutsDialog");
  dialog->setWindowTitle(tr("Shortcuts"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  const auto list = shortcutList();
  auto* table = new QTableWidget(static_cast<int>(list.size()), 2, dialog);
  table->setObjectName("shortcutsTable");
  table->setHorizontalHeaderLabels({tr("Action"), tr("Key")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (int row = 0; row < static_cast<int>(list.size()); ++row) {
    table->setItem(row, 0, new QTableWidgetItem(list[row].first));
    table->setItem(row, 1, new QTableWidgetItem(list[row].second));
  }
  table->resizeColumnsToContents();
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(table);
  dialog->resize(420, 480);
  dialog->show();  // not modal: it can stay open beside the window
}

void MainWindow::setOverlayVisible(OverlayKind kind, bool visible) {
  for (CameraView* v : camera_views_) v->setOverlayVisible(kind, visible);
  // The 3D view draws the same kinds; the actions exist once all of them are made.
  const bool all_made = std::all_of(overlay_actions_.begin(), overlay_actions_.end(), [](QAction* a) { return a; });
  if (sequence_ && all_made) showFrame(navigator_->index());
}

void MainWindow::stepEvent(int direction) {
  if (!sequence_ || events_->events().empty()) return;
  const int frame = sequence_->frames()[navigator_->index()];
  const int index = direction > 0 ? events_->nextEvent(frame) : events_->previousEvent(frame);
  if (index < 0) return;
  showFrameNumber(events_->events()[index].frame);
  events_->selectEvent(index);
}

void MainWindow::openWithDialog() {
  const QString start =
      sequence_ ? QFileInfo(QString::fromStdString(sequence_->path())).absolutePath() : QDir::homePath();
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open sequence"), start);
  if (!dir.isEmpty()) openSequence(dir);
}

bool MainWindow::openSequence(const QString& path) {
  std::shared_ptr<const Sequence> sequence;
  try {
    sequence = Sequence::open(QDir::cleanPath(path).toStdString());  // checks it has frames
  } catch (const std::exception& e) {
    // triact::Error names the file and the problem; anything else (OpenCV, the file
    // system) is reported the same way rather than taking the GUI down.
    reportError(tr("Cannot open sequence %1").arg(QDir::toNativeSeparators(path)), QString::fromStdString(e.what()));
    return false;
  }
  if (!confirmLabelsSaved()) return false;
  sequence_ = sequence;
  flow_.reset();
  flow_frame_ = -1;
  rememberRecent(QFileInfo(QString::fromStdString(sequence_->path())).absoluteFilePath());
  last_index_ = -1;
  hand_selection_ = {};  // the new sequence's hand is found as usual until a user marks it
  selected_track_ = -1;  // (the views are shown afresh below)
  for (CameraView* v : camera_views_) v->setSelectedTrack(-1);
  setWindowTitle(tr("Triact - %1[*]").arg(QFileInfo(QString::fromStdString(sequence_->path())).fileName()));

  frame_times_.clear();
  frame_times_.reserve(sequence_->numFrames());
  times_.clear();
  for (int frame : sequence_->frames()) {
    frame_times_.push_back(sequence_->timeMs(frame));
    times_[frame] = frame_times_.back();
  }
  navigator_->setFrames(sequence_->frames(), frame_times_);
  sequence_up_.reset();
  applyUprightCameras();
  depth_view_->setCamera(sequence_->rig().cam(0));
  depth_view_->setRig(sequence_->rig());
  depth_view_->clearPicks();
  const QString results_error = loadResults();
  const QString sequence_dir = QString::fromStdString(sequence_->path());
  lanes_->setFrameRange(sequence_->frames().front(), sequence_->frames().back());
  lanes_->setComparison({}, QString());
  setLabelClasses(sequence_->task().classNames());
  labels_->reset(sequence_dir, sequence_->task(), sequence_->labels());
  labels_row_->show();
  if (LabelDocument::hasRecovery(sequence_dir)) {
    const QString when = QFileInfo(labels_->recoveryPath()).lastModified().toString(Qt::ISODate);
    const auto answer = ask(tr("Recover labels"),
                            tr("Labels of this sequence were not saved when Triact last stopped (%1). Recover them?").arg(when),
                            QMessageBox::Yes | QMessageBox::No);
    try {
      if (answer == QMessageBox::Yes)
        labels_->recover();
      else
        labels_->discardRecovery();
    } catch (const std::exception& e) {
      reportError(tr("Cannot recover the labels"), QString::fromStdString(e.what()));
    }
  }
  showFrame(0);
  // Showing the frame clears the status bar; the results' problem should stay in sight.
  if (!results_error.isEmpty()) statusBar()->showMessage(results_error);
  if (!sequence_->warnings().empty() && statusBar()->currentMessage().isEmpty()) {
    QStringList warnings;
    for (const auto& w : sequence_->warnings()) warnings << QString::fromStdString(w);
    statusBar()->showMessage(warnings.join("; "), 15000);
  }
  return true;
}

QString MainWindow::loadResults() {
  if (hidden_cancelled_) *hidden_cancelled_ = true;  // the results it was for are going
  results_.reset();
  plot_->clear();
  events_->clearEvents();
  results_row_->hide();
  plot_->hide();
  likelihood_plot_->clear();
  likelihood_plot_->hide();
  lanes_->setRecognised({});
  const std::string dir = resultsDir();
  if (!hasRunResults(dir)) return {};
  try {
    results_ = std::make_shared<const RunResults>(readRunResults(dir));
  } catch (const std::exception& e) {
    // The images are still worth seeing: the sequence stays open without results.
    const QString title =
        tr("Cannot read the results in %1").arg(QDir::toNativeSeparators(QString::fromStdString(dir)));
    reportError(title, QString::fromStdString(e.what()));
    return title + ": " + QString::fromStdString(e.what());
  }

  showHandErrors();
  // The actions are in the label lanes above the plot, on the same x axis.
  lanes_->setRecognised(results_->segments);
  // Fig. 7: the likelihoods and the mode, with the number of tracks; shown with stage 3.
  likelihood_plot_->setFrameRange(sequence_->frames().front(), sequence_->frames().back());
  std::vector<std::pair<int, int>> counts;
  for (int f : sequence_->frames()) {
    const auto [first, last] = results_->tracksAt(f);
    counts.emplace_back(f, static_cast<int>(last - first));
  }
  likelihood_plot_->setTrackCounts(counts);
  std::vector<LikelihoodPlot::Row> rows;
  for (const RecognitionRecord& r : results_->recognition) rows.push_back({r.frame, r.safety, r.likelihood});
  likelihood_plot_->setRecognition(rows, results_->classes);
  events_->setEvents(trackingEvents(*results_, sequence_->groundTruth()));
  addHiddenHandEvents();
  results_row_->show();
  plot_->show();
  likelihood_plot_->setVisible(results_->hasRecognition());
  return {};
}

void MainWindow::addHiddenHandEvents() {
  if (!sequence_ || !results_ || sequence_->numDepthFrames() == 0 || sequence_->groundTruth().empty()) return;
  hidden_cancelled_ = std::make_shared<std::atomic<bool>>(false);
  background_->start([this, sequence = sequence_, results = results_, cancelled = hidden_cancelled_] {
    std::vector<TrackingEvent> hidden;
    try {
      const GroundTruth& truth = sequence->groundTruth();
      auto depth = [&](int frame) { return *cancelled ? cv::Mat() : sequence->depth(frame); };
      hidden = handHiddenEvents(handHiddenInCam0(truth, sequence->rig().cam(0), depth), *results, truth);
      if (*cancelled) return;
    } catch (const std::exception&) {
      return;  // a broken depth map is reported when its frame is shown
    }
    if (hidden.empty()) return;
    QMetaObject::invokeMethod(
        this,
        [this, cancelled, hidden] {
          if (!*cancelled) events_->setEvents(mergedEvents(events_->events(), hidden));
        },
        Qt::QueuedConnection);
  });
}

void MainWindow::waitForBackgroundWork() {
  background_->waitForDone();
  QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
}

void MainWindow::setFrameIndex(int index) {
  if (!sequence_) return;
  // The navigator clamps and emits indexChanged, which shows the frame; setting the
  // current index again shows nothing new.
  navigator_->setIndex(index);
}

void MainWindow::showFrameNumber(int frame) {
  if (!sequence_) return;
  const auto& frames = sequence_->frames();
  auto it = std::lower_bound(frames.begin(), frames.end(), frame);
  if (it == frames.end()) --it;
  else if (it != frames.begin() && frame - *(it - 1) < *it - frame) --it;
  setFrameIndex(static_cast<int>(it - frames.begin()));
}

int MainWindow::frameIndex() const { return sequence_ ? navigator_->index() : -1; }

void MainWindow::showFrame(int index) {
  if (!sequence_ || index < 0 || index >= static_cast<int>(sequence_->numFrames())) return;
  const int frame = sequence_->frames()[index];
  events_->followFrame(frame);
  // The next frames the way the user goes are decoded meanwhile: after a step or a short
  // skip (playing, stepping, dragging the slider); after a far jump nothing is known of the
  // next one, and decoding guesses would only take a core from this frame.
  const int moved = last_index_ < 0 ? 0 : index - last_index_;
  last_index_ = index;
  if (moved != 0 && std::abs(moved) <= prefetcher_->ahead())
    prefetcher_->shown(sequence_, index, moved > 0 ? 1 : -1);
  else if (moved == 0)
    prefetcher_->shown(sequence_, index, 1);
  else
    prefetcher_->shown(nullptr, index, 0);  // drops what was asked for
  // While playing or dragging the slider, the 3D view is brought to the frame only as often
  // as it renders (depth_view_'s interval): decoding the depth map and building the cloud of
  // frames it would never draw would hold up the cameras and the timeline.
  const bool scrubbing = navigator_->isPlaying() || navigator_->slider()->isSliderDown();
  const bool show_3d = !scrubbing || depth_view_->msUntilRenderDue() == 0;
  // The frame's files decoded side by side into the cache (a jump finds none of them
  // there); a file that fails is read again below and reported.
  cv::parallel_for_(cv::Range(0, kNumCameras + (show_3d ? 1 : 0)), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) {
      try {
        if (k < kNumCameras)
          sequence_->image(k, frame);
        else
          sequence_->depth(frame);
      } catch (...) {
      }
    }
  });
  QStringList errors;
  for (int c = 0; c < kNumCameras; ++c) {
    try {
      camera_views_[c]->setImage(sequence_->image(c, frame), frame);
      CameraOverlay overlay = makeCameraOverlay(*sequence_, results_.get(), c, frame);
      if (flow_points_)
        if (const SceneFlowFrame* flow = sceneFlowAt(index))
          for (const ScenePoint& p : flow->points) {
            if (!p.moving) continue;
            const Camera& cam = sequence_->rig().cam(c);
            const Eigen::Vector3d w = p.world.cast<double>();
            if (cam.depth(w) <= 1.0) continue;
            overlay.flow.push_back({c == 0 ? Eigen::Vector2d(p.pixel.x, p.pixel.y) : cam.project(w),
                                    speedColour(p.velocity.norm())});
          }
      camera_views_[c]->setOverlay(overlay);
    } catch (const std::exception& e) {
      camera_views_[c]->setMessage(QString::fromStdString(e.what()), frame);
      errors << QString::fromStdString(e.what());
    }
  }
  if (show_3d) {
    pending_3d_index_ = -1;
    show3D(index, &errors);
  } else {
    pending_3d_index_ = index;
    if (!pending_3d_->isActive()) pending_3d_->start(depth_view_->msUntilRenderDue());
  }
  plot_->setCurrentFrame(frame);
  likelihood_plot_->setCurrentFrame(frame);
  labels_->advanceTo(frame);  // a key's segment follows playback
  lanes_->setCurrentFrame(frame);
  // A stale message would blame this frame for another one's broken file.
  if (errors.isEmpty())
    statusBar()->clearMessage();
  else
    statusBar()->showMessage(errors.join("; "));
  emit frameShown(index);
}

void MainWindow::show3D(int index, QStringList* errors) {
  const int frame = sequence_->frames()[index];
  // The cloud, the scene and the lines of this frame, rendered once.
  depth_view_->beginChanges();
  std::array<bool, kNumOverlayKinds> visible{};
  for (int k = 0; k < kNumOverlayKinds; ++k) visible[k] = overlay_actions_[k]->isChecked();
  SceneOverlay scene = makeSceneOverlay(*sequence_, results_.get(), frame, visible);
  for (auto& g : scene.ellipsoids)
    if (g.track_id == selected_track_) g.colour = Qt::white;  // the pick, as in the cameras
  depth_view_->setScene(scene);
  const SceneFlowFrame* flow = cloud_colours_ == CloudColours::kDepth ? nullptr : sceneFlowAt(index);
  if (flow) {
    std::vector<Eigen::Vector3f> points;
    std::vector<QColor> colours;
    for (const ScenePoint& p : flow->points) {
      points.push_back(p.world);
      colours.push_back(cloud_colours_ == CloudColours::kSpeed ? speedColour(p.velocity.norm())
                        : p.cluster >= 0                        ? trackColour(p.cluster)
                                                                : QColor(90, 90, 90));
    }
    depth_view_->setColouredPoints(points, colours,
                                   cloud_colours_ == CloudColours::kSpeed
                                       ? tr("stage 1's points by speed: blue at rest, red 1000 mm/s and more")
                                       : tr("stage 1's points by object (%1 objects), grey: in none").arg(flow->objects.size()),
                                   frame);
  } else {
    try {
      depth_view_->setDepth(sequence_->depth(frame), frame);
    } catch (const std::exception& e) {
      depth_view_->setMessage(QString::fromStdString(e.what()), frame);
      errors->append(QString::fromStdString(e.what()));
    }
  }
  updatePolylines(frame);
  depth_view_->endChanges();
}

bool MainWindow::runPipeline() {
  if (run_thread_ || retrain_thread_) return false;  // one run at a time
  if (!sequence_) {
    reportError(tr("Cannot run the pipeline"), tr("no sequence is open (File > Open)"));
    return false;
  }
  try {
    pipeline_options_.check();
  } catch (const std::exception& e) {
    reportError(tr("Cannot run the pipeline with these options"), QString::fromStdString(e.what()));
    return false;
  }
  // Stage 3 with the model when it was trained for this task (as `triact run` does with
  // the built-in one); without one, stages 1-2.
  std::shared_ptr<const RecognitionModel> model;
  QString note;
  if (!model_dir_.isEmpty()) {
    try {
      // The model being edited, with its unsaved references, else the folder's.
      auto loaded = model_doc_->isLoaded() && model_doc_->dir() == model_dir_
                        ? std::make_shared<const RecognitionModel>(model_doc_->model())
                        : std::make_shared<const RecognitionModel>(loadModel(QDir::cleanPath(model_dir_).toStdString()));
      if (modelFitsSequence(*loaded, *sequence_))
        model = loaded;
      else
        note = tr(" (no recognition: the model's task does not fit the sequence's)");
    } catch (const std::exception& e) {
      reportError(tr("Cannot read the recognition model %1").arg(QDir::toNativeSeparators(model_dir_)),
                  QString::fromStdString(e.what()));
      return false;
    }
  }
  const std::string out = resultsDir();
  // The hand's trace too (hand_trace.csv): its "palm behind" events tell where the hand was lost.
  PipelineOptions options = pipeline_options_;
  options.hand_trace = true;
  run_thread_ = new PipelineThread(sequence_, options, model, out, hand_selection_, this);
  run_thread_->setPartialInterval(partial_interval_ms_);
  // The results so far, shown as they come: the overlays and the error plot follow the run.
  connect(run_thread_, &PipelineThread::partialResults, this, [this](std::shared_ptr<const RunResults> so_far) {
    if (!runIsForOpenSequence()) return;
    results_ = so_far;
    showHandErrors();
    plot_->show();
    showFrame(navigator_->index());
    emit partialResultsShown(static_cast<int>(so_far->hand.size()));
  });
  connect(run_thread_, &PipelineThread::progressed, this, [this](int done, int total, const QString&) {
    run_progress_->setRange(0, total);
    run_progress_->setValue(done);
  });
  connect(run_thread_, &PipelineThread::succeeded, this, [this](int frames, double seconds) {
    QString status = tr("Run finished: %1 frames in %2 s").arg(frames).arg(seconds, 0, 'f', 1);
    // The window may have opened another sequence meanwhile: only its own results are shown.
    if (runIsForOpenSequence()) {
      const QString results_error = loadResults();
      labelsChanged();  // the agreement with the new run
      showFrame(navigator_->index());
      if (!results_error.isEmpty()) status = results_error;
    }
    endRun(status);
    emit runFinished("finished");
  });
  connect(run_thread_, &PipelineThread::cancelled, this, [this] {
    restoreResults();
    endRun(tr("Run cancelled"));
    emit runFinished("cancelled");
  });
  connect(run_thread_, &PipelineThread::failed, this, [this](const QString& message) {
    restoreResults();
    endRun(QString());
    reportError(tr("The run failed"), message);
    emit runFinished("failed");
  });
  showProgressWidgets();
  statusBar()->showMessage(tr("Running the pipeline on %1").arg(QString::fromStdString(sequence_->path())) + note);
  run_thread_->start();
  return true;
}

void MainWindow::setPipelineOptions(const PipelineOptions& options) {
  pipeline_options_ = options;
  options_panel_->setOptions(options);
}

void MainWindow::cancelRun() {
  if (run_thread_) run_thread_->stop();
  if (retrain_thread_) retrain_thread_->stop();
}

void MainWindow::showProgressWidgets() {
  run_->setEnabled(false);
  cancel_run_->setEnabled(true);
  run_progress_->setRange(0, 0);  // busy until the first report
  statusBar()->addPermanentWidget(run_progress_);
  statusBar()->addPermanentWidget(cancel_button_);
  run_progress_->show();
  cancel_button_->show();
}

void MainWindow::hideProgressWidgets() {
  statusBar()->removeWidget(run_progress_);  // hides them
  statusBar()->removeWidget(cancel_button_);
  cancel_run_->setEnabled(false);
  run_->setEnabled(true);
}

void MainWindow::restoreResults() {
  // What a run showed as it went is not on disk: back to what is.
  if (!runIsForOpenSequence()) return;
  loadResults();
  labelsChanged();
  showFrame(navigator_->index());
}

std::string MainWindow::resultsDir() const {
  return (std::filesystem::path(sequence_->path()) / kResultsFolder).string();
}

bool MainWindow::runIsForOpenSequence() const {
  return run_thread_ && sequence_ && resultsDir() == run_thread_->outDir();
}

void MainWindow::showHandErrors() {
  // The hand's error, where the frame has a ground-truth wrist.
  std::vector<HandErrorPlot::Point> errors;
  for (const HandRecord& h : results_->hand) {
    auto gt = sequence_->groundTruth().find(h.frame);
    if (gt != sequence_->groundTruth().end() && gt->second.hasWrist())
      errors.push_back({h.frame, (h.wrist - gt->second.wrist).norm()});
  }
  plot_->setFrameRange(sequence_->frames().front(), sequence_->frames().back());
  plot_->setErrors(errors);
}

void MainWindow::setCloudColours(CloudColours colours) {
  cloud_colours_ = colours;
  if (sequence_) showFrame(navigator_->index());
}

void MainWindow::setFlowPointsShown(bool shown) {
  flow_points_ = shown;
  if (flow_points_action_->isChecked() != shown) flow_points_action_->setChecked(shown);
  if (sequence_) showFrame(navigator_->index());
}

const SceneFlowFrame* MainWindow::sceneFlowAt(int index) {
  if (!sequence_ || index < 0 || index >= static_cast<int>(sequence_->numFrames())) return nullptr;
  const int frame = sequence_->frames()[index];
  if (flow_ && flow_frame_ == frame) return flow_.get();
  try {
    // The frame before gives the velocities; stage 1 as a run does it, with the run's options.
    SceneFlow flow(sequence_->rig(), pipeline_options_.sceneflow);
    if (index > 0) flow.process(sequence_->frames()[index - 1], sequence_->timeMs(sequence_->frames()[index - 1]),
                                sequence_->images(sequence_->frames()[index - 1]));
    flow_ = std::make_unique<SceneFlowFrame>(flow.process(frame, sequence_->timeMs(frame), sequence_->images(frame)));
    flow_frame_ = frame;
  } catch (const std::exception& e) {
    flow_.reset();
    flow_frame_ = -1;
    statusBar()->showMessage(tr("Stage 1 of frame %1: %2").arg(frame).arg(QString::fromStdString(e.what())));
    return nullptr;
  }
  return flow_.get();
}

void MainWindow::setEnlargedCamera(int camera) {
  enlarged_camera_ = camera >= 0 && camera < kNumCameras ? camera : -1;
  for (int c = 0; c < kNumCameras; ++c) camera_views_[c]->setVisible(enlarged_camera_ < 0 || c == enlarged_camera_);
}

void MainWindow::selectTrack(int track_id) {
  selected_track_ = track_id;
  for (CameraView* v : camera_views_) v->setSelectedTrack(track_id);
  const int index = navigator_->index();
  if (sequence_ && index >= 0 && index < static_cast<int>(sequence_->numFrames())) {
    QStringList errors;
    show3D(index, &errors);
  }
  if (track_id >= 0) statusBar()->showMessage(tr("Track %1 selected").arg(track_id), 5000);
}

bool MainWindow::useSelectedTrackAsHand() {
  if (!sequence_ || !results_ || selected_track_ < 0 || isRunning() || isRetraining()) {
    reportError(tr("Cannot mark the hand"), tr("click the hand's outline in a camera view first (with a run's results shown)"));
    return false;
  }
  for (const TrackRecord& r : results_->tracks)
    if (r.track_id == selected_track_) {
      hand_selection_.mode = HandSelection::Mode::kPoint;
      hand_selection_.point = r.ellipsoid.center;
      statusBar()->showMessage(tr("The hand is track %1 from frame %2: running again").arg(selected_track_).arg(r.frame));
      return runPipeline();
    }
  return false;
}

bool MainWindow::ensureModel() {
  if (model_doc_->isLoaded()) return true;
  if (model_dir_.isEmpty()) {
    reportError(tr("No recognition model"), tr("open a project (File > Open project) or start with a model folder"));
    return false;
  }
  try {
    model_doc_->load(model_dir_);
  } catch (const std::exception& e) {
    reportError(tr("Cannot read the recognition model %1").arg(QDir::toNativeSeparators(model_dir_)),
                QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool MainWindow::recordReference() {
  if (!sequence_ || !results_) {
    reportError(tr("Cannot record a reference"), tr("the open sequence has no run's tracks (Run > Run pipeline)"));
    return false;
  }
  if (!ensureModel()) return false;
  const int frame = sequence_->frames()[navigator_->index()];
  int segment = lanes_->selectedSegment();
  if (segment < 0) segment = segmentAt(labels_->segments(), frame);
  int track = selected_track_;
  if (track < 0 && results_->handAt(frame)) track = results_->handAt(frame)->track_id;
  if (segment < 0 || track < 0) {
    reportError(tr("Cannot record a reference"),
                segment < 0 ? tr("select a labelled segment (click it in the labels lane)")
                            : tr("select a track (click its outline in a camera view)"));
    return false;
  }
  try {
    model_doc_->addReference(triact::recordReference(model_doc_->model(), sequence_->name(), *results_, track,
                                                     labels_->segments(), static_cast<size_t>(segment)));
  } catch (const std::exception& e) {
    reportError(tr("Cannot record a reference"), QString::fromStdString(e.what()));
    return false;
  }
  const int index = static_cast<int>(model_doc_->model().references.size()) - 1;
  references_->selectReference(index);
  statusBar()->showMessage(tr("Recorded track %1 over frames %2-%3 as a reference of %4 (unsaved)")
                               .arg(track)
                               .arg(labels_->segments()[segment].begin_frame)
                               .arg(labels_->segments()[segment].end_frame)
                               .arg(model_doc_->stateName(index)),
                           8000);
  return true;
}

bool MainWindow::saveModel() {
  if (!model_doc_->isLoaded()) return false;
  try {
    model_doc_->save();
  } catch (const std::exception& e) {
    reportError(tr("Cannot save the model"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Saved the model in %1").arg(QDir::toNativeSeparators(model_doc_->dir())), 5000);
  return true;
}

void MainWindow::previewReference(int index) {
  previewed_reference_ = index;
  if (index >= 0 && sequence_) {
    const auto& r = model_doc_->model().references[index];
    if (r.sequence == sequence_->name()) showFrameNumber(r.begin_frame);
  }
  if (sequence_) updatePolylines(sequence_->frames()[navigator_->index()]);
}

void MainWindow::updatePolylines(int frame) {
  std::vector<DepthCloudView::Polyline> lines;
  // The hand's trail over the last 3 s.
  if (results_) {
    DepthCloudView::Polyline trail{{}, handColour()};
    const double now = sequence_->timeMs(frame);
    for (const HandRecord& h : results_->hand) {
      if (h.frame > frame) break;
      if (now - sequence_->timeMs(h.frame) <= 3000.0) trail.points.push_back(h.wrist);
    }
    lines.push_back(std::move(trail));
  }
  // The previewed reference in white, the others of its state in the state's colour.
  if (previewed_reference_ >= 0 && model_doc_->isLoaded()) {
    const auto& model = model_doc_->model();
    const auto& chosen = model.references[previewed_reference_];
    const auto palette = ActionPalette(model.classNames());
    const QColor colour = palette.colour(model.classNames()[model.states[chosen.state].class_index]);
    for (size_t i = 0; i < model.references.size(); ++i)
      if (model.references[i].state == chosen.state && static_cast<int>(i) != previewed_reference_)
        lines.push_back({model.references[i].points, colour});
    lines.push_back({chosen.points, QColor(Qt::white)});
  }
  depth_view_->setPolylines(lines);
}

bool MainWindow::openProject(const QString& path) {
  Project project;
  try {
    project = readProject(QDir::cleanPath(path).toStdString());
  } catch (const std::exception& e) {
    reportError(tr("Cannot open project %1").arg(QDir::toNativeSeparators(path)), QString::fromStdString(e.what()));
    return false;
  }
  setProject(project);
  statusBar()->showMessage(tr("Project %1: %2 sequences, model %3")
                               .arg(QDir::toNativeSeparators(path))
                               .arg(project.sequences.size())
                               .arg(QString::fromStdString(project.model)),
                           8000);
  return true;
}

void MainWindow::setProject(const Project& project) {
  project_ = project;
  has_project_ = true;
  model_dir_ = QString::fromStdString(project.model);
  model_doc_->close();
  // A project's model folder may not exist yet: the first retrain writes it.
  if (std::filesystem::exists(std::filesystem::path(project.model) / "model.json")) ensureModel();
}

bool MainWindow::saveProject(const QString& path) {
  Project project = project_;
  if (!has_project_) {
    // A new project: the open sequence, and the model in use or one beside the project file.
    if (sequence_) project.sequences = {sequence_->path()};
    project.model = (std::filesystem::path(QDir::cleanPath(path).toStdString()).parent_path() / "model").string();
  }
  try {
    writeProject(QDir::cleanPath(path).toStdString(), project);
  } catch (const std::exception& e) {
    reportError(tr("Cannot save project %1").arg(QDir::toNativeSeparators(path)), QString::fromStdString(e.what()));
    return false;
  }
  if (!has_project_) setProject(project);
  return true;
}

bool MainWindow::retrain() {
  if (isRunning() || isRetraining()) return false;
  if (!has_project_ || project_.sequences.empty()) {
    reportError(tr("Cannot retrain"), tr("open a project first (File > Open project), or save one (File > Save project as)"));
    return false;
  }
  if (!sequence_ || !results_) {
    reportError(tr("Cannot retrain"), tr("the open sequence has no run's tracks to recognise (Run > Run pipeline)"));
    return false;
  }
  if (!confirmLabelsSaved()) return false;  // training reads labels.csv
  RecognitionModel keep;
  if (model_doc_->isLoaded()) keep = model_doc_->model();
  const std::string out = resultsDir();
  retrain_thread_ = new RetrainThread(project_, keep, sequence_, out, pipeline_options_, this);
  connect(retrain_thread_, &RetrainThread::progressed, this, [this](int done, int total, const QString& what) {
    run_progress_->setRange(0, total);
    run_progress_->setValue(done);
    statusBar()->showMessage(what);
  });
  const auto end = [this](const QString& outcome, const QString& status) {
    retrain_thread_->wait();
    retrain_thread_->deleteLater();
    retrain_thread_ = nullptr;
    hideProgressWidgets();
    if (!status.isEmpty()) statusBar()->showMessage(status);
    emit retrainFinished(outcome);
  };
  connect(retrain_thread_, &RetrainThread::succeeded, this, [this, end] {
    const bool had_score = agreement_->hasScore();
    const RecognitionScore before = agreement_->score();
    model_doc_->setModel(retrain_thread_->model(), QString::fromStdString(project_.model));
    const QString results_error = loadResults();
    labelsChanged();
    if (had_score) agreement_->setPrevious(before);
    showFrame(navigator_->index());
    retrain_notes_.clear();
    for (const auto& note : retrain_thread_->notes()) retrain_notes_ << QString::fromStdString(note);
    QString status = results_error.isEmpty()
                         ? tr("Retrained from %1 sequences and recognised again").arg(project_.sequences.size())
                         : results_error;
    if (!retrain_notes_.isEmpty())
      status += tr(" (%n note(s): %1)", "", retrain_notes_.size()).arg(retrain_notes_.front());
    end("finished", status);
    if (!retrain_notes_.isEmpty() && error_dialogs_)
      QMessageBox::information(this, tr("Retrained"), tr("Training noted:") + "\n\n" + retrain_notes_.join("\n\n"));
  });
  connect(retrain_thread_, &RetrainThread::cancelled, this, [end] { end("cancelled", tr("Retrain cancelled")); });
  connect(retrain_thread_, &RetrainThread::failed, this, [this, end](const QString& message) {
    end("failed", QString());
    reportError(tr("Retraining failed"), message);
  });
  showProgressWidgets();
  statusBar()->showMessage(tr("Retraining from %1 sequences").arg(project_.sequences.size()));
  retrain_thread_->start();
  return true;
}

void MainWindow::endRun(const QString& status) {
  // The worker has sent its last signal and is returning from run().
  run_thread_->wait();
  run_thread_->deleteLater();
  run_thread_ = nullptr;
  hideProgressWidgets();
  if (!status.isEmpty()) statusBar()->showMessage(status);
}

QString MainWindow::askSavePath(const QString& title, const QString& filter) {
  return QFileDialog::getSaveFileName(this, title, QString(), filter);
}

QImage MainWindow::picture() {
  QImage image = grab().toImage();
  if (depth_view_->isVisible()) {
    QPainter painter(&image);
    const QImage view = depth_view_->picture();
    painter.drawImage(QRect(depth_view_->mapTo(this, QPoint(0, 0)), depth_view_->size()), view);
  }
  return image;
}

bool MainWindow::exportScreenshot(QWidget* widget, const QString& path) {
  QImage image;
  if (widget == depth_view_)
    image = depth_view_->picture();
  else if (widget == this)
    image = picture();
  else
    image = widget->grab().toImage();
  if (!image.save(path, "PNG")) {
    reportError(tr("Cannot export"), tr("%1 cannot be written").arg(QDir::toNativeSeparators(path)));
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1").arg(QDir::toNativeSeparators(path)), 5000);
  return true;
}

bool MainWindow::exportPointCloud(const QString& path) {
  const DepthCloud& cloud = depth_view_->cloud();
  if (!sequence_ || cloud.empty()) {
    reportError(tr("Cannot export the point cloud"), tr("the frame shown has no depth map"));
    return false;
  }
  PlyCloud ply;
  ply.positions = cloud.points;
  const double lo = depth_view_->colorMinDepth(), hi = std::max(depth_view_->colorMaxDepth(), lo + 1.0);
  for (float d : cloud.depths) {
    // The 3D view's colours: near red, far blue.
    const QColor c = QColor::fromHsvF(std::clamp((d - lo) / (hi - lo), 0.0, 1.0) * 0.667, 1.0, 1.0);
    ply.colours.push_back({static_cast<uint8_t>(c.red()), static_cast<uint8_t>(c.green()), static_cast<uint8_t>(c.blue())});
  }
  try {
    writePly(QDir::cleanPath(path).toStdString(), ply);
  } catch (const std::exception& e) {
    reportError(tr("Cannot export the point cloud"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1 points to %2").arg(ply.positions.size()).arg(QDir::toNativeSeparators(path)), 5000);
  return true;
}

bool MainWindow::exportVideo(const QString& path, int camera, int first_frame, int last_frame) {
  if (!sequence_ || camera < 0 || camera >= kNumCameras) return false;
  const auto& frames = sequence_->frames();
  const int from = navigator_->nearestIndex(std::min(first_frame, last_frame));
  const int to = navigator_->nearestIndex(std::max(first_frame, last_frame));
  const int shown = navigator_->index();
  const double span_ms = sequence_->timeMs(frames[to]) - sequence_->timeMs(frames[from]);
  const double fps = to > from && span_ms > 0 ? 1000.0 * (to - from) / span_ms : 14.0;
  // Each frame as the view shows it; the first one fixes the video's size (MJPG wants it
  // even), and a view resized meanwhile is scaled to it.
  const auto grabFrame = [&](int index) {
    setFrameIndex(index);
    const QImage image = camera_views_[camera]->grab().toImage().convertToFormat(QImage::Format_RGB888);
    const cv::Mat rgb(image.height(), image.width(), CV_8UC3, const_cast<uchar*>(image.constBits()),
                      static_cast<size_t>(image.bytesPerLine()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    return bgr;
  };
  cv::Mat first = grabFrame(from);
  const cv::Size frame_size(std::max(2, first.cols & ~1), std::max(2, first.rows & ~1));
  cv::VideoWriter writer;
  if (!writer.open(QDir::cleanPath(path).toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, frame_size)) {
    setFrameIndex(shown);
    reportError(tr("Cannot export the video"), tr("%1 cannot be written").arg(QDir::toNativeSeparators(path)));
    return false;
  }
  showProgressWidgets();
  cancel_run_->setEnabled(false);  // the export runs in the GUI thread, to its end
  run_progress_->setRange(0, to - from + 1);
  for (int i = from; i <= to; ++i) {
    cv::Mat bgr = i == from ? first : grabFrame(i);
    if (bgr.size() != frame_size) cv::resize(bgr, bgr, frame_size, 0, 0, cv::INTER_AREA);
    writer.write(bgr);
    run_progress_->setValue(i - from + 1);
    QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  }
  writer.release();
  hideProgressWidgets();
  setFrameIndex(shown);
  statusBar()->showMessage(tr("Wrote %1 frames of cam%2 to %3").arg(to - from + 1).arg(camera).arg(QDir::toNativeSeparators(path)),
                           8000);
  return true;
}

void MainWindow::exportVideoWithDialog() {
  if (!sequence_) return;
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Export video"));
  auto* form = new QFormLayout(&dialog);
  auto* camera = new QComboBox;
  for (int c = 0; c < kNumCameras; ++c) camera->addItem(QString("cam%1").arg(c));
  auto* first = new QSpinBox;
  auto* last = new QSpinBox;
  for (QSpinBox* box : {first, last}) box->setRange(sequence_->frames().front(), sequence_->frames().back());
  first->setValue(sequence_->frames().front());
  last->setValue(sequence_->frames().back());
  // A selected labelled segment is the likely range.
  if (const int s = lanes_->selectedSegment(); s >= 0) {
    first->setValue(labels_->segments()[s].begin_frame);
    last->setValue(labels_->segments()[s].end_frame);
  }
  form->addRow(tr("Camera"), camera);
  form->addRow(tr("First frame"), first);
  form->addRow(tr("Last frame"), last);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  const QString path = askSavePath(tr("Export video"), tr("AVI (*.avi)"));
  if (!path.isEmpty()) exportVideo(path, camera->currentIndex(), first->value(), last->value());
}

void MainWindow::reportError(const QString& title, const QString& message) {
  statusBar()->showMessage(title + ": " + message);
  emit errorReported(title, message);
  if (error_dialogs_) QMessageBox::critical(this, title, title + "\n\n" + message);
}

void MainWindow::applyUprightCameras() {
  const bool on = upright_action_ && upright_action_->isChecked() && sequence_;
  if (on && !sequence_up_) {
    // rig.yaml's up, or estimated from the first frame's static scene (as triact run does).
    try {
      sequence_up_ = sceneUp(*sequence_).up;
    } catch (const std::exception& e) {
      sequence_up_ = -sequence_->rig().cam(0).R.row(1).transpose();
      statusBar()->showMessage(tr("Upright cameras: %1").arg(QString::fromStdString(e.what())), 5000);
    }
  }
  for (int c = 0; c < kNumCameras; ++c) {
    const int turns = on ? static_cast<int>(std::lround(uprightRoll(sequence_->rig().cam(c), *sequence_up_) / (M_PI / 2.0)))
                         : 0;
    camera_views_[c]->setQuarterTurns(turns);
  }
}

}  // namespace triact
