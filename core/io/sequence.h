#pragma once
// A sequence on disk (sequence-format.md): rig, three image folders, optional frame times,
// task, ground truth, labels and cam0 depth maps. Opening checks the structure and the
// text files; images are read lazily, on first use, through a small cache, so a sequence
// of 10,000 frames opens at once. Reading images is thread-safe.

#include <array>
#include <list>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/geometry/rig.h"
#include "core/io/groundtruth.h"
#include "core/io/labels.h"
#include "core/io/task.h"
#include "core/util/progress.h"

namespace triact {

struct SequenceOpenOptions {
  size_t cache_images = 96;  // decoded images kept in memory (all cameras and depth together)
};

class Sequence {
 public:
  // Opens and checks `dir`; throws triact::Error naming the file, line or key at fault.
  static std::shared_ptr<Sequence> open(const std::string& dir, const SequenceOpenOptions& options = {});

  const std::string& path() const { return dir_; }
  // The sequence's folder name (a trailing '/' of path() ignored; path() itself if it has
  // none): how results, scores and reference trajectories name it.
  std::string name() const;
  const Rig& rig() const { return rig_; }
  // Frame numbers with images, increasing (gaps are dropped frames).
  const std::vector<int>& frames() const { return frames_; }
  size_t numFrames() const { return frames_.size(); }
  // Index of `frame` in frames(), or -1.
  int indexOf(int frame) const;
  // Time of a frame in ms: frames.csv, or frame * frame_interval_ms.
  double timeMs(int frame) const;
  bool hasFrameTimes() const { return !times_.empty(); }

  const Task& task() const { return task_; }
  bool hasTask() const { return has_task_; }
  const GroundTruth& groundTruth() const { return ground_truth_; }
  bool hasGroundTruth() const { return has_ground_truth_; }
  const std::vector<Segment>& labels() const { return labels_; }
  bool hasLabels() const { return has_labels_; }
  bool hasDepth(int frame) const;
  size_t numDepthFrames() const { return depth_frames_.size(); }
  // Things a user should know that are not errors (e.g. no task.yaml: the default task).
  const std::vector<std::string>& warnings() const { return warnings_; }

  std::string imagePath(int camera, int frame) const;
  std::string depthPath(int frame) const;
  // 8-bit grey image of `camera` at `frame` (colour converted); throws on a bad file.
  cv::Mat image(int camera, int frame) const;
  // The three images of `frame`, decoded side by side (decoding is a good part of a run).
  std::array<cv::Mat, kNumCameras> images(int frame) const;
  // 16-bit depth of cam0 in mm (0 = none), or an empty Mat when the frame has none.
  cv::Mat depth(int frame) const;

  // Reads every image and depth map and checks it (decodable, 8-bit, the size of its
  // camera). Returns one message per problem; empty when all are fine.
  std::vector<std::string> checkImages(const Progress& progress = {}) const;

 private:
  Sequence() = default;
  cv::Mat cached(const std::string& key, const std::function<cv::Mat()>& load) const;

  std::string dir_;
  Rig rig_;
  std::vector<int> frames_;
  std::unordered_map<int, double> times_;
  Task task_;
  bool has_task_ = false;
  GroundTruth ground_truth_;
  bool has_ground_truth_ = false;
  std::vector<Segment> labels_;
  bool has_labels_ = false;
  std::vector<int> depth_frames_;
  std::vector<std::string> warnings_;

  size_t cache_capacity_ = 96;
  mutable std::mutex cache_mutex_;
  mutable std::list<std::pair<std::string, cv::Mat>> cache_lru_;
  mutable std::unordered_map<std::string, std::list<std::pair<std::string, cv::Mat>>::iterator> cache_index_;
};

// Reads one image file as the format requires: 8-bit grey (colour converted), and of
// the expected size when width/height > 0. Throws triact::Error naming the file.
cv::Mat readGreyImage(const std::string& path, int width = 0, int height = 0);
cv::Mat readDepthImage(const std::string& path, int width = 0, int height = 0);

// Lists the frame numbers of a folder of NNNNNN.png files; other files are ignored, a
// .png file with another name is an error.
std::vector<int> listFrameFiles(const std::string& folder);

}  // namespace triact
