#include "ui/camera_view.h"

#include <Eigen/LU>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QTransform>
#include <QPainterPath>
#include <cmath>

#include "core/util/strings.h"

namespace triact {
namespace {

constexpr QRgb kBackground = qRgb(32, 32, 32);
constexpr QRgb kCaption = qRgb(230, 230, 230);
constexpr QRgb kMessage = qRgb(220, 120, 80);
constexpr int kMargin = 4;
constexpr double kTrackPen = 1.5;  // px on screen, whatever the image's scale
constexpr double kHandPen = 3.5;
constexpr double kCross = 7.0;    // half size of the wrist's cross
constexpr double kMarker = 3.5;   // radius / half size of the point markers

// Text with a dark outline, readable on any grey.
void drawLabel(QPainter& painter, const QPointF& at, const QString& text, const QColor& colour) {
  QPainterPath path;
  path.addText(at, painter.font(), text);
  painter.strokePath(path, QPen(QColor(0, 0, 0, 190), 3.0));
  painter.fillPath(path, colour);
}

}  // namespace

CameraView::CameraView(const QString& camera_name, QWidget* parent) : QWidget(parent), camera_name_(camera_name) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMessage(tr("no sequence"));
}

void CameraView::setImage(const cv::Mat& grey, int frame) {
  if (grey.empty() || grey.type() != CV_8UC1) {
    setMessage(tr("not an 8-bit grey image"), frame);
    return;
  }
  // QImage would only wrap the Mat's buffer, which the sequence's cache may drop: copy.
  image_ = QImage(grey.data, grey.cols, grey.rows, static_cast<int>(grey.step), QImage::Format_Grayscale8).copy();
  updateShown();
  frame_ = frame;
  message_.clear();
  update();
}

void CameraView::setMessage(const QString& message, int frame) {
  image_ = QImage();
  shown_ = QImage();
  frame_ = frame;
  message_ = message;
  overlay_ = {};
  update();
}

void CameraView::setOverlay(const CameraOverlay& overlay) {
  overlay_ = overlay;
  update();
}

void CameraView::setOverlayVisible(OverlayKind kind, bool visible) {
  overlay_visible_[static_cast<int>(kind)] = visible;
  update();
}

QString CameraView::caption() const {
  if (frame_ < 0) return camera_name_;
  return camera_name_ + tr("  frame ") + QString::fromStdString(frameFileStem(frame_));
}

int CameraView::captionHeight() const { return fontMetrics().height() + 2 * kMargin; }

void CameraView::setQuarterTurns(int turns) {
  quarter_turns_ = ((turns % 4) + 4) % 4;
  updateShown();
  update();
}

void CameraView::updateShown() {
  shown_ = quarter_turns_ == 0 || image_.isNull() ? image_
                                                  : image_.transformed(QTransform().rotate(-90.0 * quarter_turns_));
}

Eigen::Vector2d CameraView::toShown(const Eigen::Vector2d& p) const {
  const double w = image_.width() - 1, h = image_.height() - 1;
  switch (quarter_turns_) {
    case 1: return {p.y(), w - p.x()};
    case 2: return {w - p.x(), h - p.y()};
    case 3: return {h - p.y(), p.x()};
    default: return p;
  }
}

Eigen::Vector2d CameraView::fromShown(const Eigen::Vector2d& q) const {
  const double w = image_.width() - 1, h = image_.height() - 1;
  switch (quarter_turns_) {
    case 1: return {w - q.y(), q.x()};
    case 2: return {w - q.x(), h - q.y()};
    case 3: return {q.y(), h - q.x()};
    default: return q;
  }
}

QRect CameraView::imageRect() const {
  if (shown_.isNull()) return {};
  const QRect area(kMargin, captionHeight(), width() - 2 * kMargin, height() - captionHeight() - kMargin);
  if (area.width() <= 0 || area.height() <= 0) return {};
  const QSize size = shown_.size().scaled(area.size(), Qt::KeepAspectRatio);
  return QRect(area.x() + (area.width() - size.width()) / 2, area.y() + (area.height() - size.height()) / 2,
               size.width(), size.height());
}

QPointF CameraView::toWidget(const Eigen::Vector2d& pixel) const {
  const QRect r = imageRect();
  if (r.isEmpty()) return {};
  const Eigen::Vector2d q = toShown(pixel);
  return {r.x() + (q.x() + 0.5) * r.width() / shown_.width(), r.y() + (q.y() + 0.5) * r.height() / shown_.height()};
}

Eigen::Vector2d CameraView::toImage(const QPointF& point) const {
  const QRect r = imageRect();
  if (r.isEmpty()) return Eigen::Vector2d::Constant(-1e9);
  return fromShown({(point.x() - r.x()) * shown_.width() / r.width() - 0.5,
                    (point.y() - r.y()) * shown_.height() / r.height() - 0.5});
}

int CameraView::trackAt(const QPointF& point) const {
  if (image_.isNull() || (!overlayVisible(OverlayKind::kTracks) && !overlayVisible(OverlayKind::kHand))) return -1;
  const Eigen::Vector2d x = toImage(point);
  int best = -1;
  double best_area = 0.0;
  for (const CameraOverlay::Track& t : overlay_.tracks) {
    const bool drawn = overlayVisible(OverlayKind::kTracks) || (t.hand && overlayVisible(OverlayKind::kHand));
    if (!drawn) continue;
    const Eigen::Vector2d d = x - t.ellipse.center;
    const Eigen::Matrix2d shape = t.ellipse.shape();
    if (std::abs(shape.determinant()) < 1e-12 || d.dot(shape.inverse() * d) > 1.0) continue;
    const double area = t.ellipse.major * t.ellipse.minor;
    if (best < 0 || area < best_area) {
      best = t.track_id;
      best_area = area;
    }
  }
  return best;
}

