#include "core/io/sequence_writer.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/io/csv.h"
#include "core/io/parallel.h"
#include "core/io/rig_io.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace fs = std::filesystem;

namespace triact {

namespace {

void writePng(const std::string& path, const cv::Mat& image) {
  // Level 1: the noisy images barely compress further, and writing stays fast.
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 1};
  const std::string tmp = path + ".tmp.png";
  bool ok = false;
  try {
    ok = cv::imwrite(tmp, image, params);
  } catch (const cv::Exception& e) {
    throw fileError(path, "cannot be written: " + std::string(e.err));
  }
  if (!ok) throw fileError(path, "cannot be written");
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw fileError(path, "cannot be written: " + ec.message());
}

}  // namespace

SequenceWriter::SequenceWriter(const std::string& dir, const Rig& rig) : dir_(dir), rig_(rig) {
  // depth/cam0 is created with the first depth map: a sequence without depth has no folder.
  for (const char* sub : {"cam0", "cam1", "cam2"}) createDirectories((fs::path(dir) / sub).string());
  writeRig((fs::path(dir) / "rig.yaml").string(), rig);
}

void SequenceWriter::writeFrame(int frame, const std::array<cv::Mat, 3>& images, const cv::Mat& depth) const {
  const std::string stem = frameFileStem(frame) + ".png";
  std::vector<std::pair<std::string, cv::Mat>> files;
  for (int c = 0; c < 3; ++c) {
    const Camera& cam = rig_.cam(c);
    if (images[c].type() != CV_8UC1 || images[c].cols != cam.width || images[c].rows != cam.height)
      throw Error("SequenceWriter: image of cam" + std::to_string(c) + " must be 8-bit grey of its camera's size");
    files.emplace_back((fs::path(dir_) / ("cam" + std::to_string(c)) / stem).string(), images[c]);
  }
  if (!depth.empty()) {
    if (depth.type() != CV_16UC1) throw Error("SequenceWriter: depth must be 16-bit (mm)");
    const fs::path folder = fs::path(dir_) / "depth" / "cam0";
    createDirectories(folder.string());
    files.emplace_back((folder / stem).string(), depth);
  }
  // PNG encoding is the slow part of writing a frame: the files are encoded in parallel.
  parallelEach(static_cast<int>(files.size()), [&](int i) { writePng(files[i].first, files[i].second); });
}

void SequenceWriter::writeFrameTimes(const std::vector<std::pair<int, double>>& frame_times) const {
  std::string out = "frame,time_ms\n";
  for (const auto& [frame, t] : frame_times) out += std::to_string(frame) + "," + formatNumber(t) + "\n";
  writeFileAtomic((fs::path(dir_) / "frames.csv").string(), out);
}

void SequenceWriter::writeTask(const Task& task) const { triact::writeTask((fs::path(dir_) / "task.yaml").string(), task); }

void SequenceWriter::writeGroundTruth(const GroundTruth& gt) const {
  triact::writeGroundTruth((fs::path(dir_) / "groundtruth.csv").string(), gt);
}

void SequenceWriter::writeLabels(const std::vector<Segment>& segments) const {
  triact::writeLabels((fs::path(dir_) / "labels.csv").string(), segments);
}

}  // namespace triact
