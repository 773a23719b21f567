#pragma once
// Render tests in the F3D way: a test renders a picture, and it is compared with a baseline
// PNG in tests/baselines/ with a tolerance. A missing baseline is written from the picture
// and the test fails, so that baselines are only ever made on purpose, by a person who then
// looks at them. On a mismatch the picture and a difference image are written to a folder
// of the build for a person to look at.

#include <opencv2/core.hpp>
#include <string>

namespace triact::test {

struct ImageTolerance {
  double max_mean_difference = 1.5;  // mean over pixels of the largest channel difference (0-255)
  int off_threshold = 48;            // a pixel is "off" when a channel differs by more than this
  double max_off_fraction = 0.003;   // fraction of pixels that may be off
};

struct ImageComparison {
  bool passed = false;
  std::string message;  // what was compared and what was found; says where files went
  double mean_difference = 0.0;
  double off_fraction = 0.0;
};

// `actual`: 8-bit BGR. `baseline_path`: the PNG to compare with (written when missing).
// `output_dir`: where the picture (NAME.png) and difference (NAME.diff.png) go on a mismatch,
// NAME being the baseline's file name without extension.
ImageComparison compareWithBaseline(const cv::Mat& actual, const std::string& baseline_path,
                                    const std::string& output_dir, const ImageTolerance& tolerance = {});

}  // namespace triact::test
