#pragma once
// The colour of each action class, the same in every view: the paper's Fig. 7 for its
// actions (screw1 red, screw2 black, clean green, plug brown, transfer blue), unknown grey,
// and distinct hues for any other action of a task.yaml, by its place among the classes.

#include <QColor>
#include <string>
#include <vector>

namespace triact {

class ActionPalette {
 public:
  ActionPalette() = default;
  // `classes`: unknown, transfer, then the task's actions (Task::classNames()).
  explicit ActionPalette(std::vector<std::string> classes) : classes_(std::move(classes)) {}
  QColor colour(const std::string& action) const;
  const std::vector<std::string>& classes() const { return classes_; }

 private:
  std::vector<std::string> classes_;
};

}  // namespace triact
