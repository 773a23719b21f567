#include "core/io/rig_io.h"

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "core/io/csv.h"
#include "core/io/yaml.h"
#include "core/util/error.h"

namespace triact {

namespace {

const char* const kCameraNames[kNumCameras] = {"cam0", "cam1", "cam2"};

cv::FileNode requireKey(const cv::FileNode& parent, const std::string& key, const std::string& path,
                        const std::string& full_key) {
  const cv::FileNode node = parent[key];
  if (node.empty() || node.isNone()) throw keyError(path, full_key, "is missing");
  return node;
}

int readPositiveInt(const cv::FileNode& parent, const std::string& key, const std::string& path,
                    const std::string& full_key) {
  const cv::FileNode node = requireKey(parent, key, path, full_key);
  if (!node.isInt() || static_cast<int>(node) <= 0)
    throw keyError(path, full_key, "expected a positive integer");
  return static_cast<int>(node);
}

// Reads an !!opencv-matrix of `rows` x `cols` doubles (its transpose is accepted too for vectors).
cv::Mat readMatrix(const cv::FileNode& parent, const std::string& key, int rows, int cols, const std::string& path,
                   const std::string& full_key) {
  const cv::FileNode node = requireKey(parent, key, path, full_key);
  cv::Mat m;
  try {
    if (!node.isMap() || node["rows"].empty() || node["cols"].empty() || node["data"].empty())
      throw keyError(path, full_key, "expected an !!opencv-matrix with rows, cols, dt and data");
    const cv::FileNode data = node["data"];
    if (node["rows"].isInt() && node["cols"].isInt() && data.isSeq() &&
        data.size() != static_cast<size_t>(static_cast<int>(node["rows"]) * static_cast<int>(node["cols"])))
      throw keyError(path, full_key,
                     "expected " + std::to_string(static_cast<int>(node["rows"]) * static_cast<int>(node["cols"])) +
                         " values in data (rows x cols), found " + std::to_string(data.size()));
    node >> m;
  } catch (const cv::Exception& e) {
    throw keyError(path, full_key, "is not a valid !!opencv-matrix (" + std::string(e.err) + ")");
  }
  if (m.empty() || m.channels() != 1)
    throw keyError(path, full_key, "is not a valid !!opencv-matrix");
  const bool vector_like = rows == 1 || cols == 1;
  const bool size_ok = (m.rows == rows && m.cols == cols) || (vector_like && m.rows == cols && m.cols == rows);
  if (!size_ok)
    throw keyError(path, full_key,
                   "expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix, found " +
                       std::to_string(m.rows) + "x" + std::to_string(m.cols));
  m.convertTo(m, CV_64F);
  for (int i = 0; i < m.rows * m.cols; ++i)
    if (!std::isfinite(m.at<double>(i))) throw keyError(path, full_key, "contains a value that is not finite");
  return m.reshape(1, rows);
}

}  // namespace

void checkRig(const Rig& rig, const std::string& source) {
  if (!(rig.frame_interval_ms > 0.0) || !std::isfinite(rig.frame_interval_ms))
    throw keyError(source, "frame_interval_ms", "expected a positive number of milliseconds");
  for (int c = 0; c < kNumCameras; ++c) {
    const Camera& cam = rig.cameras[c];
    const std::string name = kCameraNames[c];
    if (cam.width <= 0 || cam.height <= 0)
      throw keyError(source, name + ".image_width", "image size must be positive");
    if (!(cam.K(0, 0) > 0.0) || !(cam.K(1, 1) > 0.0))
      throw keyError(source, name + ".K", "focal lengths K[0][0] and K[1][1] must be positive");
    if (cam.K(1, 0) != 0.0 || cam.K(2, 0) != 0.0 || cam.K(2, 1) != 0.0 || cam.K(2, 2) != 1.0)
      throw keyError(source, name + ".K", "expected an upper-triangular intrinsic matrix with K[2] = [0, 0, 1]");
    const double orth = (cam.R.transpose() * cam.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (!(orth <= 1e-6))
      throw keyError(source, name + ".R",
                     "is not orthonormal (max |R^T R - I| = " + formatNumber(orth) + ", allowed 1e-6)");
    if (cam.R.determinant() < 0.0) throw keyError(source, name + ".R", "is a reflection (det R = -1), not a rotation");
    if (c > 0 && !(rig.baseline(0, c) > 1e-6))
      throw keyError(source, name + ".t", "puts " + name + " at cam0's optical centre (no baseline for stereo)");
  }
  if (rig.up && (!rig.up->allFinite() || !(rig.up->norm() > 0.0)))
    throw keyError(source, "up", "expected a non-zero finite 3-vector (the world's up direction)");
}

Rig readRig(const std::string& path) {
  if (!std::filesystem::exists(path)) throw fileError(path, "is missing (every sequence needs rig.yaml)");
  cv::FileStorage fs = openYaml(path);
  const cv::FileNode root = fs.root();
  Rig rig;
  const cv::FileNode interval = requireKey(root, "frame_interval_ms", path, "frame_interval_ms");
  if (!interval.isReal() && !interval.isInt())
    throw keyError(path, "frame_interval_ms", "expected a number of milliseconds");
  rig.frame_interval_ms = static_cast<double>(interval);
  for (int c = 0; c < kNumCameras; ++c) {
    const std::string name = kCameraNames[c];
    const cv::FileNode node = requireKey(root, name, path, name);
    if (!node.isMap()) throw keyError(path, name, "expected a map with image_width, image_height, K, dist, R, t");
    Camera& cam = rig.cameras[c];
    cam.width = readPositiveInt(node, "image_width", path, name + ".image_width");
    cam.height = readPositiveInt(node, "image_height", path, name + ".image_height");
    cv::cv2eigen(readMatrix(node, "K", 3, 3, path, name + ".K"), cam.K);
    cv::Mat dist = readMatrix(node, "dist", 1, 5, path, name + ".dist");
    for (int i = 0; i < 5; ++i) cam.dist[i] = dist.at<double>(i);
    cv::cv2eigen(readMatrix(node, "R", 3, 3, path, name + ".R"), cam.R);
    cv::Mat t = readMatrix(node, "t", 3, 1, path, name + ".t");
    for (int i = 0; i < 3; ++i) cam.t[i] = t.at<double>(i);
  }
  if (!root["up"].empty() && !root["up"].isNone()) {
    const cv::Mat up = readMatrix(root, "up", 3, 1, path, "up");
    const Eigen::Vector3d u(up.at<double>(0), up.at<double>(1), up.at<double>(2));
    if (!(u.norm() > 0.0)) throw keyError(path, "up", "expected a non-zero finite 3-vector (the world's up direction)");
    rig.up = u.normalized();
  }
  checkRig(rig, path);
  return rig;
}

void writeRig(const std::string& path, const Rig& rig) {
  checkRig(rig, path);
  const std::string tmp = path + ".tmp.yaml";
  {
    cv::FileStorage fs(tmp, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw fileError(path, "cannot be opened for writing");
    fs << "frame_interval_ms" << rig.frame_interval_ms;
    for (int c = 0; c < kNumCameras; ++c) {
      const Camera& cam = rig.cameras[c];
      cv::Mat K, R, dist(1, 5, CV_64F), t(3, 1, CV_64F);
      cv::eigen2cv(cam.K, K);
      cv::eigen2cv(cam.R, R);
      for (int i = 0; i < 5; ++i) dist.at<double>(i) = cam.dist[i];
      for (int i = 0; i < 3; ++i) t.at<double>(i) = cam.t[i];
      fs << kCameraNames[c] << "{";
      fs << "image_width" << cam.width << "image_height" << cam.height;
      fs << "K" << K << "dist" << dist << "R" << R << "t" << t;
      fs << "}";
    }
    if (rig.up) {
      cv::Mat up(3, 1, CV_64F);
      for (int i = 0; i < 3; ++i) up.at<double>(i) = (*rig.up)[i];
      fs << "up" << up;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw fileError(path, "cannot be replaced: " + ec.message());
}

}  // namespace triact
