#pragma once
// groundtruth.csv: 3D reference points of the working hand per frame (world, mm).
// A point that is unknown in a frame holds NaN.

#include <Eigen/Core>
#include <map>
#include <string>

namespace triact {

struct HandGroundTruth {
  Eigen::Vector3d fingertip = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d wrist = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d forearm = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  bool hasWrist() const { return wrist.allFinite(); }
  bool hasWristAndFingertip() const { return hasWrist() && fingertip.allFinite(); }
};

using GroundTruth = std::map<int, HandGroundTruth>;  // frame -> points

GroundTruth readGroundTruth(const std::string& path);
void writeGroundTruth(const std::string& path, const GroundTruth& gt);

}  // namespace triact
