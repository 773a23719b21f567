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

// Raw costs of one row, disparity-major: cost[k * width + x] = popcount(left[x] ^ right[x - d])
// with d = min_d + k; `invalid` where x - d leaves the image.
TRIACT_POPCNT_CLONES
void rowCosts(const uint64_t* left, const uint64_t* right, int width, int min_d, int D, uint8_t invalid,
              uint8_t* cost) {
  for (int k = 0; k < D; ++k) {
    uint8_t* c = cost + static_cast<size_t>(k) * width;
    const int first = std::min(width, min_d + k);
    for (int x = 0; x < first; ++x) c[x] = invalid;
    const uint64_t* r = right - (min_d + k);
    for (int x = first; x < width; ++x) c[x] = static_cast<uint8_t>(__builtin_popcountll(left[x] ^ r[x]));
  }
}

}  // namespace

void BlockMatcherOptions::check() const {
  auto fail = [](const std::string& o, const std::string& e) { throw Error("stereo option " + o + ": expected " + e); };
  if (min_disparity < 0) fail("min_disparity", "a non-negative disparity");
  if (num_disparities < 2 || num_disparities > 512) fail("num_disparities", "2 to 512");
  if (census_radius < 1 || census_radius > 3) fail("census_radius", "1 to 3");
  // Window sums of 48-bit costs stay within int16 up to a 15x15 window.
  if (window_radius < 0 || window_radius > 7) fail("window_radius", "0 to 7");
  if (uniqueness < 0.0 || uniqueness >= 1.0) fail("uniqueness", "a fraction in [0, 1)");
  if (min_texture < 0.0 || min_texture >= 1.0) fail("min_texture", "a fraction in [0, 1)");
  if (lr_tolerance < 0.0) fail("lr_tolerance", "a non-negative number of pixels");
}

