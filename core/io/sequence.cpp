#include "core/io/sequence.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "core/io/csv.h"
#include "core/io/parallel.h"
#include "core/io/rig_io.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace fs = std::filesystem;

namespace triact {

namespace {

const char* const kCameraFolders[kNumCameras] = {"cam0", "cam1", "cam2"};

std::string joinPath(const std::string& dir, const std::string& name) { return (fs::path(dir) / name).string(); }

std::string describeFrames(const std::vector<int>& frames, size_t limit = 5) {
  std::string s;
  for (size_t i = 0; i < frames.size() && i < limit; ++i) s += (i ? ", " : "") + frameFileStem(frames[i]);
  if (frames.size() > limit) s += " and " + std::to_string(frames.size() - limit) + " more";
  return s;
}

}  // namespace

std::vector<int> listFrameFiles(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw fileError(folder, "is missing (expected a folder of NNNNNN.png images)");
  std::vector<int> frames;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext != ".png") continue;
    const std::string stem = entry.path().stem().string();
    const bool six_digits =
        stem.size() == 6 && std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!six_digits || entry.path().extension() != ".png")
      throw fileError(entry.path().string(), "is not named as a frame (expected a 6-digit frame number, NNNNNN.png)");
    frames.push_back(std::stoi(stem));
  }
  if (ec) throw fileError(folder, "cannot be listed: " + ec.message());
  std::sort(frames.begin(), frames.end());
  return frames;
}

namespace {

// The image file as stored (any depth and channels); throws naming the file.
cv::Mat readImageFile(const std::string& path) {
  if (!fs::exists(path)) throw fileError(path, "is missing");
  cv::Mat raw;
  try {
    raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw fileError(path, "cannot be decoded as PNG: " + std::string(e.err));
  }
  if (raw.empty()) throw fileError(path, "cannot be decoded as PNG (unreadable or corrupt)");
  return raw;
}

}  // namespace

cv::Mat readGreyImage(const std::string& path, int width, int height) {
  const cv::Mat raw = readImageFile(path);
  if (raw.depth() != CV_8U)
    throw fileError(path, "expected an 8-bit image, found " + std::to_string(raw.elemSize1() * 8) + "-bit");
  cv::Mat grey;
  if (raw.channels() == 1) grey = raw;
  else if (raw.channels() == 3) cv::cvtColor(raw, grey, cv::COLOR_BGR2GRAY);
  else if (raw.channels() == 4) cv::cvtColor(raw, grey, cv::COLOR_BGRA2GRAY);
  else throw fileError(path, "has " + std::to_string(raw.channels()) + " channels; expected grey or colour");
  if (width > 0 && (grey.cols != width || grey.rows != height))
    throw fileError(path, "is " + std::to_string(grey.cols) + "x" + std::to_string(grey.rows) +
                              "; rig.yaml gives its camera " + std::to_string(width) + "x" + std::to_string(height));
  return grey;
}

cv::Mat readDepthImage(const std::string& path, int width, int height) {
  const cv::Mat raw = readImageFile(path);
  if (raw.type() != CV_16UC1) throw fileError(path, "expected a 16-bit single-channel depth map in mm");
  if (width > 0 && (raw.cols != width || raw.rows != height))
    throw fileError(path, "is " + std::to_string(raw.cols) + "x" + std::to_string(raw.rows) +
                              "; cam0 is " + std::to_string(width) + "x" + std::to_string(height));
  return raw;
}

std::string Sequence::name() const {
  fs::path p(dir_);
  if (p.filename().empty()) p = p.parent_path();
  const std::string name = p.filename().string();
  return name.empty() ? dir_ : name;
}

