#include "core/synth/motion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/io/task.h"
#include "core/util/error.h"

namespace triact::synth {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Minimum-jerk profile from 0 to 1 over tau in [0, 1].
double minimumJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

Eigen::Vector3d nlerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s) {
  const Eigen::Vector3d v = (1.0 - s) * a + s * b;
  return v.norm() > 1e-9 ? Eigen::Vector3d(v.normalized()) : b;
}

}  // namespace

WorkerMotion::WorkerMotion(const PersonParams& person, const Workcell& workcell,
                           const std::vector<std::string>& cycle, double duration_s, int interruptions, unsigned seed)
    : person_(person), workcell_(workcell) {
  std::mt19937 rng(seed * 1597334677u + 3u);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (double& p : phase_) p = 2 * kPi * U(rng);
  const double k = person.height_scale;
  const double reach = person.palm_offset_mm + 105.0 * k;  // wrist to fingertip
  auto jitter = [&](double spread) { return 1.0 + spread * (2.0 * U(rng) - 1.0); };

  // Interruptions: the i-th of n goes after the first action to end past a random point of
  // the i-th n-th of the time that leaves room for them (so never before the first action,
  // and as many as asked for). Before, they went after actions picked by an estimate of their
  // count, and when the pick lay past the last action there was none: 3 of the benchmark's 22
  // sequences that asked for one had none.
  if (duration_s < minimumSecondsForInterruptions(interruptions))
    throw Error("synth: " + std::to_string(interruptions) + " interruptions need at least " +
                std::to_string(std::lround(minimumSecondsForInterruptions(interruptions))) + " s of motion");
  std::vector<double> interrupt_after_s;
  const double span = duration_s - kInterruptionRoomS;
  for (int i = 0; i < interruptions; ++i) interrupt_after_s.push_back(span * (i + 0.15 + 0.7 * U(rng)) / interruptions);

  Eigen::Vector3d wrist = workcell.worker_base + Eigen::Vector3d(-250.0 * k, -180.0, 960.0);  // rest on the bench
  Eigen::Vector3d dir = Eigen::Vector3d(0.0, -0.8, -0.6).normalized();
  double t = 0.0;
  auto addLabel = [&](const std::string& action, double t0, double t1) {
    if (!labels_.empty() && labels_.back().action == action) labels_.back().t1 = t1;
    else labels_.push_back({action, t0, t1});
  };
  auto transferTo = [&](const Eigen::Vector3d& target, const Eigen::Vector3d& target_dir, const std::string& label,
                        double lift) {
    const double dist = (target - wrist).norm();
    const double dur = (0.55 + dist / 700.0) / person.speed * jitter(0.15);
    Piece p{Kind::kTransfer, t, t + dur, wrist, target, dir, target_dir};
    p.lift = lift;
    pieces_.push_back(p);
    addLabel(label, t, t + dur);
    t += dur;
    wrist = target;
    dir = target_dir;
  };

  size_t next_interruption = 0;
  for (int n = 0; t < duration_s; ++n) {
    const std::string& action = cycle[n % cycle.size()];
    const auto loc = workcell.locations.find(action);
    if (loc == workcell.locations.end()) throw Error("synth: the workcell has no location for action '" + action + "'");
    const Eigen::Vector3d approach = workcell.approach.at(action);
    const bool plug = action.rfind("screw", 0) != 0 && action != "clean";
    // A plug starts a push away from the socket and ends in it.
    const double push = plug ? 35.0 * person.amplitude * jitter(0.2) : 0.0;
    const Eigen::Vector3d base = loc->second + approach * (reach + push);
    const Eigen::Vector3d action_dir = -approach;
    const double lift = (60.0 + 80.0 * U(rng)) * person.amplitude;
    // After an interruption the way back has brought the hand to the action already; a
    // transfer of no distance was a hop in place, labelled transfer. (The same draws either
    // way: the rest of the sequence does not change.)
    if ((base - wrist).norm() > 1.0)
      transferTo(base, action_dir, kTransfer, lift);
    else
      jitter(0.15);

    Piece p{Kind::kScrew, t, t, base, base, action_dir, action_dir};
    p.phase = 2 * kPi * U(rng);
    double dur = 0.0;
    if (action.rfind("screw", 0) == 0) {
      p.kind = Kind::kScrew;
      dur = (2.4 + 1.4 * U(rng)) / person.speed;
      p.amplitude = 16.0 * person.amplitude * jitter(0.2);
      p.frequency = 1.5 * person.speed * jitter(0.15);
    } else if (action == "clean") {
      p.kind = Kind::kClean;
      dur = (2.0 + 1.4 * U(rng)) / person.speed;
      p.amplitude = 70.0 * person.amplitude * jitter(0.2);
      p.frequency = 0.9 * person.speed * jitter(0.15);
      p.stroke = Eigen::Vector3d(1.0, 0.25 * (U(rng) - 0.5), 0.0).normalized();
    } else {
      p.kind = Kind::kPlug;
      dur = (1.5 + 1.0 * U(rng)) / person.speed;
      p.amplitude = push;
    }
    p.t1 = t + dur;
    pieces_.push_back(p);
    addLabel(action, t, t + dur);
    t += dur;
    // The next motion starts where this one ended (the last piece so far is `p`).
    double end_roll;
    rightHand(p.t1, &wrist, &dir, &end_roll);

    if (next_interruption < interrupt_after_s.size() && t >= interrupt_after_s[next_interruption]) {
      ++next_interruption;
      // Interruption: to the face or to the toolbox, a pause, and back.
      const bool face = U(rng) < 0.6;
      const Eigen::Vector3d torso = workcell.worker_base + Eigen::Vector3d(0, 0, 1230.0 * k);
      const Eigen::Vector3d target = face ? torso + Eigen::Vector3d(-60.0, -140.0, 330.0 * k)
                                          : Eigen::Vector3d(-520.0, 120.0, 900.0 + 120.0 + 140.0);
      const Eigen::Vector3d target_dir = face ? Eigen::Vector3d(0.3, 0.2, 1.0).normalized()
                                              : Eigen::Vector3d(0.0, -0.3, -1.0).normalized();
      transferTo(target, target_dir, kUnknown, face ? 40.0 : 120.0);
      const double dwell = (0.8 + 1.0 * U(rng)) / person.speed;
      Piece d{Kind::kDwell, t, t + dwell, wrist, wrist, dir, dir};
      d.amplitude = 12.0;
      d.frequency = 2.2;
      pieces_.push_back(d);
      addLabel(kUnknown, t, t + dwell);
      t += dwell;
      // The way back to the next action is a transfer: the motion from one place to where
      // the next action is done. (As part of the interruption, it was followed by a hop in
      // place labelled transfer, which no trajectory can show.)
      const std::string& next = cycle[(n + 1) % cycle.size()];
      transferTo(workcell.locations.at(next) + workcell.approach.at(next) * reach, -workcell.approach.at(next),
                 kTransfer, 60.0);
    }
  }
}

