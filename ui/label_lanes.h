#pragma once
// Label lanes under the timeline, as in ELAN: the ground truth being edited (a
// LabelDocument), and read-only lanes for the run's recognised segments and, optionally, a
// second labels file to compare with. A legend above them shows each action's colour and
// its key. On the edited lane the mouse selects a segment (a click), drags a boundary (press
// within a few pixels of it), and a right click offers change action, split at the current
// frame, merge with the next segment and delete. A drag is one edit, applied on release.
// The x axis is the one of HandErrorPlot (same margins), so both line up.

#include <QString>
#include <QWidget>
#include <optional>
#include <string>
#include <vector>

#include "core/io/label_edits.h"
#include "ui/action_palette.h"
#include "ui/frame_plot.h"

namespace triact {

class LabelDocument;

class LabelLanes : public QWidget {
  Q_OBJECT

 public:
  explicit LabelLanes(QWidget* parent = nullptr);

  void setDocument(LabelDocument* document);
  LabelDocument* document() const { return document_; }
  void setFrameRange(int first, int last);
  // `keys`: the key of each class in the palette's order ("" where it has none).
  void setPalette(const ActionPalette& palette, const std::vector<QString>& keys);
  const ActionPalette& palette() const { return palette_; }
  void setRecognised(const std::vector<Segment>& segments);
  // A second labels file shown read-only under the others; an empty `name` hides it.
  void setComparison(const std::vector<Segment>& segments, const QString& name);
  const std::vector<Segment>& recognised() const { return recognised_; }
  const std::vector<Segment>& comparison() const { return comparison_; }
  bool hasComparison() const { return !comparison_name_.isEmpty(); }
  int currentFrame() const { return current_frame_; }

  // The selected segment of the edited lane (-1: none) and the selected boundary, if any.
  int selectedSegment() const;
  std::optional<std::pair<int, SegmentSide>> selectedBoundary() const;
  void selectSegment(int index);
  // Selects the boundary of the segment that begins or ends at `frame` (kBegin preferred
  // when both do: the segment that starts there).
  void selectBoundaryAt(int frame);
  void clearSelection();

  // The edits the Labels menu makes. Each acts on the selected segment, or on the one under
  // the current frame when none is selected, and returns whether it changed anything.
  bool splitAtCurrentFrame();
  bool mergeWithNext();
  bool deleteSegment();
  bool setAction(const std::string& action);
  // Moves the selected boundary by `delta` frames (the current frame follows it).
  bool nudgeBoundary(int delta);
  // The boundary frame after (+1) or before (-1) the current frame, or -1 when none.
  int boundaryFrom(int direction) const;

  // Geometry, for tests: the rectangle of a lane (0: labels, 1: run, 2: comparison) and x
  // of a frame boundary (the left edge of frame `frame`).
  QRect laneRect(int lane) const;
  double xOfFrame(double frame) const;
  int frameAtX(double x) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 public slots:
  void setCurrentFrame(int frame);

 signals:
  // The user clicked or dragged at frame `frame`, or a nudge moved a boundary there.
  void frameClicked(int frame);
  // An edit from the lanes could not be made (why).
  void editRefused(const QString& reason);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  int numLanes() const { return hasComparison() ? 3 : 2; }
  int targetSegment() const;  // selected, else under the current frame, else -1
  // The boundary (segment, side) drawn within a few pixels of x on the edited lane, if any.
  std::optional<std::pair<int, SegmentSide>> edgeNear(double x) const;
  const std::vector<Segment>& editedSegments() const;
  void paintLane(QPainter& painter, int lane, const std::vector<Segment>& segments, const QString& name);
  bool applyEdit(const std::vector<Segment>& segments, const QString& text);

  LabelDocument* document_ = nullptr;
  ActionPalette palette_;
  std::vector<QString> keys_;
  FrameAxis axis_;
  int current_frame_ = -1;
  std::vector<Segment> recognised_, comparison_;
  QString comparison_name_;
  // The selection, by frames so that it survives edits that renumber the segments.
  std::optional<int> selected_begin_;                       // begin frame of the selected segment
  std::optional<std::pair<int, SegmentSide>> boundary_;     // (frame, side) of the selected boundary
  // A boundary being dragged: the segments at the press, and the preview.
  bool dragging_ = false;
  int drag_index_ = -1;
  SegmentSide drag_side_ = SegmentSide::kBegin;
  std::vector<Segment> drag_start_, drag_preview_;
};

}  // namespace triact
