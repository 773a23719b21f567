#include "core/eval/sceneflow_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace triact {

namespace {

double percentile(const double* hist, int bins, double bin_width, double q) {
  double total = 0.0;
  for (int i = 0; i < bins; ++i) total += hist[i];
  if (total <= 0.0) return 0.0;
  double acc = 0.0;
  for (int i = 0; i < bins; ++i) {
    acc += hist[i];
    if (acc >= q * total) return (i + 0.5) * bin_width;
  }
  return bins * bin_width;
}

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

constexpr double kDepthBin = 0.5, kDisparityBin = 0.005;

}  // namespace

SceneFlowEvaluator::SceneFlowEvaluator(const Rig& rig, const SceneFlowEvalOptions& options)
    : rig_(rig), options_(options) {
  fb_ = rig.cam(0).fx() * rig.baseline(0, 1);
}

void SceneFlowEvaluator::add(const SceneFlowFrame& frame, const cv::Mat& depth, const HandGroundTruth* hand,
                             const HandGroundTruth* previous_hand, double dt_ms) {
  if (!frame.has_velocity) return;
  ++frames_;
  objects_ += static_cast<long long>(frame.objects.size());
  stereo_ms_ += frame.timings.stereo_ms;
  flow_ms_ += frame.timings.flow_ms;
  clustering_ms_ += frame.timings.clustering_ms;
  points_ += static_cast<long long>(frame.points.size());
  grid_cells_ += frame.grid_cells;
  if (!depth.empty()) {
    for (const auto& p : frame.points) {
      const int u = cvRound(p.pixel.x), v = cvRound(p.pixel.y);
      if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows) continue;
      const double truth = depth.at<uint16_t>(v, u);
      if (truth <= 0.0) continue;
      const double err = std::abs(p.depth - truth);
      const double disp_err = std::abs(fb_ / p.depth - fb_ / truth);
      depth_hist_[std::min(kBins - 1, static_cast<int>(err / kDepthBin))] += 1.0;
      disparity_hist_[std::min(kBins - 1, static_cast<int>(disp_err / kDisparityBin))] += 1.0;
      ++scored_;
      depth_sum_ += truth;
      outliers_ += disp_err > options_.outlier_disparity_px;
    }
  }
  if (hand && previous_hand && hand->hasWrist() && previous_hand->hasWrist() && hand->fingertip.allFinite() &&
      dt_ms > 0.0) {
    const Camera& cam0 = rig_.cam(0);
    const Eigen::Vector3d motion = cam0.R * (hand->wrist - previous_hand->wrist);
    const double lateral_speed = motion.head<2>().norm() * 1000.0 / dt_ms;
    if (lateral_speed > options_.hand_moving_mm_s) {
      ++moving_;
      for (const auto& o : frame.objects)
        if (distanceToSegment(o.ellipsoid.center, hand->wrist, hand->fingertip) <= options_.detection_radius_mm) {
          ++detected_;
          break;
        }
    }
  }
}

void SceneFlowEvaluator::merge(const SceneFlowEvaluator& o) {
  for (int i = 0; i < kBins; ++i) depth_hist_[i] += o.depth_hist_[i], disparity_hist_[i] += o.disparity_hist_[i];
  points_ += o.points_;
  grid_cells_ += o.grid_cells_;
  scored_ += o.scored_;
  outliers_ += o.outliers_;
  depth_sum_ += o.depth_sum_;
  frames_ += o.frames_;
  moving_ += o.moving_;
  detected_ += o.detected_;
  objects_ += o.objects_;
  stereo_ms_ += o.stereo_ms_;
  flow_ms_ += o.flow_ms_;
  clustering_ms_ += o.clustering_ms_;
}

SceneFlowReport SceneFlowEvaluator::report(const std::string& name) const {
  SceneFlowReport r;
  r.name = name;
  r.frames = frames_;
  r.density = grid_cells_ ? double(points_) / grid_cells_ : 0.0;
  r.depth_error_median_mm = percentile(depth_hist_.data(), kBins, kDepthBin, 0.5);
  r.depth_error_p90_mm = percentile(depth_hist_.data(), kBins, kDepthBin, 0.9);
  r.disparity_error_median_px = percentile(disparity_hist_.data(), kBins, kDisparityBin, 0.5);
  r.disparity_error_p90_px = percentile(disparity_hist_.data(), kBins, kDisparityBin, 0.9);
  r.outlier_fraction = scored_ ? double(outliers_) / scored_ : 0.0;
  const double mean_depth = scored_ ? depth_sum_ / scored_ : 0.0;
  r.one_pixel_depth_mm = mean_depth * mean_depth / fb_;
  r.hand_moving_frames = moving_;
  r.hand_detected_frames = detected_;
  r.objects_per_frame = frames_ ? double(objects_) / frames_ : 0.0;
  r.stereo_ms = frames_ ? stereo_ms_ / frames_ : 0.0;
  r.flow_ms = frames_ ? flow_ms_ / frames_ : 0.0;
  r.clustering_ms = frames_ ? clustering_ms_ / frames_ : 0.0;
  return r;
}

nlohmann::json SceneFlowReport::toJson() const {
  return {{"name", name},
          {"frames", frames},
          {"stereo",
           {{"density", density},
            {"depth_error_median_mm", depth_error_median_mm},
            {"depth_error_p90_mm", depth_error_p90_mm},
            {"disparity_error_median_px", disparity_error_median_px},
            {"disparity_error_p90_px", disparity_error_p90_px},
            {"outlier_fraction", outlier_fraction},
            {"one_pixel_depth_mm", one_pixel_depth_mm}}},
          {"detection",
           {{"hand_moving_frames", hand_moving_frames},
            {"hand_detected_frames", hand_detected_frames},
            {"rate", detectionRate()},
            {"objects_per_frame", objects_per_frame}}},
          {"ms_per_frame", {{"stereo", stereo_ms}, {"flow", flow_ms}, {"clustering", clustering_ms}}}};
}

std::string formatSceneFlowReports(const std::vector<SceneFlowReport>& reports) {
  std::string out =
      "sequence      frames  density  depth err med/p90 mm  disp err med/p90 px  outliers  1px@depth  hand det.  "
      "objects  ms stereo/flow/clust\n";
  char line[512];
  for (const auto& r : reports) {
    std::snprintf(line, sizeof(line),
                  "%-12s %7d  %6.1f%%  %8.1f / %-8.1f  %8.2f / %-7.2f  %6.2f%%  %7.0f mm  %6.1f%% (%d/%d)  %5.2f  "
                  "%5.1f / %.1f / %.1f\n",
                  r.name.c_str(), r.frames, 100.0 * r.density, r.depth_error_median_mm, r.depth_error_p90_mm,
                  r.disparity_error_median_px, r.disparity_error_p90_px, 100.0 * r.outlier_fraction,
                  r.one_pixel_depth_mm, 100.0 * r.detectionRate(), r.hand_detected_frames, r.hand_moving_frames,
                  r.objects_per_frame, r.stereo_ms, r.flow_ms, r.clustering_ms);
    out += line;
  }
  return out;
}

}  // namespace triact