void WorkerMotion::rightHand(double t, Eigen::Vector3d* wrist, Eigen::Vector3d* dir, double* roll) const {
  *roll = 0.0;
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t, [](double x, const Piece& p) { return x < p.t1; });
  if (it == pieces_.end()) --it;
  const Piece& p = *it;
  const double local = std::clamp(t - p.t0, 0.0, p.t1 - p.t0);
  const double a = 2 * kPi * p.frequency * local;
  switch (p.kind) {
    case Kind::kTransfer: {
      const double s = minimumJerk(local / std::max(1e-9, p.t1 - p.t0));
      *wrist = p.from + s * (p.to - p.from) + p.lift * std::sin(kPi * s) * Eigen::Vector3d(0.0, 0.3, 1.0).normalized();
      *dir = nlerp(p.dir_from, p.dir_to, s);
      break;
    }
    case Kind::kScrew:
      // Small circles of the wrist with a turning of the hand about its axis.
      *wrist = p.from + p.amplitude * Eigen::Vector3d(std::cos(a + p.phase) - std::cos(p.phase),
                                                      std::sin(a + p.phase) - std::sin(p.phase), 0.0);
      *dir = p.dir_from;
      *roll = 0.6 * std::sin(a);
      break;
    case Kind::kClean:
      *wrist = p.from + p.amplitude * std::sin(a) * p.stroke;
      *dir = p.dir_from;
      *roll = 0.15 * std::sin(a);
      break;
    case Kind::kPlug: {
      // Approach, push, retract: in along the hand's direction and back out.
      const double tau = local / std::max(1e-9, p.t1 - p.t0);
      const double push = tau < 0.4 ? minimumJerk(tau / 0.4) : tau < 0.6 ? 1.0 : 1.0 - minimumJerk((tau - 0.6) / 0.4);
      *wrist = p.from + p.amplitude * push * p.dir_from + Eigen::Vector3d(0, 0, 20.0 * (1.0 - push));
      *dir = p.dir_from;
      break;
    }
    case Kind::kDwell:
      *wrist = p.from + p.amplitude * Eigen::Vector3d(std::sin(a), 0.3 * std::sin(1.7 * a), 0.5 * std::cos(a));
      *dir = p.dir_from;
      break;
  }
}

