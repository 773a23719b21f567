#pragma once
// The main window of triact-gui: the three camera images of the current frame side by
// side, cam0's depth as a point cloud below them, and a frame navigator. Opening a broken
// sequence or reading a broken image is reported, never fatal.

#include <QMainWindow>
#include <QString>
#include <array>
#include <memory>

#include "core/geometry/rig.h"

class QAction;

namespace triact {

class CameraView;
class DepthCloudView;
class FrameNavigator;
class Sequence;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens the sequence in folder `path` and shows its first frame. When it cannot be
  // opened, reports why (errorReported; a message box too when error dialogs are on),
  // keeps what was open and returns false.
  bool openSequence(const QString& path);
  // Shows frame index `index` (clamped) of the open sequence; the navigator follows.
  void setFrameIndex(int index);
  // Shows the frame with number `frame`, or the nearest one that exists.
  void showFrameNumber(int frame);
  int frameIndex() const;  // -1 when nothing is open
  std::shared_ptr<const Sequence> sequence() const { return sequence_; }

  // Message boxes are modal and would block a test; tests turn them off and watch
  // errorReported instead. On by default.
  void setErrorDialogsEnabled(bool enabled) { error_dialogs_ = enabled; }

  CameraView* cameraView(int camera) const { return camera_views_.at(camera); }
  DepthCloudView* depthCloudView() const { return depth_view_; }
  FrameNavigator* frameNavigator() const { return navigator_; }
  QAction* nextFrameAction() const { return next_frame_; }
  QAction* previousFrameAction() const { return previous_frame_; }

 signals:
  // A sequence could not be opened (title: what failed; message: the file and the problem).
  void errorReported(const QString& title, const QString& message);
  // Frame index `index` is now shown in every view.
  void frameShown(int index);

 private slots:
  void openWithDialog();
  void showFrame(int index);

 private:
  void createMenus();
  void reportError(const QString& title, const QString& message);

  std::shared_ptr<const Sequence> sequence_;
  bool error_dialogs_ = true;
  std::array<CameraView*, kNumCameras> camera_views_{};
  DepthCloudView* depth_view_ = nullptr;
  FrameNavigator* navigator_ = nullptr;
  QAction* next_frame_ = nullptr;
  QAction* previous_frame_ = nullptr;
};

}  // namespace triact
