#include "core/sceneflow/block_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/util/error.h"

namespace triact {

namespace {

#if defined(__x86_64__) && defined(__GNUC__)
#define TRIACT_POPCNT_CLONES __attribute__((target_clones("popcnt", "default")))
#else
#define TRIACT_POPCNT_CLONES
#endif

// Raw costs of one row: cost[x * D + k] = popcount(left[x] ^ right[x - (min + k)]).
TRIACT_POPCNT_CLONES
void rowCosts(const uint64_t* left, const uint64_t* right, int width, int min_d, int D, uint8_t invalid,
              uint8_t* cost) {
  for (int x = 0; x < width; ++x) {
    uint8_t* c = cost + static_cast<size_t>(x) * D;
    const uint64_t l = left[x];
    for (int k = 0; k < D; ++k) {
      const int xr = x - min_d - k;
      c[k] = xr >= 0 ? static_cast<uint8_t>(__builtin_popcountll(l ^ right[xr])) : invalid;
    }
  }
}

// Horizontal box sum over [x - r, x + r] (edges clamped) of a row of costs.
void boxRow(const uint8_t* cost, int width, int D, int r, uint16_t* out) {
  std::vector<uint16_t> run(D, 0);
  auto at = [&](int x) { return cost + static_cast<size_t>(std::clamp(x, 0, width - 1)) * D; };
  for (int x = -r; x <= r; ++x) {
    const uint8_t* c = at(x);
    for (int k = 0; k < D; ++k) run[k] += c[k];
  }
  for (int x = 0; x < width; ++x) {
    uint16_t* o = out + static_cast<size_t>(x) * D;
    for (int k = 0; k < D; ++k) o[k] = run[k];
    const uint8_t* add = at(x + r + 1);
    const uint8_t* sub = at(x - r);
    for (int k = 0; k < D; ++k) run[k] = static_cast<uint16_t>(run[k] + add[k] - sub[k]);
  }
}

}  // namespace

void BlockMatcherOptions::check() const {
  auto fail = [](const std::string& o, const std::string& e) { throw Error("stereo option " + o + ": expected " + e); };
  if (min_disparity < 0) fail("min_disparity", "a non-negative disparity");
  if (num_disparities < 2 || num_disparities > 512) fail("num_disparities", "2 to 512");
  if (census_radius < 1 || census_radius > 3) fail("census_radius", "1 to 3");
  if (window_radius < 0 || window_radius > 15) fail("window_radius", "0 to 15");
  if (uniqueness < 0.0 || uniqueness >= 1.0) fail("uniqueness", "a fraction in [0, 1)");
  if (min_texture < 0.0 || min_texture >= 1.0) fail("min_texture", "a fraction in [0, 1)");
  if (lr_tolerance < 0.0) fail("lr_tolerance", "a non-negative number of pixels");
}

cv::Mat censusTransform(const cv::Mat& image, int r) {
  CV_Assert(image.type() == CV_8UC1 && r >= 1 && r <= 3);
  cv::Mat padded;
  cv::copyMakeBorder(image, padded, r, r, r, r, cv::BORDER_REPLICATE);
  cv::Mat codes(image.size(), CV_64F);
  cv::parallel_for_(cv::Range(0, image.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      uint64_t* out = reinterpret_cast<uint64_t*>(codes.ptr<double>(y));
      for (int x = 0; x < image.cols; ++x) {
        const uint8_t centre = padded.at<uint8_t>(y + r, x + r);
        uint64_t code = 0;
        for (int dy = -r; dy <= r; ++dy) {
          const uint8_t* row = padded.ptr<uint8_t>(y + r + dy) + x + r;
          for (int dx = -r; dx <= r; ++dx) {
            if (dx == 0 && dy == 0) continue;
            code = (code << 1) | (row[dx] < centre ? 1u : 0u);
          }
        }
        out[x] = code;
      }
    }
  });
  return codes;
}

