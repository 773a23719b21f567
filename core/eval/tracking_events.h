#pragma once
// The events of a run worth a look, frame by frame (what the GUI's event list shows): the
// hand's error above a threshold, the hand unseen, re-initialisations of the hand, jumps of
// the hand's position, and tracks born or deleted near the hand. From a run's results and the
// sequence's ground truth; no Qt.

#include <map>
#include <string>
#include <vector>

#include "core/io/groundtruth.h"
#include "core/io/run_results.h"

namespace triact {

struct TrackingEventOptions {
  double error_threshold_mm = 100.0;  // hand error above this is an event (once per run of frames)
  double jump_mm = 80.0;              // the hand moving more than this between consecutive estimates
  double near_hand_mm = 150.0;        // a track born or deleted within this distance of the wrist
  int unseen_frames = 3;              // the hand held where it was for at least this many frames
  double behind_mm = 60.0;            // the palm this far from where its mean shift converged (hand_trace.csv)
  int behind_frames = 3;              // ... for at least this many of its steps in a row
  void check() const;                 // throws triact::Error on a negative distance or count
};

enum class TrackingEventKind {
  kHandError,
  kHandUnseen,
  kReinit,
  kJump,
  kTrackBorn,
  kTrackDeleted,
  kHandHidden,
  kHandBehind
};

struct TrackingEvent {
  int frame = 0;
  TrackingEventKind kind = TrackingEventKind::kHandError;
  std::string text;  // one line for a person, e.g. "hand error above 100 mm for 4 frames (max 182 mm)"
};

// "hand error", "hand unseen", "re-initialised", "jump", "track born", "track deleted",
// "hand hidden", "palm behind".
std::string trackingEventKindName(TrackingEventKind kind);

// The events of `results`, by frame (and kind within a frame):
// - hand error: the wrist's distance to the ground-truth wrist above the threshold, one
//   event per run of consecutive hand estimates above it, at the run's first frame;
// - hand unseen: a run of at least unseen_frames consecutive hand estimates identical to the
//   one before them, at the run's first frame. The tracker holds a hand it does not see (gone,
//   hidden) exactly where it was; one holding still is re-measured and moves a little;
// - re-initialised: a hand.csv row with reinit=1;
// - jump: the wrist moved more than jump_mm from the previous hand estimate;
// - track born / deleted: a track id's first / last frame in tracks.csv, when its centre
//   lies within near_hand_mm of the wrist of that frame. Tracks already there in the first
//   frame of tracks.csv are not born, and those still there in the last are not deleted;
// - palm behind (with hand_trace.csv, `triact run --hand-trace`): a run of at least
//   behind_frames steps of the hand whose mean shift converged farther than behind_mm from
//   the palm after the step (the palm follows it only hand_shift_gain of the way: a hand
//   moving faster than that leaves it behind, on the forearm or whatever moves there), at the
//   run's first frame, with the largest distance and the flow's largest step over it.
std::vector<TrackingEvent> trackingEvents(const RunResults& results, const GroundTruth& ground_truth,
                                          const TrackingEventOptions& options = {});

// [ours] Where cam0 did not see the true hand (`hidden`: frame -> hidden, handHiddenInCam0 of
// core/eval/tracking_eval.h): one "hand hidden" event per run of at least `min_frames` hidden
// frames in a row (of the frames `hidden` has), at the run's first frame, with the hand's mean
// error over it (from `results`' estimates), e.g. "hand hidden in cam0, 4 frames, 84 mm off".
// By frame.
std::vector<TrackingEvent> handHiddenEvents(const std::map<int, bool>& hidden, const RunResults& results,
                                            const GroundTruth& ground_truth, int min_frames = 3);
// `a` and `b`, both by frame, merged by frame (and kind within a frame).
std::vector<TrackingEvent> mergedEvents(std::vector<TrackingEvent> a, const std::vector<TrackingEvent>& b);

}  // namespace triact
