#include "core/recognition/classifier.h"

#include <filesystem>

#include "core/util/error.h"

namespace triact {

void ForestClassifier::train(const std::vector<std::vector<float>>& samples, const std::vector<int>& labels,
                             int num_classes, const ForestOptions& o, const std::string& what) {
  if (samples.empty() || samples.size() != labels.size()) throw Error(what + ": no training windows");
  std::vector<int> count(num_classes, 0);
  for (int l : labels) ++count.at(l);
  for (int c = 0; c < num_classes; ++c)
    if (count[c] == 0)
      throw Error(what + ": class " + std::to_string(c) + " has no training windows; the labelled sequences must show every class");
  cv::Mat x(static_cast<int>(samples.size()), static_cast<int>(samples[0].size()), CV_32F);
  for (int r = 0; r < x.rows; ++r)
    for (int c = 0; c < x.cols; ++c) x.at<float>(r, c) = samples[r][c];
  cv::Mat y(static_cast<int>(labels.size()), 1, CV_32S);
  for (int r = 0; r < y.rows; ++r) y.at<int>(r) = labels[r];
  forest_ = cv::ml::RTrees::create();
  forest_->setMaxDepth(o.max_depth);
  forest_->setMinSampleCount(o.min_samples);
  forest_->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, o.trees, 0.0));
  forest_->setCalculateVarImportance(false);
  // Classes as frequent as each other: rare classes (unknown) must not be out-voted.
  cv::Mat priors(1, num_classes, CV_32F);
  for (int c = 0; c < num_classes; ++c) priors.at<float>(c) = static_cast<float>(labels.size()) / count[c];
  forest_->setPriors(priors);
  cv::Mat var_type(x.cols + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<uint8_t>(x.cols) = cv::ml::VAR_CATEGORICAL;
  forest_->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y, cv::noArray(), cv::noArray(), cv::noArray(), var_type));
  num_classes_ = num_classes;
}

std::vector<double> ForestClassifier::probabilities(const std::vector<float>& features) const {
  std::vector<double> p(num_classes_, 1.0 / std::max(1, num_classes_));
  if (!trained()) return p;
  cv::Mat x(1, static_cast<int>(features.size()), CV_32F, const_cast<float*>(features.data()));
  cv::Mat votes;
  forest_->getVotes(x, votes, 0);
  // Row 0: the class labels; row 1: the votes for each.
  double total = 0.0;
  std::fill(p.begin(), p.end(), 0.5);  // smoothing: no class is ever certain
  for (int c = 0; c < votes.cols; ++c) {
    const int label = votes.at<int>(0, c);
    if (label >= 0 && label < num_classes_) p[label] += votes.at<int>(1, c);
  }
  for (double v : p) total += v;
  for (double& v : p) v /= total;
  return p;
}

void ForestClassifier::save(const std::string& path) const {
  if (!trained()) throw Error(path + ": cannot save an untrained classifier");
  forest_->save(path);
}

void ForestClassifier::load(const std::string& path, int num_classes, int num_features) {
  if (!std::filesystem::exists(path)) throw fileError(path, "missing (a model folder holds transfer.yaml, action.yaml and known.yaml)");
  try {
    forest_ = cv::ml::RTrees::load(path);
  } catch (const cv::Exception& e) {
    throw fileError(path, std::string("not a readable OpenCV random forest: ") + e.what());
  }
  if (!forest_ || !forest_->isTrained()) throw fileError(path, "not a trained OpenCV random forest");
  if (forest_->getVarCount() != num_features)
    throw fileError(path, "expects " + std::to_string(forest_->getVarCount()) + " features, the task gives " +
                              std::to_string(num_features));
  num_classes_ = num_classes;
}

std::vector<double> Level1Classifiers::discriminant(const Window& window, const Task& task,
                                                    const Eigen::Vector3d& up) const {
  const auto t = transfer.probabilities(windowFeatures(window, task, up, FeatureSet::kMotion));
  const auto a = action.probabilities(windowFeatures(window, task, up, FeatureSet::kSpatial));
  const auto k = known.probabilities(windowFeatures(window, task, up, FeatureSet::kSpatial));
  std::vector<double> d(2 + task.actions.size());
  d[0] = k[0];
  d[1] = k[1] * t[1];
  for (size_t i = 0; i < task.actions.size(); ++i) d[2 + i] = k[1] * t[0] * a[i];
  return d;
}

}  // namespace triact
