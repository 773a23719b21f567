#pragma once
// The worker thread of Retrain (references panel): trains a model from a project's
// labelled sequences, keeping the references a user recorded, writes it into the project's
// model folder, then runs stage 3 again over the open sequence's tracks and writes its
// recognition results. Like PipelineThread, it reaches the GUI only through queued signals.

#include <QString>
#include <QThread>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/pipeline/project.h"
#include "core/pipeline/recognition_run.h"

namespace triact {

class RetrainThread : public QThread {
  Q_OBJECT

 public:
  // `results_dir`: the open sequence's results (tracks.csv), where recognition goes, with
  // `options` (the run options a user set, as Run pipeline uses them; also how a project's
  // sequence without a run's tracks is tracked for training).
  RetrainThread(const Project& project, const RecognitionModel& keep_from, std::shared_ptr<const Sequence> sequence,
                const std::string& results_dir, const PipelineOptions& options, QObject* parent = nullptr);
  ~RetrainThread() override;
  void stop() { stop_ = true; }
  // The new model, once succeeded was sent.
  const RecognitionModel& model() const { return model_; }
  // What training said of the sequences on the way (as `triact train` prints it: frames it
  // left out where the hand was lost, tracks made with other options), once succeeded was sent.
  const std::vector<std::string>& notes() const { return notes_; }

 signals:
  void progressed(int done, int total, const QString& what);
  void succeeded();
  void cancelled();
  void failed(const QString& message);

 protected:
  void run() override;

 private:
  Project project_;
  RecognitionModel keep_from_, model_;
  std::vector<std::string> notes_;
  std::shared_ptr<const Sequence> sequence_;
  std::string results_dir_;
  PipelineOptions options_;
  std::atomic<bool> stop_{false};
};

}  // namespace triact
