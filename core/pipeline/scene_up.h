#pragma once
// The world's up direction of a sequence: rig.yaml's `up`, or estimated from the static scene
// of its first frame (trinocular stereo with the default options, then estimateUp).

#include <Eigen/Core>
#include <string>

#include "core/geometry/rig.h"
#include "core/io/sequence.h"

namespace triact {

struct SceneUp {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // unit, world
  // Where it came from: "rig.yaml", "estimated" (from the scene), or "cam0" (nothing to
  // estimate from: cam0's image up, as if the rig were upright).
  std::string source;
};

// Deterministic: the same sequence gives the same up in every command and in the window.
SceneUp sceneUp(const Sequence& seq);
// The sequence's rig with `up` set (as sceneUp gives it).
Rig uprightRig(const Sequence& seq);

}  // namespace triact
