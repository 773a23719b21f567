#pragma once
// Stage 1 of the method (method.md): scene flow from the trinocular rig and the detection of
// all moving objects. Per frame triple: trinocular stereo gives 3D points with their cam0
// pixels; dense optical flow on cam0 from the previous frame gives each point its lateral
// 3D velocity (V_X = Z u / f_x, V_Y = Z v / f_y per second; the velocity along depth is not
// computed, as in the paper; each point keeps its depth step along the flow, see ScenePoint);
// points faster than a threshold are moving; graph-based
// clustering of the moving points gives the objects, each approximated by an ellipsoid.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/ellipsoid.h"
#include "core/geometry/rig.h"
#include "core/sceneflow/clustering.h"
#include "core/sceneflow/optical_flow.h"
#include "core/sceneflow/stereo.h"

namespace triact {

struct SceneFlowOptions {
  StereoOptions stereo;
  OpticalFlowOptions flow;
  ClusteringOptions clustering;
  double moving_speed_mm_s = 50.0;  // points faster than this (laterally) are moving
  double max_frame_gap = 3.0;       // no velocities across a gap of more than this many frame intervals
  // [ours] Moving points whose image change (ScenePoint::image_change) is under this lie on a
  // still surface the flow bled onto: they stay moving (the hand's tracker reads them as a
  // sign of motion nearby) but form no objects. 0: every moving point is clustered.
  double cluster_min_change = 1.4;
  void check() const;               // throws triact::Error naming the option
};

struct ScenePoint {
  Eigen::Vector3f world;                                // mm
  Eigen::Vector3f velocity = Eigen::Vector3f::Zero();  // world, mm/s (lateral to cam0)
  cv::Point2f pixel;                                    // cam0, px
  float depth = 0.0f;                                   // z in cam0, mm
  // [ours] The change of depth since the previous frame: this depth minus the previous frame's
  // at the pixel the optical flow says the point came from (NaN where that had none). Too
  // noisy per point for the velocity, which stays lateral as in the paper; robust as the
  // median over an object's points (the hand's flow step).
  float depth_step = std::numeric_limits<float>::quiet_NaN();
  // [ours] How much cam0's image changed around the point since the previous frame: the mean
  // absolute grey difference over 5 x 5 px at its pixel, relative to the frame's median over
  // all points (the sensor noise, as most of a scene holds still). Near 1 or below: the
  // surface there did not move, whatever the flow says (flow bleeds past a moving outline).
  float image_change = std::numeric_limits<float>::quiet_NaN();
  int cluster = -1;                                     // index into SceneFlowFrame::objects, -1: none
  bool moving = false;
  // The point's pixel in an image of cam0 (or a map over it, such as a flow field), clamped to it.
  cv::Point pixelIn(const cv::Mat& m) const {
    return {std::clamp(cvRound(pixel.x), 0, m.cols - 1), std::clamp(cvRound(pixel.y), 0, m.rows - 1)};
  }
};

struct SceneObject {
  Ellipsoid ellipsoid;
  Eigen::Vector3f velocity = Eigen::Vector3f::Zero();  // median of its points, mm/s
  int num_points = 0;
};

struct SceneFlowTimings {
  double stereo_ms = 0.0, flow_ms = 0.0, clustering_ms = 0.0;
};

struct SceneFlowFrame {
  int frame = 0;
  double time_ms = 0.0;
  bool has_velocity = false;  // false on the first frame or after a long gap
  int grid_cells = 0;         // cells of cam0's matching grid (each holds at most one point)
  std::vector<ScenePoint> points;
  std::vector<SceneObject> objects;
  SceneFlowTimings timings;
};

// The lateral velocity that cam0's optical flow gives a point (method.md, stage 1, step 3):
// V_X = -Z u / f_x, V_Y = -Z v / f_y per second in cam0's frame, in world axes, where (u, v) is
// the flow from this frame back to the previous one at the point's pixel.
class LateralVelocity {
 public:
  LateralVelocity(const Camera& cam0, double per_second)
      : to_world_(cam0.R.transpose().cast<float>()),
        fx_(static_cast<float>(cam0.fx())),
        fy_(static_cast<float>(cam0.fy())),
        per_second_(static_cast<float>(per_second)) {}
  Eigen::Vector3f operator()(const cv::Vec2f& back, float depth) const {
    return to_world_ *
           Eigen::Vector3f(-back[0] * depth / fx_ * per_second_, -back[1] * depth / fy_ * per_second_, 0.0f);
  }

 private:
  Eigen::Matrix3f to_world_;
  float fx_, fy_, per_second_;
};

class SceneFlow {
 public:
  SceneFlow(const Rig& rig, const SceneFlowOptions& options);
  ~SceneFlow();

  // Processes the next frame triple of a sequence (frames in increasing order); velocities
  // come from the previous frame given here. Not thread-safe: one instance per thread.
  SceneFlowFrame process(int frame, double time_ms, const std::array<cv::Mat, 3>& images);
  // Forgets the previous frame (after seeking).
  void reset();
  const SceneFlowOptions& options() const { return options_; }

 private:
  Rig rig_;
  SceneFlowOptions options_;
  TrinocularStereo stereo_;
  OpticalFlow flow_;
  cv::Mat previous_;
  cv::Mat previous_depth_;  // CV_32F on cam0's matching grid: the previous frame's depth, 0: none
  double previous_time_ms_ = 0.0;
};

}  // namespace triact
