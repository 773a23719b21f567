#include "ui/label_lanes.h"

#include <QContextMenuEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "ui/label_document.h"

namespace triact {
namespace {

constexpr int kLeft = FrameAxis::kLeft;  // as the plots: the x axes line up
constexpr int kRight = FrameAxis::kRight;
constexpr int kLegendHeight = 18;
constexpr int kLaneHeight = 18;
constexpr int kLaneGap = 3;
constexpr double kGrabPixels = 4.0;  // how near a boundary a press grabs it
constexpr QRgb kBackground = qRgb(32, 32, 32);
constexpr QRgb kLaneBackground = qRgb(220, 220, 220);  // light: screw2 is black
constexpr QRgb kText = qRgb(220, 220, 220);
constexpr QRgb kCursor = qRgb(255, 220, 60);
constexpr QRgb kSelection = qRgb(255, 255, 255);

}  // namespace

LabelLanes::LabelLanes(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);  // the cursor shape tells where a boundary can be grabbed
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void LabelLanes::setDocument(LabelDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_)
    connect(document_, &LabelDocument::changed, this, [this] {
      dragging_ = false;
      update();
    });
  update();
}

void LabelLanes::setFrameRange(int first, int last) {
  axis_.set(first, last);
  clearSelection();
  update();
}

void LabelLanes::setPalette(const ActionPalette& palette, const std::vector<QString>& keys) {
  palette_ = palette;
  keys_ = keys;
  update();
}

void LabelLanes::setRecognised(const std::vector<Segment>& segments) {
  recognised_ = segments;
  update();
}

void LabelLanes::setComparison(const std::vector<Segment>& segments, const QString& name) {
  comparison_ = name.isEmpty() ? std::vector<Segment>{} : segments;
  comparison_name_ = name;
  updateGeometry();
  update();
}

void LabelLanes::setCurrentFrame(int frame) {
  current_frame_ = frame;
  update();
}

const std::vector<Segment>& LabelLanes::editedSegments() const {
  static const std::vector<Segment> kNone;
  return document_ ? document_->segments() : kNone;
}

int LabelLanes::selectedSegment() const {
  if (!selected_begin_) return -1;
  const auto& s = editedSegments();
  const int i = segmentAt(s, *selected_begin_);
  return i >= 0 && s[i].begin_frame == *selected_begin_ ? i : -1;
}

std::optional<std::pair<int, SegmentSide>> LabelLanes::selectedBoundary() const {
  if (!boundary_) return std::nullopt;
  const auto& s = editedSegments();
  for (int i = 0; i < static_cast<int>(s.size()); ++i)
    if (segmentEdge(s[i], boundary_->second) == boundary_->first) return {{i, boundary_->second}};
  return std::nullopt;
}

void LabelLanes::selectSegment(int index) {
  const auto& s = editedSegments();
  boundary_.reset();
  if (index < 0 || index >= static_cast<int>(s.size()))
    selected_begin_.reset();
  else
    selected_begin_ = s[index].begin_frame;
  update();
}

void LabelLanes::selectBoundaryAt(int frame) {
  const auto& s = editedSegments();
  boundary_.reset();
  selected_begin_.reset();
  for (int i = 0; i < static_cast<int>(s.size()); ++i) {
    if (s[i].begin_frame == frame) {
      boundary_ = {frame, SegmentSide::kBegin};
      selected_begin_ = frame;
      break;
    }
    if (segmentEdge(s[i], SegmentSide::kEnd) == frame) {
      boundary_ = {frame, SegmentSide::kEnd};
      selected_begin_ = s[i].begin_frame;
    }
  }
  update();
}

void LabelLanes::clearSelection() {
  selected_begin_.reset();
  boundary_.reset();
  update();
}

int LabelLanes::targetSegment() const {
  const int selected = selectedSegment();
  return selected >= 0 ? selected : segmentAt(editedSegments(), current_frame_);
}

bool LabelLanes::applyEdit(const std::vector<Segment>& segments, const QString& text) {
  return document_ && document_->apply(segments, text);
}

bool LabelLanes::splitAtCurrentFrame() {
  // The split lies at the current frame: the segment under it, whatever is selected.
  const int i = segmentAt(editedSegments(), current_frame_);
  if (i < 0) {
    emit editRefused(tr("no segment at frame %1 to split").arg(current_frame_));
    return false;
  }
  const bool done = applyEdit(splitSegment(editedSegments(), i, current_frame_), tr("Split at frame %1").arg(current_frame_));
  if (!done) emit editRefused(tr("a segment cannot be split at its first frame"));
  else selected_begin_ = current_frame_;
  return done;
}

bool LabelLanes::mergeWithNext() {
  const int i = targetSegment();
  if (i < 0 || i + 1 >= static_cast<int>(editedSegments().size())) {
    emit editRefused(tr("no segment with a next one to merge with"));
    return false;
  }
  return applyEdit(triact::mergeWithNext(editedSegments(), i), tr("Merge segments"));
}

