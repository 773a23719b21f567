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

TEST(WristModel, FeaturesCountThePointsPerCellInCam0sAxes) {
  const WristGrid grid;  // 7 x 7 x 3 cells of 35 x 35 x 60 mm, centred on the palm
  const Eigen::Vector3d palm(100, 200, 3000), axis(0, -1, 0);
  // Three points in the palm's own cell, one a cell to cam0's right, one outside the grid.
  const std::vector<Eigen::Vector3f> points = {
      {100, 200, 3000}, {110, 190, 3010}, {90, 210, 2990}, {140, 200, 3000}, {100, 200, 3500}};
  const Eigen::VectorXd f = wristFeatures(grid, palm, axis, points, Eigen::Matrix3d::Identity());
  ASSERT_EQ(f.size(), grid.features());
  auto cell = [&](int x, int y, int z) { return f[(x * grid.ny + y) * grid.nz + z]; };
  EXPECT_NEAR(cell(3, 3, 1), std::log1p(3.0), 1e-12);
  EXPECT_NEAR(cell(4, 3, 1), std::log1p(1.0), 1e-12);
  EXPECT_NEAR(f.head(grid.cells()).sum(), std::log1p(3.0) + std::log1p(1.0), 1e-12);
  EXPECT_EQ(f.segment<3>(grid.cells()), axis);
  EXPECT_EQ(f[grid.cells() + 3], 1.0);

  // A camera turned 90 degrees about its depth axis: the point to the world's right is in
  // another cell, and the axis is turned with it.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::VectorXd g = wristFeatures(grid, palm, axis, points, R);
  const Eigen::Vector3d moved = R * Eigen::Vector3d(40, 0, 0);  // (0, 40, 0): a cell down in cam0's image
  ASSERT_NEAR(moved.y(), 40.0, 1e-9);
  EXPECT_NEAR(g[(3 * grid.ny + 4) * grid.nz + 1], std::log1p(1.0), 1e-12);
  EXPECT_NEAR(g[(4 * grid.ny + 3) * grid.nz + 1], 0.0, 1e-12);
  EXPECT_TRUE(g.segment<3>(grid.cells()).isApprox(R * axis));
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
  WristModel m = WristModel::fit(grid, x, y);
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
  fs::remove(file);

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
  expectError("%YAML:1.0\nformat: \"triact-wrist-model\"\nversion: 1\n", "grid");
  expectError(
      "%YAML:1.0\nformat: \"triact-wrist-model\"\nversion: 1\ngrid: {nx: 7, ny: 7, nz: 3, lateral_mm: 35, "
      "depth_mm: 60}\n",
      "forest_x");
  expectError("not yaml: [", "");
  fs::remove(file);
}

}  // namespace
}  // namespace triact
