#include "ui/model_document.h"

#include <QDir>
#include <QUndoCommand>
#include <QUndoStack>

namespace triact {

class ModelDocument::ReferencesCommand : public QUndoCommand {
 public:
  ReferencesCommand(ModelDocument* document, std::vector<ReferenceTrajectory> before,
                    std::vector<ReferenceTrajectory> after, const QString& text)
      : QUndoCommand(text), document_(document), before_(std::move(before)), after_(std::move(after)) {}
  void redo() override { document_->setReferences(after_); }
  void undo() override { document_->setReferences(before_); }

 private:
  ModelDocument* document_;
  std::vector<ReferenceTrajectory> before_, after_;
};

ModelDocument::ModelDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {}

void ModelDocument::load(const QString& dir) {
  RecognitionModel model = loadModel(QDir::cleanPath(dir).toStdString());  // throws first
  setModel(model, dir);
}

void ModelDocument::setModel(const RecognitionModel& model, const QString& dir) {
  model_ = model;
  dir_ = dir;
  loaded_ = true;
  undo_->clear();
  emit changed();
}

void ModelDocument::close() {
  model_ = {};
  dir_.clear();
  loaded_ = false;
  undo_->clear();
  emit changed();
}

bool ModelDocument::isModified() const { return !undo_->isClean(); }

void ModelDocument::setReferences(const std::vector<ReferenceTrajectory>& references) {
  model_.references = references;
  emit changed();
}

void ModelDocument::push(std::vector<ReferenceTrajectory> after, const QString& text) {
  undo_->push(new ReferencesCommand(this, model_.references, std::move(after), text));
}

void ModelDocument::addReference(const ReferenceTrajectory& reference) {
  if (!loaded_) return;
  auto after = model_.references;
  after.push_back(reference);
  push(std::move(after), tr("Record reference"));
}

bool ModelDocument::renameReference(int index, const QString& name) {
  if (index < 0 || index >= static_cast<int>(model_.references.size())) return false;
  if (model_.references[index].name == name.toStdString()) return false;
  auto after = model_.references;
  after[index].name = name.trimmed().toStdString();
  push(std::move(after), tr("Rename reference"));
  return true;
}

bool ModelDocument::removeReference(int index) {
  if (index < 0 || index >= static_cast<int>(model_.references.size())) return false;
  // Every state keeps one reference: a model without would not load again.
  int of_state = 0;
  for (const auto& r : model_.references) of_state += r.state == model_.references[index].state;
  if (of_state < 2) return false;
  auto after = model_.references;
  after.erase(after.begin() + index);
  push(std::move(after), tr("Delete reference"));
  return true;
}

QString ModelDocument::stateName(int index) const {
  if (index < 0 || index >= static_cast<int>(model_.references.size())) return {};
  const int s = model_.references[index].state;
  return s >= 0 && s < static_cast<int>(model_.states.size()) ? QString::fromStdString(model_.states[s].name) : QString();
}

void ModelDocument::save() {
  saveModel(QDir::cleanPath(dir_).toStdString(), model_);
  undo_->setClean();
}

}  // namespace triact
