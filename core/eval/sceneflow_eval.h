#pragma once
// Scoring stage 1 against the generator's ground truth (issue: scene flow and detection):
// stereo density and depth error against the cam0 depth maps, and how often a detected
// object lies near the moving hand.

#include <array>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/rig.h"
#include "core/io/groundtruth.h"
#include "core/sceneflow/scene_flow.h"

namespace triact {

struct SceneFlowEvalOptions {
  double hand_moving_mm_s = 100.0;     // the hand moves when its wrist's lateral speed (cam0's image
                                       // plane) exceeds this: the sensor sees no motion along depth
  double detection_radius_mm = 100.0;  // an object within this of the hand (wrist-fingertip) detects it
  double outlier_disparity_px = 3.0;   // a stereo point is an outlier beyond this disparity error
};

// Summary over the frames added.
struct SceneFlowReport {
  std::string name;
  int frames = 0;                 // frames with velocities (scored)
  double density = 0.0;           // fraction of cam0's matching grid with a 3D point
  double depth_error_median_mm = 0.0, depth_error_p90_mm = 0.0;
  double disparity_error_median_px = 0.0, disparity_error_p90_px = 0.0;
  double outlier_fraction = 0.0;  // of the points with ground truth
  double one_pixel_depth_mm = 0.0;  // depth error of one pixel of disparity at the median depth
  int hand_moving_frames = 0, hand_detected_frames = 0;
  double objects_per_frame = 0.0;
  double stereo_ms = 0.0, flow_ms = 0.0, clustering_ms = 0.0;  // mean per frame

  double detectionRate() const { return hand_moving_frames ? double(hand_detected_frames) / hand_moving_frames : 0.0; }
  nlohmann::json toJson() const;
};

class SceneFlowEvaluator {
 public:
  SceneFlowEvaluator(const Rig& rig, const SceneFlowEvalOptions& options = {});

  // One processed frame with its ground truth: cam0 depth (CV_16U mm, or empty), the hand
  // in this frame and the previous one (nullptr when unknown), and the time between them.
  void add(const SceneFlowFrame& frame, const cv::Mat& depth, const HandGroundTruth* hand,
           const HandGroundTruth* previous_hand, double dt_ms);
  SceneFlowReport report(const std::string& name) const;
  // Sums the counts of several evaluators (e.g. a set of sequences) into one report.
  void merge(const SceneFlowEvaluator& other);

 private:
  // Errors are kept as histograms: exact enough for percentiles, small for long sequences.
  static constexpr int kBins = 4000;
  std::array<double, kBins> depth_hist_{};      // 0.5 mm bins
  std::array<double, kBins> disparity_hist_{};  // 0.005 px bins
  Rig rig_;
  SceneFlowEvalOptions options_;
  double fb_ = 0.0;
  long long points_ = 0, grid_cells_ = 0, scored_ = 0, outliers_ = 0;
  double depth_sum_ = 0.0;
  int frames_ = 0, moving_ = 0, detected_ = 0;
  long long objects_ = 0;
  double stereo_ms_ = 0.0, flow_ms_ = 0.0, clustering_ms_ = 0.0;
};

// Text table of reports, one line each.
std::string formatSceneFlowReports(const std::vector<SceneFlowReport>& reports);

}  // namespace triact
