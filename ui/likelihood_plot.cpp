#include "ui/likelihood_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace triact {
namespace {

constexpr int kLeft = FrameAxis::kLeft;
constexpr int kRight = FrameAxis::kRight;
constexpr int kTop = 6;
constexpr int kPlotHeight = 90;
constexpr int kModeGap = 3;
constexpr int kModeHeight = 8;
constexpr QRgb kText = qRgb(220, 220, 220);
constexpr QRgb kCount = qRgb(150, 150, 150);
constexpr QRgb kSafety = qRgb(220, 50, 50);
constexpr QRgb kRegular = qRgb(60, 170, 80);

}  // namespace

LikelihoodPlot::LikelihoodPlot(QWidget* parent) : FramePlot(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void LikelihoodPlot::setRecognition(const std::vector<Row>& rows, const std::vector<std::string>& classes) {
  rows_ = rows;
  classes_ = classes;
  palette_ = ActionPalette(classes);
  update();
}

void LikelihoodPlot::setTrackCounts(const std::vector<std::pair<int, int>>& counts) {
  counts_ = counts;
  update();
}

void LikelihoodPlot::clear() {
  rows_.clear();
  classes_.clear();
  counts_.clear();
  update();
}

int LikelihoodPlot::maxTrackCount() const {
  int m = 0;
  for (const auto& c : counts_) m = std::max(m, c.second);
  return m;
}

double LikelihoodPlot::safetyFraction() const {
  if (rows_.empty()) return 0.0;
  return double(std::count_if(rows_.begin(), rows_.end(), [](const Row& r) { return r.safety; })) / rows_.size();
}

QRect LikelihoodPlot::plotRect() const { return QRect(kLeft, kTop, std::max(1, width() - kLeft - kRight), kPlotHeight); }

QSize LikelihoodPlot::sizeHint() const { return {600, kTop + kPlotHeight + kModeGap + kModeHeight + 4}; }
QSize LikelihoodPlot::minimumSizeHint() const { return {160, sizeHint().height()}; }

void LikelihoodPlot::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  paintFrame(painter, "p 1", "0");
  const QRect r = plotRect();
  const QFontMetrics fm = painter.fontMetrics();

  painter.setRenderHint(QPainter::Antialiasing, true);
  // The number of tracks, behind the likelihoods, scaled to its own maximum.
  const int max_count = maxTrackCount();
  if (max_count > 0) {
    QPainterPath steps;
    for (size_t i = 0; i < counts_.size(); ++i) {
      const double x = xOfFrame(counts_[i].first);
      const double y = r.bottom() - double(counts_[i].second) / max_count * (r.height() - 1);
      if (i == 0) {
        steps.moveTo(x, y);
      } else {
        steps.lineTo(x, steps.currentPosition().y());
        steps.lineTo(x, y);
      }
    }
    painter.setPen(QPen(QColor(kCount), 1.0));
    painter.drawPath(steps);
    painter.drawText(QRect(r.left(), r.top(), r.width() - 4, fm.height()), Qt::AlignRight | Qt::AlignTop,
                     tr("tracks (max %1)").arg(max_count));
  }
  // One curve per class.
  for (size_t c = 0; c < classes_.size(); ++c) {
    QPainterPath curve;
    bool started = false;
    for (const Row& row : rows_) {
      if (c >= row.likelihood.size()) continue;
      const QPointF p(xOfFrame(row.frame), r.bottom() - std::clamp(row.likelihood[c], 0.0, 1.0) * (r.height() - 1));
      if (!started)
        curve.moveTo(p);
      else
        curve.lineTo(p);
      started = true;
    }
    QColor colour = palette_.colour(classes_[c]);
    if (colour.lightness() < 40) colour = QColor(235, 235, 235);  // screw2's black on the dark plot: white
    painter.setPen(QPen(colour, 1.4));
    painter.drawPath(curve);
  }
  if (rows_.empty()) {
    painter.setPen(QColor(kText));
    painter.drawText(r, Qt::AlignCenter, tr("no recognition (run with a model)"));
  }
  painter.setRenderHint(QPainter::Antialiasing, false);

  // The mode strip.
  const int y = r.bottom() + kModeGap;
  for (size_t i = 0; i < rows_.size(); ++i) {
    const double x0 = xOfFrame(rows_[i].frame);
    const double x1 = i + 1 < rows_.size() ? xOfFrame(rows_[i + 1].frame) : xOfFrame(rows_[i].frame + 1);
    painter.fillRect(QRectF(x0, y, std::max(1.0, x1 - x0), kModeHeight), QColor(rows_[i].safety ? kSafety : kRegular));
  }
  painter.setPen(QColor(kText));
  painter.drawText(QRect(0, y - 3, kLeft - 4, kModeHeight + 6), Qt::AlignRight | Qt::AlignVCenter, tr("mode"));

  paintCursor(painter);
}

}  // namespace triact
