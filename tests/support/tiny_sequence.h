#pragma once
// A small valid sequence written into a folder for io tests (64x48 images, seeded content).

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/rig.h"

namespace triact::test {

// Pinhole cameras of one size, cam1 150 mm right of cam0 and cam2 150 mm below it.
Rig tinyRig(int width = 64, int height = 48, double focal = 80.0);
// The paper's rig at 640x480: f = 800 px, cam1 150 mm right of cam0, cam2 150 mm below.
inline Rig idealRig() { return tinyRig(640, 480, 800.0); }
// Three 640x480 images of one grey.
std::array<cv::Mat, 3> uniformImages(uint8_t grey);
// Adds seeded Gaussian noise of `sigma` grey levels to an 8-bit image (saturating).
void addNoise(cv::Mat& image, cv::RNG& rng, double sigma);

// Writes frames `frames` with rig.yaml, task.yaml, labels.csv, groundtruth.csv, frames.csv
// and depth maps; returns the folder.
std::string writeTinySequence(const std::string& dir, const std::vector<int>& frames = {0, 1, 2, 3, 4},
                              unsigned seed = 1);

}  // namespace triact::test
