#include "tests/support/pattern_sequence.h"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

#include "core/io/sequence_writer.h"
#include "core/io/task.h"
#include "tests/support/tiny_sequence.h"

namespace triact::test {

Rig patternRig(int width, int height) { return tinyRig(width, height, 0.95 * width); }

cv::Mat patternDepth(const Camera& cam0, int frame) {
  cv::Mat depth(cam0.height, cam0.width, CV_16UC1);
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      // The plane n . X = 2500 mm in camera coordinates; along the ray z (x, y, 1) it is at
      // z = 2500 / (n . (x, y, 1)).
      const Eigen::Vector2d n = cam0.pixelToNormalized(Eigen::Vector2d(u, v));
      const double z = 2500.0 / (1.0 + 0.3 * n.x() + 0.4 * n.y());
      depth.at<uint16_t>(v, u) = static_cast<uint16_t>(std::clamp(z, 1.0, 65535.0));
    }
  }
  const int w = depth.cols, h = depth.rows;
  const cv::Rect hand(w / 8 + 6 * frame, h / 2, w / 5, h / 4);
  cv::rectangle(depth, hand & cv::Rect(0, 0, w, h), cv::Scalar(1800), cv::FILLED);
  cv::circle(depth, cv::Point(3 * w / 4, h / 4), h / 10, cv::Scalar(0), cv::FILLED);
  return depth;
}

std::string writePatternSequence(const std::string& dir, const std::vector<int>& frames,
                                 const std::vector<int>& frames_without_depth, unsigned seed) {
  const Rig rig = patternRig();
  SequenceWriter writer(dir, rig);
  cv::RNG rng(seed);
  std::vector<std::pair<int, double>> times;
  for (int f : frames) {
    std::array<cv::Mat, kNumCameras> images;
    for (int c = 0; c < kNumCameras; ++c) {
      const Camera& cam = rig.cam(c);
      cv::Mat& im = images[c];
      im.create(cam.height, cam.width, CV_8UC1);
      for (int v = 0; v < im.rows; ++v) {
        for (int u = 0; u < im.cols; ++u) {
          const double s = c == 0   ? double(u) / im.cols
                           : c == 1 ? double(v) / im.rows
                                    : 0.5 * (double(u) / im.cols + double(v) / im.rows);
          im.at<uint8_t>(v, u) = static_cast<uint8_t>(40 + 150 * s);
        }
      }
      const int w = im.cols, h = im.rows;
      cv::circle(im, cv::Point(w / 6 + 12 * f, h / 3), h / 8, cv::Scalar(245), cv::FILLED, cv::LINE_AA);
      cv::rectangle(im, cv::Rect(w / 2, h / 8 + 6 * f, w / 4, h / 10), cv::Scalar(15), cv::FILLED);
      cv::putText(im, "cam" + std::to_string(c) + " f" + std::to_string(f), cv::Point(4, h - 6),
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255), 1, cv::LINE_AA);
      // A little seeded noise so the images look like images, not drawings.
      addNoise(im, rng, 3);
    }
    const bool depth =
        std::find(frames_without_depth.begin(), frames_without_depth.end(), f) == frames_without_depth.end();
    writer.writeFrame(f, images, depth ? patternDepth(rig.cam(0), f) : cv::Mat());
    times.emplace_back(f, f * 71.0);
  }
  writer.writeFrameTimes(times);
  writer.writeTask(Task::defaultTask());
  return dir;
}

}  // namespace triact::test
