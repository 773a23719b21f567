#include "core/recognition/ldt.h"

#include <gtest/gtest.h>

namespace triact {
namespace {

Trajectory line(int n, const Eigen::Vector3d& start, const Eigen::Vector3d& step) {
  Trajectory t;
  for (int i = 0; i < n; ++i) t.push_back(start + i * step);
  return t;
}

TEST(Ldt, IdenticalTrajectoriesHaveDistanceZero) {
  const Trajectory a = line(8, {0, 0, 2500}, {20, 0, 0});
  EXPECT_EQ(ldtDistance(a, a, 30.0), 0);
  EXPECT_DOUBLE_EQ(ldtSimilarity(a, a, 30.0), 1.0);
}

TEST(Ldt, AShiftBeyondEpsilonMismatchesEveryPointUnlessCentred) {
  const Trajectory a = line(8, {0, 0, 2500}, {20, 0, 0});
  const Trajectory b = line(8, {0, 100, 2500}, {20, 0, 0});  // 100 mm below
  EXPECT_EQ(ldtDistance(a, b, 30.0), 8);
  EXPECT_DOUBLE_EQ(ldtSimilarity(a, b, 30.0), 0.0);
  EXPECT_EQ(ldtDistance(centred(a), centred(b), 30.0), 0);
  // A shift below epsilon matches.
  EXPECT_EQ(ldtDistance(a, line(8, {0, 20, 2500}, {20, 0, 0}), 30.0), 0);
}

TEST(Ldt, OneOutlierCostsOneSubstitution) {
  const Trajectory a = line(8, {0, 0, 2500}, {20, 0, 0});
  Trajectory b = a;
  b[3].y() += 200.0;
  EXPECT_EQ(ldtDistance(a, b, 30.0), 1);
  EXPECT_DOUBLE_EQ(ldtSimilarity(a, b, 30.0), 1.0 - 1.0 / 8.0);
}

TEST(Ldt, DifferentLengthsCostTheInsertions) {
  const Trajectory a = line(8, {0, 0, 2500}, {20, 0, 0});
  const Trajectory b(a.begin() + 1, a.end() - 1);  // two points shorter
  EXPECT_EQ(ldtDistance(a, b, 5.0), 2);
  EXPECT_EQ(ldtDistance(b, a, 5.0), 2);
  EXPECT_DOUBLE_EQ(ldtSimilarity(a, b, 5.0), 1.0 - 2.0 / 8.0);
  EXPECT_EQ(ldtDistance(a, {}, 5.0), 8);
  EXPECT_DOUBLE_EQ(ldtSimilarity({}, {}, 5.0), 1.0);
  // Hand-computed: a 3-point and a 2-point path, one matching pair: 3 - 1 = 2 edits.
  const Trajectory c = {{0, 0, 0}, {100, 0, 0}, {200, 0, 0}};
  const Trajectory d = {{100, 5, 0}, {400, 0, 0}};
  EXPECT_EQ(ldtDistance(c, d, 10.0), 2);
}

}  // namespace
}  // namespace triact