BodyPose WorkerMotion::pose(double t) const {
  BodyPose pose;
  const double k = person_.height_scale;
  Eigen::Vector3d right_target, right_dir;
  rightHand(t, &right_target, &right_dir, &pose.hand_roll[0]);

  // The torso leans towards the working hand and sways a little.
  const Eigen::Vector3d base = workcell_.worker_base;
  const double lean_x = std::clamp(0.3 * (right_target.x() - base.x() + 150.0 * k), -90.0, 90.0);
  const double lean_y = -std::clamp(0.15 * (base.y() - right_target.y()), 0.0, 70.0);
  pose.torso_center = base + Eigen::Vector3d(lean_x + 15.0 * std::sin(2 * kPi * 0.21 * t + phase_[0]),
                                             lean_y + 10.0 * std::sin(2 * kPi * 0.17 * t + phase_[1]), 1230.0 * k);
  shoulderPositions(person_, pose.torso_center, pose.shoulder);

  // Right arm: two-link IK to the planned wrist; the reached wrist is the ground truth.
  pose.wrist[0] = solveArm(pose.shoulder[0], right_target, person_.upper_arm_mm, person_.forearm_mm,
                           Eigen::Vector3d(-0.6, 0.3, -1.0), &pose.elbow[0]);
  pose.hand_direction[0] = right_dir;

  // Left hand: resting on the bench beside the workpiece, drifting, and making room when
  // the right hand comes near.
  Eigen::Vector3d left = Eigen::Vector3d(320.0, 230.0, 965.0) +
                         Eigen::Vector3d(45.0 * std::sin(2 * kPi * 0.23 * t + phase_[2]),
                                         30.0 * std::sin(2 * kPi * 0.31 * t + phase_[3]),
                                         15.0 * std::sin(2 * kPi * 0.37 * t + phase_[4]));
  const Eigen::Vector3d away = left - pose.wrist[0];
  if (away.norm() < 260.0) left += away.normalized() * (260.0 - away.norm());
  pose.wrist[1] = solveArm(pose.shoulder[1], left, person_.upper_arm_mm, person_.forearm_mm,
                           Eigen::Vector3d(0.6, 0.3, -1.0), &pose.elbow[1]);
  pose.hand_direction[1] = Eigen::Vector3d(-0.3, -0.7, -0.6).normalized();
  pose.hand_roll[1] = 0.2 * std::sin(2 * kPi * 0.2 * t + phase_[5]);

  // The head watches the working hand.
  pose.head_center = pose.torso_center + Eigen::Vector3d(0.1 * (pose.wrist[0].x() - pose.torso_center.x()),
                                                         -25.0, 410.0 * k - 0.05 * std::max(0.0, 1200.0 - pose.wrist[0].z()));
  pose.head_yaw = std::atan2(pose.wrist[0].x() - pose.head_center.x(), pose.head_center.y() - pose.wrist[0].y());
  return pose;
}

}  // namespace triact::synth
