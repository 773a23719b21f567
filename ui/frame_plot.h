#pragma once
// What the timeline's widgets share: an x axis of frame numbers over a plot area with the
// same margins in each (so that the label lanes, the hand's error and the likelihoods line
// up), a cursor at the current frame, and for plots a click or drag that asks for the frame
// under the mouse.

#include <QRect>
#include <QString>
#include <QWidget>

class QPainter;

namespace triact {

// Frame numbers first..last over the width of an area, both ends included.
struct FrameAxis {
  static constexpr int kLeft = 48;  // room for the labels at the left
  static constexpr int kRight = 8;
  int first = 0, last = 0;

  void set(int first_frame, int last_frame);
  // x of `frame` (clamped to the range) in `area`; the middle when the range is one frame.
  double x(const QRect& area, double frame) const;
  // The frame nearest x (clamped to the area).
  int frameAt(const QRect& area, double x) const;
};

// A plot against frame: the axis, the current frame, and click/drag -> frameClicked.
class FramePlot : public QWidget {
  Q_OBJECT

 public:
  explicit FramePlot(QWidget* parent = nullptr);

  // The x axis runs from frame `first` to frame `last` (the sequence's frames).
  void setFrameRange(int first, int last);
  int currentFrame() const { return current_frame_; }
  // The area of the curves, and the x of a frame there and back (clamped to the range).
  virtual QRect plotRect() const = 0;
  double xOfFrame(int frame) const { return axis_.x(plotRect(), frame); }
  int frameAtX(double x) const { return axis_.frameAt(plotRect(), x); }

 public slots:
  void setCurrentFrame(int frame);

 signals:
  // The user clicked or dragged at frame number `frame` (perhaps one that does not exist).
  void frameClicked(int frame);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  // The background, the two axes of plotRect() and the labels of its top and bottom.
  void paintFrame(QPainter& painter, const QString& top_label, const QString& bottom_label) const;
  // The current frame's cursor, from the plot's top to the widget's bottom.
  void paintCursor(QPainter& painter) const;

  FrameAxis axis_;
  int current_frame_ = -1;
};

}  // namespace triact
