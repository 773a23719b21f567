#include "core/tracking/wrist_model.h"

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "core/io/csv.h"
#include "core/util/error.h"

namespace triact {

namespace {

const char* const kForestKeys[3] = {"forest_x", "forest_y", "forest_z"};

cv::Mat asRow(const Eigen::VectorXd& v) {
  cv::Mat row(1, static_cast<int>(v.size()), CV_32F);
  for (int k = 0; k < v.size(); ++k) row.at<float>(0, k) = static_cast<float>(v[k]);
  return row;
}

}  // namespace

Eigen::VectorXd wristFeatures(const WristGrid& grid, const WristState& hand, const std::vector<ScenePoint>& points,
                              double halo_change, const Camera& cam0) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(grid.features());
  const int cells = grid.cells(), occluders = 2 * cells;
  const Eigen::Vector3d palm = cam0.R * hand.palm + cam0.t;
  const Eigen::Vector3d half(0.5 * grid.nx, 0.5 * grid.ny, 0.5 * grid.nz);
  const Eigen::Vector3d cell(grid.lateral_mm, grid.lateral_mm, grid.depth_mm);
  const double front = palm.z() - grid.depth_mm;
  const int coarse = grid.features() - grid.coarse * grid.coarse;
  const double coarse_half = 0.5 * grid.coarse, depth_reach = half.z() * grid.depth_mm;
  for (const auto& p : points) {
    const Eigen::Vector3d q = cam0.R * p.world.cast<double>() + cam0.t;
    if (p.moving) {
      if (!(p.image_change < halo_change) && std::abs(q.z() - palm.z()) < depth_reach) {
        const int cx = static_cast<int>(std::floor((q.x() - palm.x()) / grid.coarse_mm + coarse_half));
        const int cy = static_cast<int>(std::floor((q.y() - palm.y()) / grid.coarse_mm + coarse_half));
        if (cx >= 0 && cy >= 0 && cx < grid.coarse && cy < grid.coarse) f[coarse + cx * grid.coarse + cy] += 1.0;
      }
      const Eigen::Vector3d c = (q - palm).cwiseQuotient(cell) + half;
      const int ix = static_cast<int>(std::floor(c.x())), iy = static_cast<int>(std::floor(c.y())),
                iz = static_cast<int>(std::floor(c.z()));
      if (ix < 0 || iy < 0 || iz < 0 || ix >= grid.nx || iy >= grid.ny || iz >= grid.nz) continue;
      const int k = (ix * grid.ny + iy) * grid.nz + iz;
      f[k] += 1.0;
      if (!(p.image_change < halo_change)) f[cells + k] += 1.0;
    } else if (q.z() > 0.0 && q.z() < front) {
      const double scale = palm.z() / q.z();  // along cam0's ray to the palm's depth
      const int ix = static_cast<int>(std::floor((q.x() * scale - palm.x()) / grid.lateral_mm + half.x()));
      const int iy = static_cast<int>(std::floor((q.y() * scale - palm.y()) / grid.lateral_mm + half.y()));
      if (ix < 0 || iy < 0 || ix >= grid.nx || iy >= grid.ny) continue;
      f[occluders + ix * grid.ny + iy] += 1.0;
    }
  }
  const int state = occluders + grid.nx * grid.ny;
  for (int k = 0; k < state; ++k) f[k] = std::log1p(f[k]);
  f.segment<3>(state) = cam0.R * hand.axis;
  f[state + 3] = std::min(1.0, hand.hidden_steps / 30.0);
  f[state + 4] = hand.shift_residual_mm / 100.0;
  f[state + 5] = 1.0;
  for (int k = coarse; k < f.size(); ++k) f[k] = std::log1p(f[k]);
  return f;
}

WristModel WristModel::fit(const WristGrid& grid, const Eigen::MatrixXd& features, const Eigen::MatrixXd& errors,
                           const WristForestOptions& options) {
  if (features.rows() == 0) throw Error("wrist model: no samples to fit (sequences with ground truth and a hand?)");
  if (features.cols() != grid.features() || errors.cols() != 3 || errors.rows() != features.rows())
    throw Error("wrist model: features and errors do not match the grid");
  if (options.trees < 1 || options.max_depth < 1 || options.min_samples < 1 || options.active_features < 1)
    throw Error("wrist model: trees, depth, samples per split and features per split must be >= 1");
  cv::Mat x, y;
  cv::eigen2cv(features, x);
  x.convertTo(x, CV_32F);
  WristModel m;
  m.grid_ = grid;
  m.samples = static_cast<int>(features.rows());
  for (int axis = 0; axis < 3; ++axis) {
    cv::eigen2cv(Eigen::MatrixXd(errors.col(axis)), y);
    y.convertTo(y, CV_32F);
    auto forest = cv::ml::RTrees::create();
    forest->setMaxDepth(options.max_depth);
    forest->setMinSampleCount(options.min_samples);
    forest->setActiveVarCount(std::min(options.active_features, grid.features()));
    forest->setRegressionAccuracy(0.01f);
    forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.trees, 0.0));
    cv::theRNG().state = 0x5eed + static_cast<uint64_t>(axis);  // the same samples, the same model
    forest->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y));
    m.forests_[static_cast<size_t>(axis)] = forest;
  }
  return m;
}

