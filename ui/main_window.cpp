#include "ui/main_window.h"

#include <algorithm>

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QStringList>
#include <QVBoxLayout>
#include <exception>
#include <vector>

#include "core/io/sequence.h"
#include "ui/camera_view.h"
#include "ui/depth_cloud_view.h"
#include "ui/frame_navigator.h"

namespace triact {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Triact"));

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
  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 0);
  layout->addWidget(splitter, 1);
  layout->addWidget(navigator_);
  setCentralWidget(central);

  connect(navigator_, &FrameNavigator::indexChanged, this, &MainWindow::showFrame);
  createMenus();
  statusBar()->showMessage(tr("File > Open a sequence folder"));
}

MainWindow::~MainWindow() = default;

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open sequence..."), this, &MainWindow::openWithDialog);
  open->setShortcut(QKeySequence::Open);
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
  view->addSeparator();
  QAction* reset = view->addAction(tr("&Reset 3D view"), depth_view_, &DepthCloudView::resetView);
  reset->setShortcut(Qt::Key_R);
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
  sequence_ = sequence;
  setWindowTitle(tr("Triact - %1").arg(QFileInfo(QString::fromStdString(sequence_->path())).fileName()));

  std::vector<double> times;
  times.reserve(sequence_->numFrames());
  for (int frame : sequence_->frames()) times.push_back(sequence_->timeMs(frame));
  navigator_->setFrames(sequence_->frames(), times);
  depth_view_->setCamera(sequence_->rig().cam(0));
  showFrame(0);
  if (!sequence_->warnings().empty() && statusBar()->currentMessage().isEmpty()) {
    QStringList warnings;
    for (const auto& w : sequence_->warnings()) warnings << QString::fromStdString(w);
    statusBar()->showMessage(warnings.join("; "), 15000);
  }
  return true;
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
  QStringList errors;
  for (int c = 0; c < kNumCameras; ++c) {
    try {
      camera_views_[c]->setImage(sequence_->image(c, frame), frame);
    } catch (const std::exception& e) {
      camera_views_[c]->setMessage(QString::fromStdString(e.what()), frame);
      errors << QString::fromStdString(e.what());
    }
  }
  try {
    depth_view_->setDepth(sequence_->depth(frame), frame);
  } catch (const std::exception& e) {
    depth_view_->setMessage(QString::fromStdString(e.what()), frame);
    errors << QString::fromStdString(e.what());
  }
  // A stale message would blame this frame for another one's broken file.
  if (errors.isEmpty())
    statusBar()->clearMessage();
  else
    statusBar()->showMessage(errors.join("; "));
  emit frameShown(index);
}

void MainWindow::reportError(const QString& title, const QString& message) {
  statusBar()->showMessage(title + ": " + message);
  emit errorReported(title, message);
  if (error_dialogs_) QMessageBox::critical(this, title, title + "\n\n" + message);
}

}  // namespace triact
