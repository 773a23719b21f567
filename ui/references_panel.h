#pragma once
// The reference trajectories of the open model (ModelDocument), one row each: state, the
// sequence and frames it came from, its length, a user's name for it. Buttons record a new one (from the
// selected labelled segment and track: the main window does it), rename, delete, undo and
// redo, save the model and retrain. Selecting a row asks for a preview (the main window
// shows its frames and draws it in the 3D view against the other references of its state).

#include <QWidget>

class QLabel;
class QPushButton;
class QTableWidget;

namespace triact {

class ModelDocument;

class ReferencesPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ReferencesPanel(ModelDocument* document, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  // The selected reference's index in the model (-1: none).
  int selectedReference() const;
  void selectReference(int index);
  bool renameSelected(const QString& name);
  bool deleteSelected();
  QPushButton* recordButton() const { return record_; }
  QPushButton* retrainButton() const { return retrain_; }

 signals:
  void recordRequested();
  void retrainRequested();
  void saveRequested();
  // Reference `index` was selected (-1: the selection was cleared).
  void previewRequested(int index);
  void editRefused(const QString& reason);

 private:
  void refresh();

  ModelDocument* document_;
  QLabel* caption_;
  QTableWidget* table_;
  QPushButton *record_, *rename_, *delete_, *undo_, *redo_, *save_, *retrain_;
  bool refreshing_ = false;
};

}  // namespace triact
