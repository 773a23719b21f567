#pragma once
// The ground-truth labels of the open sequence while a user edits them: the segments, an
// undo stack that holds every edit, the live labelling with a key per action, a recovery
// file written every few seconds while there are unsaved edits, and the explicit save to
// SEQ/labels.csv (atomic, the previous file kept as labels.csv.bak). No Qt widget: the
// label lanes and the main window drive it, and tests can too.

#include <QObject>
#include <QString>
#include <string>
#include <vector>

#include "core/io/label_edits.h"
#include "core/io/labels.h"
#include "core/io/task.h"

class QTimer;
class QUndoStack;

namespace triact {

class LabelDocument : public QObject {
  Q_OBJECT

 public:
  explicit LabelDocument(QObject* parent = nullptr);
  ~LabelDocument() override;

  // Starts editing the labels of the sequence in `sequence_dir` (read from its labels.csv
  // by the caller): clears the undo stack and the live labelling. Nothing is written.
  void reset(const QString& sequence_dir, const Task& task, const std::vector<Segment>& segments);
  // Nothing open: no file, no segments.
  void close();
  bool isOpen() const { return !sequence_dir_.isEmpty(); }

  const std::vector<Segment>& segments() const { return segments_; }
  const Task& task() const { return task_; }
  QUndoStack* undoStack() const { return undo_; }
  bool isModified() const;  // edits since the last save (or since reset)

  // Replaces the segments by `segments` as one undoable edit called `text`. Checked first
  // (checkLabels); an invalid list or one equal to the current changes nothing and
  // returns false.
  bool apply(const std::vector<Segment>& segments, const QString& text);

  // Live labelling (LiveLabeller): a key for `action` at frame `frame`, the current frame
  // moving to `frame`, the key that ends the open segment. Each press is one undoable edit,
  // and the frames labelled after it until the next key belong to that same edit.
  void press(const std::string& action, int frame);
  void advanceTo(int frame);
  void finish(int frame);
  bool isLiveOpen() const { return live_.isOpen(); }
  const LiveLabeller& live() const { return live_; }

  QString labelsPath() const;    // SEQ/labels.csv
  QString recoveryPath() const;  // SEQ/labels.csv.autosave
  // Writes labels.csv (the old one kept as .bak), removes the recovery file, marks the
  // labels saved. Throws triact::Error when the file cannot be written (nothing changes).
  void save();
  // Writes the recovery file now when there are edits it does not hold yet.
  void autosave();
  // The recovery interval, ms (default 3000).
  void setAutosaveInterval(int ms);
  // Whether a recovery file from an earlier session lies beside `sequence_dir`'s labels.
  static bool hasRecovery(const QString& sequence_dir);
  // Takes the recovery file's labels as an unsaved (and undoable) edit. Throws
  // triact::Error when it cannot be read; nothing changes then.
  void recover();
  // Removes the recovery file (the user chose to discard it, or the labels were saved).
  void discardRecovery();

 signals:
  // The segments changed (an edit, undo, redo, recovery or reset).
  void changed();
  // Saved, or edited after a save: what a title bar's "*" shows.
  void modifiedChanged(bool modified);

 private:
  class EditCommand;
  void setSegments(const std::vector<Segment>& segments);
  // Applies `segments` into the undo stack's last live edit when the live labelling is still
  // in it, else as a new edit.
  void applyLive(const std::vector<Segment>& segments, const QString& text, bool new_edit);

  QString sequence_dir_;
  Task task_;
  std::vector<Segment> segments_;
  QUndoStack* undo_;
  QTimer* autosave_timer_;
  LiveLabeller live_;
  int live_session_ = 0;         // which press the live edits belong to
  bool autosave_pending_ = false;  // edits the recovery file does not hold
};

}  // namespace triact
