#pragma once
// [ours] A learned correction of the hand's wrist estimate (the palm plus wrist_offset_mm along
// the hand's axis, see Tracker). The tracker's palm sits on whatever part of the hand its
// points show: the fingers beside a workpiece that hides the palm, the bend of a hand hanging
// from the wrist. How the moving points lie around the palm tells much of where the wrist
// is, more than one rule per case did. So a regression, by random forests (OpenCV ml, one per
// axis of cam0), from the points' occupancy of a grid around the palm, in cam0's axes, and
// the hand's axis, to the error of the estimate (true wrist minus estimate), fitted on
// sequences with ground truth (`triact train-wrist`); the built-in model,
// resources/hand/wrist_model.yaml.gz, on synthetic sequences of persons and viewpoints of their
// own and the benchmark set's two training sequences, none of its tracking or test sequences
// (scripts/train-wrist-model.sh).

#include <Eigen/Core>
#include <array>
#include <opencv2/ml.hpp>
#include <string>
#include <vector>

#include "core/geometry/camera.h"
#include "core/sceneflow/scene_flow.h"

namespace triact {

// 2: the grid of the moving points that are not halo, the occluders' grid, the hand's state.
// 3: a coarse grid around the fine one.
inline constexpr int kWristModelVersion = 3;

// The grids around the palm: nx x ny cells laterally (cam0's x, y), nz in depth, centred on it;
// and a coarse one, coarse x coarse cells of coarse_mm laterally over the fine grid's depth.
// The fine grid reaches 122 mm from the palm; a palm left on the forearm below a hand raised
// to the face, or pointing up at a screw, lies 180-190 mm from the wrist (track_06, track_09),
// and what tells that case is the hand beyond.
struct WristGrid {
  int nx = 7, ny = 7, nz = 3;
  double lateral_mm = 35.0, depth_mm = 60.0;
  int coarse = 5;
  double coarse_mm = 80.0;
  int cells() const { return nx * ny * nz; }
  // The moving points' cells, those of the moving points that are not halo, the occluders'
  // (nx x ny), the axis (3), the hand's hidden steps and mean-shift residual, a constant, and
  // the coarse grid's cells of the moving points that are not halo.
  int features() const { return 2 * cells() + nx * ny + 6 + coarse * coarse; }
};

// What the tracker knows of the hand in a frame.
struct WristState {
  Eigen::Vector3d palm = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // unit, palm towards wrist
  int hidden_steps = 0;                             // steps without moving points under its kernel
  double shift_residual_mm = 0.0;                   // how far its recent mean shifts went from their start
};

// One frame's features, in cam0's axes: log(1 + points) per cell of the moving points, of the
// moving points that are not halo (image_change of at least `halo_change`, see
// TrackerOptions::hand_halo_change), and of the still points in front of the palm by more than
// a depth cell (an occluder: the palm may be hidden behind it), each seen along cam0's ray at
// the palm's depth; the hand's axis; its hidden steps (/30, at most 1) and mean-shift residual
// (/100 mm); 1; log(1 + points) per coarse cell of the moving points that are not halo.
Eigen::VectorXd wristFeatures(const WristGrid& grid, const WristState& hand, const std::vector<ScenePoint>& points,
                              double halo_change, const Camera& cam0);

// Deep trees with small leaves: trained on the 18,897 frames of 66 sequences, depth 10 with 20
// samples to a split fitted the 9 tracking sequences worse (offline, forests on train-wrist's
// --samples: Fig. 5 mean 31.0 mm; depth 14 / 10 samples: 28.8; 16 / 5: 28.1; 18 / 5:
// 27.5-27.8; 20 / 4: 27.6; 24 / 3: 27.1). The built-in model, depth 18 / 5 from the 37,947
// frames of 130 sequences, is 30 MB gzipped (save to a name ending in .gz).
struct WristForestOptions {
  int trees = 40;
  int max_depth = 18;
  int min_samples = 5;        // per split
  int active_features = 100;  // tried per split
};

class WristModel {
 public:
  WristModel() = default;
  // Fits `errors` (true wrist minus estimate, cam0's axes, one row per sample) on `features`
  // (one row per sample). Throws triact::Error without samples.
  static WristModel fit(const WristGrid& grid, const Eigen::MatrixXd& features, const Eigen::MatrixXd& errors,
                        const WristForestOptions& options = {});
  // OpenCV YAML, gzipped when the file's name ends in .gz: format "triact-wrist-model",
  // version, grid, samples, trained_from, and the three forests. load throws triact::Error
  // naming the file when it is malformed or of another version.
  static WristModel load(const std::string& path);
  void save(const std::string& path) const;  // atomically

  const WristGrid& grid() const { return grid_; }
  // The estimate's error in cam0's axes, predicted from a frame's features (zero for features
  // of another grid).
  Eigen::Vector3d correction(const Eigen::VectorXd& features) const;

  std::vector<std::string> trained_from;  // the sequences
  int samples = 0;

 private:
  WristGrid grid_;
  std::array<cv::Ptr<cv::ml::RTrees>, 3> forests_;  // x, y, z of cam0
};

}  // namespace triact
