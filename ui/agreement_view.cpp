#include "ui/agreement_view.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace triact {

AgreementView::AgreementView(QWidget* parent) : QWidget(parent) {
  summary_ = new QLabel;
  summary_->setObjectName("agreementSummary");
  summary_->setWordWrap(true);
  table_ = new QTableWidget(0, 4);
  table_->setObjectName("agreementTable");
  table_->setHorizontalHeaderLabels({tr("class"), tr("N"), tr("RR %"), tr("WER %")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(summary_);
  layout->addWidget(table_, 1);
  setFixedWidth(330);
  clear();
}

void AgreementView::clear() {
  has_score_ = false;
  score_ = {};
  table_->setRowCount(0);
  table_->hide();  // an empty table says nothing
  summary_->setText(tr("Agreement: no labels or no recognition yet"));
}

void AgreementView::setSegments(const std::vector<Segment>& labels, const std::vector<Segment>& recognised,
                                const std::vector<std::string>& classes, const std::map<int, double>& time_ms) {
  if (labels.empty() || recognised.empty()) {
    clear();
    summary_->setText(labels.empty() ? tr("Agreement: nothing labelled yet")
                                     : tr("Agreement: the run has no recognition (Run > Run pipeline with a model)"));
    return;
  }
  RecognitionInput input;
  input.name = "open sequence";
  input.truth = labels;
  input.recognised = recognised;
  input.time_ms = time_ms;
  score_ = scoreRecognition({input}, classes);
  has_score_ = true;
  showScore();
}

void AgreementView::setPrevious(const RecognitionScore& score) {
  previous_ = score;
  has_previous_ = true;
  if (has_score_) showScore();
}

void AgreementView::clearPrevious() {
  has_previous_ = false;
  if (has_score_) showScore();
}

void AgreementView::showScore() {
  table_->show();
  const auto was = [&](double now, double before, bool known) {
    QString text = QString::number(now, 'f', 1);
    if (has_previous_ && known) text += tr(" (was %1)").arg(before, 0, 'f', 1);
    return text;
  };
  summary_->setText(tr("Run vs labels: frame accuracy %1 %, edit score %2")
                        .arg(was(100.0 * score_.frameAccuracy(), 100.0 * previous_.frameAccuracy(), true))
                        .arg(was(score_.edit_score, previous_.edit_score, true)));
  table_->setRowCount(static_cast<int>(score_.classes.size()));
  for (int row = 0; row < static_cast<int>(score_.classes.size()); ++row) {
    const std::string& c = score_.classes[row];
    const ClassScore& s = score_.per_class.at(c);
    const auto old = previous_.per_class.find(c);
    const bool known = old != previous_.per_class.end() && old->second.total > 0;
    const ClassScore before = known ? old->second : ClassScore{};
    const auto percent = [&](double now, double then) { return s.total ? was(100.0 * now, 100.0 * then, known) : QString("-"); };
    const QString cells[] = {QString::fromStdString(c), QString::number(s.total), percent(s.rr(), before.rr()),
                             percent(s.wer(), before.wer())};
    for (int col = 0; col < 4; ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (col > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(row, col, item);
    }
  }
}

}  // namespace triact
