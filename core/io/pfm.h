#pragma once
// Middlebury PFM images (the disparity format of the stereo benchmarks): one float channel,
// little endian, rows stored bottom to top.

#include <opencv2/core.hpp>
#include <string>

namespace triact {

// Writes a CV_32F single-channel image; NaN values are written as +inf ("no match").
void writePfm(const std::string& path, const cv::Mat& image);
// Reads a grey PFM ("Pf") into CV_32F; throws triact::Error naming the file.
cv::Mat readPfm(const std::string& path);

}  // namespace triact
