#include "app/cli/recognition_commands.h"

#include <filesystem>
#include <map>
#include <ostream>

#include "app/cli/progress_printer.h"
#include "app/cli/stop.h"
#include "app/cli/tracking_commands.h"
#include "core/io/csv.h"
#include "core/io/run_results.h"
#include "core/io/sequence.h"
#include "core/pipeline/run_controller.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace fs = std::filesystem;

namespace triact::cli {


std::string defaultModelDir() {
  const fs::path dir = fs::path(TRIACT_RESOURCE_DIR) / "model";
  return fs::exists(dir / "model.json") ? dir.string() : std::string();
}

int runTrain(const TrainCommand& cmd, bool progress, std::ostream& out, std::ostream& err) {
  if (cmd.model.empty()) throw Error("train: --model DIR is required");
  // A sequence without a run's tracks is tracked as `triact run` would track it.
  PipelineOptions tracking;
  setWristModel(tracking, cmd.wrist_model);
  ProgressPrinter printer(err, progress);
  Progress p{printer.callback(), &stopFlag()};
  const RecognitionModel model = trainFromSequences(
      cmd.sequences, cmd.options, cmd.with_truth, tracking, p, [&](TrainingMessage kind, const std::string& text) {
        printer.finish();
        out << (kind == TrainingMessage::kNote ? "note: " : "") << text << "\n";
      });
  printer.finish();
  saveModel(cmd.model, model);
  out << "wrote " << cmd.model << ": " << model.states.size() << " states, " << model.references.size()
      << " reference trajectories, from " << model.trained_from.size() << " sequences\n";
  for (size_t s = 0; s < model.states.size(); ++s) {
    int refs = 0;
    for (const auto& r : model.references) refs += r.state == static_cast<int>(s);
    out << "  " << model.states[s].name << ": " << refs << (refs == 1 ? " reference" : " references") << ", mean "
        << formatNumber(std::round(model.states[s].duration_s * 100) / 100) << " s\n";
  }
  return 0;
}

int runRecognise(const RecogniseCommand& cmd, bool progress, std::ostream& out, std::ostream& err) {
  const std::string model_dir = cmd.model.empty() ? defaultModelDir() : cmd.model;
  if (model_dir.empty()) throw Error("recognise: no --model given and no built-in model in resources/model");
  const RecognitionModel model = loadModel(model_dir);
  ProgressPrinter printer(err, progress);
  for (size_t k = 0; k < cmd.sequences.size(); ++k) {
    const std::string& dir = cmd.sequences[k];
    const auto seq = Sequence::open(dir);
    if (!seq->hasTask()) throw Error(dir + ": recognition needs task.yaml (the task's actions and their locations)");
    const fs::path results = fs::path(dir) / (cmd.results.empty() ? "triact" : cmd.results);
    if (!hasRunResults(results.string()))
      throw Error((results / "tracks.csv").string() + ": is missing; run 'triact run " + dir +
                  (cmd.results.empty() ? "" : " --out " + results.string()) + "' first");
    Progress p{[&](size_t done, size_t total, const std::string& what) { printer.update(done, total, what); },
               &stopFlag()};
    RunResults tracks = readRunResults(results.string());
    fs::path written = results;
    if (cmd.true_hand) {
      tracks = withTrueHand(*seq, std::move(tracks));
      written = results / "true-hand";
      createDirectories(written.string());
    }
    const auto frames = recogniseTracks(*seq, tracks, model, cmd.options, p);
    if (cmd.true_hand) {
      // With the hand they were recognised from, so that the folder is a run's results of its own.
      writeTracksCsv((written / "tracks.csv").string(), tracks.tracks);
      writeHandCsv((written / "hand.csv").string(), tracks.hand);
    }
    writeRecognitionResult(written.string(), model.classNames(), frames, model.window,
                           segmentTask(model, seq->rig().frame_interval_ms, cmd.options.min_interruption_s));
    int safety = 0;
    for (const auto& r : frames) safety += r.safety;
    out << "wrote " << written.string() << ": " << frames.size() << " frames, safety mode in " << safety << "\n";
  }
  printer.finish();
  return 0;
}

bool scoreRecognitionOf(const std::vector<std::string>& sequences, const std::string& results, RecognitionScore& score) {
  std::vector<RecognitionInput> inputs;
  std::vector<std::string> classes;
  for (const auto& dir : sequences) {
    const fs::path res = fs::path(dir) / results;
    if (!fs::exists(res / "segments.csv")) continue;
    const auto seq = Sequence::open(dir);
    if (!seq->hasLabels()) throw Error(dir + ": has no labels.csv to score the recognition against");
    RecognitionInput in;
    in.name = seq->name();
    const RunResults run = readRunResults(res.string());
    in.truth = segmentsUpTo(seq->labels(), lastRunFrame(run.frames, seq->frames()));  // what the run covered
    in.recognised = run.segments;
    for (int f : seq->frames()) in.time_ms[f] = seq->timeMs(f);
    for (const auto& r : run.recognition) in.safety[r.frame] = r.safety;
    if (classes.empty()) classes = seq->task().classNames();
    inputs.push_back(std::move(in));
  }
  if (inputs.empty()) return false;
  score = scoreRecognition(inputs, classes);
  return true;
}

}  // namespace triact::cli