cv::Mat censusTransform(const cv::Mat& image, int r) {
  CV_Assert(image.type() == CV_8UC1 && r >= 1 && r <= 3);
  cv::Mat padded;
  cv::copyMakeBorder(image, padded, r, r, r, r, cv::BORDER_REPLICATE);
  cv::Mat codes(image.size(), CV_64F);
  const int width = image.cols;
  cv::parallel_for_(cv::Range(0, image.rows), [&, width, r](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      uint64_t* out = reinterpret_cast<uint64_t*>(codes.ptr<double>(y));
      std::fill(out, out + width, 0);
      const uint8_t* centre = padded.ptr<uint8_t>(y + r) + r;
      // One neighbour offset at a time over the whole row (a loop the compiler vectorises),
      // the first neighbour ending up in the highest bit.
      int bit = (2 * r + 1) * (2 * r + 1) - 2;
      for (int dy = -r; dy <= r; ++dy) {
        const uint8_t* row = padded.ptr<uint8_t>(y + r + dy) + r;
        for (int dx = -r; dx <= r; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const uint8_t* n = row + dx;
          for (int x = 0; x < width; ++x) out[x] |= static_cast<uint64_t>(n[x] < centre[x]) << bit;
          --bit;
        }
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
  cv::parallel_for_(cv::Range(0, bands), [&, width, height, D, min_d, r](const cv::Range& range) {
    // Disparity-major buffers ([k][x]): every step below is a loop over x that vectorises
    // (sizes are captured by value so that the compiler knows the loops' lengths).
    const size_t cells = static_cast<size_t>(width) * D;
    const int rows_in_window = 2 * r + 1;
    std::vector<uint8_t> raw(cells * rows_in_window);  // ring of raw cost rows
    std::vector<uint16_t> column(cells);                 // sum over the window's rows
    std::vector<uint16_t> cost(cells);                   // sum over the whole window
    std::vector<int32_t> prefix(width + 1);
    std::vector<uint16_t> best(width), second(width), best_right(width);
    std::vector<int16_t> best_k(width), best_right_k(width);
    std::vector<int32_t> total(width);
    const uint64_t* codes_l = reinterpret_cast<const uint64_t*>(cl.ptr<double>(0));
    const uint64_t* codes_r = reinterpret_cast<const uint64_t*>(cr.ptr<double>(0));
    auto computeRow = [&](int y, int slot) {
      const size_t offset = static_cast<size_t>(std::clamp(y, 0, height - 1)) * width;
      rowCosts(codes_l + offset, codes_r + offset, width, min_d, D, static_cast<uint8_t>(bits),
               raw.data() + cells * slot);
    };
    for (int band = range.start; band < range.end; ++band) {
      const int y_begin = height * band / bands, y_end = height * (band + 1) / bands;
      std::fill(column.begin(), column.end(), 0);
      for (int i = 0; i < rows_in_window; ++i) {
        computeRow(y_begin - r + i, i);
        const uint8_t* src = raw.data() + cells * i;
        for (size_t c = 0; c < cells; ++c) column[c] += src[c];
      }
      for (int y = y_begin; y < y_end; ++y) {
        // Horizontal box sum of the column sums: the window (2r+1)^2 around (x, y).
        for (int k = 0; k < D; ++k) {
          const uint16_t* col = column.data() + static_cast<size_t>(k) * width;
          uint16_t* out = cost.data() + static_cast<size_t>(k) * width;
          prefix[0] = 0;
          for (int x = 0; x < width; ++x) prefix[x + 1] = prefix[x] + col[x];
          // Edges (window cut by the border) apart from the interior, which vectorises.
          const int lo_end = std::min(r, width), hi_begin = std::max(lo_end, width - r - 1);
          for (int x = 0; x < lo_end; ++x)
            out[x] = static_cast<uint16_t>(prefix[std::min(x + r + 1, width)] - prefix[0]);
          const int32_t* ahead = prefix.data() + r + 1;
          const int32_t* behind = prefix.data() - r;
          for (int x = lo_end; x < hi_begin; ++x) out[x] = static_cast<uint16_t>(ahead[x] - behind[x]);
          for (int x = hi_begin; x < width; ++x)
            out[x] = static_cast<uint16_t>(prefix[std::min(x + r + 1, width)] - prefix[std::max(x - r, 0)]);
        }
        // Winner for the left image, cost spread, and winner for the right image (whose
        // pixel xr sees left pixel xr + d).
        std::fill(best.begin(), best.end(), std::numeric_limits<uint16_t>::max());
        std::fill(best_right.begin(), best_right.end(), std::numeric_limits<uint16_t>::max());
        std::fill(best_k.begin(), best_k.end(), 0);
        std::fill(best_right_k.begin(), best_right_k.end(), -1);
        std::fill(total.begin(), total.end(), 0);
        for (int k = 0; k < D; ++k) {
          const uint16_t* c = cost.data() + static_cast<size_t>(k) * width;
          const int16_t kk = static_cast<int16_t>(k);
          // Kept as plain loops of one element type each, so that the compiler vectorises them.
          uint16_t* b = best.data();
          int16_t* bk = best_k.data();
          for (int x = 0; x < width; ++x) {
            bk[x] = c[x] < b[x] ? kk : bk[x];
            b[x] = c[x] < b[x] ? c[x] : b[x];
          }
          int32_t* t = total.data();
          for (int x = 0; x < width; ++x) t[x] += c[x];
          const int shift = min_d + k;
          uint16_t* br = best_right.data();
          int16_t* brk = best_right_k.data();
          const uint16_t* cs = c + shift;
          for (int xr = 0; xr < width - shift; ++xr) {
            brk[xr] = cs[xr] < br[xr] ? kk : brk[xr];
            br[xr] = cs[xr] < br[xr] ? cs[xr] : br[xr];
          }
        }
        std::fill(second.begin(), second.end(), std::numeric_limits<uint16_t>::max());
        for (int k = 0; k < D; ++k) {
          const uint16_t* c = cost.data() + static_cast<size_t>(k) * width;
          const int16_t lo = static_cast<int16_t>(k - 1), hi = static_cast<int16_t>(k + 1);
          const int16_t* bk = best_k.data();
          uint16_t* sc = second.data();
          for (int x = 0; x < width; ++x) {
            // Within +-1 of the winner the cost does not count as a second minimum: the mask
            // (all ones there) turns it into the largest cost.
            const uint16_t inside = static_cast<uint16_t>(-static_cast<int16_t>((bk[x] >= lo) & (bk[x] <= hi)));
            const uint16_t v = c[x] | inside;
            sc[x] = v < sc[x] ? v : sc[x];
          }
        }
        float* out = disparity.ptr<float>(y);
        for (int x = 0; x < width; ++x) {
          const int kb = best_k[x];
          const int k_max = std::min(D, x - min_d + 1);  // disparities whose match is in the image
          if (kb <= 0 || kb >= k_max - 1) continue;      // at the edge of the range: no true minimum
          const double mean = static_cast<double>(total[x]) / D;
          if (mean <= 0.0 || (mean - best[x]) / mean < o.min_texture) continue;
          if (best[x] > (1.0 - o.uniqueness) * second[x]) continue;
          const int xr = x - min_d - kb;
          if (best_right_k[xr] < 0 || std::abs(best_right_k[xr] - kb) > o.lr_tolerance) continue;
          float sub = 0.0f;
          if (o.subpixel) {
            const double cm = cost[static_cast<size_t>(kb - 1) * width + x], c0 = best[x],
                         cp = cost[static_cast<size_t>(kb + 1) * width + x];
            const double denom = cm - 2.0 * c0 + cp;
            sub = denom > 0.0 ? static_cast<float>(0.5 * (cm - cp) / denom) : 0.0f;
          }
          out[x] = static_cast<float>(min_d + kb) + sub;
        }
        // Slide the window down by one row: the oldest row's slot takes the new row.
        if (y + 1 < y_end) {
          const int slot = (y - y_begin) % rows_in_window;
          uint8_t* old = raw.data() + cells * slot;
          for (size_t c = 0; c < cells; ++c) column[c] -= old[c];
          computeRow(y + r + 1, slot);
          for (size_t c = 0; c < cells; ++c) column[c] += old[c];
        }
      }
    }
  });
  return disparity;
}

}  // namespace triact
