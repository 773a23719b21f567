#pragma once
// The worker's motion: the right hand performs the task cycle (screw: small turning
// motions at the screw; clean: back-and-forth strokes; plug: approach, push, retract;
// transfer: a smooth arc between locations), with speed and amplitude varying per person
// and per repetition, and optional interruptions (the hand leaves the task, to the face or
// to the toolbox), labelled `unknown`. The left arm, the head and the torso move too.

#include <string>
#include <vector>

#include "core/synth/scene.h"

namespace triact::synth {

// A labelled span of time (s): what the right hand does.
struct TimedSegment {
  std::string action;  // a task action, "transfer" or "unknown"
  double t0 = 0.0, t1 = 0.0;
};

// An interruption and the action after it fit in the last kInterruptionRoomS seconds; each
// interruption takes a share of the time before of at least kSecondsPerInterruption.
constexpr double kInterruptionRoomS = 10.0;
constexpr double kSecondsPerInterruption = 9.0;
inline double minimumSecondsForInterruptions(int n) {
  return n > 0 ? kInterruptionRoomS + kSecondsPerInterruption * n : 0.0;
}

class WorkerMotion {
 public:
  // Plans `duration_s` seconds of work through `cycle` (action names that have a location
  // in the workcell), with `interruptions` interruptions at random action boundaries (throws triact::Error
  // when they do not fit: see minimumSecondsForInterruptions).
  WorkerMotion(const PersonParams& person, const Workcell& workcell, const std::vector<std::string>& cycle,
               double duration_s, int interruptions, unsigned seed);

  BodyPose pose(double t) const;
  const std::vector<TimedSegment>& segments() const { return labels_; }

 private:
  enum class Kind { kTransfer, kScrew, kClean, kPlug, kDwell };
  struct Piece {
    Kind kind;
    double t0, t1;
    Eigen::Vector3d from, to;          // wrist (transfer: start and end; actions: base)
    Eigen::Vector3d dir_from, dir_to;  // hand direction at the start and the end
    double amplitude = 0.0, frequency = 0.0, lift = 0.0, phase = 0.0;
    Eigen::Vector3d stroke = Eigen::Vector3d::UnitX();
  };
  void rightHand(double t, Eigen::Vector3d* wrist, Eigen::Vector3d* dir, double* roll) const;

  PersonParams person_;
  Workcell workcell_;
  std::vector<Piece> pieces_;
  std::vector<TimedSegment> labels_;
  double phase_[6];  // phases of the secondary motions
};

}  // namespace triact::synth