cv::Mat matchRectifiedPair(const cv::Mat& left, const cv::Mat& right, const BlockMatcherOptions& o) {
  o.check();
  if (left.type() != CV_8UC1 || right.type() != CV_8UC1 || left.size() != right.size())
    throw Error("stereo: the pair must be two 8-bit grey images of the same size");
  const int width = left.cols, height = left.rows, D = o.num_disparities, min_d = o.min_disparity;
  const int r = o.window_radius;
  const int bits = (2 * o.census_radius + 1) * (2 * o.census_radius + 1) - 1;
  const cv::Mat cl = censusTransform(left, o.census_radius), cr = censusTransform(right, o.census_radius);
  cv::Mat disparity(height, width, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));

  const int bands = std::max(1, o.threads > 0 ? o.threads : cv::getNumThreads());
  cv::parallel_for_(cv::Range(0, bands), [&](const cv::Range& range) {
    for (int band = range.start; band < range.end; ++band) {
      const int y_begin = height * band / bands, y_end = height * (band + 1) / bands;
      const size_t cells = static_cast<size_t>(width) * D;
      std::vector<uint8_t> raw(cells);
      // Ring of the horizontally aggregated rows y - r .. y + r, and their running sum.
      std::vector<std::vector<uint16_t>> ring(2 * r + 1, std::vector<uint16_t>(cells));
      std::vector<uint16_t> sum(cells, 0);
      std::vector<int> best_right_cost(width), best_right_d(width);
      auto rowAt = [&](int y) {
        const int yy = std::clamp(y, 0, height - 1);
        rowCosts(reinterpret_cast<const uint64_t*>(cl.ptr<double>(yy)),
                 reinterpret_cast<const uint64_t*>(cr.ptr<double>(yy)), width, min_d, D,
                 static_cast<uint8_t>(bits), raw.data());
      };
      for (int y = y_begin - r; y <= y_begin + r; ++y) {
        auto& slot = ring[(y - (y_begin - r)) % (2 * r + 1)];
        rowAt(y);
        boxRow(raw.data(), width, D, r, slot.data());
        for (size_t i = 0; i < cells; ++i) sum[i] += slot[i];
      }
      for (int y = y_begin; y < y_end; ++y) {
        // sum holds the window of rows y - r .. y + r.
        float* out = disparity.ptr<float>(y);
        std::fill(best_right_cost.begin(), best_right_cost.end(), std::numeric_limits<int>::max());
        std::fill(best_right_d.begin(), best_right_d.end(), -1);
        std::vector<int> best_k(width, -1);
        std::vector<float> subpixel(width, 0.0f);
        for (int x = 0; x < width; ++x) {
          const uint16_t* c = sum.data() + static_cast<size_t>(x) * D;
          const int k_max = std::min(D, x - min_d + 1);  // disparities that stay in the image
          if (k_max < 3) continue;
          int best = std::numeric_limits<int>::max(), kb = 0;
          long total = 0;
          for (int k = 0; k < k_max; ++k) {
            total += c[k];
            if (c[k] < best) best = c[k], kb = k;
            // For the right image's own winner (left-right check): right pixel x - d.
            const int xr = x - min_d - k;
            if (c[k] < best_right_cost[xr]) best_right_cost[xr] = c[k], best_right_d[xr] = k;
          }
          int second = std::numeric_limits<int>::max();
          for (int k = 0; k < k_max; ++k)
            if (std::abs(k - kb) > 1 && c[k] < second) second = c[k];
          const double mean = static_cast<double>(total) / k_max;
          if (mean <= 0.0 || (mean - best) / mean < o.min_texture) continue;
          if (second != std::numeric_limits<int>::max() && best > (1.0 - o.uniqueness) * second) continue;
          if (kb == 0 || kb == k_max - 1) continue;  // at the edge of the search range: not a minimum
          best_k[x] = kb;
          if (o.subpixel) {
            const double cm = c[kb - 1], c0 = c[kb], cp = c[kb + 1];
            const double denom = cm - 2.0 * c0 + cp;
            subpixel[x] = denom > 0.0 ? static_cast<float>(0.5 * (cm - cp) / denom) : 0.0f;
          }
        }
        for (int x = 0; x < width; ++x) {
          if (best_k[x] < 0) continue;
          const int xr = x - min_d - best_k[x];
          if (xr < 0 || best_right_d[xr] < 0 || std::abs(best_right_d[xr] - best_k[x]) > o.lr_tolerance) continue;
          out[x] = static_cast<float>(min_d + best_k[x]) + subpixel[x];
        }
        // Slide the window down by one row.
        if (y + 1 < y_end) {
          auto& oldest = ring[(y - r - (y_begin - r)) % (2 * r + 1)];
          for (size_t i = 0; i < cells; ++i) sum[i] -= oldest[i];
          rowAt(y + r + 1);
          boxRow(raw.data(), width, D, r, oldest.data());
          for (size_t i = 0; i < cells; ++i) sum[i] += oldest[i];
        }
      }
    }
  });
  return disparity;
}

}  // namespace triact
