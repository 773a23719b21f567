#pragma once
// Tracking scores (method.md, "Scoring"; the paper's Fig. 5): per sequence, the mean and
// standard deviation of the distance between the hand estimate and the ground-truth wrist,
// the fraction of frames with a hand estimate, and the re-initialisations.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/groundtruth.h"

namespace triact {

struct HandEstimate {
  int frame = 0;
  int track_id = 0;
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  bool reinit = false;
};

// Reads a hand.csv (sequence-format.md); throws triact::Error naming the file and line.
std::vector<HandEstimate> readHandCsv(const std::string& path);

struct TrackingScore {
  std::string name;
  int frames = 0;              // frames with a ground-truth wrist
  int estimated = 0;           // of those, frames with a hand estimate
  double mean_error_mm = 0.0, std_error_mm = 0.0, median_error_mm = 0.0, max_error_mm = 0.0;
  int reinitialisations = 0;
  double coverage() const { return frames ? double(estimated) / frames : 0.0; }
  nlohmann::json toJson() const;
};

TrackingScore scoreTracking(const std::string& name, const std::vector<HandEstimate>& hand, const GroundTruth& gt);
std::string formatTrackingScores(const std::vector<TrackingScore>& scores);

}  // namespace triact