std::shared_ptr<Sequence> Sequence::open(const std::string& dir, const SequenceOpenOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw fileError(dir, "is not a sequence folder (no such directory)");
  std::shared_ptr<Sequence> seq(new Sequence());
  seq->dir_ = dir;
  seq->cache_capacity_ = std::max<size_t>(options.cache_images, 1);
  seq->rig_ = readRig(joinPath(dir, "rig.yaml"));

  // The three cameras must hold the same frames; a frame missing from all is dropped.
  std::vector<int> per_camera[kNumCameras];
  for (int c = 0; c < kNumCameras; ++c) per_camera[c] = listFrameFiles(joinPath(dir, kCameraFolders[c]));
  if (per_camera[0].empty()) throw fileError(joinPath(dir, "cam0"), "holds no frames (NNNNNN.png)");
  for (int c = 1; c < kNumCameras; ++c) {
    std::vector<int> only0, onlyc;
    std::set_difference(per_camera[0].begin(), per_camera[0].end(), per_camera[c].begin(), per_camera[c].end(),
                        std::back_inserter(only0));
    std::set_difference(per_camera[c].begin(), per_camera[c].end(), per_camera[0].begin(), per_camera[0].end(),
                        std::back_inserter(onlyc));
    if (!only0.empty())
      throw fileError(joinPath(dir, kCameraFolders[c]), "lacks frame " + describeFrames(only0) + " that cam0 has");
    if (!onlyc.empty())
      throw fileError(joinPath(dir, kCameraFolders[c]), "has frame " + describeFrames(onlyc) + " that cam0 lacks");
  }
  seq->frames_ = per_camera[0];

  const std::string frames_csv = joinPath(dir, "frames.csv");
  if (fs::exists(frames_csv)) {
    int last_frame = -1;
    double last_time = 0.0;
    readCsv(frames_csv, {"frame", "time_ms"}, [&](int line, const std::vector<std::string>& f) {
      const auto frame = parseInt(f[0]);
      const auto time = parseDouble(f[1]);
      if (!frame || *frame < 0) throw lineError(frames_csv, line, "frame '" + f[0] + "' is not a non-negative integer");
      if (!time || !std::isfinite(*time)) throw lineError(frames_csv, line, "time_ms '" + f[1] + "' is not a number");
      if (last_frame >= 0 && *frame <= last_frame)
        throw lineError(frames_csv, line, "frame " + f[0] + " is not after the frame of the line before");
      if (last_frame >= 0 && *time <= last_time)
        throw lineError(frames_csv, line, "time_ms " + f[1] + " is not after the time of the line before");
      last_frame = static_cast<int>(*frame);
      last_time = *time;
      seq->times_[last_frame] = last_time;
    });
    std::vector<int> missing;
    for (int f : seq->frames_)
      if (!seq->times_.count(f)) missing.push_back(f);
    if (!missing.empty()) throw fileError(frames_csv, "has no row for frame " + describeFrames(missing));
  }

  const std::string task_yaml = joinPath(dir, "task.yaml");
  if (fs::exists(task_yaml)) {
    seq->task_ = readTask(task_yaml);
    seq->has_task_ = true;
  } else {
    seq->task_ = Task::defaultTask();
    seq->warnings_.push_back(task_yaml + " is missing: using the generator's default task");
  }

  const std::string gt_csv = joinPath(dir, "groundtruth.csv");
  if (fs::exists(gt_csv)) {
    seq->ground_truth_ = readGroundTruth(gt_csv);
    seq->has_ground_truth_ = true;
  }
  const std::string labels_csv = joinPath(dir, "labels.csv");
  if (fs::exists(labels_csv)) {
    seq->labels_ = readLabels(labels_csv, seq->task_);
    seq->has_labels_ = true;
  }

  const std::string depth_dir = joinPath(joinPath(dir, "depth"), "cam0");
  if (fs::is_directory(depth_dir)) {
    seq->depth_frames_ = listFrameFiles(depth_dir);
    std::vector<int> extra;
    std::set_difference(seq->depth_frames_.begin(), seq->depth_frames_.end(), seq->frames_.begin(),
                        seq->frames_.end(), std::back_inserter(extra));
    if (!extra.empty()) throw fileError(depth_dir, "has frame " + describeFrames(extra) + " that cam0 lacks");
  }
  return seq;
}

