#include "core/sceneflow/stereo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace triact {

namespace {

// Small islands of disparities unlike everything around them are mismatches: OpenCV's
// speckle filter on a fixed-point copy (1/16 px) finds them.
void removeSpeckles(cv::Mat* disparity, int max_size, double range_px) {
  cv::Mat fixed(disparity->size(), CV_16S);
  for (int v = 0; v < disparity->rows; ++v) {
    const float* d = disparity->ptr<float>(v);
    int16_t* f = fixed.ptr<int16_t>(v);
    for (int u = 0; u < disparity->cols; ++u) f[u] = d[u] > 0.0f ? static_cast<int16_t>(cvRound(d[u] * 16.0f)) : -16;
  }
  cv::filterSpeckles(fixed, -16, max_size, range_px * 16.0);
  disparity->setTo(std::numeric_limits<float>::quiet_NaN(), fixed == -16);
}

}  // namespace

void StereoOptions::check() const {
  matcher.check();
  auto fail = [](const std::string& o, const std::string& e) { throw Error("stereo option " + o + ": expected " + e); };
  if (downsample != 1 && downsample != 2 && downsample != 4) fail("downsample", "1, 2 or 4");
  if (!(min_depth_mm > 0.0) || !(max_depth_mm > min_depth_mm)) fail("min/max_depth_mm", "0 < min < max");
  if (!(fusion_tolerance_px >= 0.0)) fail("fusion_tolerance_px", "a non-negative number of pixels");
  if (speckle_size < 0) fail("speckle_size", "a non-negative number of pixels");
  if (!(speckle_range_px > 0.0)) fail("speckle_range_px", "a positive disparity step");
}

TrinocularStereo::TrinocularStereo(const Rig& rig, const StereoOptions& options) : rig_(rig), options_(options) {
  options_.check();
  const int ds = options_.downsample;
  for (int p = 0; p < 2; ++p) {
    Pair& pair = pairs_[p];
    pair.rect = std::make_unique<RectifiedPair>(rig, 0, p + 1);
    // Disparities at the matching resolution that cover the depth range (with a margin of
    // one on each side: a winner at the edge of the range is rejected).
    const double fb = pair.rect->focal() * pair.rect->baseline() / ds;
    pair.matcher = options_.matcher;
    pair.matcher.min_disparity = std::max(0, static_cast<int>(std::floor(fb / options_.max_depth_mm)) - 1);
    pair.matcher.num_disparities =
        static_cast<int>(std::ceil(fb / options_.min_depth_mm)) + 2 - pair.matcher.min_disparity;
    const cv::Size full = pair.rect->matchSize();
    const cv::Size size(full.width / ds, full.height / ds);
    pair.cam0_pixel.create(size, CV_32FC2);
    pair.ray0.create(size, CV_32FC3);
    const Camera& cam0 = rig.cam(0);
    for (int v = 0; v < size.height; ++v)
      for (int u = 0; u < size.width; ++u) {
        // Centre of matcher pixel (u, v) in full-resolution matcher coordinates.
        const double uf = (u + 0.5) * ds - 0.5, vf = (v + 0.5) * ds - 0.5;
        const double d_unit = pair.rect->focal() * pair.rect->baseline();  // disparity of rectified depth 1 mm
        const Eigen::Vector3d X = pair.rect->toWorld(uf, vf, d_unit);
        const Eigen::Vector3d Xc = cam0.toCamera(X);
        const Eigen::Vector2d px = cam0.projectCamera(Xc);
        pair.cam0_pixel.at<cv::Vec2f>(v, u) = cv::Vec2f(static_cast<float>(px.x()), static_cast<float>(px.y()));
        pair.ray0.at<cv::Vec3f>(v, u) =
            cv::Vec3f(static_cast<float>(Xc.x()), static_cast<float>(Xc.y()), static_cast<float>(Xc.z()));
      }
  }
}

