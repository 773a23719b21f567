#pragma once
// groundtruth.csv: 3D reference points of the working hand per frame (world, mm).
// A point that is unknown in a frame holds NaN.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>

namespace triact {

struct HandGroundTruth {
  Eigen::Vector3d fingertip = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d wrist = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d forearm = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  bool hasWrist() const { return wrist.allFinite(); }
  bool hasWristAndFingertip() const { return hasWrist() && fingertip.allFinite(); }
  // Where `p` lies from the wrist along the arm: its offset's component up the forearm
  // (towards the forearm point) and towards the fingertip, mm, signed. None without the
  // forearm point and the fingertip, or where either coincides with the wrist.
  struct ArmOffset {
    double up_forearm_mm = 0.0, to_fingertip_mm = 0.0;
  };
  std::optional<ArmOffset> alongArm(const Eigen::Vector3d& p) const;
};

using GroundTruth = std::map<int, HandGroundTruth>;  // frame -> points

GroundTruth readGroundTruth(const std::string& path);
void writeGroundTruth(const std::string& path, const GroundTruth& gt);

}  // namespace triact
