#include "core/tracking/wrist_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/util/error.h"

namespace triact {
namespace {

namespace fs = std::filesystem;

ScenePoint point(double x, double y, double z, bool moving, float image_change = 5.0f) {
  ScenePoint p;
  p.world = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  p.moving = moving;
  p.image_change = image_change;
  return p;
}

TEST(WristModel, FeaturesCountThePointsPerCellInCam0sAxes) {
  const WristGrid grid;  // 7 x 7 x 3 cells of 35 x 35 x 60 mm, centred on the palm
  WristState hand;
  hand.palm = Eigen::Vector3d(100, 200, 3000);
  hand.axis = Eigen::Vector3d(0, -1, 0);
  hand.hidden_steps = 15;
  hand.shift_residual_mm = 20.0;
  // Three moving points in the palm's own cell (one of them halo), one a cell to cam0's right,
  // one outside the grid; a still point in front of the palm (an occluder, seen along cam0's ray
  // at the palm's depth: at x 50 and 1500 mm it lies on the ray through x 100 at 3000 mm), and
  // one behind it.
  const std::vector<ScenePoint> points = {point(100, 200, 3000, true),      point(110, 190, 3010, true),
                                          point(90, 210, 2990, true, 1.0f), point(140, 200, 3000, true),
                                          point(100, 200, 3500, true),      point(50, 100, 1500, false),
                                          point(100, 200, 3400, false)};
  Camera cam0;
  const Eigen::VectorXd f = wristFeatures(grid, hand, points, 1.4, cam0);
  ASSERT_EQ(f.size(), grid.features());
  const int cells = grid.cells();
  auto cell = [&](int x, int y, int z) { return (x * grid.ny + y) * grid.nz + z; };
  EXPECT_NEAR(f[cell(3, 3, 1)], std::log1p(3.0), 1e-12);
  EXPECT_NEAR(f[cell(4, 3, 1)], std::log1p(1.0), 1e-12);
  EXPECT_NEAR(f.head(cells).sum(), std::log1p(3.0) + std::log1p(1.0), 1e-12);
  EXPECT_NEAR(f[cells + cell(3, 3, 1)], std::log1p(2.0), 1e-12);  // not the halo point
  EXPECT_NEAR(f.segment(cells, cells).sum(), std::log1p(2.0) + std::log1p(1.0), 1e-12);
  const int occluders = 2 * cells;
  EXPECT_NEAR(f[occluders + 3 * grid.ny + 3], std::log1p(1.0), 1e-12);
  EXPECT_NEAR(f.segment(occluders, grid.nx * grid.ny).sum(), std::log1p(1.0), 1e-12);
  const int state = occluders + grid.nx * grid.ny;
  EXPECT_EQ(f.segment<3>(state), hand.axis);
  EXPECT_NEAR(f[state + 3], 0.5, 1e-12);
  EXPECT_NEAR(f[state + 4], 0.2, 1e-12);
  EXPECT_EQ(f[state + 5], 1.0);
  // The coarse grid, 5 x 5 cells of 80 mm (the palm's own cell (2, 2) spans -40 to 40 mm):
  // the two points there that are not halo, the one 40 mm to the right in the next; the one
  // 500 mm behind is beyond the fine grid's depth, and still points do not count.
  const int coarse = state + 6;
  ASSERT_EQ(f.size(), coarse + 25);
  EXPECT_NEAR(f[coarse + 2 * 5 + 2], std::log1p(2.0), 1e-12);
  EXPECT_NEAR(f[coarse + 3 * 5 + 2], std::log1p(1.0), 1e-12);
  EXPECT_NEAR(f.tail(25).sum(), std::log1p(2.0) + std::log1p(1.0), 1e-12);

  // A camera turned 90 degrees about its depth axis: the point to the world's right is in
  // another cell, and the axis is turned with it.
  cam0.R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::VectorXd g = wristFeatures(grid, hand, points, 1.4, cam0);
  ASSERT_NEAR((cam0.R * Eigen::Vector3d(40, 0, 0)).y(), 40.0, 1e-9);  // a cell down in cam0's image
  EXPECT_NEAR(g[cell(3, 4, 1)], std::log1p(1.0), 1e-12);
  EXPECT_NEAR(g[cell(4, 3, 1)], 0.0, 1e-12);
  EXPECT_TRUE(g.segment<3>(state).isApprox(cam0.R * hand.axis));
}

TEST(WristModel, FitLearnsTheErrorFromTheFeaturesAndRoundTripsThroughItsFile) {
  // The error depends on two cells: the forest must tell frames apart by them.
  const WristGrid grid;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  auto error = [&](const Eigen::VectorXd& f) {
    return Eigen::Vector3d(f[10] > 1.0 ? 40.0 : -40.0, f[50] > 1.0 ? -30.0 : 10.0, 8.0);
  };
  const int n = 1500;
  Eigen::MatrixXd x(n, grid.features()), y(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < grid.features(); ++k) x(i, k) = k == grid.cells() + 3 ? 1.0 : u(rng);
    y.row(i) = error(x.row(i).transpose()).transpose();
  }
  WristForestOptions options;
  options.active_features = 80;  // of 374, two of which tell
  WristModel m = WristModel::fit(grid, x, y, options);
  EXPECT_EQ(m.samples, n);
  double off = 0.0;
  Eigen::VectorXd probe(grid.features());
  for (int i = 0; i < 100; ++i) {
    for (int k = 0; k < grid.features(); ++k) probe[k] = k == grid.cells() + 3 ? 1.0 : u(rng);
    off += (m.correction(probe) - error(probe)).norm() / 100.0;
  }
  EXPECT_LT(off, 15.0);                                                        // of errors 41-50 mm long
  EXPECT_EQ(m.correction(Eigen::VectorXd::Zero(5)), Eigen::Vector3d::Zero());  // another grid's features

