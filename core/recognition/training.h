#pragma once
// Learning a recognition model from labelled sequences (`triact train`): the level-1
// classifiers from windows of the hand's trajectory, the reference trajectories of every
// state cut from the labelled segments, and the mean duration of every state.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/labels.h"
#include "core/recognition/model.h"

namespace triact {

// One labelled sequence: its task, labels and the trajectory of the relevant object.
struct TrainingSequence {
  std::string name;
  Task task;
  std::vector<Segment> labels;
  std::vector<int> frames;      // frames with a position, ascending
  std::vector<double> times_s;  // one per frame
  Trajectory points;            // world, mm, one per frame
  Eigen::Vector3d up = Eigen::Vector3d(0, -1, 0);  // world direction of height (Rig::imageUp)
  // Windows of the other tracked objects (body parts, passers-by), away from the relevant
  // one: examples of motion that is none of the task's, so that the recogniser learns to
  // find the relevant object among all tracks.
  std::vector<Window> others;
  bool references = true;  // cut reference trajectories and durations from it (false: classifier data only)
  bool ground_truth = false;  // the true hand's trajectory (the actions' reach is learned from these when any)
  // Per frame (empty: none): the tracked hand was lost there, off the true one (see
  // TrainingOptions::lost_hand_mm). Its labels do not tell what the track did: no window or
  // reference that holds such a frame is learned from.
  std::vector<bool> lost;
  // Per frame, with `lost`: the true palm (NaN where there is none). A segment where the hand
  // was lost takes its reference from it.
  Trajectory truth;
};

struct TrainingOptions {
  int window = 8;
  ForestOptions forest;
  int max_frame_gap = 2;  // a window spans no gap longer than this many frames
  int far_examples = 4;   // every this many known windows, one moved far from the workpiece is an unknown example (0: none)
  double far_min_mm = 400.0, far_max_mm = 900.0;  // how far
  double reach_quantile = 0.99;  // an action's reach: this quantile of the hand's distance from its location
  // [ours] The classifiers also learn from copies of each ground-truth trajectory with a
  // simulated tracking error (withTrackingError): an offset that drifts (per axis noise_mm,
  // correlation noise_correlation from one step to the next) plus jitter_mm per step. They
  // are applied to the tracked hand, which is 50-100 mm off on average and seldom for a
  // single frame. 20 test sequences, frame accuracy: true hand 89.4 -> 90.5 %, tracked
  // 77.6 -> 79.5 % (4 copies: 89.8 / 79.3; noise 50 mm: 88.5 / 79.4).
  // [ours] With ground truth, a tracked hand farther than this from the true wrist is lost in
  // that frame (TrainingSequence::lost), and the other tracks there are no unknown examples
  // within 250 mm of the true palm either (one of them may be the hand). The benchmark's
  // train_02 lost its hand for 68 % of its frames (mean wrist error 327 mm), and the
  // classifiers learned its actions from another body part's windows, its references were
  // cut from them, and the hand's own track was an example of unknown motion. 0: off.
  double lost_hand_mm = 150.0;
  int noisy_copies = 8;
  double noise_mm = 35.0;
  double noise_correlation = 0.9;
  double jitter_mm = 8.0;
};

// A copy of `truth` (classifier data only) whose positions carry a simulated tracking error
// (see TrainingOptions::noisy_copies); the same seed gives the same copy. Throws
// triact::Error for a negative spread or a correlation outside [0, 1).
TrainingSequence withTrackingError(const TrainingSequence& truth, const TrainingOptions& options, unsigned seed);

// Throws triact::Error when the sequences disagree on the task or a class has no example.
RecognitionModel trainModel(const std::vector<TrainingSequence>& sequences, const TrainingOptions& options);

// The state of the HMM that labelled segment `i` belongs to: its action's state, or for a
// transfer the transfer between the actions labelled before and after it; -1 if none
// (unknown, or a transfer next to an interruption or at either end).
int segmentState(const std::vector<HmmState>& states, const std::vector<Segment>& labels, size_t i);

// The window of `window` positions ending at index `end` of a trajectory, if its frames
// have no gap longer than max_gap.
bool windowAt(const std::vector<int>& frames, const std::vector<double>& times, const Trajectory& points, size_t end,
              int window, int max_gap, Window& out);

}  // namespace triact
