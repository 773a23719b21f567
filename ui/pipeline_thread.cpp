#include "ui/pipeline_thread.h"

#include <QElapsedTimer>
#include <exception>

namespace triact {

PipelineThread::PipelineThread(std::shared_ptr<const Sequence> sequence, const PipelineOptions& options,
                               std::shared_ptr<const RecognitionModel> model, const std::string& out_dir,
                               const HandSelection& hand, QObject* parent)
    : QThread(parent),
      sequence_(std::move(sequence)),
      options_(options),
      hand_(hand),
      model_(std::move(model)),
      out_dir_(out_dir) {
  qRegisterMetaType<std::shared_ptr<const RunResults>>();
}

PipelineThread::~PipelineThread() {
  stop();
  wait();
}

void PipelineThread::run() {
  try {
    RunController controller(sequence_, options_, hand_, model_);
    QElapsedTimer since_partial;
    since_partial.start();
    controller.setFrameCallback([this, &since_partial](const RunResult& so_far) {
      if (since_partial.elapsed() < partial_interval_ms_) return;
      since_partial.restart();
      emit partialResults(std::make_shared<const RunResults>(toRunResults(so_far)));
    });
    const Progress progress{[this](std::size_t done, std::size_t total, const std::string& what) {
                              emit progressed(static_cast<int>(done), static_cast<int>(total),
                                              QString::fromStdString(what));
                            },
                            &stop_};
    const RunResult result = controller.run(progress);
    // A stop asked for after the last frame still leaves nothing written.
    if (stopRequested()) {
      emit cancelled();
      return;
    }
    writeRunResult(out_dir_, result, options_, sequence_->path());
    emit succeeded(result.frames, result.seconds);
  } catch (const std::exception& e) {
    // The controller throws triact::Error when stopped; anything else is a real failure.
    if (stopRequested())
      emit cancelled();
    else
      emit failed(QString::fromStdString(e.what()));
  }
}

}  // namespace triact
