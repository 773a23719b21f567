#include "app/cli/tracking_commands.h"

#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "app/cli/progress_printer.h"
#include "app/cli/recognition_commands.h"
#include "app/cli/stop.h"
#include "core/eval/tracking_eval.h"
#include "core/eval/tracking_events.h"
#include "core/io/csv.h"
#include "core/io/run_results.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace fs = std::filesystem;

namespace triact::cli {

Eigen::Vector3d parsePoint(const std::string& text, const std::string& option) {
  const auto fields = splitCsvLine(text);
  Eigen::Vector3d p;
  if (fields.size() != 3) throw Error(option + " '" + text + "': expected X,Y,Z in mm");
  for (int k = 0; k < 3; ++k) {
    const auto v = parseDouble(fields[k]);
    if (!v) throw Error(option + " '" + text + "': '" + fields[k] + "' is not a number");
    p[k] = *v;
  }
  return p;
}

std::string defaultWristModelPath() {
  const fs::path file = fs::path(TRIACT_RESOURCE_DIR) / "hand" / "wrist_model.yaml.gz";
  return fs::exists(file) ? file.string() : std::string();
}

void setWristModel(PipelineOptions& options, const std::string& value) {
  options.wrist_model.reset();
  options.wrist_model_path.clear();
  if (value == "none") return;
  const std::string path = value.empty() ? defaultWristModelPath() : value;
  if (path.empty()) return;
  options.wrist_model = std::make_shared<WristModel>(WristModel::load(path));
  options.wrist_model_path = path;
}

int runTrainWrist(const TrainWristCommand& cmd, bool progress, std::ostream& out, std::ostream& err) {
  if (cmd.out.empty()) throw Error("train-wrist: --out FILE is required");
  if (!(cmd.max_error_mm > 0.0)) throw Error("train-wrist: --max-error must be > 0");
  PipelineOptions options = cmd.options;
  options.wrist_model.reset();  // learn the error of the uncorrected estimate
  options.wrist_samples = true;
  const WristGrid grid;
  std::vector<Eigen::VectorXd> features;
  std::vector<Eigen::Vector3d> errors;
  std::vector<std::string> names;
  double before = 0.0;
  std::ostringstream samples;  // --samples
  samples << "sequence,frame,learned,error_x,error_y,error_z";
  for (int k = 0; k < grid.features(); ++k) samples << ",f" << k;
  samples << '\n';
  ProgressPrinter printer(err, progress);
  Progress p{printer.callback(), &stopFlag()};
  for (const auto& dir : cmd.sequences) {
    const auto seq = Sequence::open(dir);
    for (const auto& w : seq->warnings()) err << "triact: warning: " << w << "\n";
    if (!seq->hasGroundTruth()) throw Error(dir + ": has no groundtruth.csv with the wrist to learn from");
    const RunResult result = RunController(seq, options, HandSelection{}).run(p);
    Rig rig = seq->rig();
    rig.up = result.up;  // the up the run resolved: the wrist model's axes are its upright cam0's
    const Eigen::Matrix3d cam0_R = rig.uprightCam0().R;
    const auto& truth = seq->groundTruth();
    size_t used = 0;
    for (const auto& s : result.wrist_samples) {
      const auto it = truth.find(s.frame);
      if (it == truth.end() || !it->second.hasWrist() || s.features.size() != grid.features()) continue;
      const Eigen::Vector3d error = cam0_R * (it->second.wrist - s.raw_wrist);
      if (!cmd.samples.empty()) {
        samples << seq->name() << ',' << s.frame << ',' << (error.norm() < cmd.max_error_mm ? 1 : 0);
        for (int k = 0; k < 3; ++k) samples << ',' << error[k];
        for (int k = 0; k < s.features.size(); ++k) samples << ',' << s.features[k];
        samples << '\n';
      }
      if (error.norm() >= cmd.max_error_mm) continue;
      features.push_back(s.features);
      errors.push_back(error);
      before += error.norm();
      ++used;
    }
    printer.finish();
    out << dir << ": " << used << " of " << result.wrist_samples.size() << " frames with a hand learned from\n";
    names.push_back(seq->name());
  }
  Eigen::MatrixXd x(static_cast<long>(features.size()), grid.features()), y(static_cast<long>(errors.size()), 3);
  for (size_t i = 0; i < features.size(); ++i) {
    x.row(static_cast<long>(i)) = features[i].transpose();
    y.row(static_cast<long>(i)) = errors[i].transpose();
  }
  WristModel model = WristModel::fit(grid, x, y, cmd.forest);
  model.trained_from = names;
  double after = 0.0;
  for (size_t i = 0; i < features.size(); ++i) after += (errors[i] - model.correction(features[i])).norm();
  model.save(cmd.out);
  if (!cmd.samples.empty()) writeFileAtomic(cmd.samples, samples.str());
  const double n = std::max<double>(1.0, static_cast<double>(features.size()));
  out << "wrote " << cmd.out << ": " << features.size() << " frames, mean wrist error on them "
      << formatNumber(std::round(10.0 * before / n) / 10) << " -> " << formatNumber(std::round(10.0 * after / n) / 10)
      << " mm\n";
  return 0;
}

int runRun(const RunCommand& cmd, bool progress, std::ostream& out, std::ostream& err) {
  HandSelection hand;
  if (!cmd.hand_at.empty()) {
    hand.mode = HandSelection::Mode::kPoint;
    hand.point = parsePoint(cmd.hand_at, "--hand-at");
  } else if (cmd.hand != "auto") {
    hand.mode = HandSelection::Mode::kPoint;
    hand.point = parsePoint(cmd.hand, "--hand");
  }
  const auto seq = Sequence::open(cmd.sequence);
  for (const auto& w : seq->warnings()) err << "triact: warning: " << w << "\n";
  const std::string dir = cmd.out.empty() ? (fs::path(cmd.sequence) / "triact").string() : cmd.out;
  if (fs::absolute(dir) == fs::absolute(cmd.sequence)) throw Error("run: --out must not be the sequence folder itself");
  // Stage 3 with the given model, or the built-in one when the sequence's task fits it.
  std::shared_ptr<const RecognitionModel> model;
  if (cmd.model != "none") {
    const std::string model_dir = cmd.model.empty() ? defaultModelDir() : cmd.model;
    if (!model_dir.empty()) {
      auto loaded = std::make_shared<RecognitionModel>(loadModel(model_dir));
      if (modelFitsSequence(*loaded, *seq)) {
        model = loaded;
      } else if (!cmd.model.empty()) {
        throw Error(cmd.model + ": trained for another task than " + cmd.sequence + "'s task.yaml (actions " +
                    joinCsv(loaded->task.cycle) + "); train one with: triact train SEQ... --model DIR");
      } else {
        err << "triact: note: no recognition: the built-in model's task does not fit " << cmd.sequence
            << "'s; train one with triact train\n";
      }
    }
  }
  PipelineOptions options = cmd.options;
  setWristModel(options, cmd.wrist_model);
  RunController controller(seq, options, hand, model);
  ProgressPrinter printer(err, progress);
  Progress p{printer.callback(), &stopFlag()};
  const RunResult result = controller.run(p);
  printer.finish();
  writeRunResult(dir, result, options, cmd.sequence);
  int reinit = 0;
  for (const auto& h : result.hand) reinit += h.reinit;
  out << "wrote " << dir << ": " << result.frames << " frames in " << formatNumber(std::round(result.seconds * 10) / 10)
      << " s (" << formatNumber(std::round(10.0 * result.frames / std::max(1e-9, result.seconds)) / 10) << " fps), hand in "
      << result.hand.size() << " frames, " << reinit << " re-initialisations";
  if (model) {
    int safety = 0;
    for (const auto& r : result.recognition) safety += r.safety;
    out << ", safety mode in " << safety << " of " << result.recognition.size() << " frames";
  }
  out << "\n";
  return 0;
}

int runEval(const EvalCommand& cmd, std::ostream& out, std::ostream& err) {
  std::vector<TrackingScore> scores;
  std::vector<std::pair<std::string, std::vector<TrackingEvent>>> events;  // with --events, per sequence
  std::string partial;  // the runs that processed only part of their sequence
  for (const auto& dir : cmd.sequences) {
    const auto seq = Sequence::open(dir);
    if (!seq->hasGroundTruth()) throw Error(dir + ": has no groundtruth.csv to score against");
    const fs::path results = fs::path(dir) / (cmd.results.empty() ? "triact" : cmd.results);
    const std::string hand = (results / "hand.csv").string();
    if (!fs::exists(hand)) throw Error(hand + ": is missing; run 'triact run " + dir + "' first");
    // A run with --max-frames is scored over the frames it processed.
    const int run_frames = readRunFrames(results.string());
    const int last = lastRunFrame(run_frames, seq->frames());
    GroundTruth truth = seq->groundTruth();
    truth.erase(truth.upper_bound(last), truth.end());
    if (!seq->frames().empty() && last < seq->frames().back())
      partial += "  " + seq->name() + ": the run processed " + std::to_string(run_frames) + " of " +
                 std::to_string(seq->frames().size()) + " frames; scored over those\n";
    std::map<int, bool> hidden;  // where cam0 did not see the true hand, when the sequence has its depth
    if (seq->numDepthFrames() > 0)
      hidden = handHiddenInCam0(truth, seq->rig().cam(0), [&seq](int frame) { return seq->depth(frame); });
    scores.push_back(scoreTracking(seq->name(), readHandCsv(hand), truth, segmentsUpTo(seq->labels(), last), hidden));
    if (cmd.events) {
      const RunResults run = readRunResults(results.string());
      events.emplace_back(seq->name(), mergedEvents(trackingEvents(run, truth), handHiddenEvents(hidden, run, truth)));
    }
  }
  out << "Tracking of the working hand (the paper's Fig. 5): distance of the estimated wrist to the ground truth\n";
  out << formatTrackingScores(scores) << partial;
  RecognitionScore recognition;
  const bool has_recognition = scoreRecognitionOf(cmd.sequences, cmd.results.empty() ? "triact" : cmd.results, recognition);
  if (has_recognition) {
    out << "\nRecognition of the working actions (the paper's Table 1)\n" << formatRecognitionScore(recognition);
  }
  for (const auto& [name, list] : events) {
    out << "\nEvents of " << name << " (" << list.size() << ")\n";
    for (const auto& e : list)
      out << "  frame " << e.frame << "  " << trackingEventKindName(e.kind) << ": " << e.text << "\n";
  }
  if (!cmd.json.empty()) {
    nlohmann::json j;
    if (has_recognition) j["recognition"] = recognition.toJson();
    for (const auto& s : scores) j["tracking"].push_back(s.toJson());
    if (!scores.empty()) j["tracking_summary"] = summarizeTracking(scores).toJson();
    for (const auto& [name, list] : events) {
      nlohmann::json& of = j["events"][name];
      of = nlohmann::json::array();
      for (const auto& e : list)
        of.push_back({{"frame", e.frame}, {"kind", trackingEventKindName(e.kind)}, {"text", e.text}});
    }
    writeFileAtomic(cmd.json, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace triact::cli
