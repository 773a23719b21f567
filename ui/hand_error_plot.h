#pragma once
// The hand's error against frame (the paper's Fig. 5): the distance from the run's wrist
// estimate (hand.csv) to the ground-truth wrist, with its mean and a threshold as lines and
// a cursor at the current frame. When the run recognised actions, a strip below shows the
// recognised action of each frame as coloured bands, over a second row of the true labels.
// Clicking (or dragging) asks for the frame under the mouse. Drawn with QPainter.

#include <QWidget>
#include <string>
#include <vector>

#include "core/io/labels.h"
#include "ui/frame_plot.h"

namespace triact {

class HandErrorPlot : public FramePlot {
  Q_OBJECT

 public:
  struct Point {
    int frame = 0;
    double error_mm = 0.0;
  };

  explicit HandErrorPlot(QWidget* parent = nullptr);

  // One point per frame with both a hand estimate and a ground-truth wrist, by frame.
  void setErrors(const std::vector<Point>& points);
  // The recognised segments and the true ones (either may be empty); `classes` fixes the
  // colour of each action, so both rows use the same colours.
  void setActions(const std::vector<Segment>& recognised, const std::vector<Segment>& truth,
                  const std::vector<std::string>& classes);
  // Forgets the errors and the actions.
  void clear();
  void setThreshold(double threshold_mm);

  const std::vector<Point>& points() const { return points_; }
  double meanError() const { return mean_; }  // 0 when there are no points
  double threshold() const { return threshold_; }
  bool hasActions() const { return !recognised_.empty() || !truth_.empty(); }
  const std::vector<Segment>& recognisedSegments() const { return recognised_; }
  const std::vector<Segment>& trueSegments() const { return truth_; }
  // The colour of `action`'s bands (grey for an action of none of the classes).
  QColor actionColour(const std::string& action) const;

  // The area of the error curve.
  QRect plotRect() const override;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  int bandsHeight() const;
  double yOfError(double error_mm) const;
  double maxError() const;

  std::vector<Point> points_;
  double mean_ = 0.0;
  double threshold_ = 100.0;  // mm
  std::vector<Segment> recognised_, truth_;
  std::vector<std::string> classes_;
};

}  // namespace triact