  const fs::path file = fs::temp_directory_path() / "triact_wrist_model_test.yaml";
  m.trained_from = {"w_1", "w_2"};
  m.save(file.string());
  const WristModel loaded = WristModel::load(file.string());
  EXPECT_TRUE(loaded.correction(probe).isApprox(m.correction(probe), 1e-6));
  EXPECT_EQ(loaded.trained_from, m.trained_from);
  EXPECT_EQ(loaded.samples, n);
  EXPECT_EQ(loaded.grid().features(), grid.features());
  EXPECT_EQ(loaded.grid().coarse, grid.coarse);
  EXPECT_EQ(loaded.grid().coarse_mm, grid.coarse_mm);
  fs::remove(file);

  // Gzipped when the name ends in .gz (the built-in model is), and read back as it was.
  const fs::path gz = fs::temp_directory_path() / "triact_wrist_model_test.yaml.gz";
  m.save(gz.string());
  std::ifstream in(gz, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  EXPECT_EQ(magic[0], 0x1f);
  EXPECT_EQ(magic[1], 0x8b);
  EXPECT_FALSE(fs::exists(gz.string() + ".tmp.gz"));
  const WristModel unzipped = WristModel::load(gz.string());
  EXPECT_TRUE(unzipped.correction(probe).isApprox(m.correction(probe), 1e-6));
  EXPECT_EQ(unzipped.trained_from, m.trained_from);
  fs::remove(gz);

  EXPECT_THROW(WristModel::fit(grid, Eigen::MatrixXd(0, grid.features()), Eigen::MatrixXd(0, 3)), Error);
}

TEST(WristModel, LoadRejectsAnotherFormatOrVersionAndMissingWeightsNamingTheFile) {
  const fs::path file = fs::temp_directory_path() / "triact_wrist_model_bad.yaml";
  auto expectError = [&](const std::string& text, const std::string& expected) {
    std::ofstream(file) << text;
    try {
      WristModel::load(file.string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file.string()), std::string::npos) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
    }
  };
  expectError("%YAML:1.0\nformat: \"triact-model\"\nversion: 1\n", "triact-wrist-model");
  expectError("%YAML:1.0\nformat: \"triact-wrist-model\"\nversion: 2\n", "version");
  expectError("%YAML:1.0\nformat: \"triact-wrist-model\"\nversion: 3\n", "grid");
  expectError(
      "%YAML:1.0\nformat: \"triact-wrist-model\"\nversion: 3\ngrid: {nx: 7, ny: 7, nz: 3, lateral_mm: 35, "
      "depth_mm: 60}\n",
      "grid");  // no coarse grid
  expectError(
      "%YAML:1.0\nformat: \"triact-wrist-model\"\nversion: 3\ngrid: {nx: 7, ny: 7, nz: 3, lateral_mm: 35, "
      "depth_mm: 60, coarse: 5, coarse_mm: 80}\n",
      "forest_x");
  expectError("not yaml: [", "");
  fs::remove(file);
}

}  // namespace
}  // namespace triact
