#pragma once
// The features of a window of W time steps of one track's trajectory (method.md, stage 3,
// level 1): how it moves (speed mean and spread, path length, straightness, turning) and
// where (height, the distance to each of the task's action locations, and where it ends).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/task.h"
#include "core/recognition/ldt.h"

namespace triact {

struct Window {
  Trajectory points;           // world, mm, oldest first
  std::vector<double> times;   // seconds, one per point
};

// Which features a classifier sees.
enum class FeatureSet {
  kMotion,    // speed mean, speed std, path length, straightness, turning, height
  kSpatial,   // motion, then the distance from the window's mean to each action location, then
              // [ours] for its newest position (the mean of the last two) the distance to the
              // nearest action location and the height: the mean lags half a window behind a
              // hand that leaves the task (20 test sequences, true hand: safety 40 ms sooner)
  kDistance,  // the distance to the nearest action location, its mean speed there, the height
};

// Where a trajectory ends: the mean of its last two positions (the tracker's jitter halved),
// its only one, or zero when it is empty.
Eigen::Vector3d newestPosition(const Trajectory& trajectory);

// The distance from `p` to the nearest of the task's action locations (0 for a task without
// actions).
double nearestLocationDistance(const Eigen::Vector3d& p, const Task& task);

// The features as one row (CV_32F-ready). `up` is the world direction of height (unit).
std::vector<float> windowFeatures(const Window& window, const Task& task, const Eigen::Vector3d& up, FeatureSet set);
int featureCount(const Task& task, FeatureSet set);

}  // namespace triact
