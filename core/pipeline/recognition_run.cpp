#include "core/pipeline/recognition_run.h"

#include "core/pipeline/scene_up.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

#include "core/io/csv.h"
#include "core/io/sequence.h"
#include "core/pipeline/run_controller.h"
#include "core/pipeline/scene_up.h"
#include "core/util/error.h"

namespace fs = std::filesystem;

namespace triact {
namespace {

// What every training sequence takes from its labelled sequence.
TrainingSequence labelledSequence(const Sequence& seq, const std::string& name) {
  if (!seq.hasTask()) throw Error(seq.path() + ": has no task.yaml; training needs the task's actions");
  if (!seq.hasLabels()) throw Error(seq.path() + ": has no labels.csv; training needs labelled actions");
  TrainingSequence t;
  t.name = name;
  t.task = seq.task();
  t.labels = seq.labels();
  t.up = uprightRig(seq).imageUp();
  return t;
}

}  // namespace

TrainingSequence trainingSequence(const Sequence& seq, const std::string& results_dir, int window,
                                  double lost_hand_mm) {
  TrainingSequence t = labelledSequence(seq, seq.name());
  const bool with_truth = lost_hand_mm > 0.0 && seq.hasGroundTruth();
  const GroundTruth& truth = seq.groundTruth();
  auto trueHand = [&](int frame) -> const HandGroundTruth* {
    const auto it = truth.find(frame);
    return with_truth && it != truth.end() && it->second.hasWristAndFingertip() ? &it->second : nullptr;
  };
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
    const HandGroundTruth* g = trueHand(h.frame);
    if (with_truth) {
      t.lost.push_back(g && (h.wrist - g->wrist).norm() > lost_hand_mm);
      t.truth.push_back(g ? truePalm(*g) : Eigen::Vector3d::Constant(std::nan("")));
    }
    hand_at[h.frame] = {h.track_id, it->second};
  }
  // The other tracks' windows, every 8th frame, where they are 250 mm or more from the hand
  // (and, with ground truth, from the true palm: the hand may be one of them).
  std::map<int, std::tuple<std::vector<int>, std::vector<double>, Trajectory>> by_track;
  for (const auto& [key, centre] : centres) {
    auto hand = hand_at.find(key.first);
    if (hand == hand_at.end() || key.second == hand->second.first) continue;  // the hand's own track
    auto& [frames, times, points] = by_track[key.second];
    frames.push_back(key.first);
    times.push_back(seq.timeMs(key.first) / 1000.0);
    points.push_back(centre);
    Window w;
    const HandGroundTruth* g = trueHand(key.first);
    if (frames.size() % 8 == 0 && (centre - hand->second.second).norm() >= 250.0 &&
        (!g || (centre - truePalm(*g)).norm() >= 250.0) &&
        windowAt(frames, times, points, frames.size() - 1, window, 2, w))
      t.others.push_back(std::move(w));
  }
  return t;
}

TrainingSequence truthSequence(const Sequence& seq) {
  TrainingSequence t = labelledSequence(seq, seq.name() + " (ground truth)");
  t.references = false;
  t.ground_truth = true;
  for (const auto& [frame, g] : seq.groundTruth()) {
    if (!g.hasWristAndFingertip()) continue;
    t.frames.push_back(frame);
    t.times_s.push_back(seq.timeMs(frame) / 1000.0);
    t.points.push_back(truePalm(g));
  }
  return t;
}