void CameraView::setSelectedTrack(int track_id) {
  selected_track_ = track_id;
  update();
}

void CameraView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  emit trackClicked(trackAt(event->localPos()));
}

void CameraView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mouseDoubleClickEvent(event);
  emit doubleClicked();
}

QSize CameraView::sizeHint() const { return {320, 240 + captionHeight()}; }

QSize CameraView::minimumSizeHint() const { return {80, 60 + captionHeight()}; }

void CameraView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(kBackground));
  painter.setPen(QColor(kCaption));
  painter.drawText(QRect(kMargin, kMargin, width() - 2 * kMargin, captionHeight() - 2 * kMargin),
                   Qt::AlignLeft | Qt::AlignVCenter, caption());
  if (image_.isNull()) {
    painter.setPen(QColor(kMessage));
    painter.drawText(rect().adjusted(kMargin, captionHeight(), -kMargin, -kMargin), Qt::AlignCenter | Qt::TextWordWrap,
                     message_);
    return;
  }
  const QRect target = imageRect();
  // Smooth when shrinking (no aliasing); when enlarging, nearest shows the pixels as they are.
  painter.setRenderHint(QPainter::SmoothPixmapTransform, target.width() < shown_.width());
  painter.drawImage(target, shown_);
  paintOverlay(painter, target);
}

void CameraView::paintOverlay(QPainter& painter, const QRect& target) const {
  if (overlay_.empty()) return;
  painter.save();
  painter.setClipRect(target);
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setBrush(Qt::NoBrush);
  const double scale = double(target.width()) / shown_.width();
  const double turn = -quarter_turns_ * M_PI / 2.0;  // an image angle as shown (clockwise on screen)
  // The scene-flow dots first, under everything else.
  for (const CameraOverlay::Dot& d : overlay_.flow) {
    painter.setPen(Qt::NoPen);
    painter.setBrush(d.colour);
    painter.drawEllipse(toWidget(d.pixel), 1.5, 1.5);
  }
  painter.setBrush(Qt::NoBrush);
  const bool tracks = overlayVisible(OverlayKind::kTracks), hand = overlayVisible(OverlayKind::kHand);
  // The hand's track last, so that its highlight lies on top.
  for (int pass = 0; pass < 2; ++pass) {
    for (const CameraOverlay::Track& t : overlay_.tracks) {
      const bool highlighted = t.hand && hand;
      if (highlighted != (pass == 1) || (!highlighted && !tracks)) continue;
      const QColor colour = highlighted ? handColour() : trackColour(t.track_id);
      const QPointF centre = toWidget(t.ellipse.center);
      painter.save();
      painter.translate(centre);
      painter.rotate((t.ellipse.angle + turn) * 180.0 / M_PI);
      painter.setPen(QPen(colour, highlighted ? kHandPen : kTrackPen));
      painter.drawEllipse(QPointF(0, 0), t.ellipse.major * scale, t.ellipse.minor * scale);
      if (t.track_id == selected_track_) {
        painter.setPen(QPen(Qt::white, 1.5, Qt::DashLine));
        painter.drawEllipse(QPointF(0, 0), t.ellipse.major * scale + 4, t.ellipse.minor * scale + 4);
      }
      painter.restore();
      // The id above the outline: the ellipse's half height is where its top lies.
      const double s = std::sin(t.ellipse.angle + turn), c = std::cos(t.ellipse.angle + turn);
      const double half_height = std::hypot(t.ellipse.major * s, t.ellipse.minor * c) * scale;
      const QString label = QString::number(t.track_id);
      drawLabel(painter, centre + QPointF(-painter.fontMetrics().horizontalAdvance(label) / 2.0, -half_height - 4),
                label, colour);
    }
  }
  if (hand && overlay_.has_wrist) {
    const QPointF w = toWidget(overlay_.wrist);
    painter.setPen(QPen(handColour(), 2.0));
    painter.drawLine(w + QPointF(-kCross, -kCross), w + QPointF(kCross, kCross));
    painter.drawLine(w + QPointF(-kCross, kCross), w + QPointF(kCross, -kCross));
  }
  if (overlayVisible(OverlayKind::kGroundTruth)) {
    for (const CameraOverlay::Marker& m : overlay_.ground_truth) {
      const QPointF p = toWidget(m.pixel);
      painter.setPen(QPen(m.colour, 2.0));
      painter.drawEllipse(p, kMarker, kMarker);
      drawLabel(painter, p + QPointF(kMarker + 3, kMarker + 3), m.label, m.colour);
    }
  }
  if (overlayVisible(OverlayKind::kActions)) {
    for (const CameraOverlay::Marker& m : overlay_.actions) {
      const QPointF p = toWidget(m.pixel);
      painter.setPen(QPen(m.colour, 1.5));
      painter.drawRect(QRectF(p - QPointF(kMarker, kMarker), p + QPointF(kMarker, kMarker)));
      drawLabel(painter, p + QPointF(kMarker + 3, -kMarker - 2), m.label, m.colour);
    }
  }
  painter.restore();
}

}  // namespace triact
