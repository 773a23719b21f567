#pragma once
// The level-1 trajectory classifiers (method.md, stage 3): a random forest (OpenCV ml
// RTrees) each, whose class votes are the class probabilities; three of them combined into
// the discriminant vector over unknown, transfer and the task's actions.

#include <opencv2/ml.hpp>
#include <string>
#include <vector>

#include "core/io/task.h"
#include "core/recognition/features.h"

namespace triact {

struct ForestOptions {
  int trees = 60;
  int max_depth = 10;
  int min_samples = 4;
};

class ForestClassifier {
 public:
  // samples: one row of features per sample; labels in [0, num_classes).
  void train(const std::vector<std::vector<float>>& samples, const std::vector<int>& labels, int num_classes,
             const ForestOptions& options, const std::string& what);
  // Vote fractions, smoothed so that no class is certain (sum 1).
  std::vector<double> probabilities(const std::vector<float>& features) const;
  bool trained() const { return forest_ && forest_->isTrained(); }
  int numClasses() const { return num_classes_; }
  void save(const std::string& path) const;
  void load(const std::string& path, int num_classes, int num_features);

 private:
  cv::Ptr<cv::ml::RTrees> forest_;
  int num_classes_ = 0;
};

// Indices into Task::classNames(): 0 unknown, 1 transfer, 2... the actions in the order of
// task.actions.
struct Level1Classifiers {
  ForestClassifier transfer;  // on motion: 0 a working action, 1 transfer
  ForestClassifier action;    // on motion and spatial context: which action (task.actions order)
  ForestClassifier known;     // on motion and the distances to the action locations: 0 unknown, 1 known
  // known * transfer, known * (1 - transfer) * action, and 1 - known for unknown.
  std::vector<double> discriminant(const Window& window, const Task& task, const Eigen::Vector3d& up) const;
};

}  // namespace triact
