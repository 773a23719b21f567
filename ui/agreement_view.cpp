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
  setFixedWidth(260);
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
  table_->show();
  summary_->setText(tr("Run vs labels: frame accuracy %1 %, edit score %2")
                        .arg(100.0 * score_.frameAccuracy(), 0, 'f', 1)
                        .arg(score_.edit_score, 0, 'f', 1));
  table_->setRowCount(static_cast<int>(score_.classes.size()));
  for (int row = 0; row < static_cast<int>(score_.classes.size()); ++row) {
    const std::string& c = score_.classes[row];
    const ClassScore& s = score_.per_class.at(c);
    const auto percent = [&](double v) { return s.total ? QString::number(100.0 * v, 'f', 1) : QString("-"); };
    const QString cells[] = {QString::fromStdString(c), QString::number(s.total), percent(s.rr()), percent(s.wer())};
    for (int col = 0; col < 4; ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (col > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(row, col, item);
    }
  }
}

}  // namespace triact
