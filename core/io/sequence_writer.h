#pragma once
// Writes a sequence in the format of sequence-format.md (the generator and tests use it).

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/rig.h"
#include "core/io/groundtruth.h"
#include "core/io/labels.h"
#include "core/io/task.h"

namespace triact {

class SequenceWriter {
 public:
  // Creates `dir` and its image folders and writes rig.yaml.
  SequenceWriter(const std::string& dir, const Rig& rig);

  // Three 8-bit grey images of the rig's sizes, and optionally cam0's 16-bit depth (mm).
  void writeFrame(int frame, const std::array<cv::Mat, 3>& images, const cv::Mat& depth = {}) const;
  void writeFrameTimes(const std::vector<std::pair<int, double>>& frame_times) const;
  void writeTask(const Task& task) const;
  void writeGroundTruth(const GroundTruth& gt) const;
  void writeLabels(const std::vector<Segment>& segments) const;

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  Rig rig_;
};

}  // namespace triact
