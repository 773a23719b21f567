#pragma once
// The main window of triact-gui: the three camera images of the current frame side by
// side, cam0's depth as a point cloud below them, and a frame navigator. When the sequence
// has a run's results (SEQ/triact/), the camera images show them as overlays and a plot of
// the hand's error (and the recognised actions) lies below the navigator. Opening a broken
// sequence, results file or image is reported, never fatal.

#include <QMainWindow>
#include <QString>
#include <array>
#include <memory>

#include "core/geometry/rig.h"
#include "ui/camera_overlay.h"

class QAction;

namespace triact {

class CameraView;
class DepthCloudView;
class FrameNavigator;
class HandErrorPlot;
class Sequence;
struct RunResults;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens the sequence in folder `path` and shows its first frame. When it cannot be
  // opened, reports why (errorReported; a message box too when error dialogs are on),
  // keeps what was open and returns false. A run's results in `path`/triact are shown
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

  // Message boxes are modal and would block a test; tests turn them off and watch
  // errorReported instead. On by default.
  void setErrorDialogsEnabled(bool enabled) { error_dialogs_ = enabled; }

  CameraView* cameraView(int camera) const { return camera_views_.at(camera); }
  DepthCloudView* depthCloudView() const { return depth_view_; }
  FrameNavigator* frameNavigator() const { return navigator_; }
  HandErrorPlot* handErrorPlot() const { return plot_; }
  // The View menu's checkable action that shows or hides one kind of overlay.
  QAction* overlayAction(OverlayKind kind) const { return overlay_actions_.at(static_cast<int>(kind)); }
  QAction* nextFrameAction() const { return next_frame_; }
  QAction* previousFrameAction() const { return previous_frame_; }

 signals:
  // A sequence or its results could not be read (title: what failed; message: the file
  // and the problem).
  void errorReported(const QString& title, const QString& message);
  // Frame index `index` is now shown in every view.
  void frameShown(int index);

 private slots:
  void openWithDialog();
  void showFrame(int index);

 private:
  void createMenus();
  // Reads `sequence_`'s results, if any; returns what went wrong ("" when nothing did).
  QString loadResults();
  void setOverlayVisible(OverlayKind kind, bool visible);
  void reportError(const QString& title, const QString& message);

  std::shared_ptr<const Sequence> sequence_;
  std::shared_ptr<const RunResults> results_;
  bool error_dialogs_ = true;
  std::array<CameraView*, kNumCameras> camera_views_{};
  DepthCloudView* depth_view_ = nullptr;
  FrameNavigator* navigator_ = nullptr;
  HandErrorPlot* plot_ = nullptr;
  std::array<QAction*, kNumOverlayKinds> overlay_actions_{};
  QAction* next_frame_ = nullptr;
  QAction* previous_frame_ = nullptr;
};

}  // namespace triact
