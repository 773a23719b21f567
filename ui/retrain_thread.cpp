#include "ui/retrain_thread.h"

#include <exception>

#include "core/io/sequence.h"
#include "core/pipeline/run_controller.h"

namespace triact {

RetrainThread::RetrainThread(const Project& project, const RecognitionModel& keep_from,
                             std::shared_ptr<const Sequence> sequence, const std::string& results_dir,
                             const PipelineOptions& options, QObject* parent)
    : QThread(parent),
      project_(project),
      keep_from_(keep_from),
      sequence_(std::move(sequence)),
      results_dir_(results_dir),
      options_(options) {}

RetrainThread::~RetrainThread() {
  stop();
  wait();
}

void RetrainThread::run() {
  try {
    const Progress progress{[this](std::size_t done, std::size_t total, const std::string& what) {
                              emit progressed(static_cast<int>(done), static_cast<int>(total),
                                              QString::fromStdString(what));
                            },
                            &stop_};
    TrainingOptions options;
    options.window = keep_from_.window;
    notes_.clear();
    const auto log = [this](TrainingMessage kind, const std::string& text) {
      if (kind == TrainingMessage::kNote) notes_.push_back(text);
    };
    model_ = trainFromSequences(project_.sequences, options, /*with_truth=*/true, options_, progress, log, &keep_from_);
    if (stop_) {
      emit cancelled();
      return;
    }
    const auto frames =
        recogniseTracks(*sequence_, readRunResults(results_dir_), model_, options_.recognition, progress);
    if (stop_) {
      emit cancelled();
      return;
    }
    // Both written only when both are done: a stopped retrain changes nothing on disk.
    saveModel(project_.model, model_);
    writeRecognitionResult(
        results_dir_, model_.classNames(), frames, model_.window,
        segmentTask(model_, sequence_->rig().frame_interval_ms, options_.recognition.min_interruption_s));
    emit succeeded();
  } catch (const std::exception& e) {
    if (stop_)
      emit cancelled();
    else
      emit failed(QString::fromStdString(e.what()));
  }
}

}  // namespace triact
