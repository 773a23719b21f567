#include "core/pipeline/run_controller.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <map>
#include <sstream>

#include "core/io/csv.h"
#include "core/io/labels.h"
#include "core/io/yaml.h"
#include "core/pipeline/recognition_run.h"
#include "core/pipeline/scene_up.h"
#include "core/recognition/features.h"
#include "core/recognition/segments.h"
#include "core/util/error.h"

namespace triact {

RunController::RunController(std::shared_ptr<const Sequence> sequence, const PipelineOptions& options,
                             const HandSelection& hand, std::shared_ptr<const RecognitionModel> model)
    : sequence_(std::move(sequence)), options_(options), hand_(hand), model_(std::move(model)) {
  options_.check();
}

std::optional<int> HandHandover::update(const RecognitionFrame& frame, int hand_track) {
  const bool working = !frame.safety && frame.track_id >= 0 && frame.track_id != hand_track &&
                       frame.action != kTransfer && frame.action != kUnknown;
  if (!working || steps_ <= 0) {
    track_ = -1;
    count_ = 0;
    return std::nullopt;
  }
  if (frame.track_id != track_) {
    track_ = frame.track_id;
    count_ = 0;
  }
  if (++count_ < steps_) return std::nullopt;
  track_ = -1;
  count_ = 0;
  return frame.track_id;
}

ArrivalHandover::ArrivalHandover(const PipelineOptions& options, Task task)
    : radius_(options.arrival_handover_mm),
      far_(options.arrival_handover_far_mm),
      max_(options.arrival_handover_max_mm),
      steps_(options.arrival_handover_steps),
      task_(std::move(task)) {}

std::optional<int> ArrivalHandover::update(const std::vector<Track>& tracks, int hand_track,
                                           const RecognitionFrame& frame) {
  if (!(radius_ > 0.0) || task_.actions.empty()) return std::nullopt;
  const Track* hand = nullptr;
  for (const auto& t : tracks)
    if (t.id == hand_track) hand = &t;
  const bool lost = hand && frame.safety && nearestLocationDistance(hand->ellipsoid.center, task_) > far_;
  lost_steps_ = lost ? lost_steps_ + 1 : 0;
  unknown_.push_back(frame.action == kUnknown);
  if (static_cast<int>(unknown_.size()) > steps_) unknown_.pop_front();
  // Most of those frames without a known action: a hand that plugs in safety mode (the
  // class not clearly ahead) is not lost.
  const bool unknown = 2 * std::count(unknown_.begin(), unknown_.end(), true) >= steps_;
  std::optional<int> to;
  for (const auto& t : tracks) {
    if (t.id == hand_track || arrived_.count(t.id) || nearestLocationDistance(t.ellipsoid.center, task_) > radius_)
      continue;
    arrived_.insert(t.id);
    if (lost_steps_ >= steps_ && unknown && (t.ellipsoid.center - hand->ellipsoid.center).norm() <= max_ && !to)
      to = t.id;
  }
  // The spell goes on after a hand-over: one taken puts the hand at a location, which ends it;
  // one the tracker declines (a track too near the palm, handover_min_distance_mm) leaves the
  // hand lost, and the next arrival may still find it.
  return to;
}

RunResult RunController::run(const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const Sequence& seq = *sequence_;
  const SceneUp up = sceneUp(seq);
  Rig rig = seq.rig();
  rig.up = up.up;
  SceneFlow sceneflow(rig, options_.sceneflow);
  Tracker tracker(rig, options_.tracker);
  tracker.setWristModel(options_.wrist_model);
  tracker.setRecordWristFeatures(options_.wrist_samples);
  if (hand_.mode == HandSelection::Mode::kPoint) {
    tracker.setHandSeed(hand_.point);
  } else {
    const auto& gt = seq.groundTruth();
    auto first = std::find_if(gt.begin(), gt.end(), [](const auto& kv) { return kv.second.hasWrist(); });
    if (first == gt.end())
      throw Error(seq.path() + ": --hand auto needs groundtruth.csv with a wrist; give --hand X,Y,Z instead");
    tracker.setHandSeed(first->second.wrist);
  }
  RunResult result;
  result.up = up.up;
  result.up_source = up.source;
  std::unique_ptr<Recogniser> recogniser;
  TrackPositionFeed feed;
  HandHandover handover(options_.hand_handover_steps);
  std::optional<ArrivalHandover> arrival;
  if (model_) {
    if (!seq.hasTask()) throw Error(seq.path() + ": recognition needs task.yaml (the task's actions and their locations)");
    recogniser = std::make_unique<Recogniser>(*model_, seq.task(), rig.imageUp(), options_.recognition);
    result.classes = model_->classNames();
    result.window = model_->window;
    result.segment_task = segmentTask(*model_, seq.rig().frame_interval_ms, options_.recognition.min_interruption_s);
    arrival.emplace(options_, seq.task());
  }
  std::vector<int> frames = seq.frames();
  if (options_.max_frames > 0 && frames.size() > static_cast<size_t>(options_.max_frames))
    frames.resize(static_cast<size_t>(options_.max_frames));
  // The next frame's images are read and decoded while this one is processed.
  auto load = [&seq](int frame) { return std::async(std::launch::async, [&seq, frame] { return seq.images(frame); }); };
  std::future<std::array<cv::Mat, 3>> next;
  if (!frames.empty()) next = load(frames.front());
  for (size_t i = 0; i < frames.size(); ++i) {
    if (progress.stopRequested()) throw Error("run: stopped at frame " + std::to_string(frames[i]) + "; nothing written");
    const int frame = frames[i];
    const std::array<cv::Mat, 3> images = next.get();
    if (i + 1 < frames.size()) next = load(frames[i + 1]);
    const SceneFlowFrame sf = sceneflow.process(frame, seq.timeMs(frame), images);
    const TrackerFrame tf = tracker.step(sf, images);
    // The records as their files will hold them, and stage 3 from those: `triact recognise`
    // over the files gives this run's recognition again.
    const size_t first_row = result.tracks.size();
    for (const auto& t : tf.tracks) result.tracks.push_back(roundedAsWritten(TrackRecord{frame, t.id, t.ellipsoid}));
    if (tf.hand) {
      result.hand.push_back(roundedAsWritten(HandRecord{frame, tf.hand_track, *tf.hand, tf.hand_reinitialised}));
      if (options_.wrist_samples) result.wrist_samples.push_back({frame, *tf.raw_hand, tf.wrist_features});
      if (options_.hand_trace && tf.hand_step)
        result.hand_trace.push_back({frame, tf.hand_track, *tf.hand_step, *tf.raw_hand, *tf.hand});
    }
    if (recogniser) {
      const TrackRecord* rows = result.tracks.data();
      const std::vector<TrackPosition> positions = feed.next(rows + first_row, rows + result.tracks.size());
      result.recognition.push_back(
          recogniser->step(frame, seq.timeMs(frame) / 1000.0, positions, tf.hand ? tf.hand_track : -1));
      if (const auto to = handover.update(result.recognition.back(), tf.hand_track)) tracker.handOver(*to);
      else if (const auto at = arrival->update(tf.tracks, tf.hand_track, result.recognition.back()))
        tracker.handOver(*at);
    }
    ++result.frames;
    if (frame_callback_) frame_callback_(result);
    progress.report(i + 1, frames.size(), "tracking " + seq.path());
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

RunResults toRunResults(const RunResult& result) {
  RunResults r;
  r.frames = result.frames;
  r.tracks = result.tracks;
  r.hand = result.hand;
  r.hand_trace = result.hand_trace;
  return r;
}

bool modelFitsSequence(const RecognitionModel& model, const Sequence& sequence) {
  return sequence.hasTask() && sequence.task().cycle == model.task.cycle &&
         sequence.task().classNames() == model.task.classNames();
}

void writeRecognitionResult(const std::string& dir, const std::vector<std::string>& classes,
                            const std::vector<RecognitionFrame>& frames, int window, const SegmentTask& task) {
  std::string rec = "frame,mode,action,track_id";
  for (const auto& c : classes) rec += ",p_" + c;
  rec += "\n";
  for (const auto& r : frames) {
    rec += std::to_string(r.frame) + "," + (r.safety ? "safety" : "regular") + "," + r.action + "," +
           std::to_string(r.track_id);
    for (double p : r.likelihood) rec += "," + formatRounded(p, 1e4);
    rec += "\n";
  }
  writeFileAtomic((std::filesystem::path(dir) / "recognition.csv").string(), rec);
  writeLabels((std::filesystem::path(dir) / "segments.csv").string(),
              segmentsFromFrames(frames, 6, window / 2, window, task));
}

namespace {
// A value of options.yaml as it writes it: strings quoted.
std::string entryText(const cv::FileNode& n) {
  if (n.isString()) return "\"" + static_cast<std::string>(n) + "\"";
  if (n.isInt()) return std::to_string(static_cast<int>(n));
  return formatNumber(static_cast<double>(n));
}

// options.yaml's stage 1-2 entries ("section.key" -> value): all but the run's own (sequence,
// frames, seconds) and recognition.
std::map<std::string, std::string> trackingEntries(const cv::FileStorage& yaml) {
  std::map<std::string, std::string> entries;
  const cv::FileNode root = yaml.root();
  for (auto it = root.begin(); it != root.end(); ++it) {
    const cv::FileNode node = *it;
    const std::string name = node.name();
    if (name == "sequence" || name == "frames" || name == "seconds" || name == "recognition" || name == "up" ||
        name == "up_source")
      continue;
    if (!node.isMap()) {
      entries[name] = entryText(node);
      continue;
    }
    for (auto sub = node.begin(); sub != node.end(); ++sub) entries[name + "." + (*sub).name()] = entryText(*sub);
  }
  return entries;
}
}  // namespace

std::vector<std::string> trackingOptionsChanged(const std::string& options_path, const PipelineOptions& now) {
  const auto before = trackingEntries(openYaml(options_path));
  const auto entries = [](const PipelineOptions& o) {
    return trackingEntries(cv::FileStorage(runOptionsYaml({}, o, ""), cv::FileStorage::READ | cv::FileStorage::MEMORY));
  };
  const auto after = entries(now);
  // An option newer than the run is at what runs did before it existed: its default, but for
  // an option whose default changed since it was added, the one it was added with.
  PipelineOptions before_added;
  before_added.tracker.hand_max_recede_speed_mm_s = 3000.0;  // added off, on at 1500 since
  before_added.tracker.hand_rebirth_mm = 0.0;                // added on; runs before had none
  const auto unset = entries(before_added);
  std::vector<std::string> changed;
  for (const auto& [key, value] : after) {
    const auto it = before.find(key);
    if (it == before.end()) {
      const auto d = unset.find(key);
      if (d == unset.end() || d->second != value) changed.push_back(key + ": not set (now " + value + ")");
    } else if (it->second != value) {
      changed.push_back(key + ": " + it->second + " (now " + value + ")");
    }
  }
  return changed;
}

void writeRunResult(const std::string& dir, const RunResult& result, const PipelineOptions& o,
                    const std::string& sequence_path) {
  createDirectories(dir);
  if (!result.classes.empty()) {
    writeRecognitionResult(dir, result.classes, result.recognition, result.window, result.segment_task);
  } else {
    // Stage 3 of an earlier run would not fit these tracks.
    std::error_code ec;  // a file that is not there is fine
    for (const char* stale : {"recognition.csv", "segments.csv"})
      std::filesystem::remove(std::filesystem::path(dir) / stale, ec);
  }
  writeTracksCsv((std::filesystem::path(dir) / "tracks.csv").string(), result.tracks);
  writeHandCsv((std::filesystem::path(dir) / "hand.csv").string(), result.hand);
  const std::string trace = (std::filesystem::path(dir) / "hand_trace.csv").string();
  if (o.hand_trace) {
    writeHandTraceCsv(trace, result.hand_trace);
  } else {
    std::error_code ec;  // an earlier run's trace would not fit these tracks
    std::filesystem::remove(trace, ec);
  }
  writeFileAtomic((std::filesystem::path(dir) / "options.yaml").string(), runOptionsYaml(result, o, sequence_path));
}

std::string runOptionsYaml(const RunResult& result, const PipelineOptions& o, const std::string& sequence_path) {
  std::ostringstream opt;
  opt << "%YAML:1.0\n---\n"
      << "sequence: \"" << sequence_path << "\"\n"
      << "frames: " << result.frames << "\n"
      << "seconds: " << formatRounded(result.seconds, 100) << "\n"
      << "up: [ " << formatRounded(result.up.x(), 1e6) << ", " << formatRounded(result.up.y(), 1e6) << ", "
      << formatRounded(result.up.z(), 1e6) << " ]\n"
      << "up_source: \"" << (result.up_source.empty() ? "unknown" : result.up_source) << "\"\n"
      << "stereo:\n   downsample: " << o.sceneflow.stereo.downsample
      << "\n   min_depth_mm: " << o.sceneflow.stereo.min_depth_mm
      << "\n   max_depth_mm: " << o.sceneflow.stereo.max_depth_mm
      << "\n   fusion_tolerance_px: " << o.sceneflow.stereo.fusion_tolerance_px
      << "\n   census_radius: " << o.sceneflow.stereo.matcher.census_radius
      << "\n   window_radius: " << o.sceneflow.stereo.matcher.window_radius
      << "\n   uniqueness: " << o.sceneflow.stereo.matcher.uniqueness << "\n"
      << "flow:\n   method: " << flowMethodName(o.sceneflow.flow.method)
      << "\n   dis_preset: " << o.sceneflow.flow.dis_preset
      << "\n   dis_finest_scale: " << o.sceneflow.flow.dis_finest_scale << "\n"
      << "moving_speed_mm_s: " << o.sceneflow.moving_speed_mm_s << "\n"
      << "cluster_min_change: " << o.sceneflow.cluster_min_change << "\n"
      << "clustering:\n   max_distance_mm: " << o.sceneflow.clustering.max_distance_mm
      << "\n   max_velocity_difference_mm_s: " << o.sceneflow.clustering.max_velocity_difference_mm_s
      << "\n   min_points: " << o.sceneflow.clustering.min_points
      << "\n   max_semi_axis_mm: " << o.sceneflow.clustering.max_semi_axis_mm << "\n"
      << "tracker:\n   bins: " << o.tracker.model.bins << "\n   update_rate: " << o.tracker.model.update_rate
      << "\n   max_static_steps: " << o.tracker.max_static_steps
      << "\n   static_motion_mm: " << o.tracker.static_motion_mm
      << "\n   birth_distance_mm: " << o.tracker.birth_distance_mm
      << "\n   merge_distance_mm: " << o.tracker.merge_distance_mm
      << "\n   wrist_offset_mm: " << o.tracker.wrist_offset_mm << "\n   cluster_pull: " << o.tracker.cluster_pull
      << "\n   ratio_weights: " << (o.tracker.mean_shift.ratio_weights ? 1 : 0)
      << "\n   hand_sigma_mm: " << o.tracker.hand_sigma_mm << "\n   hand_distal_bias: " << o.tracker.hand_distal_bias
      << "\n   hand_appearance: " << (o.tracker.hand_appearance ? 1 : 0)
      << "\n   hand_track_corrected: " << (o.tracker.hand_track_corrected ? 1 : 0)
      << "\n   wrist_smoothing: " << o.tracker.wrist_smoothing << "\n   hand_flow: " << (o.tracker.hand_flow ? 1 : 0)
      << "\n   hand_depth_flow: " << (o.tracker.hand_depth_flow ? 1 : 0)
      << "\n   hand_shift_gain: " << o.tracker.hand_shift_gain << "\n   hand_flow_gain: " << o.tracker.hand_flow_gain
      << "\n   hand_fine_flow: " << (o.tracker.hand_fine_flow ? 1 : 0)
      << "\n   hand_moving_speed_mm_s: " << o.tracker.hand_moving_speed_mm_s
      << "\n   hand_velocity_sigma_mm_s: " << o.tracker.hand_velocity_sigma_mm_s
      << "\n   hand_start_radius_mm: " << o.tracker.hand_start_radius_mm
      << "\n   hand_start_settled_mm: " << o.tracker.hand_start_settled_mm
      << "\n   hand_probe_mm: " << o.tracker.hand_probe_mm << "\n   hand_axis_rate: " << o.tracker.hand_axis_rate
      << "\n   hand_axis_flip_steps: " << o.tracker.hand_axis_flip_steps
      << "\n   hand_axis_prior: " << o.tracker.hand_axis_prior << "\n   hand_tip_mm: " << o.tracker.hand_tip_mm
      << "\n   hand_tip_gain: " << o.tracker.hand_tip_gain << "\n   hand_halo_change: " << o.tracker.hand_halo_change
      << "\n   hand_still_tolerance_mm: " << o.tracker.hand_still_tolerance_mm
      << "\n   hand_still_grey_tolerance: " << o.tracker.hand_still_grey_tolerance
      << "\n   hand_still_fraction: " << o.tracker.hand_still_fraction
      << "\n   hand_max_speed_mm_s: " << o.tracker.hand_max_speed_mm_s
      << "\n   hand_max_depth_speed_mm_s: " << o.tracker.hand_max_depth_speed_mm_s
      << "\n   hand_max_recede_speed_mm_s: " << o.tracker.hand_max_recede_speed_mm_s
      << "\n   max_hand_hidden_steps: " << o.tracker.max_hand_hidden_steps
      << "\n   reinit_distance_mm: " << o.tracker.reinit_distance_mm
      << "\n   hand_rebirth_mm: " << o.tracker.hand_rebirth_mm
      << "\n   hand_rebirth_steps: " << o.tracker.hand_rebirth_steps
      << "\n   hand_handover_steps: " << o.hand_handover_steps << "\n   arrival_handover_mm: " << o.arrival_handover_mm
      << "\n   arrival_handover_far_mm: " << o.arrival_handover_far_mm
      << "\n   arrival_handover_max_mm: " << o.arrival_handover_max_mm
      << "\n   arrival_handover_steps: " << o.arrival_handover_steps
      << "\n   handover_min_distance_mm: " << o.tracker.handover_min_distance_mm << "\n   wrist_model: \""
      << (o.wrist_model ? o.wrist_model_path : std::string("none")) << "\"\n";
  if (!result.classes.empty())
    opt << "recognition:\n   particles: " << o.recognition.particles << "\n   fresh: " << o.recognition.fresh
        << "\n   fresh_on_working: " << o.recognition.fresh_on_working
        << "\n   epsilon_mm: " << o.recognition.epsilon_mm << "\n   phase_offsets: " << o.recognition.phase_offsets
        << "\n   phase_noise: " << o.recognition.phase_noise << "\n   sharpness: " << o.recognition.sharpness
        << "\n   destination_tolerance_mm: " << o.recognition.destination_tolerance_mm
        << "\n   destination_softness_mm: " << o.recognition.destination_softness_mm
        << "\n   reach_margin_mm: " << o.recognition.reach_margin_mm
        << "\n   reach_softness_mm: " << o.recognition.reach_softness_mm
        << "\n   unknown_threshold: " << o.recognition.unknown_threshold
        << "\n   min_likelihood: " << o.recognition.min_likelihood
        << "\n   min_class_share: " << o.recognition.min_class_share
        << "\n   confirm_transfer_steps: " << o.recognition.confirm_transfer_steps
        << "\n   regular_after: " << o.recognition.regular_after
        << "\n   regular_after_other_track: " << o.recognition.regular_after_other_track
        << "\n   regular_after_lost_track: " << o.recognition.regular_after_lost_track
        << "\n   unknown_hand_mm: " << o.recognition.unknown_hand_mm
        << "\n   handover_frames: " << o.recognition.handover_frames
        << "\n   min_interruption_s: " << o.recognition.min_interruption_s << "\n   seed: " << o.recognition.seed
        << "\n";
  return opt.str();
}

}  // namespace triact
