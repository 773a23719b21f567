#include "ui/references_panel.h"

#include <QDir>
#include <QGridLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include "ui/model_document.h"

namespace triact {

ReferencesPanel::ReferencesPanel(ModelDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  caption_ = new QLabel;
  caption_->setWordWrap(true);
  table_ = new QTableWidget(0, 5);
  table_->setObjectName("referencesTable");
  table_->setHorizontalHeaderLabels({tr("state"), tr("sequence"), tr("frames"), tr("points"), tr("name")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setStretchLastSection(true);
  record_ = new QPushButton(tr("Record"));
  record_->setToolTip(tr("Record the selected track over the selected labelled segment as a reference of its action"));
  rename_ = new QPushButton(tr("Rename..."));
  delete_ = new QPushButton(tr("Delete"));
  undo_ = new QPushButton(tr("Undo"));
  redo_ = new QPushButton(tr("Redo"));
  save_ = new QPushButton(tr("Save model"));
  retrain_ = new QPushButton(tr("Retrain"));
  retrain_->setToolTip(tr("Retrain from the project's sequences and recognise the open sequence again"));
  auto* buttons = new QGridLayout;
  buttons->addWidget(record_, 0, 0);
  buttons->addWidget(rename_, 0, 1);
  buttons->addWidget(delete_, 0, 2);
  buttons->addWidget(undo_, 1, 0);
  buttons->addWidget(redo_, 1, 1);
  buttons->addWidget(save_, 1, 2);
  buttons->addWidget(retrain_, 2, 0, 1, 3);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(caption_);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);

  connect(record_, &QPushButton::clicked, this, &ReferencesPanel::recordRequested);
  connect(retrain_, &QPushButton::clicked, this, &ReferencesPanel::retrainRequested);
  connect(save_, &QPushButton::clicked, this, &ReferencesPanel::saveRequested);
  connect(rename_, &QPushButton::clicked, this, [this] {
    const int i = selectedReference();
    if (i < 0) return;
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Rename reference"), tr("Name:"), QLineEdit::Normal,
                                               QString::fromStdString(document_->model().references[i].name), &ok);
    if (ok) renameSelected(name);
  });
  connect(delete_, &QPushButton::clicked, this, &ReferencesPanel::deleteSelected);
  connect(undo_, &QPushButton::clicked, document_->undoStack(), &QUndoStack::undo);
  connect(redo_, &QPushButton::clicked, document_->undoStack(), &QUndoStack::redo);
  connect(document_->undoStack(), &QUndoStack::canUndoChanged, undo_, &QWidget::setEnabled);
  connect(document_->undoStack(), &QUndoStack::canRedoChanged, redo_, &QWidget::setEnabled);
  connect(document_, &ModelDocument::changed, this, &ReferencesPanel::refresh);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    if (!refreshing_) emit previewRequested(selectedReference());
  });
  refresh();
}

int ReferencesPanel::selectedReference() const {
  const auto rows = table_->selectionModel()->selectedRows();
  if (rows.isEmpty()) return -1;
  return table_->item(rows.first().row(), 0)->data(Qt::UserRole).toInt();
}

void ReferencesPanel::selectReference(int index) {
  for (int row = 0; row < table_->rowCount(); ++row)
    if (table_->item(row, 0)->data(Qt::UserRole).toInt() == index) {
      table_->selectRow(row);
      return;
    }
  table_->clearSelection();
}

bool ReferencesPanel::renameSelected(const QString& name) { return document_->renameReference(selectedReference(), name); }

bool ReferencesPanel::deleteSelected() {
  const int i = selectedReference();
  if (i < 0) return false;
  if (!document_->removeReference(i)) {
    emit editRefused(tr("the last reference of %1 cannot be deleted: every state needs one").arg(document_->stateName(i)));
    return false;
  }
  return true;
}

void ReferencesPanel::refresh() {
  const int selected = selectedReference();
  refreshing_ = true;
  table_->setRowCount(0);
  const bool loaded = document_->isLoaded();
  caption_->setText(loaded ? tr("Model %1%2").arg(QDir::toNativeSeparators(document_->dir()),
                                                  document_->isModified() ? tr(" (unsaved)") : QString())
                           : tr("No model open (File > Open project, or open a sequence with the built-in model)"));
  for (QPushButton* b : {record_, rename_, delete_, save_, retrain_}) b->setEnabled(loaded);
  undo_->setEnabled(document_->undoStack()->canUndo());
  redo_->setEnabled(document_->undoStack()->canRedo());
  if (loaded) {
    const auto& refs = document_->model().references;
    table_->setRowCount(static_cast<int>(refs.size()));
    for (int i = 0; i < static_cast<int>(refs.size()); ++i) {
      const auto& r = refs[i];
      const QString cells[] = {document_->stateName(i), QString::fromStdString(r.sequence),
                               QString("%1-%2").arg(r.begin_frame).arg(r.end_frame), QString::number(r.points.size()),
                               QString::fromStdString(r.name)};
      for (int col = 0; col < 5; ++col) {
        auto* item = new QTableWidgetItem(cells[col]);
        if (col == 0) {
          item->setData(Qt::UserRole, i);
          if (r.recorded) item->setToolTip(tr("recorded by a user; kept when the model is retrained"));
        }
        if (r.recorded) {
          QFont f = item->font();
          f.setBold(true);
          item->setFont(f);
        }
        table_->setItem(i, col, item);
      }
    }
  }
  refreshing_ = false;
  if (selected >= 0) selectReference(std::min(selected, table_->rowCount() - 1));
}

}  // namespace triact
