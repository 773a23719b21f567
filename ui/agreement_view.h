#pragma once
// How well the run's recognised segments agree with the labels as they stand: frame
// accuracy and segmental edit score above a table of the paper's Table 1 per class (true
// segments N, RR, WER), scored by core/eval as `triact eval` does. Updated whenever either
// side changes, so a user sees at once what an edit of the labels does to the scores.

#include <QWidget>
#include <string>
#include <vector>

#include "core/eval/recognition_eval.h"
#include "core/io/labels.h"

class QLabel;
class QTableWidget;

namespace triact {

class AgreementView : public QWidget {
  Q_OBJECT

 public:
  explicit AgreementView(QWidget* parent = nullptr);

  // Scores `recognised` against `labels`; `time_ms` gives the offsets their unit. With no
  // recognised segments or no labels it shows why there is no score.
  void setSegments(const std::vector<Segment>& labels, const std::vector<Segment>& recognised,
                   const std::vector<std::string>& classes, const std::map<int, double>& time_ms);
  void clear();
  // The score before a change (a retrained model), shown beside the current one until
  // clearPrevious().
  void setPrevious(const RecognitionScore& score);
  void clearPrevious();
  bool hasPrevious() const { return has_previous_; }

  bool hasScore() const { return has_score_; }
  const RecognitionScore& score() const { return score_; }
  QLabel* summary() const { return summary_; }
  QTableWidget* table() const { return table_; }

 private:
  QLabel* summary_;
  QTableWidget* table_;
  void showScore();

  RecognitionScore score_, previous_;
  bool has_score_ = false, has_previous_ = false;
};

}  // namespace triact
