#pragma once
// What the recogniser saw, against frame, like the paper's Fig. 7: the likelihood of each
// class (recognition.csv's p_<class>, in the action's colour), a strip below with the mode
// (safety red, regular green) and the number of tracks of each frame as a grey step line
// on a scale of its own (right). A cursor at the current frame; clicking or dragging asks
// for the frame under the mouse. The x axis is HandErrorPlot's and LabelLanes' (same
// margins), so all three line up. Drawn with QPainter.

#include <QWidget>
#include <string>
#include <vector>

#include "ui/action_palette.h"
#include "ui/frame_plot.h"

namespace triact {

class LikelihoodPlot : public FramePlot {
  Q_OBJECT

 public:
  struct Row {
    int frame = 0;
    bool safety = false;
    std::vector<double> likelihood;  // one per class
  };

  explicit LikelihoodPlot(QWidget* parent = nullptr);

  // `rows` by frame; `classes` names the likelihoods (and colours them).
  void setRecognition(const std::vector<Row>& rows, const std::vector<std::string>& classes);
  // (frame, number of tracks), by frame.
  void setTrackCounts(const std::vector<std::pair<int, int>>& counts);
  void clear();

  const std::vector<Row>& rows() const { return rows_; }
  const std::vector<std::pair<int, int>>& trackCounts() const { return counts_; }
  int maxTrackCount() const;
  // The fraction of rows in safety mode (0 without rows).
  double safetyFraction() const;

  QRect plotRect() const override;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<Row> rows_;
  std::vector<std::string> classes_;
  ActionPalette palette_;
  std::vector<std::pair<int, int>> counts_;
};

}  // namespace triact
