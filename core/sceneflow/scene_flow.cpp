#include "core/sceneflow/scene_flow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/util/error.h"
#include "core/util/statistics.h"

namespace triact {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void SceneFlowOptions::check() const {
  stereo.check();
  flow.check();
  clustering.check();
  if (!(moving_speed_mm_s >= 0.0)) throw Error("scene flow option moving_speed_mm_s: expected a speed >= 0");
  if (!(max_frame_gap >= 1.0)) throw Error("scene flow option max_frame_gap: expected at least 1 interval");
  if (!(cluster_min_change >= 0.0))
    throw Error("scene flow option cluster_min_change: expected an image change >= 0 (0: off)");
}

SceneFlow::SceneFlow(const Rig& rig, const SceneFlowOptions& options)
    : rig_(rig), options_(options), stereo_(rig, options.stereo), flow_(options.flow) {
  options_.check();
}

SceneFlow::~SceneFlow() = default;

void SceneFlow::reset() {
  previous_.release();
  previous_depth_.release();
}

SceneFlowFrame SceneFlow::process(int frame, double time_ms, const std::array<cv::Mat, 3>& images) {
  SceneFlowFrame out;
  out.frame = frame;
  out.time_ms = time_ms;
  auto start = std::chrono::steady_clock::now();
  StereoResult stereo = stereo_.compute(images);
  out.timings.stereo_ms = millisecondsSince(start);
  out.grid_cells = stereo.grid.area();

  // This frame's depth on cam0's matching grid, for the next frame's depth steps.
  const int ds = options_.stereo.downsample;
  cv::Mat depth_grid(stereo.grid, CV_32F, cv::Scalar(0.0f));
  const cv::Rect grid_rect(0, 0, stereo.grid.width, stereo.grid.height);
  out.points.reserve(stereo.points.size());
  for (const auto& p : stereo.points) {
    ScenePoint sp;
    sp.world = p.world;
    sp.pixel = p.pixel;
    sp.depth = p.depth;
    out.points.push_back(sp);
    const cv::Point cell = matchingCell(p.pixel, ds);
    if (grid_rect.contains(cell)) depth_grid.at<float>(cell) = p.depth;
  }

  const double dt_ms = time_ms - previous_time_ms_;
  const bool usable = !previous_.empty() && dt_ms > 0.0 && dt_ms <= options_.max_frame_gap * rig_.frame_interval_ms;
  if (usable) {
    start = std::chrono::steady_clock::now();
    // Flow from this frame back to the previous one, at this frame's pixels: the motion
    // that brought each point here is minus that displacement.
    const cv::Mat back = flow_.compute(images[0], previous_);
    out.timings.flow_ms = millisecondsSince(start);
    const Camera& cam0 = rig_.cam(0);
    const LateralVelocity velocity(cam0, 1000.0 / dt_ms);
    const float threshold2 = static_cast<float>(options_.moving_speed_mm_s * options_.moving_speed_mm_s);
    for (auto& p : out.points) {
      const cv::Vec2f d = back.at<cv::Vec2f>(p.pixelIn(back));
      p.velocity = velocity(d, p.depth);
      p.moving = p.velocity.squaredNorm() > threshold2;
      if (previous_depth_.size() == depth_grid.size()) {
        const cv::Point source = matchingCell(cv::Point2f(p.pixel.x + d[0], p.pixel.y + d[1]), ds);
        if (grid_rect.contains(source)) {
          const float before = previous_depth_.at<float>(source);
          if (before > 0.0f) p.depth_step = p.depth - before;
        }
      }
    }
    out.has_velocity = true;
    // The image change at every point (see ScenePoint::image_change): the mean absolute grey
    // difference to the previous frame over 5 x 5 px, over the frame's median.
    cv::Mat difference, change;
    cv::absdiff(images[0], previous_, difference);
    cv::boxFilter(difference, change, CV_32F, cv::Size(5, 5));
    std::vector<float> at(out.points.size());
    for (size_t i = 0; i < out.points.size(); ++i) {
      const cv::Point c(std::clamp(cvRound(out.points[i].pixel.x), 0, change.cols - 1),
                        std::clamp(cvRound(out.points[i].pixel.y), 0, change.rows - 1));
      at[i] = change.at<float>(c);
    }
    if (!at.empty()) {
      const float noise = std::max(0.5f, upperMedian(at));  // grey levels (a noise-free image: 0)
      for (size_t i = 0; i < out.points.size(); ++i) out.points[i].image_change = at[i] / noise;
    }

    start = std::chrono::steady_clock::now();
    std::vector<Eigen::Vector3f> positions, velocities;
    std::vector<int> index;
    const float min_change = static_cast<float>(options_.cluster_min_change);
    for (int i = 0; i < static_cast<int>(out.points.size()); ++i)
      if (out.points[i].moving && !(out.points[i].image_change < min_change)) {
        positions.push_back(out.points[i].world);
        velocities.push_back(out.points[i].velocity);
        index.push_back(i);
      }
    const auto clusters = clusterPoints(positions, velocities, options_.clustering);
    for (const auto& members : clusters) {
      SceneObject object;
      object.ellipsoid = fitEllipsoid(positions, members, cam0.R, cam0.t, options_.clustering);
      object.num_points = static_cast<int>(members.size());
      // The median per axis: flow at an object's outline is blurred with the background's.
      std::vector<float> axis(members.size());
      for (int k = 0; k < 3; ++k) {
        for (size_t m = 0; m < members.size(); ++m) axis[m] = velocities[members[m]][k];
        object.velocity[k] = upperMedian(axis);
      }
      for (int m : members) out.points[index[m]].cluster = static_cast<int>(out.objects.size());
      out.objects.push_back(object);
    }
    out.timings.clustering_ms = millisecondsSince(start);
  }
  previous_ = images[0].clone();
  previous_depth_ = depth_grid;
  previous_time_ms_ = time_ms;
  return out;
}

}  // namespace triact
