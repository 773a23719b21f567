#include "tests/support/tiny_sequence.h"

#include <opencv2/core.hpp>

#include "core/io/sequence_writer.h"

namespace triact::test {

Rig tinyRig(int width, int height, double focal) {
  Rig rig;
  for (auto& cam : rig.cameras) {
    cam.width = width;
    cam.height = height;
    cam.K << focal, 0.0, (width - 1) / 2.0, 0.0, focal, (height - 1) / 2.0, 0.0, 0.0, 1.0;
  }
  // World = cam0's frame; cam1 150 mm to the right, cam2 150 mm below (t = -R C).
  rig.cameras[1].t = Eigen::Vector3d(-150.0, 0.0, 0.0);
  rig.cameras[2].t = Eigen::Vector3d(0.0, -150.0, 0.0);
  return rig;
}

std::array<cv::Mat, 3> uniformImages(uint8_t grey) {
  return {cv::Mat(480, 640, CV_8UC1, cv::Scalar(grey)), cv::Mat(480, 640, CV_8UC1, cv::Scalar(grey)),
          cv::Mat(480, 640, CV_8UC1, cv::Scalar(grey))};
}

void addNoise(cv::Mat& image, cv::RNG& rng, double sigma) {
  cv::Mat noise(image.size(), CV_16SC1), noisy;
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  image.convertTo(noisy, CV_16SC1);
  noisy += noise;
  noisy.convertTo(image, CV_8UC1);
}

std::string writeTinySequence(const std::string& dir, const std::vector<int>& frames, unsigned seed) {
  const Rig rig = tinyRig();
  SequenceWriter writer(dir, rig);
  cv::RNG rng(seed);
  std::vector<std::pair<int, double>> times;
  GroundTruth gt;
  for (int f : frames) {
    std::array<cv::Mat, 3> images;
    for (auto& im : images) {
      im.create(rig.cam(0).height, rig.cam(0).width, CV_8UC1);
      rng.fill(im, cv::RNG::UNIFORM, 0, 256);
    }
    cv::Mat depth(rig.cam(0).height, rig.cam(0).width, CV_16UC1, cv::Scalar(2500));
    writer.writeFrame(f, images, depth);
    times.emplace_back(f, f * 71.0);
    HandGroundTruth h;
    h.fingertip = Eigen::Vector3d(10.0, 20.0, 2500.0 + f);
    h.wrist = Eigen::Vector3d(12.5, 90.25, 2510.0);
    h.forearm = Eigen::Vector3d(15.0, 200.0, 2520.0);
    gt[f] = h;
  }
  writer.writeFrameTimes(times);
  writer.writeTask(Task::defaultTask());
  writer.writeGroundTruth(gt);
  std::vector<Segment> labels{{frames.front(), frames.front() + 1, "screw1"}};
  if (frames.back() >= frames.front() + 2) labels.push_back({frames.front() + 2, frames.back(), "transfer"});
  writer.writeLabels(labels);
  return dir;
}

}  // namespace triact::test