int Sequence::indexOf(int frame) const {
  auto it = std::lower_bound(frames_.begin(), frames_.end(), frame);
  return (it != frames_.end() && *it == frame) ? static_cast<int>(it - frames_.begin()) : -1;
}

double Sequence::timeMs(int frame) const {
  auto it = times_.find(frame);
  return it != times_.end() ? it->second : frame * rig_.frame_interval_ms;
}

bool Sequence::hasDepth(int frame) const {
  return std::binary_search(depth_frames_.begin(), depth_frames_.end(), frame);
}

std::string Sequence::imagePath(int camera, int frame) const {
  return joinPath(joinPath(dir_, kCameraFolders[camera]), frameFileStem(frame) + ".png");
}

std::string Sequence::depthPath(int frame) const {
  return joinPath(joinPath(joinPath(dir_, "depth"), "cam0"), frameFileStem(frame) + ".png");
}

cv::Mat Sequence::cached(const std::string& key, const std::function<cv::Mat()>& load) const {
  {
    std::lock_guard<std::mutex> lock(cache_mutex_);
    auto it = cache_index_.find(key);
    if (it != cache_index_.end()) {
      cache_lru_.splice(cache_lru_.begin(), cache_lru_, it->second);
      return it->second->second;
    }
  }
  cv::Mat m = load();  // decoded outside the lock so that threads load in parallel
  std::lock_guard<std::mutex> lock(cache_mutex_);
  if (!cache_index_.count(key)) {
    cache_lru_.emplace_front(key, m);
    cache_index_[key] = cache_lru_.begin();
    while (cache_lru_.size() > cache_capacity_) {
      cache_index_.erase(cache_lru_.back().first);
      cache_lru_.pop_back();
    }
  }
  return m;
}

cv::Mat Sequence::image(int camera, int frame) const {
  if (camera < 0 || camera >= kNumCameras) throw Error("camera index " + std::to_string(camera) + " is not 0, 1 or 2");
  if (indexOf(frame) < 0) throw Error(dir_ + ": has no frame " + frameFileStem(frame));
  const Camera& cam = rig_.cam(camera);
  const std::string path = imagePath(camera, frame);
  return cached(path, [&] { return readGreyImage(path, cam.width, cam.height); });
}

std::array<cv::Mat, kNumCameras> Sequence::images(int frame) const {
  std::array<cv::Mat, kNumCameras> out;
  parallelEach(kNumCameras, [&](int c) { out[c] = image(c, frame); });
  return out;
}

cv::Mat Sequence::depth(int frame) const {
  if (!hasDepth(frame)) return {};
  const std::string path = depthPath(frame);
  return cached(path, [&] { return readDepthImage(path, rig_.cam(0).width, rig_.cam(0).height); });
}

std::vector<std::string> Sequence::checkImages(const Progress& progress) const {
  std::vector<std::string> problems;
  const size_t total = frames_.size();
  for (size_t i = 0; i < total; ++i) {
    if (progress.stopRequested()) {
      problems.push_back("stopped before every image was checked");
      break;
    }
    const int frame = frames_[i];
    for (int c = 0; c < kNumCameras; ++c) {
      try {
        readGreyImage(imagePath(c, frame), rig_.cam(c).width, rig_.cam(c).height);
      } catch (const Error& e) {
        problems.push_back(e.what());
      }
    }
    if (hasDepth(frame)) {
      try {
        readDepthImage(depthPath(frame), rig_.cam(0).width, rig_.cam(0).height);
      } catch (const Error& e) {
        problems.push_back(e.what());
      }
    }
    progress.report(i + 1, total, "checking images");
  }
  return problems;
}

}  // namespace triact
