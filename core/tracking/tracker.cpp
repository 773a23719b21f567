#include "core/tracking/tracker.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <unordered_map>
#include <unordered_set>

#include "core/util/error.h"
#include "core/util/statistics.h"

namespace triact {

void TrackerOptions::check() const {
  model.check();
  mean_shift.check();
  if (max_static_steps < 0) throw Error("tracker option max_static_steps: expected a count >= 0");
  if (!(birth_distance_mm > 0.0) || !(merge_distance_mm >= 0.0))
    throw Error("tracker option birth/merge distance: expected positive distances");
  if (!(wrist_offset_mm >= 0.0)) throw Error("tracker option wrist_offset_mm: expected a distance >= 0");
  if (cluster_pull < 0.0 || cluster_pull > 1.0) throw Error("tracker option cluster_pull: expected 0 to 1");
  if (hand_shift_gain < 0.0 || hand_shift_gain > 1.0) throw Error("tracker option hand_shift_gain: expected 0 to 1");
  if (!(hand_moving_speed_mm_s >= 0.0)) throw Error("tracker option hand_moving_speed_mm_s: expected a speed >= 0");
  if (!(hand_flow_gain > 0.0)) throw Error("tracker option hand_flow_gain: expected a factor > 0");
  if (!(hand_velocity_sigma_mm_s >= 0.0))
    throw Error("tracker option hand_velocity_sigma_mm_s: expected a speed >= 0 (0: off)");
  if (!(hand_max_speed_mm_s > 0.0) || !(hand_max_depth_speed_mm_s > 0.0) || !(hand_max_recede_speed_mm_s > 0.0))
    throw Error(
        "tracker options hand_max_speed_mm_s, hand_max_depth_speed_mm_s, hand_max_recede_speed_mm_s: expected speeds > "
        "0");
  if (!(wrist_smoothing > 0.0) || wrist_smoothing > 1.0)
    throw Error("tracker option wrist_smoothing: expected a fraction in (0, 1]");
  if (!(hand_axis_rate > 0.0) || hand_axis_rate > 1.0) throw Error("tracker option hand_axis_rate: expected a fraction in (0, 1]");
  if (!(hand_still_tolerance_mm > 0.0) || !(hand_still_grey_tolerance > 0.0) || !(hand_still_fraction > 0.0) ||
      hand_still_fraction > 1.0)
    throw Error("tracker options hand_still_*: expected tolerances > 0 and a fraction in (0, 1]");
  if (hand_axis_flip_steps < 1) throw Error("tracker option hand_axis_flip_steps: expected at least 1 step");
  if (!(hand_tip_mm >= 0.0) || !(hand_tip_radius_mm > 0.0) || !(hand_tip_quantile >= 0.0) || hand_tip_quantile > 1.0 ||
      !(hand_tip_gain >= 0.0) || hand_tip_gain > 1.0)
    throw Error("tracker options hand_tip_*: expected distances >= 0 (radius > 0) and fractions in [0, 1]");
  if (!(hand_start_settled_mm >= 0.0)) throw Error("tracker option hand_start_settled_mm: expected a distance >= 0");
  if (!(hand_probe_mm >= 0.0)) throw Error("tracker option hand_probe_mm: expected a distance >= 0 (0: off)");
  if (!(hand_start_radius_mm >= 0.0))
    throw Error("tracker option hand_start_radius_mm: expected a distance >= 0 (0: off)");
  if (!(hand_halo_change >= 0.0)) throw Error("tracker option hand_halo_change: expected a ratio >= 0 (0: off)");
  if (!(hand_axis_prior <= 1.0))
    throw Error("tracker option hand_axis_prior: expected a cosine up to 1 (negative: off)");
  if (!(hand_rebirth_mm >= 0.0) || hand_rebirth_steps < 1)
    throw Error("tracker options hand_rebirth_*: expected a distance >= 0 (0: off) and at least 1 step");
  if (!(handover_min_distance_mm >= 0.0))
    throw Error("tracker option handover_min_distance_mm: expected a distance >= 0");
}

Tracker::Tracker(const Rig& rig, const TrackerOptions& options)
    : rig_(rig),
      upright_(rig.uprightCam0()),
      options_(options),
      hand_axis_(upright_.R.transpose() * Eigen::Vector3d(0.0, -1.0, 0.0)) {
  options_.check();
  if (options_.hand_fine_flow) {
    OpticalFlowOptions flow;
    flow.dis_finest_scale = 0;
    hand_flow_ = std::make_shared<OpticalFlow>(flow);
  }
}

void Tracker::addPoint(MovingPoints& moving, const ScenePoint& p, const Eigen::Vector3f& velocity,
                       const cv::Mat& image) const {
  moving.points.push_back(p.world);
  moving.velocities.push_back(velocity);
  moving.depth_steps.push_back(p.depth_step);
  moving.halo.push_back(isHalo(p));
  moving.greys.push_back(image.at<uint8_t>(p.pixelIn(image)));
}

Tracker::MovingPoints Tracker::handPoints(const SceneFlowFrame& sf, const cv::Mat& image, double dt_s) {
  // As stage 1: the flow from this image back to the previous one, at this image's pixels.
  const cv::Mat back = hand_flow_->compute(image, previous_image_);
  const LateralVelocity lateral(rig_.cam(0), 1.0 / dt_s);
  const float threshold2 = static_cast<float>(options_.hand_moving_speed_mm_s * options_.hand_moving_speed_mm_s);
  MovingPoints moving;
  for (const auto& p : sf.points) {
    const Eigen::Vector3f velocity = lateral(back.at<cv::Vec2f>(p.pixelIn(back)), p.depth);
    if (velocity.squaredNorm() > threshold2) addPoint(moving, p, velocity, image);
  }
  return moving;
}

int Tracker::nearestTrack(const Eigen::Vector3d& point, double max_distance,
                          const std::function<bool(const Track&)>& keep) const {
  int best = -1;
  double best_d = max_distance;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (keep && !keep(tracks_[i])) continue;
    const double d = (tracks_[i].ellipsoid.center - point).norm();
    if (d <= best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

HandShift Tracker::handMeanShift(const Eigen::Vector3d& start, const TargetModel& model, const MovingPoints& moving,
                                 const std::optional<Eigen::Vector3d>& velocity) const {
  // [ours] Equation (1) at the scale of a hand, from the hand's last palm position, with a
  // mild preference for the distal end of the arm: lower in the upright cam0's image and nearer to it, as
  // the hand reaches down and forward to the workpiece. With the ellipsoid of the cluster the
  // hand's track was born from as kernel (often hand and forearm), or without the
  // preference, it slid up the forearm, 150-400 mm off after a few transfers.
  const double sigma = options_.hand_sigma_mm;
  const double limit2 = std::pow(options_.hand_truncation * sigma, 2);
  const Eigen::Vector3d distal = -upTheArm() * (options_.hand_distal_bias / sigma);
  const double sigma_v = velocity ? options_.hand_velocity_sigma_mm_s : 0.0;
  HandShift result;
  result.palm = start;
  Eigen::Vector3d c = start;
  const double start_r2 = options_.hand_start_radius_mm * options_.hand_start_radius_mm;
  for (int it = 0; it < options_.mean_shift.max_iterations; ++it) {
    // Halo points (hand_halo_change) have no weight, unless fewer than hand_min_points others
    // lie under the kernel: an untextured hand has few points of its own, and then the points
    // its flow bled onto are what tells where it moves. One pass sums both ways.
    Eigen::Vector3d sum_all = Eigen::Vector3d::Zero(), sum_own = Eigen::Vector3d::Zero();
    double mass_all = 0.0, mass_own = 0.0;
    int count = 0, own = 0, near_start = 0;
    for (size_t n = 0; n < moving.points.size(); ++n) {
      const Eigen::Vector3d q = moving.points[n].cast<double>();
      const Eigen::Vector3d d = q - c;
      const double d2 = d.squaredNorm();
      if (d2 > limit2) continue;
      if (it == 0 && d2 < start_r2) ++near_start;
      double w = std::exp(-0.5 * d2 / (sigma * sigma) + distal.dot(d));
      if (options_.hand_appearance && !model.empty()) w *= model.probability(moving.greys[n]);
      if (sigma_v > 0.0)
        w *= std::exp(-0.5 * (moving.velocities[n].cast<double>() - *velocity).squaredNorm() / (sigma_v * sigma_v));
      ++count;
      sum_all += w * q;
      mass_all += w;
      if (moving.halo[n]) continue;
      ++own;
      sum_own += w * q;
      mass_own += w;
    }
    const bool with_halo = own < options_.hand_min_points;
    const Eigen::Vector3d& sum = with_halo ? sum_all : sum_own;
    const double mass = with_halo ? mass_all : mass_own;
    if (count < options_.hand_min_points || mass <= 0.0) return result;
    if (it == 0) result.near_start = near_start;
    const Eigen::Vector3d next = sum / mass;
    const double moved = (next - c).norm();
    c = next;
    if (moved < options_.mean_shift.epsilon_mm) break;
  }
  result.palm = c;
  result.found = true;
  return result;
}

std::optional<Eigen::Vector3d> Tracker::handAxis(const Eigen::Vector3d& palm,
                                                 const std::vector<Eigen::Vector3f>& points) const {
  // The hand's own points are elongated along the hand: their major axis, turned towards the
  // rest of the arm (the moving points around the hand are mostly forearm, as the hand is
  // the arm's end), points from the palm to the wrist; unless it points down the arm by more
  // than hand_axis_prior (the torso or the other arm behind the hand also count as "arm").
  const double rh2 = options_.hand_radius_mm * options_.hand_radius_mm;
  const double ra2 = options_.arm_radius_mm * options_.arm_radius_mm;
  Eigen::Vector3d hand_mean = Eigen::Vector3d::Zero(), arm_mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> hand;
  int arm = 0;
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.cast<double>();
    const double d2 = (q - palm).squaredNorm();
    if (d2 < ra2) arm_mean += q, ++arm;
    if (d2 < rh2) hand_mean += q, hand.push_back(q);
  }
  if (hand.size() < static_cast<size_t>(options_.hand_min_points) || arm == 0) return std::nullopt;
  hand_mean /= static_cast<double>(hand.size());
  arm_mean /= static_cast<double>(arm);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& q : hand) cov += (q - hand_mean) * (q - hand_mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d axis = eig.eigenvectors().col(2).normalized();
  if (axis.dot(arm_mean - palm) < 0.0) axis = -axis;
  if (options_.hand_axis_prior >= 0.0 && axis.dot(upTheArm().normalized()) < -options_.hand_axis_prior) axis = -axis;
  return axis;
}

double Tracker::palmBeyondTip(const std::vector<Eigen::Vector3f>& points) const {
  constexpr double kAlongAxisMm = 250.0;  // the points considered, either way along the axis
  constexpr size_t kMinPoints = 10;
  std::vector<double> along;
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - palm_;
    const double t = d.dot(hand_axis_);  // > 0: up the arm
    if (std::abs(t) > kAlongAxisMm || (d - t * hand_axis_).norm() > options_.hand_tip_radius_mm) continue;
    along.push_back(t);
  }
  if (along.size() < kMinPoints) return 0.0;
  const auto k = along.begin() + static_cast<long>(options_.hand_tip_quantile * static_cast<double>(along.size() - 1));
  std::nth_element(along.begin(), k, along.end());
  return std::min(0.0, *k + options_.hand_tip_mm);
}

void Tracker::movePiece(Ellipsoid& e, const TargetModel& model, const SceneFlowFrame& sf,
                        const std::vector<Eigen::Vector3f>& points, const std::vector<float>& greys) const {
  // The point cloud holds the near surface: shift in, mean-shift, shift back.
  const Eigen::Vector3d depth_dir = rig_.cam(0).opticalAxis();
  const Eigen::Vector3d surface = 0.5 * e.axes.z() * depth_dir;
  Ellipsoid near = e;
  near.center -= surface;
  const MeanShiftResult second = pointCloudMeanShift(near, model, points, greys, options_.mean_shift);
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
}

Tracker::FlowStep Tracker::flowDisplacement(const MovingPoints& moving, double dt_s) const {
  // Laterally the weighted mean of the points' steps; in depth (hand_depth_flow) the weighted
  // median of their depth steps, as a point's depth step is a difference of two stereo depths
  // and, at the hand's outline, sometimes one of the background's.
  const double sigma = options_.hand_sigma_mm;
  const double limit2 = std::pow(options_.hand_truncation * sigma, 2);
  const double max_depth_step = options_.hand_max_depth_speed_mm_s * dt_s;
  const double max_recede_step = options_.hand_max_recede_speed_mm_s * dt_s;
  const Eigen::Vector3d depth_axis = rig_.cam(0).opticalAxis();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  std::vector<std::pair<double, double>> depth_steps;  // (step, weight)
  for (size_t n = 0; n < moving.points.size(); ++n) {
    const double dz = moving.depth_steps[n];
    // An outline over the background, see hand_max_depth_speed_mm_s and hand_max_recede_speed_mm_s.
    if (std::abs(dz) > max_depth_step || dz > max_recede_step) continue;
    const bool in_depth = options_.hand_depth_flow && std::isfinite(dz);
    const Eigen::Vector3d lateral = moving.velocities[n].cast<double>() * dt_s;
    const Eigen::Vector3d step = in_depth ? Eigen::Vector3d(lateral + dz * depth_axis) : lateral;
    const double d2 = (moving.points[n].cast<double>() - step - palm_).squaredNorm();
    if (d2 > limit2) continue;
    const double w = std::exp(-0.5 * d2 / (sigma * sigma));
    sum += w * lateral;
    mass += w;
    if (in_depth) depth_steps.emplace_back(dz, w);
  }
  FlowStep result;
  if (mass <= 0.0) return result;
  Eigen::Vector3d& displacement = result.displacement;
  displacement = options_.hand_flow_gain * sum / mass;
  result.lateral_velocity = displacement / dt_s;
  if (!depth_steps.empty()) {
    std::sort(depth_steps.begin(), depth_steps.end());
    double total = 0.0, acc = 0.0;
    for (const auto& [dz, w] : depth_steps) total += w;
    for (const auto& [dz, w] : depth_steps) {
      acc += w;
      if (acc >= 0.5 * total) {
        displacement += dz * depth_axis;
        break;
      }
    }
  }
  return result;
}

namespace {

constexpr int kCellPx = 4;  // the hand's cells: 4 x 4 px of cam0

int cellKey(const cv::Point2f& pixel) {
  return (std::max(0, cvFloor(pixel.y / kCellPx)) << 16) | std::max(0, cvFloor(pixel.x / kCellPx));
}

// The mean grey of cam0's image in a cell.
float cellGrey(const cv::Mat& image, int key) {
  const cv::Rect cell = cv::Rect((key & 0xFFFF) * kCellPx, (key >> 16) * kCellPx, kCellPx, kCellPx) &
                        cv::Rect(0, 0, image.cols, image.rows);
  return cell.area() > 0 ? static_cast<float>(cv::mean(image(cell))[0]) : -1.0f;
}

// The nearest depth seen in each cell, of the points that `keep` accepts.
template <typename Keep>
std::unordered_map<int, float> nearestDepthByCell(const std::vector<ScenePoint>& points, Keep keep) {
  std::unordered_map<int, float> cells;
  for (const auto& p : points) {
    if (!keep(p)) continue;
    auto [it, inserted] = cells.emplace(cellKey(p.pixel), p.depth);
    if (!inserted) it->second = std::min(it->second, p.depth);
  }
  return cells;
}

}  // namespace

bool joinedByPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::vector<Eigen::Vector3f>& points,
                    const std::vector<char>& halo) {
  constexpr double kRadius2 = 30.0 * 30.0;
  constexpr int kPoints = 3;
  for (const double f : {0.25, 0.5, 0.75}) {
    const Eigen::Vector3f q = (a + f * (b - a)).cast<float>();
    int n = 0;
    for (size_t k = 0; k < points.size() && n < kPoints; ++k)
      if (!halo[k] && (points[k] - q).squaredNorm() < kRadius2) ++n;
    if (n < kPoints) return false;
  }
  return true;
}

