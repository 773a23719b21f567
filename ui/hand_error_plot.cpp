#include "ui/hand_error_plot.h"

#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ui/action_palette.h"

namespace triact {
namespace {

constexpr QRgb kText = qRgb(220, 220, 220);
constexpr QRgb kCurve = qRgb(90, 170, 255);
constexpr QRgb kMean = qRgb(80, 230, 120);
constexpr QRgb kThreshold = qRgb(240, 90, 80);
constexpr int kLeft = FrameAxis::kLeft;  // room for the error labels
constexpr int kRight = FrameAxis::kRight;
constexpr int kTop = 6;
constexpr int kBottom = 18;  // room for the frame labels
constexpr int kPlotHeight = 90;
constexpr int kBandHeight = 12;
constexpr int kBandGap = 3;

}  // namespace

HandErrorPlot::HandErrorPlot(QWidget* parent) : FramePlot(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setCursor(Qt::PointingHandCursor);
}

void HandErrorPlot::setErrors(const std::vector<Point>& points) {
  points_ = points;
  double sum = 0.0;
  for (const Point& p : points_) sum += p.error_mm;
  mean_ = points_.empty() ? 0.0 : sum / points_.size();
  update();
}

void HandErrorPlot::setActions(const std::vector<Segment>& recognised, const std::vector<Segment>& truth,
                               const std::vector<std::string>& classes) {
  recognised_ = recognised;
  truth_ = truth;
  classes_ = classes;
  updateGeometry();  // the height follows the rows
  update();
}

void HandErrorPlot::clear() {
  setErrors({});
  setActions({}, {}, {});
}

void HandErrorPlot::setThreshold(double threshold_mm) {
  threshold_ = threshold_mm;
  update();
}

QColor HandErrorPlot::actionColour(const std::string& action) const {
  return ActionPalette(classes_).colour(action);
}

int HandErrorPlot::bandsHeight() const {
  if (!hasActions()) return 0;
  return 2 * (kBandHeight + kBandGap);
}

QRect HandErrorPlot::plotRect() const { return QRect(kLeft, kTop, std::max(1, width() - kLeft - kRight), kPlotHeight); }

double HandErrorPlot::maxError() const {
  double m = threshold_;
  for (const Point& p : points_) m = std::max(m, p.error_mm);
  return m * 1.1;
}

double HandErrorPlot::yOfError(double error_mm) const {
  const QRect r = plotRect();
  return r.bottom() - std::clamp(error_mm / maxError(), 0.0, 1.0) * (r.height() - 1);
}

QSize HandErrorPlot::sizeHint() const { return {600, kTop + kPlotHeight + kBottom + bandsHeight()}; }

QSize HandErrorPlot::minimumSizeHint() const { return {160, sizeHint().height()}; }

void HandErrorPlot::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  // Axes, with the error scale on the left and the frame range below.
  paintFrame(painter, QString::number(maxError(), 'f', 0), tr("0 mm"));
  const QRect r = plotRect();
  const QFontMetrics fm = painter.fontMetrics();
  painter.setPen(QColor(kText));
  const int labels_y = r.bottom() + 2;
  painter.drawText(QRect(r.left(), labels_y, r.width() / 2, fm.height()), Qt::AlignLeft | Qt::AlignTop,
                   QString::number(axis_.first));
  painter.drawText(QRect(r.left() + r.width() / 2, labels_y, r.width() / 2, fm.height()),
                   Qt::AlignRight | Qt::AlignTop, QString::number(axis_.last));

  // Threshold and mean as lines across the plot: the threshold labelled on the error scale,
  // the mean inside the plot on the right, so that the two labels never overlap.
  painter.setRenderHint(QPainter::Antialiasing, true);
  const double threshold_y = yOfError(threshold_);
  painter.setPen(QPen(QColor(kThreshold), 1.0, Qt::DashLine));
  painter.drawLine(QPointF(r.left(), threshold_y), QPointF(r.right(), threshold_y));
  painter.drawText(QRectF(0, threshold_y - fm.height() / 2.0, kLeft - 4, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, QString::number(threshold_, 'f', 0));
  if (!points_.empty()) {
    const double mean_y = yOfError(mean_);
    painter.setPen(QPen(QColor(kMean), 1.0));
    painter.drawLine(QPointF(r.left(), mean_y), QPointF(r.right(), mean_y));
    painter.drawText(QRectF(r.left(), mean_y - fm.height(), r.width() - 4, fm.height()), Qt::AlignRight | Qt::AlignBottom,
                     tr("mean %1 mm").arg(mean_, 0, 'f', 0));
  }

  // The error curve.
  if (!points_.empty()) {
    QPainterPath curve;
    curve.moveTo(xOfFrame(points_[0].frame), yOfError(points_[0].error_mm));
    for (size_t i = 1; i < points_.size(); ++i) curve.lineTo(xOfFrame(points_[i].frame), yOfError(points_[i].error_mm));
    painter.setPen(QPen(QColor(kCurve), 1.5));
    painter.drawPath(curve);
  } else {
    painter.setPen(QColor(kText));
    painter.drawText(r, Qt::AlignCenter, tr("no hand estimate with a ground-truth wrist"));
  }
  painter.setRenderHint(QPainter::Antialiasing, false);

  // The bands: recognised actions above the true labels.
  if (hasActions()) {
    const std::vector<Segment>* rows[] = {&recognised_, &truth_};
    for (int row = 0; row < 2; ++row) {
      const int y = r.bottom() + kBottom + row * (kBandHeight + kBandGap);
      painter.fillRect(QRect(r.left(), y, r.width(), kBandHeight), QColor(210, 210, 210));  // light: screw2 is black
      for (const Segment& s : *rows[row]) {
        const double x0 = xOfFrame(s.begin_frame), x1 = xOfFrame(s.end_frame + 1);
        painter.fillRect(QRectF(x0, y, std::max(1.0, x1 - x0), kBandHeight), actionColour(s.action));
      }
      painter.setPen(QColor(kText));
      painter.drawText(QRect(0, y, kLeft - 4, kBandHeight), Qt::AlignRight | Qt::AlignVCenter,
                       row == 0 ? tr("run") : tr("labels"));
    }
  }

  paintCursor(painter);  // over everything
}

}  // namespace triact
