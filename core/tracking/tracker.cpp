#include "core/tracking/tracker.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/util/error.h"

namespace triact {

void TrackerOptions::check() const {
  model.check();
  mean_shift.check();
  if (max_static_steps < 0) throw Error("tracker option max_static_steps: expected a count >= 0");
  if (!(birth_distance_mm > 0.0) || !(merge_distance_mm >= 0.0))
    throw Error("tracker option birth/merge distance: expected positive distances");
  if (!(wrist_offset_mm >= 0.0)) throw Error("tracker option wrist_offset_mm: expected a distance >= 0");
  if (cluster_pull < 0.0 || cluster_pull > 1.0) throw Error("tracker option cluster_pull: expected 0 to 1");
}

Tracker::Tracker(const Rig& rig, const TrackerOptions& options) : rig_(rig), options_(options) { options_.check(); }

int Tracker::nearestTrack(const Eigen::Vector3d& point, double max_distance) const {
  int best = -1;
  double best_d = max_distance;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const double d = (tracks_[i].ellipsoid.center - point).norm();
    if (d <= best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

Eigen::Vector3d Tracker::wristOf(const Track& hand, const std::vector<Eigen::Vector3f>& moving) const {
  // [ours] The centre of the hand's ellipsoid lies in the palm; the wrist is wrist_offset_mm
  // from it towards the arm. The arm's direction is the major axis of the moving points
  // around the hand (hand and forearm move together), else the ellipsoid's major axis; of
  // its two ends the one higher in cam0's image, as the forearm comes down to the workpiece
  // from the shoulder. (Towards the nearest other track picked the wrong end about half of
  // the time among the many body-part tracks.)
  Eigen::Vector3d axis = hand.ellipsoid.orientation().col(0);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> near;
  const double r2 = options_.arm_radius_mm * options_.arm_radius_mm;
  for (const auto& p : moving) {
    const Eigen::Vector3d q = p.cast<double>();
    if ((q - hand.ellipsoid.center).squaredNorm() < r2) near.push_back(q), mean += q;
  }
  if (near.size() >= 20) {
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& q : near) cov += (q - mean) * (q - mean).transpose();
    // Lateral only: depth is the noisy direction.
    const Eigen::Matrix3d R0 = rig_.cam(0).R;
    Eigen::Matrix2d lateral = (R0 * cov * R0.transpose()).topLeftCorner<2, 2>();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(lateral);
    const Eigen::Vector2d major = eig.eigenvectors().col(1);
    axis = R0.transpose() * Eigen::Vector3d(major.x(), major.y(), 0.0);
  }
  const Eigen::Vector3d up = -rig_.cam(0).R.row(1).transpose();  // image up, in world
  const double sign = axis.dot(up) >= 0.0 ? 1.0 : -1.0;
  return hand.ellipsoid.center + sign * options_.wrist_offset_mm * axis.normalized();
}

TrackerFrame Tracker::step(const SceneFlowFrame& sf, const std::array<cv::Mat, 3>& images) {
  TrackerFrame out;
  out.frame = sf.frame;
  const Camera& cam0 = rig_.cam(0);
  const Eigen::Vector3d depth_dir = cam0.R.row(2).transpose();  // cam0's optical axis, world

  // The moving points with their grey values, for the point-cloud stage.
  std::vector<Eigen::Vector3f> points;
  std::vector<float> greys;
  for (const auto& p : sf.points) {
    if (!p.moving) continue;
    points.push_back(p.world);
    const int u = std::clamp(cvRound(p.pixel.x), 0, images[0].cols - 1);
    const int v = std::clamp(cvRound(p.pixel.y), 0, images[0].rows - 1);
    greys.push_back(images[0].at<uint8_t>(v, u));
  }

  // 1. Move every track: image stage, then point-cloud stage; update its model.
  for (auto& t : tracks_) {
    const Eigen::Vector3d before = t.ellipsoid.center;
    MeanShiftResult first = imageMeanShift(t.ellipsoid, t.model, images, rig_, options_.mean_shift);
    Ellipsoid e = first.ellipsoid;
    // The point cloud holds the near surface: shift in, mean-shift, shift back.
    const Eigen::Vector3d surface = 0.5 * e.axes.z() * depth_dir;
    Ellipsoid near = e;
    near.center -= surface;
    const MeanShiftResult second = pointCloudMeanShift(near, t.model, points, greys, options_.mean_shift);
    if (second.weight > 0.0) {
      Eigen::Vector3d moved = second.ellipsoid.center + surface - e.center;
      if (moved.norm() > options_.max_depth_step_mm) moved *= options_.max_depth_step_mm / moved.norm();
      e.center += moved;
    }
    if (options_.cluster_pull > 0.0) {
      const SceneObject* nearest = nullptr;
      double best = options_.pull_distance_mm;
      for (const auto& object : sf.objects) {
        const double d = (object.ellipsoid.center - e.center).norm();
        if (d < best) best = d, nearest = &object;
      }
      if (nearest) e.center += options_.cluster_pull * (nearest->ellipsoid.center - e.center);
    }
    t.ellipsoid = e;
    t.model.update(TargetModel::fromEllipsoid(e, images, rig_, options_.model), options_.model.update_rate);
    t.static_steps = (e.center - before).norm() < options_.static_motion_mm ? t.static_steps + 1 : 0;
    ++t.age;
  }

  // 2. Delete tracks that have not moved for too long.
  std::vector<Track> kept;
  for (auto& t : tracks_) {
    if (t.static_steps > options_.max_static_steps) out.deleted.push_back(t.id);
    else kept.push_back(std::move(t));
  }
  tracks_ = std::move(kept);

  // 3. Merge duplicates: of two tracks on one object the older stays.
  std::sort(tracks_.begin(), tracks_.end(), [](const Track& a, const Track& b) { return a.id < b.id; });
  for (size_t i = 0; i < tracks_.size(); ++i)
    for (size_t j = i + 1; j < tracks_.size();) {
      if ((tracks_[i].ellipsoid.center - tracks_[j].ellipsoid.center).norm() < options_.merge_distance_mm) {
        out.deleted.push_back(tracks_[j].id);
        // The hand keeps its identity through a merge.
        if (tracks_[j].id == hand_id_) hand_id_ = tracks_[i].id;
        tracks_.erase(tracks_.begin() + static_cast<long>(j));
      } else {
        ++j;
      }
    }

  // 4. Births: clusters that no track explains.
  for (const auto& object : sf.objects) {
    if (nearestTrack(object.ellipsoid.center, options_.birth_distance_mm) >= 0) continue;
    Track t;
    t.id = next_id_++;
    t.ellipsoid = object.ellipsoid;
    t.model = TargetModel::fromEllipsoid(t.ellipsoid, images, rig_, options_.model);
    t.born_frame = sf.frame;
    out.born.push_back(t.id);
    tracks_.push_back(std::move(t));
  }

  // 5. The hand: chosen once by the seed point; re-initialised when its track is lost.
  auto handIndex = [&]() -> int {
    for (size_t i = 0; i < tracks_.size(); ++i)
      if (tracks_[i].id == hand_id_) return static_cast<int>(i);
    return -1;
  };
  int hand = handIndex();
  if (hand < 0) {
    if (!hand_known_ && hand_seed_) {
      hand = nearestTrack(*hand_seed_, options_.hand_select_distance_mm);
    } else if (hand_known_) {
      hand = nearestTrack(last_hand_, std::numeric_limits<double>::max());
      out.hand_reinitialised = hand >= 0;
    }
    if (hand >= 0) hand_id_ = tracks_[hand].id;
  }
  if (hand >= 0) {
    out.hand_track = hand_id_;
    out.hand = wristOf(tracks_[hand], points);
    last_hand_ = tracks_[hand].ellipsoid.center;
    hand_known_ = true;
  }
  out.tracks = tracks_;
  return out;
}

}  // namespace triact
