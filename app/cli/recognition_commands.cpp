#include "app/cli/recognition_commands.h"

#include <filesystem>
#include <map>
#include <ostream>

#include "app/cli/progress_printer.h"
#include "app/cli/stop.h"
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

namespace {

// What every training sequence takes from its labelled sequence.
TrainingSequence labelledSequence(const Sequence& seq, const std::string& name) {
  if (!seq.hasTask()) throw Error(seq.path() + ": has no task.yaml; training needs the task's actions");
  if (!seq.hasLabels()) throw Error(seq.path() + ": has no labels.csv; training needs labelled actions");
  TrainingSequence t;
  t.name = name;
  t.task = seq.task();
  t.labels = seq.labels();
  t.up = -seq.rig().cam(0).R.row(1).transpose();
  return t;
}

std::string nameOf(const std::string& dir) {
  const std::string name = fs::path(dir).filename().string();
  return name.empty() ? dir : name;
}

}  // namespace

TrainingSequence trainingSequence(const Sequence& seq, const std::string& results_dir, int window) {
  TrainingSequence t = labelledSequence(seq, nameOf(seq.path()));
  const RunResults results = readRunResults(results_dir);
  std::map<std::pair<int, int>, Eigen::Vector3d> centres;  // frame, track id -> centre
  for (const auto& r : results.tracks) centres[{r.frame, r.track_id}] = r.ellipsoid.center;
  const std::string hand_path = (fs::path(results_dir) / "hand.csv").string();
  std::map<int, std::pair<int, Eigen::Vector3d>> hand_at;  // frame -> the hand's track id and centre
  for (const auto& h : results.hand) {
    auto it = centres.find({h.frame, h.track_id});
    if (it == centres.end())
      throw fileError(hand_path, "frame " + std::to_string(h.frame) + ": track " + std::to_string(h.track_id) +
                                     " is not in tracks.csv");
    t.frames.push_back(h.frame);
    t.times_s.push_back(seq.timeMs(h.frame) / 1000.0);
    t.points.push_back(it->second);
    hand_at[h.frame] = {h.track_id, it->second};
  }
  // The other tracks' windows, every 8th frame, where they are 250 mm or more from the hand.
  std::map<int, std::tuple<std::vector<int>, std::vector<double>, Trajectory>> by_track;
  for (const auto& [key, centre] : centres) {
    auto hand = hand_at.find(key.first);
    if (hand == hand_at.end() || key.second == hand->second.first) continue;  // the hand's own track
    auto& [frames, times, points] = by_track[key.second];
    frames.push_back(key.first);
    times.push_back(seq.timeMs(key.first) / 1000.0);
    points.push_back(centre);
    Window w;
    if (frames.size() % 8 == 0 && (centre - hand->second.second).norm() >= 250.0 &&
        windowAt(frames, times, points, frames.size() - 1, window, 2, w))
      t.others.push_back(std::move(w));
  }
  return t;
}

TrainingSequence truthSequence(const Sequence& seq) {
  TrainingSequence t = labelledSequence(seq, nameOf(seq.path()) + " (ground truth)");
  t.references = false;
  for (const auto& [frame, g] : seq.groundTruth()) {
    if (!g.hasWrist() || !g.fingertip.allFinite()) continue;
    t.frames.push_back(frame);
    t.times_s.push_back(seq.timeMs(frame) / 1000.0);
    t.points.push_back(g.wrist + 0.42 * (g.fingertip - g.wrist));  // the palm's centre
  }
  return t;
}

int runTrain(const TrainCommand& cmd, bool progress, std::ostream& out, std::ostream& err) {
  if (cmd.model.empty()) throw Error("train: --model DIR is required");
  std::vector<TrainingSequence> sequences;
  std::vector<std::shared_ptr<const Sequence>> opened;
  for (const auto& dir : cmd.sequences) {
    const fs::path results = fs::path(dir) / "triact";
    const auto seq = Sequence::open(dir);
    opened.push_back(seq);
    if (!fs::exists(results / "hand.csv") || !fs::exists(results / "tracks.csv")) {
      // No tracking results yet: run stages 1-2 first, and keep what they give.
      PipelineOptions options;
      RunController controller(seq, options, HandSelection{});
      ProgressPrinter printer(err, progress);
      Progress p{printer.callback(), &stopFlag()};
      const RunResult result = controller.run(p);
      printer.finish();
      writeRunResult(results.string(), result, options, dir);
      out << "tracked " << dir << " (" << result.frames << " frames) into " << results.string() << "\n";
    }
    sequences.push_back(trainingSequence(*seq, results.string(), cmd.options.window));
  }
  if (cmd.with_truth)
    for (const auto& seq : opened)
      if (seq->hasGroundTruth()) sequences.push_back(truthSequence(*seq));
  const RecognitionModel model = trainModel(sequences, cmd.options);
  saveModel(cmd.model, model);
  out << "wrote " << cmd.model << ": " << model.states.size() << " states, " << model.references.size()
      << " reference trajectories, from " << model.trained_from.size() << " sequences\n";
  for (size_t s = 0; s < model.states.size(); ++s) {
    int refs = 0;
    for (const auto& r : model.references) refs += r.state == static_cast<int>(s);
    out << "  " << model.states[s].name << ": " << refs << " references, mean "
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
    const fs::path results = cmd.results.empty() ? fs::path(dir) / "triact" : fs::path(cmd.results);
    if (!hasRunResults(results.string()))
      throw Error((results / "tracks.csv").string() + ": is missing; run 'triact run " + dir + "' first");
    std::map<int, std::vector<TrackPosition>> by_frame;
    for (const auto& r : readRunResults(results.string()).tracks) by_frame[r.frame].push_back({r.track_id, r.ellipsoid.center});
    Recogniser recogniser(model, seq->task(), -seq->rig().cam(0).R.row(1).transpose(), cmd.options);
    std::vector<RecognitionFrame> frames;
    const auto all = seq->frames();
    for (size_t i = 0; i < all.size(); ++i) {
      if (stopFlag().load()) throw Error("recognise: stopped; nothing written for " + dir);
      const int f = all[i];
      auto it = by_frame.find(f);
      frames.push_back(recogniser.step(f, seq->timeMs(f) / 1000.0, it == by_frame.end() ? std::vector<TrackPosition>{} : it->second));
      printer.update(i + 1, all.size(), "recognising " + dir);
    }
    writeRecognitionResult(results.string(), model.classNames(), frames, model.window);
    int safety = 0;
    for (const auto& r : frames) safety += r.safety;
    out << "wrote " << results.string() << ": " << frames.size() << " frames, safety mode in " << safety << "\n";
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
    in.name = fs::path(dir).filename().string();
    in.truth = seq->labels();
    const RunResults run = readRunResults(res.string());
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
