#include "core/pipeline/scene_up.h"

#include <algorithm>
#include <vector>

#include "core/geometry/up_estimate.h"
#include "core/sceneflow/stereo.h"

namespace triact {

SceneUp sceneUp(const Sequence& seq) {
  const Rig& rig = seq.rig();
  if (rig.up) return {*rig.up, "rig.yaml"};
  const Camera& cam0 = rig.cam(0);
  const SceneUp fallback{-cam0.R.row(1).transpose(), "cam0"};
  if (seq.frames().empty()) return fallback;
  const TrinocularStereo stereo(rig, StereoOptions{});
  const StereoResult result = stereo.compute(seq.images(seq.frames().front()));
  std::vector<Eigen::Vector3d> points;
  points.reserve(result.points.size());
  for (const auto& p : result.points) points.push_back(p.world.cast<double>());
  const auto estimate = estimateUp(points, cam0, cam0.fx() * std::min(rig.baseline(0, 1), rig.baseline(0, 2)));
  if (!estimate) return fallback;
  return {estimate->up, "estimated"};
}

Rig uprightRig(const Sequence& seq) {
  Rig rig = seq.rig();
  rig.up = sceneUp(seq).up;
  return rig;
}

}  // namespace triact
