#include "ui/frame_prefetcher.h"

#include <QThreadPool>

#include "core/io/sequence.h"

namespace triact {

FramePrefetcher::FramePrefetcher(QObject* parent) : QObject(parent), pool_(new QThreadPool(this)) {
  // One worker: the machine has few cores and the GUI thread decodes too.
  pool_->setMaxThreadCount(1);
}

FramePrefetcher::~FramePrefetcher() {
  pool_->clear();
  pool_->waitForDone();
}

void FramePrefetcher::shown(const std::shared_ptr<const Sequence>& sequence, int index, int direction) {
  pool_->clear();  // what was asked for before is no longer next
  if (!sequence) return;
  const int step = direction < 0 ? -1 : 1;
  const int n = static_cast<int>(sequence->numFrames());
  for (int k = 1; k <= ahead_; ++k) {
    const int i = index + k * step;
    if (i < 0 || i >= n) break;
    const int frame = sequence->frames()[i];
    pool_->start([sequence, frame] {
      try {
        sequence->images(frame);
        sequence->depth(frame);
      } catch (...) {
        // A broken file is reported when the frame is shown, by the GUI thread.
      }
    });
  }
}

void FramePrefetcher::waitForDone() { pool_->waitForDone(); }

}  // namespace triact
