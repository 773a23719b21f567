#pragma once
// Tracking scores (method.md, "Scoring"; the paper's Fig. 5): per sequence, the mean and
// standard deviation of the distance between the hand estimate and the ground-truth wrist,
// the fraction of frames with a hand estimate, and the re-initialisations. [ours] Where it
// went wrong: the frames farther off than far_error_mm, the longest run of them, and the
// mean error while each labelled action was done.

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/eval/tracking_events.h"
#include "core/geometry/camera.h"
#include "core/io/groundtruth.h"
#include "core/io/labels.h"

namespace triact {

struct HandEstimate {
  int frame = 0;
  int track_id = 0;
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  bool reinit = false;
};

// Reads a hand.csv (sequence-format.md); throws triact::Error naming the file and line.
std::vector<HandEstimate> readHandCsv(const std::string& path);

// The error while one labelled action was done.
struct ActionError {
  std::string action;
  int frames = 0;  // frames of it with a ground-truth wrist and a hand estimate
  double mean_error_mm = 0.0;
};

struct TrackingScore {
  std::string name;
  int frames = 0;              // frames with a ground-truth wrist
  int estimated = 0;           // of those, frames with a hand estimate
  double mean_error_mm = 0.0, std_error_mm = 0.0, median_error_mm = 0.0, max_error_mm = 0.0;
  int reinitialisations = 0;
  double far_error_mm = TrackingEventOptions{}.error_threshold_mm;  // the GUI event list's threshold
  int far_frames = 0;           // frames with an estimate farther than far_error_mm from the wrist
  // The longest run of such frames in a row (frames of the ground truth; one without an
  // estimate ends a run); none when far_frames is 0.
  int longest_far_begin = -1, longest_far_end = -1;
  std::vector<ActionError> by_action;  // the labels' actions in the order they first occur
  // [ours] With cam0's ground-truth depth (handHiddenInCam0): of the frames with an estimate,
  // those whose true hand cam0 did not see, and the mean error then and otherwise; -1: no depth.
  int hidden_frames = -1, visible_frames = 0;
  double hidden_error_mm = 0.0, visible_error_mm = 0.0;
  // [ours] Where the estimates lie from the true wrist, over the frames whose ground truth
  // has the forearm point and the fingertip as well: the mean of the error's component up the
  // forearm (towards the forearm point) and towards the fingertip, signed. An estimate that
  // slid up the arm shows as a large positive first figure; one on the fingers, the second.
  int arm_frames = 0;
  double up_forearm_mm = 0.0, to_fingertip_mm = 0.0;
  double coverage() const { return frames ? double(estimated) / frames : 0.0; }
  int longestFarFrames() const { return far_frames ? longest_far_end - longest_far_begin + 1 : 0; }
  nlohmann::json toJson() const;
};

// Where cam0 did not see the true hand: frame -> hidden, for each frame with a ground-truth
// wrist and fingertip and a depth map (`depth` of cam0, 16-bit mm, 0 = none; empty: none).
// Hidden: at least 2 of 4 points along the hand (0.2-0.8 of the way from the wrist to the
// fingertip) lie behind a surface more than `margin_mm` nearer, or outside the image.
// `depth` is called from several threads at once.
std::map<int, bool> handHiddenInCam0(const GroundTruth& gt, const Camera& cam0,
                                     const std::function<cv::Mat(int)>& depth, double margin_mm = 40.0);

// `labels` (labels.csv, may be empty) gives by_action, `hidden` (handHiddenInCam0, may be
// empty) the hidden and visible errors.
TrackingScore scoreTracking(const std::string& name, const std::vector<HandEstimate>& hand, const GroundTruth& gt,
                            const std::vector<Segment>& labels = {}, const std::map<int, bool>& hidden = {});
// Over several sequences' scores (those with ground truth): the range and mean of their mean
// errors, the range of their standard deviations, all re-initialisations and the coverage.
struct TrackingSummary {
  int sequences = 0;
  double mean_of_means_mm = 0.0, min_mean_mm = 0.0, max_mean_mm = 0.0, min_std_mm = 0.0, max_std_mm = 0.0;
  int reinitialisations = 0;
  int frames = 0, estimated = 0;
  nlohmann::json toJson() const;
};
TrackingSummary summarizeTracking(const std::vector<TrackingScore>& scores);

// The Fig. 5 table, with a summary line below when there are several sequences; below it, when
// a score has labels, the mean error per action and sequence.
std::string formatTrackingScores(const std::vector<TrackingScore>& scores);

}  // namespace triact
