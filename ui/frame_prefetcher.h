#pragma once
// Loads the frames the user is likely to show next (the next few in the direction of
// motion) into the sequence's image cache on a worker thread, so that playing and scrubbing
// find them decoded. Sequence's cache is thread-safe; a frame asked for while it is being
// prefetched is simply decoded twice at worst. A new request drops the ones not yet started.

#include <QObject>
#include <memory>

class QThreadPool;

namespace triact {

class Sequence;

class FramePrefetcher : public QObject {
  Q_OBJECT

 public:
  explicit FramePrefetcher(QObject* parent = nullptr);
  // Waits for the frame being loaded (a worker must not outlive what it reads into).
  ~FramePrefetcher() override;

  // Frame index `index` of `sequence` is shown, having moved by `direction` (+1 forward,
  // -1 back, 0 a jump): the next `ahead` frames that way are loaded (forward after a jump).
  void shown(const std::shared_ptr<const Sequence>& sequence, int index, int direction);
  void setAhead(int frames) { ahead_ = frames; }
  int ahead() const { return ahead_; }
  // Waits until nothing is being loaded (tests, benchmarks).
  void waitForDone();

 private:
  QThreadPool* pool_;
  int ahead_ = 6;
};

}  // namespace triact