StereoResult TrinocularStereo::compute(const std::array<cv::Mat, 3>& images) const {
  const int ds = options_.downsample;
  StereoResult result;
  const Camera& cam0 = rig_.cam(0);
  result.grid = cv::Size(cam0.width / ds, cam0.height / ds);
  for (int p = 0; p < 2; ++p) {
    const Pair& pair = pairs_[p];
    cv::Mat left, right;
    pair.rect->rectify(images[0], images[p + 1], &left, &right);
    if (ds > 1) {
      cv::resize(left, left, cv::Size(left.cols / ds, left.rows / ds), 0, 0, cv::INTER_AREA);
      cv::resize(right, right, cv::Size(right.cols / ds, right.rows / ds), 0, 0, cv::INTER_AREA);
    }
    result.disparity[p] = matchRectifiedPair(left, right, pair.matcher);
    if (options_.speckle_size > 0) removeSpeckles(&result.disparity[p], options_.speckle_size, options_.speckle_range_px);
  }

  // Fusion on cam0's grid: each pair's points land in the cell of their cam0 pixel.
  struct Cell {
    Eigen::Vector3f cam[2];  // point in cam0 coordinates from each pair
    float inverse_depth[2] = {0.0f, 0.0f};  // 1 / z (0: none)
  };
  std::vector<Cell> cells(static_cast<size_t>(result.grid.area()));
  for (int p = 0; p < 2; ++p) {
    const Pair& pair = pairs_[p];
    const cv::Mat& disp = result.disparity[p];
    const float fb = static_cast<float>(pair.rect->focal() * pair.rect->baseline());
    for (int v = 0; v < disp.rows; ++v) {
      const float* d = disp.ptr<float>(v);
      const cv::Vec2f* px = pair.cam0_pixel.ptr<cv::Vec2f>(v);
      const cv::Vec3f* ray = pair.ray0.ptr<cv::Vec3f>(v);
      for (int u = 0; u < disp.cols; ++u) {
        if (!(d[u] > 0.0f)) continue;  // NaN: no confident match
        const float z_rect = fb / (d[u] * ds);
        const cv::Point c = matchingCell(cv::Point2f(px[u][0], px[u][1]), ds);
        const int cu = c.x, cv_ = c.y;
        if (cu < 0 || cv_ < 0 || cu >= result.grid.width || cv_ >= result.grid.height) continue;
        Cell& cell = cells[static_cast<size_t>(cv_) * result.grid.width + cu];
        const Eigen::Vector3f point(ray[u][0] * z_rect, ray[u][1] * z_rect, ray[u][2] * z_rect);
        if (point.z() <= 0.0f) continue;
        // Two matcher pixels in one cell: the nearer surface wins.
        if (cell.inverse_depth[p] > 1.0f / point.z()) continue;
        cell.cam[p] = point;
        cell.inverse_depth[p] = 1.0f / point.z();
      }
    }
  }
  const float fb_full = static_cast<float>(pairs_[0].rect->focal() * pairs_[0].rect->baseline());
  const float tolerance = static_cast<float>(options_.fusion_tolerance_px) / fb_full;  // in inverse depth
  const Eigen::Matrix3f R0t = cam0.R.transpose().cast<float>();
  const Eigen::Vector3f t0 = cam0.t.cast<float>();
  // First the fused inverse depth of every cell (0: none), then the points.
  const int gw = result.grid.width, gh = result.grid.height;
  std::vector<float> fused(cells.size(), 0.0f);
  std::vector<uint8_t> fused_pairs(cells.size(), 0);
  for (size_t i = 0; i < cells.size(); ++i) {
    const Cell& cell = cells[i];
    const bool h = cell.inverse_depth[0] > 0.0f, vv = cell.inverse_depth[1] > 0.0f;
    if (h && vv) {
      if (std::abs(cell.inverse_depth[0] - cell.inverse_depth[1]) > tolerance) continue;  // the pairs disagree
      fused[i] = 0.5f * (cell.inverse_depth[0] + cell.inverse_depth[1]);
      fused_pairs[i] = 3;
    } else if ((h || vv) && options_.keep_single_pair) {
      fused[i] = h ? cell.inverse_depth[0] : cell.inverse_depth[1];
      fused_pairs[i] = h ? 1 : 2;
    }
  }
  result.points.reserve(cells.size() / 2);
  for (int v = 0; v < gh; ++v)
    for (int u = 0; u < gw; ++u) {
      const size_t i = static_cast<size_t>(v) * gw + u;
      if (fused_pairs[i] == 0) continue;
      const Cell& cell = cells[i];
      const Eigen::Vector3f point = fused_pairs[i] == 3 ? Eigen::Vector3f(0.5f * (cell.cam[0] + cell.cam[1]))
                                                         : (fused_pairs[i] == 1 ? cell.cam[0] : cell.cam[1]);
      StereoPoint sp;
      sp.depth = point.z();
      const Eigen::Vector2d px = cam0.projectCamera(point.cast<double>());
      sp.pixel = cv::Point2f(static_cast<float>(px.x()), static_cast<float>(px.y()));
      sp.world = R0t * (point - t0);
      sp.pairs = fused_pairs[i];
      result.points.push_back(sp);
    }
  return result;
}

}  // namespace triact
