#include "ui/frame_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace triact {

void FrameAxis::set(int first_frame, int last_frame) {
  first = first_frame;
  last = std::max(first_frame, last_frame);
}

double FrameAxis::x(const QRect& area, double frame) const {
  if (last == first) return area.left() + area.width() / 2.0;
  const double f = std::clamp(frame, double(first), double(last));
  return area.left() + (f - first) / (last - first) * area.width();
}

int FrameAxis::frameAt(const QRect& area, double x) const {
  const double t = std::clamp((x - area.left()) / area.width(), 0.0, 1.0);
  return first + static_cast<int>(std::lround(t * (last - first)));
}

FramePlot::FramePlot(QWidget* parent) : QWidget(parent) {}

void FramePlot::setFrameRange(int first, int last) {
  axis_.set(first, last);
  update();
}

void FramePlot::setCurrentFrame(int frame) {
  current_frame_ = frame;
  update();
}

void FramePlot::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  emit frameClicked(frameAtX(event->localPos().x()));
}

void FramePlot::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton)) return QWidget::mouseMoveEvent(event);
  emit frameClicked(frameAtX(event->localPos().x()));
}

void FramePlot::paintFrame(QPainter& painter, const QString& top_label, const QString& bottom_label) const {
  painter.fillRect(rect(), QColor(32, 32, 32));
  const QRect r = plotRect();
  const QFontMetrics fm = painter.fontMetrics();
  painter.setPen(QColor(120, 120, 120));
  painter.drawLine(r.bottomLeft(), r.bottomRight());
  painter.drawLine(r.bottomLeft(), r.topLeft());
  painter.setPen(QColor(220, 220, 220));
  painter.drawText(QRect(0, r.top() - 2, FrameAxis::kLeft - 4, fm.height()), Qt::AlignRight | Qt::AlignTop, top_label);
  painter.drawText(QRect(0, r.bottom() - fm.height() + 2, FrameAxis::kLeft - 4, fm.height()),
                   Qt::AlignRight | Qt::AlignBottom, bottom_label);
}

void FramePlot::paintCursor(QPainter& painter) const {
  if (current_frame_ < 0) return;
  const double x = xOfFrame(current_frame_);
  painter.setPen(QPen(QColor(255, 220, 60), 1.0));
  painter.drawLine(QPointF(x, plotRect().top()), QPointF(x, height() - 1));
}

}  // namespace triact
