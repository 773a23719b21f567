#include "ui/camera_view.h"

#include <QPaintEvent>
#include <QPainter>

#include "core/util/strings.h"

namespace triact {
namespace {

constexpr QRgb kBackground = qRgb(32, 32, 32);
constexpr QRgb kCaption = qRgb(230, 230, 230);
constexpr QRgb kMessage = qRgb(220, 120, 80);
constexpr int kMargin = 4;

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
  frame_ = frame;
  message_.clear();
  update();
}

void CameraView::setMessage(const QString& message, int frame) {
  image_ = QImage();
  frame_ = frame;
  message_ = message;
  update();
}

QString CameraView::caption() const {
  if (frame_ < 0) return camera_name_;
  return camera_name_ + tr("  frame ") + QString::fromStdString(frameFileStem(frame_));
}

int CameraView::captionHeight() const { return fontMetrics().height() + 2 * kMargin; }

QRect CameraView::imageRect() const {
  if (image_.isNull()) return {};
  const QRect area(kMargin, captionHeight(), width() - 2 * kMargin, height() - captionHeight() - kMargin);
  if (area.width() <= 0 || area.height() <= 0) return {};
  const QSize size = image_.size().scaled(area.size(), Qt::KeepAspectRatio);
  return QRect(area.x() + (area.width() - size.width()) / 2, area.y() + (area.height() - size.height()) / 2,
               size.width(), size.height());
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
  painter.setRenderHint(QPainter::SmoothPixmapTransform, target.width() < image_.width());
  painter.drawImage(target, image_);
}

}  // namespace triact