std::optional<Eigen::Vector3d> Tracker::distalProbe(const Eigen::Vector3d& found, const TargetModel& model,
                                                    const MovingPoints& moving,
                                                    const std::optional<Eigen::Vector3d>& velocity) const {
  constexpr double kMinGainMm = 40.0, kMaxGainMm = 150.0, kMaxLateralMm = 50.0;
  const Eigen::Vector3d distal = -hand_axis_;
  const HandShift probe = handMeanShift(palm_ + options_.hand_probe_mm * distal, model, moving, velocity);
  if (!probe.found || probe.near_start < options_.hand_min_points) return std::nullopt;
  const Eigen::Vector3d d = probe.palm - found;
  const double along = d.dot(distal), lateral = (d - along * distal).norm();
  if (along <= kMinGainMm || along >= kMaxGainMm || lateral >= kMaxLateralMm || d.dot(upTheArm()) >= 0.0)
    return std::nullopt;
  if (!joinedByPoints(found, probe.palm, moving.points, moving.halo)) return std::nullopt;
  return probe.palm;
}

void Tracker::rememberHandCells(const SceneFlowFrame& sf, const cv::Mat& image) {
  const double r2 = options_.hand_radius_mm * options_.hand_radius_mm;
  std::unordered_set<int> own;  // the cells of those that are not halo, in the same pass
  const auto cells = nearestDepthByCell(sf.points, [&](const ScenePoint& p) {
    const bool near = p.moving && (p.world.cast<double>() - palm_).squaredNorm() < r2;
    if (near && !isHalo(p)) own.insert(cellKey(p.pixel));
    return near;
  });
  hand_cells_.clear();
  for (const auto& [key, depth] : cells) hand_cells_.push_back({key, depth, cellGrey(image, key)});
  hand_own_cells_ = own.size();
  still_change_ = 0.0;
}

