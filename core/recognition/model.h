#pragma once
// A recognition model: everything stage 3 needs, in a folder of readable files.
//   model.json      format "triact-model", version, window, states (the task's HMM: name, class,
//                   mean duration, reach), options,
//                   the sequences it was trained from
//   task.yaml       the task it was trained for (sequence-format.md)
//   references.json the reference trajectories of each state, with the sequence and frames
//                   each was cut from
//   transfer.yaml, action.yaml, known.yaml   the level-1 classifiers (OpenCV ml, YAML)

#include <string>
#include <vector>

#include "core/io/task.h"
#include "core/recognition/classifier.h"
#include "core/recognition/ldt.h"

namespace triact {

// 2: the working-action features end with where the window ends; states have reach_mm.
inline constexpr int kModelVersion = 2;

// One hidden state of the task's HMM: a working action, or the transfer from one to the next.
struct HmmState {
  std::string name;    // the action, or "transfer:<from>><to>"
  int class_index = 0; // into Task::classNames()
  int next = 0;        // the state that follows in the cycle
  double duration_s = 1.0;  // mean duration in the training sequences
  // [ours] A working action is done at its location: how far from it the hand is while it is
  // done, a high quantile over the training sequences (TrainingOptions::reach_quantile); 0 for
  // a transfer, which has no location of its own.
  double reach_mm = 0.0;
};

struct ReferenceTrajectory {
  int state = 0;
  std::string sequence;  // where it was cut from
  int begin_frame = 0, end_frame = 0;
  Trajectory points;     // world, mm, one per frame of the segment
  std::string name;      // a user's name for it (optional)
  bool recorded = false;  // recorded by a user (kept when the model is retrained), not cut by training
};

// The cyclic task as states: a1, transfer a1>a2, a2, ..., an, transfer an>a1.
std::vector<HmmState> taskStates(const Task& task);
std::string transferStateName(const std::string& from, const std::string& to);

struct RecognitionModel {
  Task task;
  int window = 8;                  // W, time steps
  std::vector<HmmState> states;
  std::vector<ReferenceTrajectory> references;
  Level1Classifiers classifiers;
  std::vector<std::string> trained_from;

  std::vector<std::string> classNames() const { return task.classNames(); }
};

// Writes the folder (created); each file atomically.
void saveModel(const std::string& dir, const RecognitionModel& model);
// Reads and checks it; throws triact::Error naming the file and what is wrong.
RecognitionModel loadModel(const std::string& dir);

}  // namespace triact
