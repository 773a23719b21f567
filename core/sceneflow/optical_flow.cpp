#include "core/sceneflow/optical_flow.h"

#include <opencv2/optflow.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/util/error.h"

namespace triact {

void OpticalFlowOptions::check() const {
  if (dis_preset < 0 || dis_preset > 2) throw Error("flow option dis_preset: expected 0 (ultrafast), 1 (fast) or 2 (medium)");
  if (dis_finest_scale < -1 || dis_finest_scale > 4) throw Error("flow option dis_finest_scale: expected -1 to 4");
}

FlowMethod parseFlowMethod(const std::string& name) {
  if (name == "dis") return FlowMethod::kDis;
  if (name == "tvl1") return FlowMethod::kTvl1;
  throw Error("flow method '" + name + "': expected dis or tvl1");
}

std::string flowMethodName(FlowMethod method) { return method == FlowMethod::kDis ? "dis" : "tvl1"; }

OpticalFlow::OpticalFlow(const OpticalFlowOptions& options) : options_(options) {
  options_.check();
  if (options_.method == FlowMethod::kDis) {
    auto dis = cv::DISOpticalFlow::create(options_.dis_preset);
    if (options_.dis_finest_scale >= 0) dis->setFinestScale(options_.dis_finest_scale);
    flow_ = dis;
  }
  else
    flow_ = cv::optflow::DualTVL1OpticalFlow::create();
}

OpticalFlow::~OpticalFlow() = default;

cv::Mat OpticalFlow::compute(const cv::Mat& from, const cv::Mat& to) {
  if (from.type() != CV_8UC1 || to.type() != CV_8UC1 || from.size() != to.size())
    throw Error("optical flow: expected two 8-bit grey images of one size");
  cv::Mat flow;
  flow_->calc(from, to, flow);
  return flow;
}

}  // namespace triact
