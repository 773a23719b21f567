#include "app/cli/commands.h"

#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <opencv2/core.hpp>
#include <ostream>
#include <sstream>

#include "app/cli/progress_printer.h"
#include "app/cli/bench_command.h"
#include "app/cli/sceneflow_commands.h"
#include "app/cli/recognition_commands.h"
#include "app/cli/tracking_commands.h"
#include "app/cli/stop.h"
#include "core/io/csv.h"
#include "core/io/sequence.h"
#include "core/pipeline/option_table.h"
#include "core/pipeline/scene_up.h"
#include "core/synth/generator.h"
#include "core/util/error.h"

namespace fs = std::filesystem;

namespace triact::cli {

namespace {

std::string fixed(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  v = std::round(v * scale) / scale + 0.0;  // + 0.0: no "-0.0" for values that round to zero
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

// `triact info SEQ`: validates the sequence and prints what it holds.
int runInfo(const std::string& dir, bool check_images, bool progress, std::ostream& out, std::ostream& err) {
  const auto seq = Sequence::open(dir);
  const Rig& rig = seq->rig();
  const auto& frames = seq->frames();
  const int span = frames.back() - frames.front() + 1;
  out << "sequence:   " << dir << "\n";
  out << "frames:     " << frames.size() << " (" << frames.front() << "-" << frames.back() << ", "
      << (span - static_cast<int>(frames.size())) << " dropped), "
      << fixed((seq->timeMs(frames.back()) - seq->timeMs(frames.front())) / 1000.0, 2) << " s, "
      << (seq->hasFrameTimes() ? "times from frames.csv" : "every " + fixed(rig.frame_interval_ms, 1) + " ms") << "\n";
  for (int c = 0; c < kNumCameras; ++c) {
    const Camera& cam = rig.cam(c);
    out << "cam" << c << ":       " << cam.width << "x" << cam.height << ", f = " << fixed(cam.fx(), 1) << "/"
        << fixed(cam.fy(), 1) << " px, " << (cam.hasDistortion() ? "distortion" : "no distortion") << ", centre ["
        << fixed(cam.center().x(), 1) << ", " << fixed(cam.center().y(), 1) << ", " << fixed(cam.center().z(), 1)
        << "] mm\n";
  }
  out << "baselines:  cam0-cam1 " << fixed(rig.baseline(0, 1), 1) << " mm (" << partnerDirection(rig, 1)
      << " cam0), cam0-cam2 " << fixed(rig.baseline(0, 2), 1) << " mm (" << partnerDirection(rig, 2)
      << " cam0)\n";
  const SceneUp up = sceneUp(*seq);
  out << "up:         [" << fixed(up.up.x(), 3) << ", " << fixed(up.up.y(), 3) << ", " << fixed(up.up.z(), 3) << "] ("
      << (up.source == "rig.yaml"    ? "rig.yaml"
          : up.source == "estimated" ? "estimated from the scene; set up in rig.yaml if it is wrong"
                                     : "not found in the scene: cam0's image up; set up in rig.yaml")
      << "), cam0's image turned " << fixed(uprightRoll(rig.cam(0), up.up) * 180.0 / 3.14159265358979323846, 1)
      << " deg from upright\n";
  out << "task:       " << (seq->hasTask() ? "task.yaml" : "default (no task.yaml)") << ", cycle";
  for (const auto& a : seq->task().cycle) out << " " << a;
  out << "\n";
  out << "optional:   frames.csv " << (seq->hasFrameTimes() ? "yes" : "no") << ", groundtruth.csv "
      << (seq->hasGroundTruth() ? std::to_string(seq->groundTruth().size()) + " rows" : "no") << ", labels.csv "
      << (seq->hasLabels() ? std::to_string(seq->labels().size()) + " segments" : "no") << ", depth/cam0 "
      << (seq->numDepthFrames() ? std::to_string(seq->numDepthFrames()) + " frames" : "no") << "\n";
  for (const auto& w : seq->warnings()) err << "triact: warning: " << w << "\n";
  if (!check_images) {
    out << "images:     not checked (--no-images)\n";
    return 0;
  }
  ProgressPrinter printer(err, progress);
  Progress p;
  p.callback = printer.callback();
  p.stop = &stopFlag();
  const auto problems = seq->checkImages(p);
  printer.finish();
  if (!problems.empty()) {
    err << "triact: " << problems.front();
    if (problems.size() > 1) err << " (and " << problems.size() - 1 << " more problems)";
    err << "\n";
    return 1;
  }
  out << "images:     " << frames.size() * 3 + seq->numDepthFrames() << " checked, all valid\n";
  return 0;
}

void addSynthOptions(CLI::App* cmd, synth::SynthOptions* o) {
  cmd->add_option("--seed", o->seed, "Random seed (same seed, same sequence)")->capture_default_str();
  cmd->add_option("--frames", o->frames, "Number of frame triples")->capture_default_str();
  cmd->add_option("--first-frame", o->first_frame, "Number of the first frame")->capture_default_str();
  cmd->add_option("--person", o->person, "Which worker (any integer)")->capture_default_str();
  cmd->add_option("--viewpoint", o->viewpoint, "Which rig pose (0: frontal, 2.7 m)")->capture_default_str();
  cmd->add_option("--distance", o->distance_mm, "Override the viewpoint's distance, mm (1000-6000)");
  cmd->add_option("--yaw", o->yaw_deg, "Added yaw, degrees")->capture_default_str();
  cmd->add_option("--width", o->width, "Image width, px")->capture_default_str();
  cmd->add_option("--height", o->height, "Image height, px")->capture_default_str();
  cmd->add_option("--focal", o->focal_px, "Focal length, px (default: 800 per 640 px of width)");
  cmd->add_option("--baseline", o->baseline_mm, "Baselines cam0-cam1 and cam0-cam2, mm")->capture_default_str();
  cmd->add_option("--interval", o->frame_interval_ms, "Time between frames, ms (10-1000)")->capture_default_str();
  cmd->add_option_function<double>(
         "--fps", [o](const double& fps) { o->frame_interval_ms = fps > 0.0 ? 1000.0 / fps : 0.0; },
         "Frame rate, frames per second (instead of --interval)")
      ->excludes("--interval");
  cmd->add_option_function<std::string>(
         "--partner-side",
         [o](const std::string& side) { o->partner_left = side == "left"; }, "Where cam1 lies in cam0's image")
      ->check(CLI::IsMember({"right", "left"}))
      ->default_str("right");
  cmd->add_option_function<std::string>(
         "--vertical-partner",
         [o](const std::string& side) { o->partner_above = side == "above"; }, "Where cam2 lies in cam0's image")
      ->check(CLI::IsMember({"below", "above"}))
      ->default_str("below");
  cmd->add_option("--roll", o->roll_deg,
                  "The rig turned about cam0's optical axis, degrees (180: upside down; the image turns clockwise)")
      ->capture_default_str();
  cmd->add_flag("--no-up{false}", o->write_up, "Leave the world's up direction out of rig.yaml (estimated from the scene)");
  cmd->add_option("--noise", o->noise_sigma, "Sensor noise sigma, grey levels")->capture_default_str();
  cmd->add_option("--contrast", o->contrast, "Contrast factor (< 1 is harder)")->capture_default_str();
  cmd->add_option("--interruptions", o->interruptions,
                  "Interruptions, each after an action at a random time (-1: one per 30 s; each needs " +
                      formatNumber(synth::kSecondsPerInterruption) + " s, plus " +
                      formatNumber(synth::kInterruptionRoomS) + " s at the end)")
      ->capture_default_str();
  cmd->add_option("--distractors", o->distractors, "Moving background objects, 0-3")->capture_default_str();
  cmd->add_option("--drop-rate", o->drop_rate, "Fraction of dropped frames")->capture_default_str();
  cmd->add_flag("--ideal-rig", o->ideal_rig, "No lens distortion, mis-alignment or gain differences");
  cmd->add_flag("--no-depth{false}", o->write_depth, "Do not write depth/cam0");
}

// The tunable options of the table the workbench's Options panel uses too (only `group`'s,
// unless null), as flags of `cmd`, each within its field's range; `apply` sets a given value.
void addTableOptions(CLI::App* cmd, const char* group,
                     const std::function<void(const PipelineOptionField&, double)>& apply) {
  for (const PipelineOptionField& f : pipelineOptionFields()) {
    if (group && std::string(group) != f.group) continue;
    const std::string flag = std::string("--") + f.flag;
    const double value = f.get(PipelineOptions{});
    CLI::Option* option = nullptr;
    switch (f.kind) {
      case PipelineOptionField::Kind::kInt:
        option = cmd->add_option_function<int>(flag, [apply, &f](const int& v) { apply(f, v); }, f.help);
        option->default_str(std::to_string(static_cast<int>(value)));
        break;
      case PipelineOptionField::Kind::kBool:
        option = cmd->add_option_function<bool>(flag, [apply, &f](const bool& v) { apply(f, v); }, f.help);
        option->default_str(value != 0.0 ? "1" : "0");
        break;
      case PipelineOptionField::Kind::kDouble:
        option = cmd->add_option_function<double>(flag, [apply, &f](const double& v) { apply(f, v); }, f.help);
        option->default_str(formatNumber(value));
        break;
    }
    // The field's range, as the Options panel's spin boxes have it: a value outside is a usage error.
    if (f.kind != PipelineOptionField::Kind::kBool) {
      const std::string range = formatNumber(f.min) + " to " + formatNumber(f.max);
      option->check(CLI::Validator(
          [&f, range](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str()) return std::string();  // not a number: the option's parse says so
            return v < f.min || v > f.max ? "expected " + range + ", got " + text : std::string();
          },
          range));
    }
  }
}

}  // namespace

int runCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"Triact: 3D tracking and recognition of working actions seen by a trinocular camera"};
  app.name(args.empty() ? "triact" : fs::path(args[0]).filename().string());
  app.require_subcommand(1);
  bool progress = false;
  app.add_flag("--progress", progress, "Show progress on stderr even when it is not a terminal");

  std::string info_dir;
  bool no_images = false;
  auto* info = app.add_subcommand("info", "Validate a sequence and print what it holds (exit 0 only if valid)");
  info->add_option("SEQ", info_dir, "Sequence folder")->required();
  info->add_flag("--no-images", no_images, "Do not read and check every image");
  info->add_flag("--progress", progress, "Show progress on stderr");

  std::string synth_dir;
  synth::SynthOptions synth_options;
  auto* synth = app.add_subcommand("synth", "Generate one synthetic trinocular sequence with ground truth");
  synth->add_option("OUT", synth_dir, "Output folder")->required();
  addSynthOptions(synth, &synth_options);
  synth->add_flag("--progress", progress, "Show progress on stderr");

  std::string set_dir;
  double set_scale = 1.0;
  auto* set = app.add_subcommand("synth-set", "Generate the benchmark set: OUT/track_* (9), OUT/train_* (2), OUT/test_* (20), OUT/rig_* (6)");
  set->add_option("OUT", set_dir, "Output folder")->required();
  set->add_option("--scale", set_scale, "Shorten every sequence by this factor (0-1], for quick runs")->capture_default_str();
  set->add_flag("--progress", progress, "Show progress on stderr");

  SceneFlowCommand sceneflow_cmd;
  auto* sceneflow = app.add_subcommand("sceneflow", "Stage 1 (scene flow, moving objects): one frame's cloud as PLY, or the "
                                                    "stereo and detection figures of sequences against their ground truth");
  sceneflow->add_option("SEQ", sceneflow_cmd.sequences, "Sequence folders")->required();
  sceneflow->add_option("--frame", sceneflow_cmd.frame, "Process this frame only (and the one before it)");
  sceneflow->add_option("--ply", sceneflow_cmd.ply, "With --frame: write the frame's points with velocities as PLY");
  sceneflow->add_option("--every", sceneflow_cmd.every, "Score every k-th frame (faster)")->capture_default_str();
  sceneflow->add_option("--json", sceneflow_cmd.json, "Write the figures as JSON");
  sceneflow->add_option("--flow", sceneflow_cmd.flow, "Optical flow: dis or tvl1")->capture_default_str();
  sceneflow
      ->add_option("--flow-finest-scale", sceneflow_cmd.options.flow.dis_finest_scale,
                   "DIS optical flow's finest pyramid level (-1: the preset's, 2; 1 is finer)")
      ->check(CLI::Range(-1, 4))
      ->capture_default_str();
  sceneflow->add_option("--moving-speed", sceneflow_cmd.options.moving_speed_mm_s, "Moving points: faster than this, mm/s")
      ->capture_default_str();
  sceneflow->add_option("--cluster-min-change", sceneflow_cmd.options.cluster_min_change,
                        "Moving points whose image changed less than this (times the noise) form no objects (0: off)")
      ->capture_default_str();
  sceneflow->add_option("--max-semi-axis", sceneflow_cmd.options.clustering.max_semi_axis_mm,
                        "Objects longer than twice this are split, mm")->capture_default_str();
  sceneflow->add_option("--min-points", sceneflow_cmd.options.clustering.min_points, "Smallest object, points")
      ->capture_default_str();
  sceneflow->add_option("--downsample", sceneflow_cmd.options.stereo.downsample, "Stereo at 1/N resolution (1, 2, 4)")
      ->capture_default_str();
  sceneflow->add_flag("--progress", progress, "Show progress on stderr");

  RunCommand run_cmd;
  auto* run = app.add_subcommand("run", "Run the pipeline (scene flow, 3D tracking of all moving objects and the hand, "
                                        "recognition of the working actions) and write tracks.csv, hand.csv, "
                                        "recognition.csv, segments.csv, options.yaml to SEQ/triact/");
  run->add_option("SEQ", run_cmd.sequence, "Sequence folder")->required();
  run->add_option("--out", run_cmd.out, "Results folder (default SEQ/triact)");
  run->add_option("--hand", run_cmd.hand, "auto (track nearest the first ground-truth wrist) or X,Y,Z in mm")
      ->capture_default_str();
  run->add_option("--hand-at", run_cmd.hand_at, "The hand is the track nearest X,Y,Z (mm) in the first frame");
  run->add_option("--model", run_cmd.model,
                  "Recognition model folder (stage 3; default: resources/model, trained on the benchmark set's "
                  "training sequences, when the sequence's task fits it; 'none': stages 1-2 only)");
  run->add_option("--wrist-model", run_cmd.wrist_model,
                  "The wrist estimate's learned correction (default: resources/hand/wrist_model.yaml.gz, trained with "
                  "triact train-wrist on synthetic sequences of their own; 'none': uncorrected)");
  run->add_flag("--hand-trace", run_cmd.options.hand_trace,
                "Also write hand_trace.csv: the hand's step in every frame (its palm before, the flow's step, where "
                "its mean shift converged, the checks that held or cut it, the palm after, its axis, the wrist "
                "before and after the wrist model), to see why a hand was lost");
  // The tunable options, from the table the workbench's Options panel uses too.
  addTableOptions(run, nullptr, [&run_cmd](const PipelineOptionField& f, double v) { f.set(run_cmd.options, v); });
  run->add_flag("--progress", progress, "Show progress on stderr");

  TrainWristCommand train_wrist_cmd;
  auto* train_wrist = app.add_subcommand(
      "train-wrist",
      "Learn the wrist estimate's correction from sequences with ground truth (runs stages 1-2 on each)");
  train_wrist->add_option("SEQ", train_wrist_cmd.sequences, "Sequence folders with groundtruth.csv")->required();
  train_wrist
      ->add_option("--out", train_wrist_cmd.out,
                   "The wrist model file to write (OpenCV YAML; gzipped when it ends in .gz)")
      ->required();
  train_wrist->add_option("--trees", train_wrist_cmd.forest.trees, "Trees per forest (one forest per axis)")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  train_wrist->add_option("--depth", train_wrist_cmd.forest.max_depth, "Depth of each tree")
      ->capture_default_str()
      ->check(CLI::Range(1, 30));
  train_wrist->add_option("--min-samples", train_wrist_cmd.forest.min_samples, "Samples a node needs to be split")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  train_wrist
      ->add_option("--max-error", train_wrist_cmd.max_error_mm,
                   "Frames whose estimate is farther off than this (a lost hand) are not learned from, mm")
      ->capture_default_str();
  train_wrist->add_option("--samples", train_wrist_cmd.samples,
                          "Also write every frame's sample (sequence, frame, learned, error in cam0's axes, features) "
                          "as CSV");
  addTableOptions(train_wrist, nullptr,
                  [&train_wrist_cmd](const PipelineOptionField& f, double v) { f.set(train_wrist_cmd.options, v); });
  train_wrist->add_flag("--progress", progress, "Show progress on stderr");

  EvalCommand eval_cmd;
  auto* eval = app.add_subcommand("eval", "Score earlier runs against ground truth (tracking table, the paper's Fig. 5)");
  eval->add_option("SEQ", eval_cmd.sequences, "Sequence folders with results in SEQ/triact/")->required();
  eval->add_option("--json", eval_cmd.json, "Write the scores as JSON");
  eval->add_option("--results", eval_cmd.results,
                   "The results folder inside each SEQ, e.g. triact/true-hand (default: triact)");
  eval->add_flag("--events", eval_cmd.events,
                 "Also list each run's events, as the workbench's event list does (hand error, unseen, "
                 "re-initialised, jumps, tracks born or deleted near the hand, the true hand hidden in cam0, the palm "
                 "behind its mean shift with a run's --hand-trace)");

  TrainCommand train_cmd;
  auto* train = app.add_subcommand("train", "Learn the recognition model (classifiers, reference trajectories, state "
                                            "durations) from labelled sequences; tracks them first when needed");
  train->add_option("SEQ", train_cmd.sequences, "Labelled sequence folders (labels.csv, task.yaml)")->required();
  train->add_option("--model", train_cmd.model, "Model folder to write")->required();
  train->add_option("--window", train_cmd.options.window, "Window W, time steps")->capture_default_str();
  train->add_option("--trees", train_cmd.options.forest.trees, "Trees per classifier")->capture_default_str();
  train->add_option("--wrist-model", train_cmd.wrist_model,
                    "How a sequence without a run's tracks is tracked first: the wrist model, as for run (default: "
                    "resources/hand/wrist_model.yaml.gz; 'none': uncorrected)");
  train->add_option("--with-truth", train_cmd.with_truth,
                    "Also learn the classifiers from the ground-truth hand where there is one (1/0)")
      ->capture_default_str();
  train
      ->add_option("--noisy-copies", train_cmd.options.noisy_copies,
                   "... and from this many copies of it with a simulated tracking error")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  train
      ->add_option("--lost-hand", train_cmd.options.lost_hand_mm,
                   "... and leave out the frames where the run's hand lies farther than this from the true wrist, "
                   "mm (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));

  RecogniseCommand recognise_cmd;
  auto* recognise = app.add_subcommand("recognise", "Stage 3 alone over the tracks of an earlier run (SEQ/triact/tracks.csv): "
                                                    "writes recognition.csv and segments.csv");
  recognise->add_option("SEQ", recognise_cmd.sequences, "Sequence folders with results in SEQ/triact/")->required();
  recognise->add_option("--model", recognise_cmd.model, "Recognition model folder (default: resources/model)");
  recognise->add_option("--results", recognise_cmd.results,
                        "The results folder inside each SEQ whose tracks it reads and where it writes, e.g. the --out "
                        "of a run (default: triact)");
  // The recogniser's options, from the same table as run's.
  addTableOptions(recognise, "Recognition", [&recognise_cmd](const PipelineOptionField& f, double v) {
    PipelineOptions o;
    o.recognition = recognise_cmd.options;
    f.set(o, v);
    recognise_cmd.options = o.recognition;
  });
  recognise->add_flag("--true-hand", recognise_cmd.true_hand,
                      "Recognise from the ground truth's hand instead of the tracked one (stage 3 without the "
                      "tracking's error); writes SEQ/<results>/true-hand/, keeps the run's own results");

  int bench_frames = 40;
  auto* bench = app.add_subcommand("bench", "Speed of each stage on the built-in synthetic scene (ms per frame triple)");
  bench->add_option("--frames", bench_frames, "Frame triples to time")->capture_default_str();
  // What an option of stages 1-2 costs: the same flags as run's.
  PipelineOptions bench_options;
  for (const char* group : {"Scene flow", "Tracking", "Hand"})
    addTableOptions(bench, group, [&bench_options](const PipelineOptionField& f, double v) { f.set(bench_options, v); });

  StereoPairCommand pair_cmd;
  auto* pair = app.add_subcommand("stereo-pair", "Disparity of a rectified pair with the project's matcher, as a "
                                                 "Middlebury PFM (no match = inf)");
  pair->add_option("LEFT", pair_cmd.left, "Left image")->required();
  pair->add_option("RIGHT", pair_cmd.right, "Right image")->required();
  pair->add_option("--out", pair_cmd.out, "Output PFM file")->required();
  pair->add_option("--max-disparity", pair_cmd.max_disparity, "Largest disparity searched + 1, px")->capture_default_str();
  pair->add_option("--min-disparity", pair_cmd.min_disparity, "Smallest disparity searched, px")->capture_default_str();

  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    err << app.get_name() << ": error: " << e.what() << " (see --help)\n";
    return 1;
  }
  const bool show_progress = progress || stderrIsTerminal();
  try {
    if (*info) return runInfo(info_dir, !no_images, show_progress, out, err);
    // Long work with progress on stderr and the stop flag of SIGINT.
    auto withProgress = [&](const std::function<void(const Progress&)>& work) {
      ProgressPrinter printer(err, show_progress);
      work(Progress{printer.callback(), &stopFlag()});
    };
    if (*synth) {
      withProgress([&](const Progress& p) { synth::generateSequence(synth_dir, synth_options, p); });
      out << "wrote " << synth_dir << "\n";
      return 0;
    }
    if (*sceneflow) return runSceneFlow(sceneflow_cmd, show_progress, out, err);
    if (*run) return runRun(run_cmd, show_progress, out, err);
    if (*eval) return runEval(eval_cmd, out, err);
    if (*train) return runTrain(train_cmd, show_progress, out, err);
    if (*train_wrist) return runTrainWrist(train_wrist_cmd, show_progress, out, err);
    if (*recognise) return runRecognise(recognise_cmd, show_progress, out, err);
    if (*bench) return runBench(bench_frames, bench_options, out, err);
    if (*pair) return runStereoPair(pair_cmd, out, err);
    if (*set) {
      withProgress([&](const Progress& p) { synth::generateBenchmarkSet(set_dir, set_scale, p); });
      out << "wrote the benchmark set to " << set_dir << "\n";
      return 0;
    }
  } catch (const Error& e) {
    err << app.get_name() << ": " << e.what() << "\n";
    return 1;
  } catch (const cv::Exception& e) {
    err << app.get_name() << ": OpenCV error: " << e.err << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << app.get_name() << ": " << e.what() << "\n";
    return 1;
  }
  return 1;
}

}  // namespace triact::cli
