#pragma once

#include <Eigen/Core>
#include <optional>
// The main window of triact-gui: the three camera images of the current frame side by
// side, cam0's depth as a point cloud below them, and a frame navigator. Under the
// navigator the label lanes (LabelLanes: the labels being edited, the run's segments) and,
// when the sequence has a run's results (SEQ/triact/), the hand's error plot on the same x
// axis, with the run's events and the agreement of the run with the labels as tabs beside
// them; the camera images show the results as overlays. Opening a broken sequence, results
// file or image is reported, never fatal. Run > Run pipeline runs the pipeline over the open
// sequence in a worker thread (PipelineThread), with its progress in the status bar, and
// shows the results it writes into SEQ/triact/. Events: a click shows an event's frame,
// N / P step to the next or previous one. The Labels menu edits the labels (LabelDocument);
// the References dock edits the model's reference trajectories (ModelDocument) and retrains.

#include <QMainWindow>
#include <QMessageBox>
#include <QString>
#include <QStringList>
#include <array>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/rig.h"
#include "core/io/labels.h"
#include "core/pipeline/project.h"
#include "core/pipeline/run_controller.h"
#include "core/sceneflow/scene_flow.h"
#include "ui/camera_overlay.h"

class QAction;
class QMenu;
class QProgressBar;
class QThreadPool;
class QTimer;
class QToolButton;

