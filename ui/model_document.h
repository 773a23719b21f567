#pragma once
// The recognition model open in the workbench while a user edits its reference
// trajectories: record one from a track, rename, delete, each undoable, and save the model
// folder. Retraining replaces the whole model (setModel), keeping the recorded references.

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "core/recognition/model.h"

class QUndoStack;

namespace triact {

class ModelDocument : public QObject {
  Q_OBJECT

 public:
  explicit ModelDocument(QObject* parent = nullptr);

  // Reads the model in `dir`; throws triact::Error (and keeps what was open) when it cannot.
  void load(const QString& dir);
  // Takes `model` as the model of folder `dir` (a retrained one: saved already).
  void setModel(const RecognitionModel& model, const QString& dir);
  void close();
  bool isLoaded() const { return loaded_; }
  const QString& dir() const { return dir_; }
  const RecognitionModel& model() const { return model_; }
  QUndoStack* undoStack() const { return undo_; }
  bool isModified() const;

  // Undoable edits of the references; an index out of range does nothing (false), and so
  // does removing the last reference of a state (a model needs one per state).
  void addReference(const ReferenceTrajectory& reference);
  bool renameReference(int index, const QString& name);
  bool removeReference(int index);
  // The state's name of reference `index` ("" when out of range).
  QString stateName(int index) const;

  // Writes the model folder. Throws triact::Error when it cannot.
  void save();

 signals:
  void changed();

 private:
  class ReferencesCommand;
  void setReferences(const std::vector<ReferenceTrajectory>& references);
  void push(std::vector<ReferenceTrajectory> after, const QString& text);

  RecognitionModel model_;
  QString dir_;
  bool loaded_ = false;
  QUndoStack* undo_;
};

}  // namespace triact