bool LabelLanes::deleteSegment() {
  const int i = targetSegment();
  if (i < 0) {
    emit editRefused(tr("no segment selected or at frame %1").arg(current_frame_));
    return false;
  }
  const bool done = applyEdit(eraseSegment(editedSegments(), i), tr("Delete segment"));
  if (done) clearSelection();
  return done;
}

bool LabelLanes::setAction(const std::string& action) {
  const int i = targetSegment();
  if (i < 0) return false;
  return applyEdit(setSegmentAction(editedSegments(), i, action),
                   tr("Change action to %1").arg(QString::fromStdString(action)));
}

bool LabelLanes::nudgeBoundary(int delta) {
  const auto b = selectedBoundary();
  if (!b) {
    emit editRefused(tr("no boundary selected (click near one, or jump to one)"));
    return false;
  }
  const auto& s = editedSegments();
  const Segment& seg = s[b->first];
  const int target = (b->second == SegmentSide::kBegin ? seg.begin_frame : seg.end_frame) + delta;
  const auto edited = moveBoundary(s, b->first, b->second, target);
  if (!applyEdit(edited, tr("Move boundary"))) return false;
  const Segment& moved = document_->segments()[b->first];
  const int edge = segmentEdge(moved, b->second);
  boundary_ = {edge, b->second};
  selected_begin_ = moved.begin_frame;
  emit frameClicked(edge);
  update();
  return true;
}

std::optional<std::pair<int, SegmentSide>> LabelLanes::edgeNear(double x) const {
  const auto& s = editedSegments();
  std::optional<std::pair<int, SegmentSide>> nearest;
  double best = kGrabPixels;
  // The nearest within reach; of two at one place (touching segments) the later segment's
  // begin, which moves the shared boundary.
  for (int i = 0; i < static_cast<int>(s.size()); ++i)
    for (SegmentSide side : {SegmentSide::kBegin, SegmentSide::kEnd}) {
      const double d = std::abs(xOfFrame(segmentEdge(s[i], side)) - x);
      if (d <= best) {
        best = d;
        nearest = {i, side};
      }
    }
  return nearest;
}

int LabelLanes::boundaryFrom(int direction) const {
  const std::vector<int> edges = segmentEdges(editedSegments());
  if (direction > 0) {
    auto it = std::upper_bound(edges.begin(), edges.end(), current_frame_);
    return it == edges.end() ? -1 : *it;
  }
  auto it = std::lower_bound(edges.begin(), edges.end(), current_frame_);
  return it == edges.begin() ? -1 : *(it - 1);
}

QRect LabelLanes::laneRect(int lane) const {
  return QRect(kLeft, kLegendHeight + lane * (kLaneHeight + kLaneGap), std::max(1, width() - kLeft - kRight),
               kLaneHeight);
}

double LabelLanes::xOfFrame(double frame) const { return axis_.x(laneRect(0), frame); }

int LabelLanes::frameAtX(double x) const { return axis_.frameAt(laneRect(0), x); }

QSize LabelLanes::sizeHint() const {
  return {600, kLegendHeight + numLanes() * (kLaneHeight + kLaneGap) + 2};
}
QSize LabelLanes::minimumSizeHint() const { return {200, sizeHint().height()}; }

void LabelLanes::paintLane(QPainter& painter, int lane, const std::vector<Segment>& segments, const QString& name) {
  const QRect r = laneRect(lane);
  painter.fillRect(r, QColor(kLaneBackground));
  for (const Segment& s : segments) {
    const double x0 = xOfFrame(s.begin_frame), x1 = xOfFrame(s.end_frame + 1);
    const QRectF box(x0, r.top(), std::max(1.0, x1 - x0), r.height());
    painter.fillRect(box, palette_.colour(s.action));
    // Touching segments of one action stay apart by a thin line.
    painter.setPen(QColor(kLaneBackground));
    painter.drawLine(QPointF(x0, r.top()), QPointF(x0, r.bottom()));
  }
  painter.setPen(QColor(kText));
  painter.drawText(QRect(0, r.top(), kLeft - 4, r.height()), Qt::AlignRight | Qt::AlignVCenter, name);
}