std::optional<double> Tracker::stillHandDepthChange(const SceneFlowFrame& sf, const cv::Mat& image) const {
  if (hand_cells_.size() < 5) return std::nullopt;
  std::unordered_set<int> wanted;
  for (const auto& c : hand_cells_) wanted.insert(c.key);
  const auto now = nearestDepthByCell(sf.points, [&](const ScenePoint& p) { return wanted.count(cellKey(p.pixel)) > 0; });
  std::vector<double> changes;
  for (const auto& c : hand_cells_) {
    const auto it = now.find(c.key);
    if (it != now.end() && std::abs(it->second - c.depth) < options_.hand_still_tolerance_mm &&
        std::abs(cellGrey(image, c.key) - c.grey) < options_.hand_still_grey_tolerance)
      changes.push_back(it->second - c.depth);
  }
  if (changes.size() < options_.hand_still_fraction * static_cast<double>(hand_cells_.size())) return std::nullopt;
  return upperMedian(std::move(changes));
}

bool Tracker::moveHand(Ellipsoid& e, const TargetModel& model, const SceneFlowFrame& sf, const cv::Mat& image,
                       const MovingPoints& moving, double dt_s) {
  // The image stage has turned the hand's ellipsoid; its centre is the palm, which moves with
  // the scene flow of the points around it (hand_flow) and then hand_shift_gain of the way to
  // where the hand's own point-cloud mean shift converges. Without moving points under the
  // kernel the hand holds still, and its depth is re-measured, or it has gone: it stays.
  const Eigen::Vector3d start = palm_;
  HandStep& record = hand_step_.emplace();
  record.start = start;
  FlowStep flow;
  if (options_.hand_flow && dt_s > 0.0) flow = flowDisplacement(moving, dt_s);
  record.flow = flow.displacement;
  palm_ += flow.displacement;
  HandShift shift = handMeanShift(palm_, model, moving, flow.lateral_velocity);
  // A shift that starts without the hand's points around the palm (hand_start_radius_mm) came
  // from the edge of the kernel, as did the flow step: when the hand's own cells still see it,
  // it holds still.
  std::optional<double> still_change;
  if (shift.found && options_.hand_start_radius_mm > 0.0 && shift.near_start < options_.hand_min_points &&
      hand_own_cells_ >= static_cast<size_t>(options_.hand_min_points) &&
      shift_residual_mm_ < options_.hand_start_settled_mm) {
    still_change = stillHandDepthChange(sf, image);
    if (still_change) {
      shift.found = false;
      palm_ = start;
    }
  }
  record.near_start = shift.near_start;
  // A palm left on the forearm: the hand may lie further down (hand_probe_mm).
  if (shift.found && options_.hand_probe_mm > 0.0)
    if (const auto further = distalProbe(shift.palm, model, moving, flow.lateral_velocity)) {
      shift.palm = *further;
      record.probe = true;
    }
  record.shift_found = shift.found;
  record.shift = shift.found ? shift.palm : start;
  bool observed = shift.found;
  if (shift.found) {
    shift_residual_mm_ = 0.5 * shift_residual_mm_ + 0.5 * (shift.palm - palm_).norm();
    palm_ += options_.hand_shift_gain * (shift.palm - palm_);
    hidden_steps_ = 0;
    if (const auto axis = handAxis(palm_, moving.points)) updateHandAxis(*axis);
    if (options_.hand_tip_mm > 0.0) palm_ += options_.hand_tip_gain * palmBeyondTip(moving.points) * hand_axis_;
    rememberHandCells(sf, image);
  } else if (const auto change = still_change ? still_change : stillHandDepthChange(sf, image)) {
    palm_ += (*change - still_change_) * rig_.cam(0).opticalAxis();
    still_change_ = *change;
    hidden_steps_ = 0;
    observed = true;
    record.held_still = true;
  } else {
    ++hidden_steps_;
  }
  // Seen: moving, or holding still by its own cells (halo cells see still surfaces whether the
  // hand is there or not).
  const bool seen =
      shift.found || (record.held_still && hand_own_cells_ >= static_cast<size_t>(options_.hand_min_points));
  unseen_steps_ = seen ? 0 : unseen_steps_ + 1;
  // No faster than a hand moves (after a gap, dt_s = 0: however far).
  const Eigen::Vector3d moved = palm_ - start;
  const double max_step = maxHandStep(dt_s);
  if (dt_s > 0.0 && moved.norm() > max_step) {
    palm_ = start + moved * (max_step / moved.norm());
    record.speed_limited = true;
  }
  e.center = palm_;
  record.palm = palm_;
  record.axis = hand_axis_;
  record.hidden_steps = hidden_steps_;
  record.shift_residual_mm = shift_residual_mm_;
  return observed;
}

