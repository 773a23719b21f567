#pragma once
// A scripted two-action task for the recognition tests: the hand screws (small circles) at
// A, moves to B, wipes (back and forth) at B, moves back; optionally an interruption (a
// wander far above the workpiece) after some cycles.

#include <cmath>
#include <random>

#include "core/recognition/training.h"

namespace triact::test {

inline Task scriptedTask() {
  Task t;
  t.actions = {{"fasten", Eigen::Vector3d(-300, 0, 2500)}, {"wipe", Eigen::Vector3d(300, 0, 2500)}};
  t.cycle = {"wipe", "fasten"};  // deliberately not in the order of `actions`
  return t;
}

// `cycles` cycles starting with wipe; an interruption after `interrupt_after` cycles (-1: none).
inline TrainingSequence scriptedSequence(int cycles, int interrupt_after, unsigned seed) {
  TrainingSequence s;
  s.name = "scripted";
  s.task = scriptedTask();
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 4.0);
  const double dt = 1.0 / 14.0;
  const Eigen::Vector3d a = s.task.actions[0].location, b = s.task.actions[1].location;
  int frame = 0;
  auto emit = [&](const std::string& label, int frames, const std::function<Eigen::Vector3d(double)>& at) {
    const int begin = frame;
    for (int i = 0; i < frames; ++i, ++frame) {
      const double u = frames > 1 ? double(i) / (frames - 1) : 0.0;
      s.frames.push_back(frame);
      s.times_s.push_back(frame * dt);
      s.points.push_back(at(u) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    }
    s.labels.push_back({begin, frame - 1, label});
  };
  auto move = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    return [from, to](double u) {
      const double e = u * u * (3 - 2 * u);
      return Eigen::Vector3d(from + e * (to - from) + Eigen::Vector3d(0, -80 * std::sin(M_PI * u), 0));
    };
  };
  for (int c = 0; c < cycles; ++c) {
    emit("wipe", 42, [&](double u) { return Eigen::Vector3d(b + Eigen::Vector3d(70 * std::sin(2 * M_PI * 3 * u), 0, 0)); });
    emit("transfer", 20, move(b, a));
    emit("fasten", 42, [&](double u) {
      return Eigen::Vector3d(a + Eigen::Vector3d(25 * std::cos(2 * M_PI * 3 * u), 25 * std::sin(2 * M_PI * 3 * u), 0));
    });
    if (c == interrupt_after) {
      const Eigen::Vector3d up = a + Eigen::Vector3d(0, -600, -200);
      emit("unknown", 40, [&](double u) {
        return Eigen::Vector3d(up + Eigen::Vector3d(150 * std::sin(2 * M_PI * u), 100 * std::cos(3 * M_PI * u), 0));
      });
    }
    emit("transfer", 20, move(a, b));
  }
  return s;
}

}  // namespace triact::test