RecognitionModel trainFromSequences(const std::vector<std::string>& dirs, const TrainingOptions& options,
                                    bool with_truth, const PipelineOptions& tracking, const Progress& progress,
                                    const TrainingLog& log, const RecognitionModel* keep_from) {
  const auto note = [&](const std::string& text) {
    if (log) log(TrainingMessage::kNote, text);
  };
  std::vector<TrainingSequence> sequences;
  std::vector<std::shared_ptr<const Sequence>> opened;
  for (size_t k = 0; k < dirs.size(); ++k) {
    const std::string& dir = dirs[k];
    if (progress.stopRequested()) throw Error("train: stopped");
    progress.report(k, dirs.size(), "reading " + dir);
    const fs::path results = fs::path(dir) / "triact";
    const auto seq = Sequence::open(dir);
    opened.push_back(seq);
    if (!fs::exists(results / "hand.csv") || !fs::exists(results / "tracks.csv")) {
      // No tracking results yet: run stages 1-2 first, and keep what they give.
      PipelineOptions pipeline = tracking;
      pipeline.max_frames = 0;
      RunController controller(seq, pipeline, HandSelection{});
      const RunResult result = controller.run(progress);  // throws when stopped
      writeRunResult(results.string(), result, pipeline, dir);
      if (log)
        log(TrainingMessage::kInfo,
            "tracked " + dir + " (" + std::to_string(result.frames) + " frames) into " + results.string());
    } else if (log) {
      // Its tracks are what training learns from: say when they were tracked otherwise than now.
      if (fs::exists(results / "options.yaml")) {
        const auto changed = trackingOptionsChanged((results / "options.yaml").string(), tracking);
        if (!changed.empty()) {
          std::string list;
          for (size_t i = 0; i < changed.size() && i < 5; ++i) list += (i ? "; " : "") + changed[i];
          if (changed.size() > 5) list += "; and " + std::to_string(changed.size() - 5) + " more";
          note("the run in " + results.string() + " tracked with other options than these: " + list +
               "; training learns from its tracks (remove it, or run again, to track anew)");
        }
      }
      const int run_frames = readRunFrames(results.string());
      if (lastRunFrame(run_frames, seq->frames()) < seq->frames().back())
        note("the run in " + results.string() + " tracked " + std::to_string(run_frames) + " of " +
             std::to_string(seq->frames().size()) +
             " frames; training learns from those (run it again without --max-frames for all)");
    }
    sequences.push_back(
        trainingSequence(*seq, results.string(), options.window, with_truth ? options.lost_hand_mm : 0.0));
    if (log && with_truth) {
      const auto& lost = sequences.back().lost;
      const auto n = std::count(lost.begin(), lost.end(), true);
      if (n > 0)
        note(dir + ": the run's hand was lost (over " + formatRounded(options.lost_hand_mm, 1) +
             " mm from the true wrist) in " + std::to_string(n) + " of its " + std::to_string(lost.size()) +
             " frames; training leaves them out");
    }
  }
  if (with_truth) {
    unsigned seed = 1;
    for (const auto& seq : opened) {
      if (!seq->hasGroundTruth()) continue;
      sequences.push_back(truthSequence(*seq));
      const TrainingSequence truth = sequences.back();
      for (int k = 0; k < options.noisy_copies; ++k) sequences.push_back(withTrackingError(truth, options, seed++));
    }
  }
  RecognitionModel model = trainModel(sequences, options);
  if (keep_from) keepRecordedReferences(model, *keep_from);
  progress.report(dirs.size(), dirs.size(), "trained");
  return model;
}

void keepRecordedReferences(RecognitionModel& model, const RecognitionModel& from) {
  for (const auto& r : from.references) {
    if (!r.recorded || r.state < 0 || r.state >= static_cast<int>(from.states.size())) continue;
    const std::string& state = from.states[r.state].name;
    for (size_t s = 0; s < model.states.size(); ++s)
      if (model.states[s].name == state) {
        ReferenceTrajectory kept = r;
        kept.state = static_cast<int>(s);
        model.references.push_back(std::move(kept));
      }
  }
}

std::vector<TrackPosition> TrackPositionFeed::next(const TrackRecord* begin, const TrackRecord* end) {
  std::vector<TrackPosition> positions;
  for (const TrackRecord* r = begin; r != end; ++r) {
    const auto [it, first] = last_.emplace(r->track_id, r->ellipsoid.center);
    positions.push_back({r->track_id, r->ellipsoid.center, first || it->second != r->ellipsoid.center});
    it->second = r->ellipsoid.center;
  }
  return positions;
}

std::map<int, std::vector<TrackPosition>> trackPositionsByFrame(const RunResults& results) {
  std::map<int, std::vector<TrackPosition>> by_frame;
  TrackPositionFeed feed;
  const TrackRecord* rows = results.tracks.data();
  for (size_t i = 0, n = results.tracks.size(); i < n;) {
    size_t j = i;
    while (j < n && rows[j].frame == rows[i].frame) ++j;
    by_frame[rows[i].frame] = feed.next(rows + i, rows + j);
    i = j;
  }
  return by_frame;
}

Eigen::Vector3d truePalm(const HandGroundTruth& truth) { return truth.wrist + 0.42 * (truth.fingertip - truth.wrist); }

