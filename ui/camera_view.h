#pragma once
// One camera's 8-bit grey image, scaled to fit the widget with its aspect ratio kept, under
// a caption that names the camera and the frame. When there is no image (nothing open, or
// the file could not be read) it shows a message in its place. Over the image it draws an
// overlay (camera_overlay.h) whose kinds are each switched on and off.

#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <array>
#include <opencv2/core.hpp>

#include "ui/camera_overlay.h"

class QPainter;

namespace triact {

class CameraView : public QWidget {
  Q_OBJECT

 public:
  explicit CameraView(const QString& camera_name, QWidget* parent = nullptr);

  // Shows `grey` (CV_8UC1; copied, so the caller may reuse it) as frame `frame`.
  void setImage(const cv::Mat& grey, int frame);
  // Shows `message` instead of an image for frame `frame` (-1: no frame).
  void setMessage(const QString& message, int frame = -1);
  // Draws `overlay` (in the image's pixels) over the image until the next one; a message
  // hides it.
  void setOverlay(const CameraOverlay& overlay);
  void clearOverlay() { setOverlay({}); }
  const CameraOverlay& overlay() const { return overlay_; }
  // All kinds are shown at first.
  void setOverlayVisible(OverlayKind kind, bool visible);
  bool overlayVisible(OverlayKind kind) const { return overlay_visible_[static_cast<int>(kind)]; }

  const QString& cameraName() const { return camera_name_; }
  int frame() const { return frame_; }            // -1 when none
  const QImage& image() const { return image_; }  // null when a message is shown
  const QString& message() const { return message_; }
  // "cam0  frame 000042", or just the camera name when there is no frame.
  QString caption() const;
  // Where the image is drawn: the largest rectangle of the image's aspect ratio that fits
  // below the caption, centred. Empty when there is no image.
  QRect imageRect() const;
  // Where image pixel `pixel` (origin at the centre of the top-left pixel) is drawn, and
  // back: the image pixel under widget point `point` (it may lie outside the image).
  QPointF toWidget(const Eigen::Vector2d& pixel) const;
  Eigen::Vector2d toImage(const QPointF& point) const;
  // The id of the track whose outline holds widget point `point` (the smallest outline
  // when several do), or -1. Only tracks that are drawn count.
  int trackAt(const QPointF& point) const;
  // The image shown turned by this many quarter turns counter-clockwise (0-3; View > Upright
  // cameras); overlays, picking and toImage/toWidget turn with it.
  void setQuarterTurns(int turns);
  int quarterTurns() const { return quarter_turns_; }
  // The track a user picked, outlined in white dashes in every frame it is in (-1: none).
  void setSelectedTrack(int track_id);
  int selectedTrack() const { return selected_track_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  // A left click on the outline of track `track_id` (-1: beside every track).
  void trackClicked(int track_id);
  // A double click anywhere in the view (the main window enlarges it).
  void doubleClicked();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  int captionHeight() const;
  // An image pixel in the turned image shown, and back.
  Eigen::Vector2d toShown(const Eigen::Vector2d& pixel) const;
  Eigen::Vector2d fromShown(const Eigen::Vector2d& shown) const;
  void updateShown();
  void paintOverlay(QPainter& painter, const QRect& target) const;

  QString camera_name_;
  int frame_ = -1;
  QImage image_;
  QImage shown_;  // image_ turned by quarter_turns_
  int quarter_turns_ = 0;
  QString message_;
  CameraOverlay overlay_;
  int selected_track_ = -1;
  std::array<bool, kNumOverlayKinds> overlay_visible_{true, true, true, true};
};

}  // namespace triact