void Tracker::updateHandAxis(const Eigen::Vector3d& measured) {
  Eigen::Vector3d a = measured;
  if (a.dot(hand_axis_) < 0.0) {
    if (++axis_reversed_steps_ < options_.hand_axis_flip_steps) {
      a = -a;  // the same line; the arm-based sign is not trusted yet
    } else {
      hand_axis_ = a;  // reversed long enough: the sign was wrong
      axis_reversed_steps_ = 0;
      return;
    }
  } else {
    axis_reversed_steps_ = 0;
  }
  hand_axis_ = ((1.0 - options_.hand_axis_rate) * hand_axis_ + options_.hand_axis_rate * a).normalized();
}

Track& Tracker::startTrack(const Ellipsoid& e, const std::array<cv::Mat, 3>& images, int frame, TrackerFrame& out) {
  Track t;
  t.id = next_id_++;
  t.ellipsoid = e;
  t.model = TargetModel::fromEllipsoid(e, images, rig_, options_.model);
  t.born_frame = frame;
  out.born.push_back(t.id);
  tracks_.push_back(std::move(t));
  return tracks_.back();
}

void Tracker::adoptHand(Track& t, bool reinitialised, TrackerFrame& out) {
  // Another track (handed over, or re-initialised from a moving one): its axis is not the lost
  // palm's, which had often turned round on the forearm (see AHandHandedOverStartsWithItsAxis-
  // UpTheArm); the hand's own track found again (hand_rebirth_mm) keeps it.
  if (reinitialised && t.id != hand_id_) hand_axis_ = upTheArm().normalized();
  hand_id_ = t.id;
  hand_step_.reset();  // that step was not the hand's
  t.ellipsoid.axes = options_.hand_axes_mm;
  palm_ = t.ellipsoid.center;
  hidden_steps_ = 0;
  hand_cells_.clear();
  hand_own_cells_ = 0;
  shift_residual_mm_ = 0.0;
  axis_reversed_steps_ = 0;
  unseen_steps_ = 0;
  wrist_correction_.reset();
  out.hand_reinitialised = reinitialised;
}

