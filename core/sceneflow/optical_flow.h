#pragma once
// Dense optical flow on cam0 between consecutive frames (method.md, stage 1, step 2). The
// paper uses TV-L1; [ours] DIS by default (fast on a CPU), TV-L1 selectable for accuracy.

#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>
#include <string>

namespace triact {

enum class FlowMethod { kDis, kTvl1 };

struct OpticalFlowOptions {
  FlowMethod method = FlowMethod::kDis;  // DIS (fast) or TV-L1 (the paper's, about 100x slower)
  int dis_preset = 0;                    // DIS preset: 0 ultrafast, 1 fast, 2 medium
  int dis_finest_scale = -1;             // DIS finest pyramid level (-1: the preset's; level 1 follows
                                         // fast small objects better, but measured less stable)
  void check() const;                    // throws triact::Error naming the option
};

FlowMethod parseFlowMethod(const std::string& name);  // "dis" or "tvl1"
std::string flowMethodName(FlowMethod method);

class OpticalFlow {
 public:
  explicit OpticalFlow(const OpticalFlowOptions& options);
  ~OpticalFlow();
  OpticalFlow(const OpticalFlow&) = delete;
  OpticalFlow& operator=(const OpticalFlow&) = delete;

  // Displacement (px, CV_32FC2) of every pixel of `from` to where it is seen in `to`.
  // Not thread-safe: one instance per thread.
  cv::Mat compute(const cv::Mat& from, const cv::Mat& to);

 private:
  OpticalFlowOptions options_;
  cv::Ptr<cv::DenseOpticalFlow> flow_;
};

}  // namespace triact
