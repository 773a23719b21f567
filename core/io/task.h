#pragma once
// task.yaml: the known cyclic working task, its action locations and their order.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace triact {

inline constexpr const char* kTransfer = "transfer";  // reserved: motion between two actions
inline constexpr const char* kUnknown = "unknown";    // reserved: motion that is no known action

struct TaskAction {
  std::string name;                                   // lowercase identifier
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  // world, mm
};

struct Task {
  std::vector<TaskAction> actions;
  std::vector<std::string> cycle;  // order of the working actions; transfers lie between

  // The task of the generator's default viewpoint (the example of sequence-format.md).
  static Task defaultTask();
  const TaskAction* find(const std::string& name) const;
  // True for the task's actions and the reserved names transfer and unknown.
  bool isKnownLabel(const std::string& name) const;
  // unknown, transfer, then the actions in the order of `actions`.
  std::vector<std::string> classNames() const;
};

// Checks the task's rules; `source` names the file in the message.
void checkTask(const Task& task, const std::string& source);
Task readTask(const std::string& path);
void writeTask(const std::string& path, const Task& task);

}  // namespace triact
