#include "tests/support/baseline_image.h"

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace triact::test {
namespace {

void writePng(const std::string& path, const cv::Mat& image) {
  fs::create_directories(fs::path(path).parent_path());
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
}

}  // namespace

ImageComparison compareWithBaseline(const cv::Mat& actual, const std::string& baseline_path,
                                    const std::string& output_dir, const ImageTolerance& tolerance) {
  CV_Assert(actual.type() == CV_8UC3);
  ImageComparison result;
  const std::string name = fs::path(baseline_path).stem().string();
  const std::string actual_path = (fs::path(output_dir) / (name + ".png")).string();
  const std::string diff_path = (fs::path(output_dir) / (name + ".diff.png")).string();
  std::ostringstream msg;

  if (!fs::exists(baseline_path)) {
    writePng(baseline_path, actual);
    msg << "baseline " << baseline_path << " did not exist; the rendered picture has been written there. "
        << "Look at it, and if it is right, commit it and run the test again.";
    result.message = msg.str();
    return result;
  }
  const cv::Mat baseline = cv::imread(baseline_path, cv::IMREAD_COLOR);
  if (baseline.empty()) {
    msg << "cannot read baseline " << baseline_path;
    result.message = msg.str();
    return result;
  }
  if (baseline.size() != actual.size()) {
    writePng(actual_path, actual);
    msg << "picture is " << actual.cols << "x" << actual.rows << ", baseline " << baseline_path << " is "
        << baseline.cols << "x" << baseline.rows << "; picture written to " << actual_path;
    result.message = msg.str();
    return result;
  }

  cv::Mat diff;
  cv::absdiff(actual, baseline, diff);
  cv::Mat channels[3];
  cv::split(diff, channels);
  cv::Mat largest = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  result.mean_difference = cv::mean(largest)[0];
  result.off_fraction = cv::countNonZero(largest > tolerance.off_threshold) / static_cast<double>(largest.total());
  result.passed =
      result.mean_difference <= tolerance.max_mean_difference && result.off_fraction <= tolerance.max_off_fraction;

  msg << "compared with " << baseline_path << ": mean difference " << result.mean_difference << " (at most "
      << tolerance.max_mean_difference << "), " << 100.0 * result.off_fraction << "% of pixels off by more than "
      << tolerance.off_threshold << " (at most " << 100.0 * tolerance.max_off_fraction << "%)";
  if (result.passed) {
    // Pictures of an earlier failure would tell a person that it still fails.
    std::error_code ignored;
    fs::remove(actual_path, ignored);
    fs::remove(diff_path, ignored);
  } else {
    writePng(actual_path, actual);
    // Amplified so that small differences show; white where a pixel is off.
    cv::Mat shown;
    largest.convertTo(shown, CV_8UC1, 4.0);
    shown.setTo(255, largest > tolerance.off_threshold);
    writePng(diff_path, shown);
    msg << "; picture written to " << actual_path << ", difference to " << diff_path;
  }
  result.message = msg.str();
  return result;
}

}  // namespace triact::test
