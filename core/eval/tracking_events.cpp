#include "core/eval/tracking_events.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/util/error.h"
#include "core/io/csv.h"

namespace triact {
namespace {

std::string mm(double v) { return formatNumber(std::round(v)) + " mm"; }

void sortByFrame(std::vector<TrackingEvent>& events) {
  std::stable_sort(events.begin(), events.end(), [](const TrackingEvent& a, const TrackingEvent& b) {
    return std::tie(a.frame, a.kind) < std::tie(b.frame, b.kind);
  });
}

}  // namespace

void TrackingEventOptions::check() const {
  if (!(error_threshold_mm >= 0.0)) throw Error("event option error_threshold_mm: expected a distance >= 0");
  if (!(jump_mm >= 0.0)) throw Error("event option jump_mm: expected a distance >= 0");
  if (!(near_hand_mm >= 0.0)) throw Error("event option near_hand_mm: expected a distance >= 0");
  if (unseen_frames < 1) throw Error("event option unseen_frames: expected a count >= 1");
  if (!(behind_mm >= 0.0)) throw Error("event option behind_mm: expected a distance >= 0");
  if (behind_frames < 1) throw Error("event option behind_frames: expected a count >= 1");
}

std::string trackingEventKindName(TrackingEventKind kind) {
  switch (kind) {
    case TrackingEventKind::kHandError: return "hand error";
    case TrackingEventKind::kHandUnseen: return "hand unseen";
    case TrackingEventKind::kReinit: return "re-initialised";
    case TrackingEventKind::kJump: return "jump";
    case TrackingEventKind::kTrackBorn: return "track born";
    case TrackingEventKind::kTrackDeleted: return "track deleted";
    case TrackingEventKind::kHandHidden:
      return "hand hidden";
    case TrackingEventKind::kHandBehind:
      return "palm behind";
  }
  return "?";
}

std::vector<TrackingEvent> trackingEvents(const RunResults& results, const GroundTruth& ground_truth,
                                          const TrackingEventOptions& options) {
  options.check();
  std::vector<TrackingEvent> events;

  // The hand: error runs, re-initialisations, jumps.
  struct ErrorRun {
    int frame = 0, frames = 0;
    double max = 0.0;
    int arm_frames = 0;  // of them, with the forearm point and fingertip: where the estimate lay
    double up_forearm = 0.0, to_fingertip = 0.0;
  };
  ErrorRun run;
  auto endRun = [&] {
    if (run.frames == 0) return;
    std::string where;
    if (run.arm_frames > 0)
      where = "; on average " + mm(run.up_forearm / run.arm_frames) + " up the forearm, " +
              mm(run.to_fingertip / run.arm_frames) + " towards the fingertip";
    events.push_back({run.frame, TrackingEventKind::kHandError,
                      "hand error above " + mm(options.error_threshold_mm) + " for " + std::to_string(run.frames) +
                          (run.frames == 1 ? " frame" : " frames") + " (max " + mm(run.max) + where + ")"});
    run = {};
  };
  int held = 0;  // estimates in a row identical to the one before them
  auto endHeld = [&](size_t i) {  // the run ends before estimate i
    if (held >= options.unseen_frames)
      events.push_back({results.hand[i - held].frame, TrackingEventKind::kHandUnseen,
                        "hand unseen for " + std::to_string(held) + " frames (held where it was last seen)"});
    held = 0;
  };
  for (size_t i = 0; i < results.hand.size(); ++i) {
    const HandRecord& h = results.hand[i];
    if (i > 0 && h.track_id == results.hand[i - 1].track_id && h.wrist == results.hand[i - 1].wrist) {
      ++held;
    } else {
      endHeld(i);
    }
    const auto gt = ground_truth.find(h.frame);
    const double error =
        gt != ground_truth.end() && gt->second.hasWrist() ? (h.wrist - gt->second.wrist).norm() : -1.0;
    if (error > options.error_threshold_mm) {
      if (run.frames == 0) run.frame = h.frame;
      ++run.frames;
      run.max = std::max(run.max, error);
      if (const auto along = gt->second.alongArm(h.wrist)) {
        ++run.arm_frames;
        run.up_forearm += along->up_forearm_mm;
        run.to_fingertip += along->to_fingertip_mm;
      }
    } else {
      endRun();
    }
    if (h.reinit)
      events.push_back({h.frame, TrackingEventKind::kReinit, "hand re-initialised on track " + std::to_string(h.track_id)});
    if (i > 0) {
      const double jump = (h.wrist - results.hand[i - 1].wrist).norm();
      if (jump > options.jump_mm)
        events.push_back({h.frame, TrackingEventKind::kJump,
                          "hand jumped " + mm(jump) + " since frame " + std::to_string(results.hand[i - 1].frame)});
    }
  }
  endRun();
  endHeld(results.hand.size());

  // The hand's steps: runs of a palm left behind its mean shift.
  struct BehindRun {
    int frame = 0, steps = 0;
    double max = 0.0, flow = 0.0;
  } behind;
  auto endBehind = [&] {
    if (behind.steps >= options.behind_frames)
      events.push_back({behind.frame, TrackingEventKind::kHandBehind,
                        "palm behind its mean shift for " + std::to_string(behind.steps) + " steps (up to " +
                            mm(behind.max) + "; the flow's step at most " + mm(behind.flow) + ")"});
    behind = {};
  };
  for (const HandTraceRecord& t : results.hand_trace) {
    const HandStep& step = t.step;
    const double d = step.shift_found ? (step.shift - step.palm).norm() : 0.0;
    if (d <= options.behind_mm) {
      endBehind();
      continue;
    }
    if (behind.steps == 0) behind.frame = t.frame;
    ++behind.steps;
    behind.max = std::max(behind.max, d);
    behind.flow = std::max(behind.flow, step.flow.norm());
  }
  endBehind();

  // The tracks: first and last frame of each id, near the hand.
  if (!results.tracks.empty()) {
    const int first_frame = results.tracks.front().frame, last_frame = results.tracks.back().frame;
    std::map<int, std::pair<const TrackRecord*, const TrackRecord*>> span;  // id -> first, last row
    for (const TrackRecord& t : results.tracks) {
      auto [it, inserted] = span.try_emplace(t.track_id, &t, &t);
      if (!inserted) it->second.second = &t;
    }
    auto nearHand = [&](const TrackRecord& t, double& distance) {
      const HandRecord* h = results.handAt(t.frame);
      if (h == nullptr) return false;
      distance = (t.ellipsoid.center - h->wrist).norm();
      return distance <= options.near_hand_mm;
    };
    for (const auto& [id, rows] : span) {
      double d = 0.0;
      if (rows.first->frame != first_frame && nearHand(*rows.first, d))
        events.push_back({rows.first->frame, TrackingEventKind::kTrackBorn,
                          "track " + std::to_string(id) + " born " + mm(d) + " from the hand"});
      if (rows.second->frame != last_frame && nearHand(*rows.second, d))
        events.push_back({rows.second->frame, TrackingEventKind::kTrackDeleted,
                          "track " + std::to_string(id) + " deleted " + mm(d) + " from the hand (last seen)"});
    }
  }
  sortByFrame(events);
  return events;
}

std::vector<TrackingEvent> handHiddenEvents(const std::map<int, bool>& hidden, const RunResults& results,
                                            const GroundTruth& ground_truth, int min_frames) {
  std::vector<TrackingEvent> events;
  int first = -1, frames = 0, estimated = 0;
  double error_sum = 0.0;
  auto endRun = [&] {
    if (frames >= min_frames) {
      std::string text = "hand hidden in cam0, " + std::to_string(frames) + " frames";
      if (estimated > 0) text += ", " + mm(error_sum / estimated) + " off";
      events.push_back({first, TrackingEventKind::kHandHidden, text});
    }
    first = -1, frames = estimated = 0, error_sum = 0.0;
  };
  for (const auto& [frame, is_hidden] : hidden) {
    if (!is_hidden) {
      endRun();
      continue;
    }
    if (frames == 0) first = frame;
    ++frames;
    const HandRecord* h = results.handAt(frame);
    const auto gt = ground_truth.find(frame);
    if (h && gt != ground_truth.end() && gt->second.hasWrist())
      ++estimated, error_sum += (h->wrist - gt->second.wrist).norm();
  }
  endRun();
  return events;
}

std::vector<TrackingEvent> mergedEvents(std::vector<TrackingEvent> a, const std::vector<TrackingEvent>& b) {
  a.insert(a.end(), b.begin(), b.end());
  sortByFrame(a);
  return a;
}

}  // namespace triact