TrackerFrame Tracker::step(const SceneFlowFrame& sf, const std::array<cv::Mat, 3>& images) {
  TrackerFrame out;
  out.frame = sf.frame;
  hand_step_.reset();
  // The moving points with their grey values, for the point-cloud stage.
  MovingPoints moving;
  for (const auto& p : sf.points)
    if (p.moving) addPoint(moving, p, p.velocity, images[0]);

  const double dt_s = last_time_ms_ >= 0.0 && sf.has_velocity ? (sf.time_ms - last_time_ms_) / 1000.0 : 0.0;
  last_time_ms_ = sf.time_ms;
  std::optional<MovingPoints> hand_moving;
  if (hand_flow_ && hand_id_ >= 0 && dt_s > 0.0 && previous_image_.size() == images[0].size())
    hand_moving = handPoints(sf, images[0], dt_s);
  if (hand_flow_) previous_image_ = images[0].clone();

  // 1. Move every track: image stage, then point-cloud stage; update its model. The tracks
  // move independently of each other, in parallel (only the hand's step changes the
  // tracker's own state, and there is one hand): the result does not depend on the threads.
  cv::parallel_for_(cv::Range(0, static_cast<int>(tracks_.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      Track& t = tracks_[static_cast<size_t>(i)];
      const Eigen::Vector3d before = t.ellipsoid.center;
      MeanShiftResult first = imageMeanShift(t.ellipsoid, t.model, images, rig_, options_.mean_shift);
      Ellipsoid e = first.ellipsoid;
      if (t.id == hand_id_) {
        t.observed = moveHand(e, t.model, sf, images[0], hand_moving ? *hand_moving : moving, dt_s);
      } else {
        movePiece(e, t.model, sf, moving.points, moving.greys);
        t.observed = e.center != before;
      }
      t.ellipsoid = e;
      t.model.update(TargetModel::fromEllipsoid(e, images, rig_, options_.model), options_.model.update_rate);
      t.static_steps = (e.center - before).norm() < options_.static_motion_mm ? t.static_steps + 1 : 0;
      ++t.age;
    }
  });

  // 2. Delete tracks that have not moved for too long.
  std::vector<Track> kept;
  // The hand's track is exempt: a hand holds still while it plugs or screws, and a track
  // deleted then was re-initialised on whatever moved elsewhere.
  for (auto& t : tracks_) {
    if (t.static_steps > options_.max_static_steps && t.id != hand_id_) out.deleted.push_back(t.id);
    else kept.push_back(std::move(t));
  }
  tracks_ = std::move(kept);

  // 3. Merge duplicates: of two tracks on one object the hand's stays, else the older. (Handing
  // the hand over to an older track moved it onto the forearm or torso next to it.)
  std::sort(tracks_.begin(), tracks_.end(), [this](const Track& a, const Track& b) {
    if ((a.id == hand_id_) != (b.id == hand_id_)) return a.id == hand_id_;
    return a.id < b.id;
  });
  for (size_t i = 0; i < tracks_.size(); ++i)
    for (size_t j = i + 1; j < tracks_.size();) {
      if ((tracks_[i].ellipsoid.center - tracks_[j].ellipsoid.center).norm() < options_.merge_distance_mm) {
        out.deleted.push_back(tracks_[j].id);
        tracks_.erase(tracks_.begin() + static_cast<long>(j));
      } else {
        ++j;
      }
    }

  // 4. Births: clusters that no track explains.
  for (const auto& object : sf.objects) {
    if (nearestTrack(object.ellipsoid.center, options_.birth_distance_mm) >= 0) continue;
    startTrack(object.ellipsoid, images, sf.frame, out);
  }

  // 5. The hand: chosen in the first frame by the seed point, the track nearest it, or a
  // track of its own when none is near (the first frame has no motion yet), its palm placed
  // so that the wrist estimate is the seed (at the seed itself it was 75 mm off the wrist in
  // the first frames: Fig. 5 mean 53.6 -> 53.0 mm, all 9 sequences 0.2-0.9 mm better).
  // Hidden for more than max_hand_hidden_steps, it is re-initialised from the moving track
  // nearest its last position, within reinit_distance_mm; until then it stays where it was.
  if (hand_id_ < 0 && hand_seed_) {
    const int nearest = nearestTrack(*hand_seed_, options_.hand_select_distance_mm);
    if (nearest >= 0) {
      adoptHand(tracks_[nearest], false, out);
    } else {
      Ellipsoid e;
      e.center = *hand_seed_ - options_.wrist_offset_mm * hand_axis_;
      e.axes = options_.hand_axes_mm;
      adoptHand(startTrack(e, images, sf.frame, out), false, out);
    }
    hand_seed_.reset();
  } else if (hand_id_ >= 0 && hidden_steps_ > options_.max_hand_hidden_steps) {
    const int best = nearestTrack(palm_, options_.reinit_distance_mm,
                                  [&](const Track& t) { return t.id != hand_id_ && t.static_steps == 0; });
    if (best >= 0) {
      const int old_id = hand_id_;
      adoptHand(tracks_[best], true, out);
      tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(), [&](const Track& t) { return t.id == old_id; }),
                    tracks_.end());
      out.deleted.push_back(old_id);
    }
  } else if (hand_id_ >= 0 && options_.hand_rebirth_mm > 0.0 && unseen_steps_ >= options_.hand_rebirth_steps) {
    // A hand unseen for long, and near it a cluster that no track explains (hand_rebirth_mm).
    const int best = nearestTrack(palm_, options_.hand_rebirth_mm, [&](const Track& t) {
      return std::find(out.born.begin(), out.born.end(), t.id) != out.born.end();
    });
    if (best >= 0) {
      // The hand's own track moves there (the same hand, found again), the new one goes.
      const int born_id = tracks_[static_cast<size_t>(best)].id;
      const Eigen::Vector3d found = tracks_[static_cast<size_t>(best)].ellipsoid.center;
      tracks_.erase(tracks_.begin() + best);
      out.born.erase(std::remove(out.born.begin(), out.born.end(), born_id), out.born.end());
      for (auto& t : tracks_)
        if (t.id == hand_id_) {
          t.ellipsoid.center = found;
          adoptHand(t, true, out);
        }
    }
  }
  if (pending_handover_ >= 0 && pending_handover_ != hand_id_) {
    for (auto& t : tracks_)
      if (t.id == pending_handover_) {
        if ((t.ellipsoid.center - palm_).norm() > options_.handover_min_distance_mm) adoptHand(t, true, out);
        break;
      }
  }
  pending_handover_ = -1;
  if (hand_id_ >= 0) {
    out.hand_track = hand_id_;
    out.hand_step = hand_step_;
    out.raw_hand = palm_ + options_.wrist_offset_mm * hand_axis_;
    out.hand = *out.raw_hand;
    if (wrist_model_ || record_wrist_features_) {
      const WristGrid grid = wrist_model_ ? wrist_model_->grid() : WristGrid{};
      out.wrist_features = wristFeatures(grid, {palm_, hand_axis_, hidden_steps_, shift_residual_mm_}, sf.points,
                                         options_.hand_halo_change, upright_);
    }
    if (wrist_model_) {
      const Eigen::Vector3d now = wrist_model_->correction(out.wrist_features);
      wrist_correction_ =
          wrist_correction_
              ? Eigen::Vector3d(*wrist_correction_ + options_.wrist_smoothing * (now - *wrist_correction_))
              : now;
      *out.hand += upright_.R.transpose() * *wrist_correction_;
    }
  }
  out.tracks = tracks_;
  // The hand's track as reported (hand_track_corrected): an unobserved hand keeps its last
  // correction; one chosen or re-initialised in this step (no hand step) takes this one.
  const auto hand =
      std::find_if(out.tracks.begin(), out.tracks.end(), [&](const Track& t) { return t.id == hand_id_; });
  if (wrist_model_ && hand != out.tracks.end()) {
    if (hand->observed || !out.hand_step) hand_correction_ = *out.hand - *out.raw_hand;
    if (options_.hand_track_corrected) hand->ellipsoid.center += hand_correction_;
  }
  return out;
}

}  // namespace triact