Eigen::Vector3d WristModel::correction(const Eigen::VectorXd& features) const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  if (!forests_[0] || features.size() != grid_.features()) return c;
  const cv::Mat row = asRow(features);
  for (int axis = 0; axis < 3; ++axis) c[axis] = forests_[static_cast<size_t>(axis)]->predict(row);
  return c;
}

void WristModel::save(const std::string& path) const {
  if (!forests_[0]) throw Error(path + ": cannot save an untrained wrist model");
  auto write = [this](cv::FileStorage& fs) {
    fs << "format"
       << "triact-wrist-model"
       << "version" << kWristModelVersion;
    fs << "grid"
       << "{"
       << "nx" << grid_.nx << "ny" << grid_.ny << "nz" << grid_.nz << "lateral_mm" << grid_.lateral_mm << "depth_mm"
       << grid_.depth_mm << "coarse" << grid_.coarse << "coarse_mm" << grid_.coarse_mm << "}";
    fs << "samples" << samples << "trained_from"
       << "[";
    for (const auto& name : trained_from) fs << name;
    fs << "]";
    for (int axis = 0; axis < 3; ++axis) {
      fs << kForestKeys[axis] << "{";
      forests_[static_cast<size_t>(axis)]->write(fs);
      fs << "}";
    }
  };
  const std::string gz = ".gz";
  if (path.size() <= gz.size() || path.compare(path.size() - gz.size(), gz.size(), gz) != 0) {
    cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    write(fs);
    writeFileAtomic(path, fs.releaseAndGetString());
    return;
  }
  // Compressed (OpenCV gzips a file whose name ends in .gz): written beside it, then renamed.
  const std::string tmp = path + ".tmp.gz";
  try {
    cv::FileStorage fs(tmp, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw fileError(tmp, "cannot be opened for writing");
    write(fs);
    fs.release();
  } catch (const cv::Exception& e) {
    std::filesystem::remove(tmp);
    throw fileError(tmp, std::string("write failed: ") + e.what());
  }
  replaceFileAtomic(tmp, path);
}

WristModel WristModel::load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw fileError(path, "is not a file");
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw fileError(path, "cannot be read as OpenCV YAML");
    if (fs["format"].empty() || fs["format"].string() != "triact-wrist-model")
      throw keyError(path, "format", "expected \"triact-wrist-model\"");
    const int version = fs["version"].empty() ? -1 : static_cast<int>(fs["version"]);
    if (version != kWristModelVersion)
      throw keyError(path, "version",
                     "version " + std::to_string(version) + ", expected " + std::to_string(kWristModelVersion) +
                         "; retrain it with triact train-wrist");
    WristModel m;
    const cv::FileNode g = fs["grid"];
    if (g.empty()) throw keyError(path, "grid", "missing");
    m.grid_.nx = static_cast<int>(g["nx"]);
    m.grid_.ny = static_cast<int>(g["ny"]);
    m.grid_.nz = static_cast<int>(g["nz"]);
    m.grid_.lateral_mm = static_cast<double>(g["lateral_mm"]);
    m.grid_.depth_mm = static_cast<double>(g["depth_mm"]);
    m.grid_.coarse = g["coarse"].empty() ? -1 : static_cast<int>(g["coarse"]);
    m.grid_.coarse_mm = static_cast<double>(g["coarse_mm"]);
    if (m.grid_.nx < 1 || m.grid_.ny < 1 || m.grid_.nz < 1 || m.grid_.cells() > 100000 || !(m.grid_.lateral_mm > 0.0) ||
        !(m.grid_.depth_mm > 0.0) || m.grid_.coarse < 0 || m.grid_.coarse > 100 ||
        (m.grid_.coarse > 0 && !(m.grid_.coarse_mm > 0.0)))
      throw keyError(path, "grid", "expected 1 to 100000 cells of a positive size, and 0 to 100 coarse cells a side");
    m.samples = fs["samples"].empty() ? 0 : static_cast<int>(fs["samples"]);
    for (const auto& name : fs["trained_from"]) m.trained_from.push_back(name.string());
    for (int axis = 0; axis < 3; ++axis) {
      const cv::FileNode node = fs[kForestKeys[axis]];
      if (node.empty()) throw keyError(path, kForestKeys[axis], "missing");
      auto forest = cv::ml::RTrees::create();
      forest->read(node);
      if (!forest->isTrained() || forest->getVarCount() != m.grid_.features())
        throw keyError(path, kForestKeys[axis],
                       "expected a trained random forest over " + std::to_string(m.grid_.features()) + " features");
      m.forests_[static_cast<size_t>(axis)] = forest;
    }
    return m;
  } catch (const cv::Exception& e) {
    throw fileError(path, std::string("not a wrist model: ") + e.what());
  }
}

}  // namespace triact