namespace triact {

class AgreementView;
class CameraView;
class DepthCloudView;
class LabelDocument;
class LabelLanes;
class LikelihoodPlot;
class ModelDocument;
class OptionsPanel;
class ReferencesPanel;
class RetrainThread;
class EventList;
class FramePrefetcher;
class FrameNavigator;
class HandErrorPlot;
class PipelineThread;
class Sequence;
struct RunResults;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // What the window asks the user (unsaved labels, a recovery file): a title, a question
  // and the buttons offered; returns the button chosen. By default a QMessageBox; tests
  // answer themselves.
  using QuestionHandler = std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                                                    QMessageBox::StandardButtons buttons)>;
  void setQuestionHandler(QuestionHandler handler) { ask_ = std::move(handler); }

  // Opens the sequence in folder `path` and shows its first frame. When it cannot be
  // opened, reports why (errorReported; a message box too when error dialogs are on),
  // keeps what was open and returns false. Unsaved label edits of the open sequence are
  // saved or discarded first as the user chooses (Cancel keeps it open, returns false); a
  // recovery file of the new sequence's labels is offered back. A run's results in `path`/triact are shown
  // with it; broken ones are reported and left out, the sequence still opens.
  bool openSequence(const QString& path);
  // Shows frame index `index` (clamped) of the open sequence; the navigator follows.
  void setFrameIndex(int index);
  // Shows the frame with number `frame`, or the nearest one that exists.
  void showFrameNumber(int frame);
  int frameIndex() const;  // -1 when nothing is open
  std::shared_ptr<const Sequence> sequence() const { return sequence_; }
  // The run's results of the open sequence; null when it has none (or broken ones).
  std::shared_ptr<const RunResults> results() const { return results_; }

  // Runs the pipeline over the open sequence in a worker thread and returns at once; the
  // results go to SEQ/triact/ and are shown when it is done (runFinished). Stage 3 runs
  // with the model in modelDir() when it was trained for the sequence's task. Returns false
  // (and reports why) when nothing is open, a run is going or the model cannot be read.
  bool runPipeline();
  // How often a run sends its results so far to be shown (ms; 0: every frame).
  void setPartialResultsInterval(int ms) { partial_interval_ms_ = ms; }
  // Asks a run that is going to stop; it writes nothing ("Run cancelled").
  void cancelRun();
  bool isRunning() const { return run_thread_ != nullptr; }
  // Stage 1 of the frame shown, computed on demand: View > Moving points (F) draws its
  // moving points over the cameras, and View > 3D colours (Alt+1..3) shows the 3D view's
  // cloud by depth (the depth map) or stage 1's points by speed or by cluster.
  enum class CloudColours { kDepth, kSpeed, kCluster };
  void setCloudColours(CloudColours colours);
  CloudColours cloudColours() const { return cloud_colours_; }
  void setFlowPointsShown(bool shown);
  // View > Upright cameras: each camera view turned so that the sequence's up is at its top.
  void applyUprightCameras();
  // Stage 1's result for frame index `index` (with the frame before it for velocities);
  // nullptr when it cannot be computed (the error is reported).
  const SceneFlowFrame* sceneFlowAt(int index);

  // Shows camera `camera` alone, enlarged (-1: all three side by side). View > Enlarge,
  // Ctrl+1..3 and Ctrl+0, or a double click on a camera view.
  void setEnlargedCamera(int camera);
  int enlargedCamera() const { return enlarged_camera_; }

  // The sequence folders opened last, most recent first (QSettings; at most 8); File > Open
  // recent lists them.
  QStringList recentSequences() const;
  QMenu* recentMenu() const { return recent_menu_; }

  // The options of runs started from the window (default: the pipeline's defaults).
  void setPipelineOptions(const PipelineOptions& options);
  const PipelineOptions& pipelineOptions() const { return pipeline_options_; }
  // The recognition model stage 3 may use ("" : none, stages 1-2 only).
  void setModelDir(const QString& dir) { model_dir_ = dir; }
  QString modelDir() const { return model_dir_; }

  // The labels of the open sequence (Labels menu). Each returns false and reports why when
  // it could not be done; none of them changes the labels then.
  // Writes SEQ/labels.csv (the previous one kept as labels.csv.bak).
  bool saveLabels();
  // Replaces the labels by those of an ELAN file (its tier "labels", else its first) or a
  // labels CSV, as one undoable edit.
  bool importLabels(const QString& path);
  // Writes the labels to an ELAN file (tiers: labels, run, and the comparison when one is
  // shown) or, for any other name, a labels CSV.
  bool exportLabels(const QString& path);
  // Shows a second labels file (CSV or ELAN's first tier) read-only under the others.
  bool loadComparison(const QString& path);
  // Takes the run's recognised segments as the labels (pre-labelling), one undoable edit.
  bool takeRecognisedSegments();
  // The key of the class `action` in the Labels menu ("" when it has none).
  static QString labelKey(int class_index);

  // The working hand and the reference trajectories.
  // The track a user picked by clicking its outline in a camera view (-1: none).
  int selectedTrack() const { return selected_track_; }
  void selectTrack(int track_id);
  // Runs the pipeline again with the hand at the selected track: its centre in the first
  // frame it has (the tracker seeds the hand in the first frame). False without a
  // selection or while a run is going.
  bool useSelectedTrackAsHand();
  // Records the selected track (else the hand's track) over the selected labelled segment
  // (else the one under the current frame) as a reference of that segment's state into
  // the open model, as one undoable edit.
  bool recordReference();
  // Saves the open model's folder.
  bool saveModel();
  // A project: the labelled sequences to retrain from and the model folder. Opening one
  // opens its model (when the folder holds one).
  bool openProject(const QString& path);
  bool saveProject(const QString& path);
  void setProject(const Project& project);
  const Project& project() const { return project_; }
  bool hasProject() const { return has_project_; }
  // Retrains from the project's sequences (the open sequence's unsaved labels are saved or
  // not, as the user chooses), keeping the recorded references, writes the model, runs
  // stage 3 again on the open sequence and shows the new scores beside the old ones.
  // Returns at once (retrainFinished); false when it cannot start.
  bool retrain();
  bool isRetraining() const { return retrain_thread_ != nullptr; }
  // What the last retrain's training noted (frames left out where a sequence's hand was lost,
  // tracks made with other options); shown in a dialog, and the first in the status bar.
  const QStringList& retrainNotes() const { return retrain_notes_; }
  ModelDocument* modelDocument() const { return model_doc_; }
  ReferencesPanel* referencesPanel() const { return references_; }
  OptionsPanel* optionsPanel() const { return options_panel_; }
  // Loads the model of modelDir() when none is open; false (and why) when it cannot.
  bool ensureModel();

  // Export (File > Export); each returns false and reports why when it cannot write.
  // What the window shows, the 3D view's native OpenGL window included (QWidget::grab
  // alone leaves it out).
  QImage picture();
  // A picture of `widget` (a view, or the whole window) as PNG.
  bool exportScreenshot(QWidget* widget, const QString& path);
  // The current frame's point cloud (cam0's depth, world mm, coloured as shown) as PLY.
  bool exportPointCloud(const QString& path);
  // A video (MJPG AVI at the sequence's frame rate) of camera `camera`'s view with its
  // overlays over the frames numbered first..last; the frame shown before comes back.
  bool exportVideo(const QString& path, int camera, int first_frame, int last_frame);

  // The window's size, position and docks as they were left (QSettings), and kept again
  // when it closes; triact-gui turns this on, tests leave it off.
  void restoreLayout();
  // Shows or hides the References panel (View > References).
  void setReferencesVisible(bool visible);

  // Message boxes are modal and would block a test; tests turn them off and watch
  // errorReported (and retrainNotes) instead. On by default.
  void setErrorDialogsEnabled(bool enabled) { error_dialogs_ = enabled; }

  CameraView* cameraView(int camera) const { return camera_views_.at(camera); }
  DepthCloudView* depthCloudView() const { return depth_view_; }
  FrameNavigator* frameNavigator() const { return navigator_; }
  HandErrorPlot* handErrorPlot() const { return plot_; }
  LikelihoodPlot* likelihoodPlot() const { return likelihood_plot_; }
  EventList* eventList() const { return events_; }
  // Waits until the background work on the results shown is done and its events are in the
  // list (for tests; the window does not need it).
  void waitForBackgroundWork();
  FramePrefetcher* prefetcher() const { return prefetcher_; }
  LabelDocument* labelDocument() const { return labels_; }
  LabelLanes* labelLanes() const { return lanes_; }
  AgreementView* agreementView() const { return agreement_; }
  // The Labels menu's action that labels with class `action` (nullptr when it has none).
  QAction* labelAction(const std::string& action) const;
  QAction* undoAction() const { return undo_; }
  QAction* redoAction() const { return redo_; }
  // The View menu's checkable action that shows or hides one kind of overlay.
  QAction* overlayAction(OverlayKind kind) const { return overlay_actions_.at(static_cast<int>(kind)); }
  QAction* nextFrameAction() const { return next_frame_; }
  QAction* uprightAction() const { return upright_action_; }
  QAction* previousFrameAction() const { return previous_frame_; }
  QAction* nextEventAction() const { return next_event_; }
  QAction* previousEventAction() const { return previous_event_; }
  QAction* runAction() const { return run_; }
  QAction* cancelRunAction() const { return cancel_run_; }
  QProgressBar* runProgressBar() const { return run_progress_; }
  QToolButton* cancelRunButton() const { return cancel_button_; }
  // Every menu action with a shortcut: (menu > action, shortcut), in menu order; what
  // Help > Shortcuts lists.
  std::vector<std::pair<QString, QString>> shortcutList() const;

 signals:
  // A sequence or its results could not be read (title: what failed; message: the file
  // and the problem).
  void errorReported(const QString& title, const QString& message);
  // Frame index `index` is now shown in every view.
  void frameShown(int index);
  // A running pipeline's results so far are shown (the overlays and the error plot).
  void partialResultsShown(int frames);
  // A run started by runPipeline ended: `outcome` is "finished", "cancelled" or "failed".
  void runFinished(const QString& outcome);
  // A retrain started by retrain() ended: "finished", "cancelled" or "failed".
  void retrainFinished(const QString& outcome);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private slots:
  void openWithDialog();
  void showFrame(int index);

 private:
  void createMenus();
  void createLabelsMenu(QMenu* labels);
  void rememberRecent(const QString& path);
  void updateRecentMenu();
  // The Labels menu's key per class, for the open sequence's task.
  void setLabelClasses(const std::vector<std::string>& classes);
  void labelsChanged();
  // Unsaved label edits: asks whether to save them; false when the user cancels.
  bool confirmLabelsSaved();
  QMessageBox::StandardButton ask(const QString& title, const QString& text, QMessageBox::StandardButtons buttons);
  std::vector<Segment> readLabelsFile(const QString& path, QString* tier_note) const;
  void previewReference(int index);
  // The 3D view's lines: the hand's trail up to the frame shown and the references previewed.
  void updatePolylines(int frame);
  // The progress bar and Cancel in the status bar while a run or a retrain goes.
  void showProgressWidgets();
  // The 3D view brought to frame index `index` (cloud, scene, lines); what fails goes to
  // `errors`.
  void show3D(int index, QStringList* errors);
  // Where the open sequence's run results lie (SEQ/triact).
  std::string resultsDir() const;
  // Whether the run going writes the open sequence's results (the window may have opened
  // another sequence since it started).
  bool runIsForOpenSequence() const;
  // The hand's error against the ground truth, into the plot (from results_).
  void showHandErrors();
  // After a cancelled or failed run: the results on disk again, not the partial ones.
  void restoreResults();
  void hideProgressWidgets();
  // Reads `sequence_`'s results, if any; returns what went wrong ("" when nothing did).
  QString loadResults();
  // Starts the background task for the hand-hidden events of results_ (see background_).
  void addHiddenHandEvents();
  void setOverlayVisible(OverlayKind kind, bool visible);
  // Shows the frame of the event after (+1) or before (-1) the frame shown.
  void stepEvent(int direction);
  void showShortcuts();
  void exportVideoWithDialog();
  // A file name from a save dialog with `filter`; "" when cancelled.
  QString askSavePath(const QString& title, const QString& filter);
  void reportError(const QString& title, const QString& message);
  // Ends the run in the GUI thread: the worker is released and the controls are reset.
  // `status`: what the status bar says then ("": left as it is).
  void endRun(const QString& status);

  std::shared_ptr<const Sequence> sequence_;
  std::shared_ptr<const RunResults> results_;
  bool error_dialogs_ = true;
  QStringList retrain_notes_;
  std::array<CameraView*, kNumCameras> camera_views_{};
  DepthCloudView* depth_view_ = nullptr;
  FrameNavigator* navigator_ = nullptr;
  HandErrorPlot* plot_ = nullptr;
  LikelihoodPlot* likelihood_plot_ = nullptr;
  EventList* events_ = nullptr;
  // [ours] Where cam0 did not see the true hand (depth maps and ground truth): worked out
  // after the results are shown, in the background, and added to the events. Set, the flag
  // tells the task that its results have gone (others loaded, the window closing): it skips
  // the depth maps left, and its events are dropped.
  QThreadPool* background_ = nullptr;
  std::shared_ptr<std::atomic<bool>> hidden_cancelled_;
  QWidget* results_row_ = nullptr;  // the events and agreement tabs, shown with results (and the plot)
  std::array<QAction*, kNumOverlayKinds> overlay_actions_{};
  QAction* next_frame_ = nullptr;
  QAction* previous_frame_ = nullptr;
  QAction* next_event_ = nullptr;
  QAction* previous_event_ = nullptr;
  QAction* run_ = nullptr;
  QAction* cancel_run_ = nullptr;
  QProgressBar* run_progress_ = nullptr;
  QToolButton* cancel_button_ = nullptr;
  PipelineThread* run_thread_ = nullptr;  // while a run is going
  PipelineOptions pipeline_options_;
  QString model_dir_;

  LabelDocument* labels_ = nullptr;
  LabelLanes* lanes_ = nullptr;
  AgreementView* agreement_ = nullptr;
  QWidget* labels_row_ = nullptr;  // under the navigator: lanes, plot and tabs, shown with a sequence
  QMenu* labels_menu_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QAction* label_keys_end_ = nullptr;  // the class actions are inserted before this one
  std::map<std::string, QAction*> label_actions_;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  std::vector<double> frame_times_;  // of sequence_->frames(), ms
  std::map<int, double> times_;      // frame -> time, ms (what the scoring takes)
  QuestionHandler ask_;

  HandSelection hand_selection_;
  int selected_track_ = -1;
  ModelDocument* model_doc_ = nullptr;
  ReferencesPanel* references_ = nullptr;
  OptionsPanel* options_panel_ = nullptr;
  RetrainThread* retrain_thread_ = nullptr;
  Project project_;
  bool has_project_ = false;
  int previewed_reference_ = -1;
  FramePrefetcher* prefetcher_ = nullptr;
  int last_index_ = -1;
  int enlarged_camera_ = -1;
  int partial_interval_ms_ = 500;
  QTimer* pending_3d_ = nullptr;  // brings the 3D view to pending_3d_index_ when it renders next
  int pending_3d_index_ = -1;
  CloudColours cloud_colours_ = CloudColours::kDepth;
  bool flow_points_ = false;
  QAction* flow_points_action_ = nullptr;
  QAction* upright_action_ = nullptr;
  std::optional<Eigen::Vector3d> sequence_up_;  // the sequence's up, once View > Upright cameras asked for it
  std::unique_ptr<SceneFlowFrame> flow_;  // the last computed, of frame flow_frame_
  int flow_frame_ = -1;  // the frame index shown before, for the prefetch direction
  bool keep_layout_ = false;
};

}  // namespace triact
