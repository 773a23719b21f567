#pragma once
// The results of a run read back from their folder (sequence-format.md, "What Triact
// writes"; by default SEQ/triact/): tracks.csv and hand.csv of stages 1-2, and
// recognition.csv and segments.csv when stage 3 ran. The pipeline writes them
// (core/pipeline/run_controller.h); the GUI shows them. Errors name the file and the line.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/ellipsoid.h"
#include "core/io/labels.h"

namespace triact {

// One row of tracks.csv. The ellipsoid's `reference` is left as the identity: the file
// holds no rig, and a reader that projects it sets cam0's rotation (Ellipsoid).
struct TrackRecord {
  int frame = 0;
  int track_id = 0;
  Ellipsoid ellipsoid;
};

// One row of hand.csv: the estimated wrist (world, mm).
struct HandRecord {
  int frame = 0;
  int track_id = 0;
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  bool reinit = false;  // the hand was re-initialised in this frame
};

// One row of recognition.csv.
struct RecognitionRecord {
  int frame = 0;
  bool safety = false;             // mode: safety or regular
  std::string action;              // the recognised class
  int track_id = -1;               // the relevant track, -1: none
  std::vector<double> likelihood;  // one per class of RunResults::classes
};

// How the hand's palm moved in one step (core/tracking's Tracker::moveHand), in world mm:
// what to look at when the hand was lost (`triact run --hand-trace`).
struct HandStep {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // the palm before the step
  Eigen::Vector3d flow = Eigen::Vector3d::Zero();   // its scene-flow step (hand_flow)
  bool shift_found = false;                         // its mean shift had points under the kernel
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // ... and converged here (the start, else)
  int near_start = 0;          // moving points within hand_start_radius_mm of where the shift began
  bool probe = false;          // the distal probe took the shift further down the hand (hand_probe_mm)
  bool held_still = false;     // no shift taken, and its own cells still saw it (hand_still_*)
  bool speed_limited = false;  // the step was cut to hand_max_speed_mm_s
  Eigen::Vector3d palm = Eigen::Vector3d::Zero();  // after the step
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // the hand's axis after it (unit, palm towards wrist)
  int hidden_steps = 0;                            // after it
  double shift_residual_mm = 0.0;                  // after it (see hand_start_settled_mm)
};

// One row of hand_trace.csv (ours, not of sequence-format.md): the hand's step in a frame, and
// the wrist estimate before and after the wrist model's correction.
struct HandTraceRecord {
  int frame = 0;
  int track_id = 0;
  HandStep step;
  Eigen::Vector3d raw_wrist = Eigen::Vector3d::Zero(), wrist = Eigen::Vector3d::Zero();
};

struct RunResults {
  std::string dir;
  // How many of the sequence's frames the run processed, from the first (options.yaml's
  // `frames`; a run with --max-frames stops early); -1: not recorded.
  int frames = -1;
  std::vector<TrackRecord> tracks;  // by frame, increasing
  std::vector<HandRecord> hand;     // by frame, increasing, one per frame at most
  // Stage 3; empty when recognition.csv is missing (a run of stages 1-2 only).
  std::vector<std::string> classes;  // from recognition.csv's header p_<class>
  std::vector<RecognitionRecord> recognition;  // by frame, increasing
  std::vector<Segment> segments;               // segments.csv; empty when missing
  std::vector<HandTraceRecord> hand_trace;     // hand_trace.csv, by frame; empty when missing

  bool hasRecognition() const { return !classes.empty(); }
  // The tracks of frame `frame`: a range of `tracks`, empty when it has none.
  std::pair<const TrackRecord*, const TrackRecord*> tracksAt(int frame) const;
  // The hand estimate of frame `frame`, or nullptr.
  const HandRecord* handAt(int frame) const;
  // The recognition of frame `frame`, or nullptr.
  const RecognitionRecord* recognitionAt(int frame) const;
};

// True when `dir` holds a run's results (its tracks.csv or hand.csv).
bool hasRunResults(const std::string& dir);
// Reads the results in `dir`. tracks.csv and hand.csv are required, recognition.csv,
// segments.csv and options.yaml optional. Throws triact::Error naming the file (and line) at
// fault.
RunResults readRunResults(const std::string& dir);

// How many frames the run in `dir` processed (options.yaml's `frames`), -1 when it does not
// say (no options.yaml, or one without `frames`). Throws triact::Error naming the file when
// `frames` is there but not a count.
int readRunFrames(const std::string& dir);
// The last frame that a run of `run_frames` frames (RunResults::frames) processed of a
// sequence with the (sorted) frames `sequence_frames`: the sequence's last when the run
// processed all or does not say; -1 when it processed none.
int lastRunFrame(int run_frames, const std::vector<int>& sequence_frames);

// Write tracks.csv and hand.csv, as sequence-format.md defines them, atomically (positions and
// axes in mm to 0.1, theta in radians to 1e-4).
void writeTracksCsv(const std::string& path, const std::vector<TrackRecord>& tracks);
void writeHandCsv(const std::string& path, const std::vector<HandRecord>& hand);
// hand_trace.csv: frame, track_id, start, flow, shift_found, shift, near_start, probe,
// held_still, speed_limited (flags 0/1), palm, axis, hidden_steps, shift_residual, raw_wrist,
// wrist (x, y, z each). Atomically; readRunResults reads it back (errors name file and line).
void writeHandTraceCsv(const std::string& path, const std::vector<HandTraceRecord>& rows);

// A record as the file holds it, to the bit what readRunResults gives back: a run keeps its
// records this way, so that what it shows and recognises is what a later reader of its
// files gets (`triact recognise` over a run's tracks gives the run's recognition).
TrackRecord roundedAsWritten(TrackRecord record);
HandRecord roundedAsWritten(HandRecord record);

}  // namespace triact