RunResults withTrueHand(const Sequence& seq, RunResults results) {
  const GroundTruth& truth = seq.groundTruth();
  // The true hand is one object: it keeps the first hand track's id through re-initialisations
  // and hand-overs (else stage 3 would see it change tracks there, and need evidence anew).
  // Where another track is the hand, that track's row takes the id, and the row of the track
  // that had it takes a new one.
  const int true_id = results.hand.empty() ? -1 : results.hand.front().track_id;
  int renamed_id = 0;
  for (const auto& t : results.tracks) renamed_id = std::max(renamed_id, t.track_id + 1);
  std::map<int, int> hand_of_frame;                 // frame -> the hand's track
  std::map<int, const HandGroundTruth*> true_palm;  // frame -> truth
  for (auto& h : results.hand) {
    hand_of_frame[h.frame] = h.track_id;
    h.track_id = true_id;
    const auto it = truth.find(h.frame);
    if (it == truth.end() || !it->second.hasWristAndFingertip()) continue;
    h.wrist = it->second.wrist;
    true_palm[h.frame] = &it->second;
  }
  if (true_palm.empty())
    throw Error(seq.path() +
                ": has no ground-truth wrist and fingertip in the frames of the run's hand; the true hand "
                "needs groundtruth.csv");
  for (auto& t : results.tracks) {
    const auto hand = hand_of_frame.find(t.frame);
    if (hand == hand_of_frame.end()) continue;
    if (t.track_id == hand->second) {
      t.track_id = true_id;
      const auto it = true_palm.find(t.frame);
      if (it != true_palm.end()) t.ellipsoid.center = truePalm(*it->second);
    } else if (t.track_id == true_id) {
      t.track_id = renamed_id;
    }
  }
  return results;
}

std::vector<RecognitionFrame> recogniseTracks(const Sequence& seq, const RunResults& results,
                                              const RecognitionModel& model, const RecognitionOptions& options,
                                              const Progress& progress) {
  const std::map<int, std::vector<TrackPosition>> by_frame = trackPositionsByFrame(results);
  std::map<int, int> hand_by_frame;  // stage 2's hand track (hand.csv), as the run gave it
  for (const auto& h : results.hand) hand_by_frame[h.frame] = h.track_id;
  Recogniser recogniser(model, seq.task(), uprightRig(seq).imageUp(), options);
  std::vector<RecognitionFrame> frames;
  std::vector<int> all = seq.frames();
  all.erase(std::upper_bound(all.begin(), all.end(), lastRunFrame(results.frames, all)), all.end());  // the run's
  frames.reserve(all.size());
  for (size_t i = 0; i < all.size(); ++i) {
    if (progress.stopRequested()) throw Error("recognise: stopped; nothing written for " + seq.path());
    const int f = all[i];
    auto it = by_frame.find(f);
    const auto hand = hand_by_frame.find(f);
    frames.push_back(recogniser.step(f, seq.timeMs(f) / 1000.0,
                                     it == by_frame.end() ? std::vector<TrackPosition>{} : it->second,
                                     hand == hand_by_frame.end() ? -1 : hand->second));
    progress.report(i + 1, all.size(), "recognising " + seq.path());
  }
  return frames;
}

ReferenceTrajectory recordReference(const RecognitionModel& model, const std::string& sequence_name,
                                    const RunResults& results, int track_id, const std::vector<Segment>& labels,
                                    size_t segment) {
  if (segment >= labels.size()) throw Error("record reference: no such segment");
  const Segment& s = labels[segment];
  const int state = segmentState(model.states, labels, segment);
  if (state < 0)
    throw Error("record reference: segment " + std::to_string(s.begin_frame) + "-" + std::to_string(s.end_frame) +
                " (" + s.action + ") belongs to no state of the task" +
                (s.action == kTransfer ? "; a transfer needs a labelled action before and after it" : ""));
  ReferenceTrajectory ref;
  ref.state = state;
  ref.sequence = sequence_name;
  ref.begin_frame = s.begin_frame;
  ref.end_frame = s.end_frame;
  ref.recorded = true;
  for (const auto& r : results.tracks)
    if (r.track_id == track_id && r.frame >= s.begin_frame && r.frame <= s.end_frame) ref.points.push_back(r.ellipsoid.center);
  if (ref.points.size() < 3)
    throw Error("record reference: track " + std::to_string(track_id) + " has " + std::to_string(ref.points.size()) +
                " positions in frames " + std::to_string(s.begin_frame) + "-" + std::to_string(s.end_frame) +
                "; a reference needs 3 at least");
  return ref;
}

}  // namespace triact
