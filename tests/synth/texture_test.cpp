#include "core/synth/texture.h"

#include <gtest/gtest.h>

#include <random>

namespace triact::synth {
namespace {

TEST(Texture, ValueNoiseIsBoundedDeterministicAndContinuous) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> U(-100.f, 100.f);
  float lo = 1.f, hi = -1.f;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3f p(U(rng), U(rng), U(rng));
    const float v = valueNoise(p, 9);
    EXPECT_EQ(v, valueNoise(p, 9));
    EXPECT_LE(std::abs(v), 1.0f);
    EXPECT_LT(std::abs(valueNoise(p + Eigen::Vector3f(1e-3f, 0, 0), 9) - v), 0.01f);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_LT(lo, -0.6f);  // it does vary over its range
  EXPECT_GT(hi, 0.6f);
  EXPECT_NE(valueNoise({0.5f, 0.5f, 0.5f}, 1), valueNoise({0.5f, 0.5f, 0.5f}, 2));
}

TEST(Texture, EveryTextureStaysAPhysicalReflectance) {
  for (Texture t : {Texture::kFlat, Texture::kNoise, Texture::kStripes, Texture::kChecker, Texture::kCells}) {
    Material m;
    m.texture = t;
    m.albedo = 0.5f;
    m.amplitude = 0.6f;
    double sum = 0.0, sum2 = 0.0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
      const float r = m.reflectance(Eigen::Vector3f(i * 3.7f, i * 1.3f, i * 0.7f));
      EXPECT_GE(r, 0.02f);
      EXPECT_LE(r, 1.0f);
      sum += r;
      sum2 += r * r;
    }
    const double var = sum2 / n - (sum / n) * (sum / n);
    EXPECT_GT(var, 1e-4) << "texture " << static_cast<int>(t) << " is flat";
  }
}

}  // namespace
}  // namespace triact::synth
