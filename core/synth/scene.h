#pragma once
// The synthetic workcell: a workbench with an engine-like workpiece, a cluttered
// background, distractors, and the worker, all in scene coordinates S (mm; x right as seen
// from the default viewpoint, y away from the camera, z up, origin on the floor under the
// bench). The generator places the rig and maps S into world = cam0 coordinates.

#include <Eigen/Core>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/synth/primitive.h"

namespace triact::synth {

// Object ids of what the renderer draws (the id buffer tells which part a pixel sees).
enum ObjectId : int {
  kRightHand = 1,
  kRightForearm = 2,
  kRightUpperArm = 3,
  kLeftHand = 4,
  kLeftForearm = 5,
  kLeftUpperArm = 6,
  kHead = 7,
  kTorso = 8,
  kLegs = 9,
  kConveyorBox = 10,
  kWalker = 11,
  kLamp = 12,
  kBench = 20,
  kWorkpiece = 21,
  kShelves = 22,
  kWall = 23,
  kFloor = 24,
  kClutter = 25,
};

// What distinguishes one worker from another.
struct PersonParams {
  int id = 0;
  double height_scale = 1.0;     // body size relative to a 1.75 m person
  double upper_arm_mm = 300.0;   // shoulder to elbow
  double forearm_mm = 265.0;     // elbow to wrist
  double palm_offset_mm = 75.0;  // wrist to palm centre (real hands: 60-90 mm)
  double shoulder_half_width_mm = 185.0;
  double speed = 1.0;            // motion speed factor (durations / speed)
  double amplitude = 1.0;        // motion amplitude factor
  bool long_sleeves = true;
  bool gloves = false;
  Material clothing;
  Material skin;
  Material glove;
  Material trousers;
};

// Person `id` (any integer; each is a different, reproducible person).
PersonParams personParams(int id);

// Where the rig stands: distance to the look-at point between workpiece and worker, yaw
// about the vertical (left/right) and elevation (looking down at the bench).
struct Viewpoint {
  double distance_mm = 2700.0;
  double yaw_deg = 0.0;
  double elevation_deg = 15.0;
};

// Viewpoint `id`: 0 is the default frontal view; others are spread over 2.2-3.3 m and
// +-30 degrees of yaw.
Viewpoint viewpointParams(int id);

// The point S the rig looks at.
Eigen::Vector3d lookAtPoint();

// The static part of the workcell and the action locations (S).
struct Workcell {
  std::vector<Primitive> static_primitives;
  std::map<std::string, Eigen::Vector3d> locations;  // screw1, screw2, clean, plug
  // Unit direction from each location to the wrist while the hand works there: the way
  // the hand reaches it without passing through the workpiece.
  std::map<std::string, Eigen::Vector3d> approach;
  Eigen::Vector3d worker_base = Eigen::Vector3d(0.0, 430.0, 0.0);  // floor point under the worker
};

// Builds the workcell. The locations are those that give the example task of
// sequence-format.md at viewpoint 0; the clutter is drawn from `seed`. The wall and the
// pegboard behind the worker get `backdrop_albedo`: set to the clothing's, it makes the
// hard case of a worker within a few grey levels of the background behind.
Workcell buildWorkcell(unsigned seed, float backdrop_albedo = 0.5f);

// Joint positions of the worker at one instant (S).
struct BodyPose {
  Eigen::Vector3d torso_center, head_center;
  Eigen::Vector3d shoulder[2], elbow[2], wrist[2];  // [0] right, [1] left
  Eigen::Vector3d hand_direction[2];               // unit, wrist -> fingertips
  double hand_roll[2] = {0.0, 0.0};                 // rad, about hand_direction
  double head_yaw = 0.0;
};

// Shoulder positions for a torso centre (the arms hang from them).
void shoulderPositions(const PersonParams& person, const Eigen::Vector3d& torso_center, Eigen::Vector3d out[2]);
// Two-link inverse kinematics: the elbow for a shoulder and a wrist target, with the elbow
// bending towards `pole`. The wrist is pulled onto the reachable sphere when too far;
// returns the wrist actually reached.
Eigen::Vector3d solveArm(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& wrist_target, double upper,
                         double fore, const Eigen::Vector3d& pole, Eigen::Vector3d* elbow);

// Ground-truth points of the working (right) hand for a pose.
struct HandPoints {
  Eigen::Vector3d fingertip, wrist, forearm;
};
HandPoints handPoints(const PersonParams& person, const BodyPose& pose);

// The worker's primitives (S) for a pose; the legs are static and come separately.
std::vector<Primitive> personPrimitives(const PersonParams& person, const BodyPose& pose);
std::vector<Primitive> legPrimitives(const PersonParams& person, const Eigen::Vector3d& worker_base);

// Moving background objects at time t (s): a box on a conveyor, a person walking past
// behind the worker, a swinging lamp. `count` of them (0-3), their phases from `seed`.
std::vector<Primitive> distractorPrimitives(int count, unsigned seed, double t);

}  // namespace triact::synth

namespace triact::synth {

// Pose of cam0 in S for a viewpoint: X_cam0 = R (X_S - C).
void cam0Pose(const Viewpoint& viewpoint, Eigen::Matrix3d* R, Eigen::Vector3d* C);

}  // namespace triact::synth