void LabelLanes::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(kBackground));
  const QFontMetrics fm(font());

  // The legend: a swatch, the key and the name of each class.
  int x = kLeft;
  const auto& classes = palette_.classes();
  for (size_t i = 0; i < classes.size(); ++i) {
    const QString key = i < keys_.size() ? keys_[i] : QString();
    const QString text = (key.isEmpty() ? QString() : key + " ") + QString::fromStdString(classes[i]);
    painter.fillRect(QRect(x, 4, 10, 10), palette_.colour(classes[i]));
    painter.setPen(QColor(kText));
    painter.drawText(QRect(x + 13, 0, fm.horizontalAdvance(text) + 2, kLegendHeight), Qt::AlignLeft | Qt::AlignVCenter, text);
    x += 13 + fm.horizontalAdvance(text) + 12;
  }
  if (document_ && document_->isLiveOpen()) {
    painter.setPen(QColor(kCursor));
    painter.drawText(QRect(x, 0, std::max(0, width() - x - kRight), kLegendHeight), Qt::AlignLeft | Qt::AlignVCenter,
                     tr("labelling %1 (E ends)").arg(QString::fromStdString(document_->live().openAction())));
  }

  paintLane(painter, 0, dragging_ ? drag_preview_ : editedSegments(), tr("labels"));
  paintLane(painter, 1, recognised_, tr("run"));
  if (hasComparison()) paintLane(painter, 2, comparison_, comparison_name_);

  // The selection on the edited lane: the segment outlined, the boundary as a thick line.
  const auto& edited = dragging_ ? drag_preview_ : editedSegments();
  const QRect r0 = laneRect(0);
  const int selected = dragging_ ? drag_index_ : selectedSegment();
  if (selected >= 0 && selected < static_cast<int>(edited.size())) {
    const Segment& s = edited[selected];
    painter.setPen(QPen(QColor(kSelection), 2.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(QRectF(xOfFrame(s.begin_frame), r0.top() + 1, xOfFrame(s.end_frame + 1) - xOfFrame(s.begin_frame),
                            r0.height() - 2));
  }
  const auto boundary = selectedBoundary();
  if (boundary && !dragging_) {
    const Segment& s = edited[boundary->first];
    const double bx = xOfFrame(segmentEdge(s, boundary->second));
    painter.setPen(QPen(QColor(kCursor), 3.0));
    painter.drawLine(QPointF(bx, r0.top() - 2), QPointF(bx, r0.bottom() + 2));
  }

  if (current_frame_ >= 0) {
    const double cx = xOfFrame(current_frame_);
    painter.setPen(QPen(QColor(kCursor), 1.0));
    painter.drawLine(QPointF(cx, kLegendHeight - 2), QPointF(cx, height() - 1));
  }
}

void LabelLanes::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  const QPointF p = event->localPos();
  const int frame = frameAtX(p.x());
  const QRect r0 = laneRect(0);
  if (document_ && p.y() >= r0.top() - kLaneGap && p.y() <= r0.bottom() + kLaneGap) {
    // A boundary within a few pixels is grabbed.
    const auto& s = editedSegments();
    if (const auto grabbed = edgeNear(p.x())) {
      std::tie(drag_index_, drag_side_) = *grabbed;
      dragging_ = true;
      drag_start_ = drag_preview_ = s;
      selectBoundaryAt(segmentEdge(s[drag_index_], drag_side_));
    } else {
      selectSegment(segmentAt(s, frame));
    }
  }
  emit frameClicked(frame);
}

void LabelLanes::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton)) {
    // Show where a boundary can be grabbed.
    const QRect r0 = laneRect(0);
    const bool near = event->localPos().y() >= r0.top() && event->localPos().y() <= r0.bottom() &&
                      edgeNear(event->localPos().x()).has_value();
    setCursor(near ? Qt::SizeHorCursor : Qt::ArrowCursor);
    return QWidget::mouseMoveEvent(event);
  }
  const int frame = frameAtX(event->localPos().x());
  if (dragging_) {
    // The end side's edge is the frame after the segment's last one.
    const int target = drag_side_ == SegmentSide::kBegin ? frame : frame - 1;
    drag_preview_ = moveBoundary(drag_start_, drag_index_, drag_side_, target);
    update();
  }
  emit frameClicked(frame);
}

void LabelLanes::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !dragging_) return QWidget::mouseReleaseEvent(event);
  dragging_ = false;
  const auto preview = drag_preview_;
  const int index = drag_index_;
  const SegmentSide side = drag_side_;
  if (applyEdit(preview, tr("Move boundary"))) {
    const Segment& s = preview[index];
    boundary_ = {segmentEdge(s, side), side};
    selected_begin_ = s.begin_frame;
  }
  update();
}

void LabelLanes::contextMenuEvent(QContextMenuEvent* event) {
  if (!document_ || !document_->isOpen()) return;
  const QRect r0 = laneRect(0);
  if (event->pos().y() < r0.top() || event->pos().y() > r0.bottom()) return;
  selectSegment(segmentAt(editedSegments(), frameAtX(event->pos().x())));
  QMenu menu(this);
  QMenu* action_menu = menu.addMenu(tr("Action"));
  for (const auto& c : palette_.classes())
    action_menu->addAction(QString::fromStdString(c), this, [this, c] { setAction(c); });
  action_menu->setEnabled(selectedSegment() >= 0);
  menu.addAction(tr("Split at current frame"), this, [this] { splitAtCurrentFrame(); });
  menu.addAction(tr("Merge with next"), this, [this] { mergeWithNext(); })->setEnabled(selectedSegment() >= 0);
  menu.addAction(tr("Delete"), this, [this] { deleteSegment(); })->setEnabled(selectedSegment() >= 0);
  menu.exec(event->globalPos());
}

}  // namespace triact
