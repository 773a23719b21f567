#include "ui/label_document.h"

#include <QDir>
#include <QFile>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>

#include "core/util/error.h"

namespace triact {

// One edit: the segments before and after it. Live labelling pushes one per frame that goes
// by; those of one key press merge into a single edit.
class LabelDocument::EditCommand : public QUndoCommand {
 public:
  EditCommand(LabelDocument* document, std::vector<Segment> before, std::vector<Segment> after, const QString& text,
              int live_session)
      : QUndoCommand(text),
        document_(document),
        before_(std::move(before)),
        after_(std::move(after)),
        live_session_(live_session) {}

  void redo() override { document_->setSegments(after_); }
  void undo() override {
    document_->live_.cancel();  // a key's segment that was undone is not stretched further
    document_->setSegments(before_);
  }
  int id() const override { return live_session_ > 0 ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const EditCommand*>(other);
    if (o->live_session_ != live_session_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  LabelDocument* document_;
  std::vector<Segment> before_, after_;
  int live_session_;
};

LabelDocument::LabelDocument(QObject* parent)
    : QObject(parent), undo_(new QUndoStack(this)), autosave_timer_(new QTimer(this)) {
  autosave_timer_->setSingleShot(true);
  autosave_timer_->setInterval(3000);
  connect(autosave_timer_, &QTimer::timeout, this, &LabelDocument::autosave);
  connect(undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

LabelDocument::~LabelDocument() = default;

void LabelDocument::reset(const QString& sequence_dir, const Task& task, const std::vector<Segment>& segments) {
  autosave_timer_->stop();
  autosave_pending_ = false;
  live_.cancel();
  sequence_dir_ = sequence_dir;
  task_ = task;
  undo_->clear();  // clean again
  segments_ = segments;
  emit changed();
  emit modifiedChanged(false);
}

void LabelDocument::close() { reset(QString(), Task::defaultTask(), {}); }

bool LabelDocument::isModified() const { return !undo_->isClean(); }

void LabelDocument::setSegments(const std::vector<Segment>& segments) {
  segments_ = segments;
  autosave_pending_ = true;
  if (!autosave_timer_->isActive()) autosave_timer_->start();
  emit changed();
}

bool LabelDocument::apply(const std::vector<Segment>& segments, const QString& text) {
  if (!isOpen() || segments == segments_) return false;
  try {
    checkLabels(segments, task_, "labels");
  } catch (const Error&) {
    return false;
  }
  live_.cancel();
  undo_->push(new EditCommand(this, segments_, segments, text, 0));
  return true;
}

void LabelDocument::applyLive(const std::vector<Segment>& segments, const QString& text, bool new_edit) {
  if (new_edit) ++live_session_;
  if (segments == segments_) return;
  undo_->push(new EditCommand(this, segments_, segments, text, live_session_));
}

void LabelDocument::press(const std::string& action, int frame) {
  if (!isOpen() || !task_.isKnownLabel(action)) return;
  const auto next = live_.press(segments_, action, frame);
  applyLive(next, tr("Label %1 from frame %2").arg(QString::fromStdString(action)).arg(frame), true);
}

void LabelDocument::advanceTo(int frame) {
  if (!live_.isOpen()) return;
  applyLive(live_.advance(segments_, frame), QString(), false);
}

void LabelDocument::finish(int frame) {
  if (!live_.isOpen()) return;
  applyLive(live_.finish(segments_, frame), QString(), false);
}

QString LabelDocument::labelsPath() const { return QDir(sequence_dir_).filePath("labels.csv"); }
QString LabelDocument::recoveryPath() const { return QDir(sequence_dir_).filePath("labels.csv.autosave"); }

void LabelDocument::save() {
  if (!isOpen()) return;
  writeLabels(labelsPath().toStdString(), segments_, /*keep_backup=*/true);
  undo_->setClean();
  discardRecovery();
}

void LabelDocument::autosave() {
  autosave_timer_->stop();
  if (!isOpen() || !autosave_pending_) return;
  autosave_pending_ = false;
  if (!isModified()) {
    discardRecovery();  // undone back to what is saved
    return;
  }
  try {
    writeLabels(recoveryPath().toStdString(), segments_);
  } catch (const Error&) {
    // The next edit tries again; the labels are still in memory.
    autosave_pending_ = true;
  }
}

void LabelDocument::setAutosaveInterval(int ms) { autosave_timer_->setInterval(ms); }

bool LabelDocument::hasRecovery(const QString& sequence_dir) {
  return QFile::exists(QDir(sequence_dir).filePath("labels.csv.autosave"));
}

void LabelDocument::recover() {
  const auto segments = readLabels(recoveryPath().toStdString(), task_);
  if (!apply(segments, tr("Recover unsaved labels"))) discardRecovery();  // nothing lost
}

void LabelDocument::discardRecovery() {
  autosave_pending_ = false;
  if (isOpen()) QFile::remove(recoveryPath());
}

}  // namespace triact
