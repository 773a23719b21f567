#pragma once
// Recognised segments (segments.csv) from the per-frame recognition.

#include <map>
#include <string>
#include <vector>

#include "core/io/labels.h"
#include "core/recognition/recogniser.h"

namespace triact {

// Runs of one action over consecutive frames; a run shorter than min_frames joins the run
// before it (the recogniser's flicker is no segment of its own), the first such run the one
// after it, and so does a run of unknown shorter than SegmentTask::min_unknown_frames (an
// interruption too short to report); except a transfer from an unknown segment to a known
// action, the hand coming back from an interruption (both at least min_frames long), and the
// last run, which the recording ends in, however short. A transfer never confirmed (in safety
// mode) that leads into an unknown run of at least min_frames was the way out into that
// interruption: it is unknown too, unknown flicker on the way included; the way back is a
// transfer, up to the known action it arrives at when it is unknown for at most `window`
// frames before it. The start-up, the first frames before any track has a full window (no
// relevant track), is no segment: nothing was recognised there. A frame's action is that of
// the window ending there, whose middle lies `lag` frames earlier: the segments are moved back
// by that much (the first begins at the first frame, the last ends at the last). With the
// recogniser's `window` (> 0), the safety mode at the start-up before the first regular frame,
// while evidence builds up (frames in safety mode that recognise nothing: a transfer not yet
// confirmed is no start-up), belongs to the start-up as well, and the first segment after a
// start-up begins where the window of its first decision began, window - 1 frames earlier. With the task (SegmentTask):
// a transfer between two segments of one action of the cycle that the cycle does not follow by itself is that action's
// own motion read as a transfer, and the three are one segment of the action (a transfer leads to the next action of
// the cycle, never back to the one it left); and the way back from an interruption, a transfer to the action it arrives
// at, lasts at least that transfer's trained duration (the recogniser reads it only once its window has left the
// interruption): frames at the unknown segment's end, which keeps min_frames, go to it.
struct SegmentTask {
  std::vector<std::string> cycle;             // the task's working actions in order
  std::map<std::string, int> arrival_frames;  // per action: the trained mean duration of the transfer to it, frames
  int min_unknown_frames = 0;                 // shorter unknown runs are no segment (0: off)
};
// The model's, for a sequence of `frame_interval_ms` per frame number (its Rig's), with
// interruptions reported from `min_interruption_s` on (RecognitionOptions::min_interruption_s).
SegmentTask segmentTask(const RecognitionModel& model, double frame_interval_ms, double min_interruption_s = 0.0);
std::vector<Segment> segmentsFromFrames(const std::vector<RecognitionFrame>& frames, int min_frames = 3, int lag = 0,
                                        int window = 0, const SegmentTask& task = {});

}  // namespace triact
