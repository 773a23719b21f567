#include "core/io/pfm.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/io/csv.h"
#include "core/util/error.h"

namespace triact {

void writePfm(const std::string& path, const cv::Mat& image) {
  if (image.type() != CV_32FC1) throw Error("writePfm: expected a CV_32F single-channel image");
  std::string out = "Pf\n" + std::to_string(image.cols) + " " + std::to_string(image.rows) + "\n-1.0\n";
  const size_t header = out.size();
  out.resize(header + image.total() * sizeof(float));
  char* dst = out.data() + header;
  for (int y = image.rows - 1; y >= 0; --y) {
    const float* row = image.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      const float v = std::isnan(row[x]) ? std::numeric_limits<float>::infinity() : row[x];
      std::memcpy(dst, &v, sizeof(float));  // little endian on every supported machine
      dst += sizeof(float);
    }
  }
  writeFileAtomic(path, out);
}

cv::Mat readPfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, "cannot be opened for reading");
  std::string magic;
  int width = 0, height = 0;
  double scale = 0.0;
  in >> magic >> width >> height >> scale;
  if (magic != "Pf") throw fileError(path, "is not a grey PFM image (expected 'Pf', found '" + magic + "')");
  if (!in || width <= 0 || height <= 0 || scale == 0.0) throw fileError(path, "has a malformed PFM header");
  in.get();  // the single whitespace after the scale
  cv::Mat image(height, width, CV_32F);
  std::vector<char> row(static_cast<size_t>(width) * sizeof(float));
  for (int y = height - 1; y >= 0; --y) {
    if (!in.read(row.data(), static_cast<std::streamsize>(row.size())))
      throw fileError(path, "is truncated: expected " + std::to_string(width) + "x" + std::to_string(height) + " floats");
    float* dst = image.ptr<float>(y);
    for (int x = 0; x < width; ++x) {
      uint32_t bits;
      std::memcpy(&bits, row.data() + x * sizeof(float), sizeof(float));
      if (scale > 0) bits = __builtin_bswap32(bits);  // big endian file
      std::memcpy(dst + x, &bits, sizeof(float));
    }
  }
  return image;
}

}  // namespace triact
