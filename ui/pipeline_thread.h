#pragma once
// The worker thread of a run from the GUI (COLMAP's ControllerThread): runs core's
// RunController over a sequence and writes its results with writeRunResult, away from the
// GUI thread, which it reaches only through queued signals. stop() sets the controller's
// stop flag; a stopped run writes nothing.

#include <QString>
#include <QThread>
#include <atomic>
#include <memory>
#include <string>

#include "core/pipeline/run_controller.h"

namespace triact {

class PipelineThread : public QThread {
  Q_OBJECT

 public:
  // Runs stages 1-2 over `sequence` (and stage 3 with `model`, when given) and writes the
  // results into `out_dir`.
  PipelineThread(std::shared_ptr<const Sequence> sequence, const PipelineOptions& options,
                 std::shared_ptr<const RecognitionModel> model, const std::string& out_dir,
                 const HandSelection& hand = {}, QObject* parent = nullptr);
  // Stops a run still going and waits for it: a thread must not outlive its QThread.
  ~PipelineThread() override;

  // Asks the run to stop at the next frame; thread-safe.
  void stop() { stop_ = true; }
  bool stopRequested() const { return stop_.load(); }
  const std::string& outDir() const { return out_dir_; }
  // How often the results so far are sent (partialResults), ms; 0: after every frame.
  void setPartialInterval(int ms) { partial_interval_ms_ = ms; }

 signals:
  // From the worker: `done` of `total` frames (what: the stage).
  void progressed(int done, int total, const QString& what);
  // From the worker: the tracks and the hand so far, every partialInterval ms.
  void partialResults(std::shared_ptr<const triact::RunResults> so_far);  // qualified: the registered name
  // Exactly one of these ends a run. succeeded: the results are written (`frames` frames in
  // `seconds` s); cancelled: stop() was called and nothing is written; failed: the run or
  // the writing threw (`message` names the file and the problem).
  void succeeded(int frames, double seconds);
  void cancelled();
  void failed(const QString& message);

 protected:
  void run() override;

 private:
  std::shared_ptr<const Sequence> sequence_;
  PipelineOptions options_;
  HandSelection hand_;
  std::shared_ptr<const RecognitionModel> model_;
  std::string out_dir_;
  std::atomic<bool> stop_{false};
  int partial_interval_ms_ = 500;
};

}  // namespace triact

// Sent across threads in a queued signal.
Q_DECLARE_METATYPE(std::shared_ptr<const triact::RunResults>)
