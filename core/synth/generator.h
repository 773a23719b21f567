#pragma once
// The synthetic trinocular scene generator: what the paper's sensor sees, with ground
// truth (hand points, action labels, cam0 depth), deterministic for a seed. It is the
// default input, the test fixture and the benchmark of every later stage.

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/rig.h"
#include "core/io/groundtruth.h"
#include "core/io/labels.h"
#include "core/io/task.h"
#include "core/synth/motion.h"
#include "core/synth/renderer.h"
#include "core/synth/scene.h"
#include "core/util/progress.h"

namespace triact::synth {

struct SynthOptions {
  unsigned seed = 1;                // drives clutter, motion plan, noise: same seed, same sequence
  int frames = 300;                 // number of frame triples (before dropping)
  int first_frame = 0;              // number of the first frame
  int person = 0;                   // which worker (any integer; see personParams)
  int viewpoint = 0;                // which rig pose (0: frontal at 2.7 m; see viewpointParams)
  double distance_mm = 0.0;         // overrides the viewpoint's distance when > 0
  double yaw_deg = 0.0;             // added to the viewpoint's yaw
  int width = 640;                  // image width, px
  int height = 480;                 // image height, px
  double focal_px = 0.0;            // focal length, px; 0: 800 px per 640 px of image width
  double baseline_mm = 150.0;       // cam0-cam1 and cam0-cam2 baselines
  bool partner_left = false;        // cam1 left of cam0 (in cam0's image) instead of right
  bool partner_above = false;       // cam2 above cam0 instead of below
  double roll_deg = 0.0;            // the rig turned about cam0's optical axis (180: upside down);
                                    // the image content turns clockwise by this angle
  bool write_up = true;             // write the world's up direction into rig.yaml
  double frame_interval_ms = 71.0;  // time between frame triples
  bool ideal_rig = false;           // true: no lens distortion, no mis-alignment, equal gains
  double noise_sigma = 2.5;         // sensor noise, grey levels (the paper's sensor: 2-3)
  double contrast = 1.0;            // scales the image's deviation from mid grey (< 1: harder)
  int interruptions = -1;           // hand leaves the task this often; -1: one per 30 s
  int distractors = 2;              // moving background objects (0-3)
  double drop_rate = 0.0;           // fraction of frames dropped (missing from all cameras)
  bool write_depth = true;          // write depth/cam0

  // Throws triact::Error naming the option when a value is out of range.
  void check() const;
  // How long the worker's motion is planned for: the frames and one interval either side.
  double motionSeconds() const { return (frames + 2) * frame_interval_ms / 1000.0; }
  // The focal length used: focal_px, or its default for the image width.
  double focal() const { return focal_px > 0.0 ? focal_px : 800.0 * width / 640.0; }
};

// One rendered frame triple with its ground truth.
struct FrameTriple {
  int frame = 0;
  double time_ms = 0.0;
  std::array<cv::Mat, 3> images;  // 8-bit grey
  std::array<cv::Mat, 3> depth;   // CV_32F depth z (mm) per camera, 0 = nothing
  std::array<cv::Mat, 3> ids;     // CV_16S object id per pixel (ObjectId), -1 = nothing
  HandGroundTruth hand;           // world coordinates
  std::string label;              // the action at this frame
};

// A planned synthetic sequence: rig, workcell, worker motion, static scene pre-rendered.
class SyntheticSequence {
 public:
  explicit SyntheticSequence(const SynthOptions& options);

  const SynthOptions& options() const { return options_; }
  const Rig& rig() const { return rig_; }
  const Task& task() const { return task_; }
  // Frame numbers that are written (dropped frames left out).
  const std::vector<int>& frames() const { return frames_; }
  // Labels for every frame number from the first to the last (dropped ones included).
  const std::vector<Segment>& labels() const { return labels_; }
  const PersonParams& person() const { return person_; }
  // Pose of the worker at a frame number (scene coordinates).
  BodyPose poseAt(int frame) const;
  // Ground truth of the working hand at a frame number (world coordinates).
  HandGroundTruth handAt(int frame) const;
  // Renders a frame number in all three cameras.
  FrameTriple render(int frame) const;
  // All primitives that move at a frame number, in world coordinates.
  std::vector<Primitive> dynamicPrimitives(int frame) const;
  // The world's up direction (world coordinates, unit).
  Eigen::Vector3d up() const { return R_ * Eigen::Vector3d::UnitZ(); }
  // Scene coordinates -> world (cam0) coordinates.
  Eigen::Vector3d toWorld(const Eigen::Vector3d& scene) const { return R_ * (scene - C_); }

 private:
  double timeSeconds(int frame) const;
  Primitive toWorld(Primitive p) const;

  SynthOptions options_;
  Rig rig_;
  Task task_;
  PersonParams person_;
  Workcell workcell_;
  std::unique_ptr<WorkerMotion> motion_;
  Eigen::Matrix3d R_;  // scene -> cam0 rotation
  Eigen::Vector3d C_;  // cam0 centre in the scene
  Lighting lighting_;
  std::vector<CameraRenderer> renderers_;
  std::vector<RenderBuffers> static_buffers_;
  std::array<double, 3> gain_{1.0, 1.0, 1.0}, offset_{0.0, 0.0, 0.0};
  std::vector<int> frames_;
  std::vector<Segment> labels_;
};

// Generates a sequence into `dir` (created; files of an earlier run there are replaced).
void generateSequence(const std::string& dir, const SynthOptions& options, const Progress& progress = {});

// One sequence of the benchmark set.
struct BenchmarkEntry {
  std::string name;  // track_01 ... train_01 ... test_01 ...
  SynthOptions options;
};

// The paper's protocol: 9 tracking sequences (5 persons, >= 300 frames), 2 training
// sequences by 2 teacher persons, 20 test sequences by 8 persons from different viewpoints.
// `length_scale` shortens every sequence for quick runs (1 = the protocol).
std::vector<BenchmarkEntry> benchmarkSet(double length_scale = 1.0);

// Writes the benchmark set into `dir`, with set.json describing it.
void generateBenchmarkSet(const std::string& dir, double length_scale, const Progress& progress = {});

}  // namespace triact::synth
