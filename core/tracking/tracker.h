#pragma once
// The 3D tracker of all moving objects and the working hand (paper Sec. 3). Every step:
// each track moves by the image-based mean shift, then by the point-cloud mean shift over
// the frame's moving points, and its target model is updated; clusters that no track
// explains start new tracks; duplicates are merged; a track that has not moved for more
// than `max_static_steps` steps is deleted. The hand is one of the tracks: chosen at the
// start by a point, and re-initialised with the track nearest its last position when its
// track is lost.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "core/geometry/ellipsoid.h"
#include "core/geometry/rig.h"
#include "core/sceneflow/scene_flow.h"
#include "core/tracking/mean_shift.h"
#include "core/tracking/target_model.h"

namespace triact {

struct TrackerOptions {
  TargetModelOptions model;
  MeanShiftOptions mean_shift;
  double static_motion_mm = 6.0;   // a step moving a track less than this is a step without motion
  int max_static_steps = 5;        // deleted after more steps than this without motion
  double birth_distance_mm = 170.0;  // a cluster whose centre is farther than this from every track starts one
  double merge_distance_mm = 100.0;  // tracks closer than this are duplicates: the younger goes (with 45 mm
                                     // and 90 mm the body-part pieces made 50-100 tracks and 7 fps)
  double max_depth_step_mm = 150.0;  // the point-cloud stage may move a track at most this far per step
  double wrist_offset_mm = 75.0;   // the hand's ellipsoid centre is the palm; the wrist lies this far along
                                   // its major axis, towards the arm
  double hand_select_distance_mm = 250.0;  // the hand is the track nearest the given point, within this
  double arm_radius_mm = 200.0;      // the arm's direction at the hand: moving points within this of it
  double cluster_pull = 0.5;         // [ours] after the mean shifts, a track moves this fraction of the
                                     // way to the nearest detected object within pull_distance_mm (0: off)
  double pull_distance_mm = 90.0;    // see cluster_pull
  void check() const;
};

struct Track {
  int id = 0;
  Ellipsoid ellipsoid;
  TargetModel model;
  int static_steps = 0;
  int age = 0;       // steps since birth
  int born_frame = 0;
};

// What the tracker reports for one frame.
struct TrackerFrame {
  int frame = 0;
  std::vector<Track> tracks;           // after the step
  int hand_track = -1;                 // id of the hand's track, -1: none
  std::optional<Eigen::Vector3d> hand;  // estimated wrist (world, mm)
  bool hand_reinitialised = false;
  std::vector<int> born, deleted;      // track ids
};

class Tracker {
 public:
  Tracker(const Rig& rig, const TrackerOptions& options);

  // The hand is the track nearest this point in the first frame that has a track near it.
  void setHandSeed(const Eigen::Vector3d& point) { hand_seed_ = point; }
  // One time step with the frame's images and stage-1 result.
  TrackerFrame step(const SceneFlowFrame& sceneflow, const std::array<cv::Mat, 3>& images);
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  Eigen::Vector3d wristOf(const Track& hand, const std::vector<Eigen::Vector3f>& moving) const;
  int nearestTrack(const Eigen::Vector3d& point, double max_distance) const;

  Rig rig_;
  TrackerOptions options_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  std::optional<Eigen::Vector3d> hand_seed_;
  int hand_id_ = -1;
  Eigen::Vector3d last_hand_ = Eigen::Vector3d::Zero();
  bool hand_known_ = false;
};

}  // namespace triact
