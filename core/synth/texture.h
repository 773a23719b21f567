#pragma once
// Solid (3D) textures: a function of the surface point in the object's own frame, so
// that all three cameras see the same surface pattern and it moves with the object.

#include <Eigen/Core>
#include <cstdint>

namespace triact::synth {

enum class Texture : uint8_t {
  kFlat,     // almost uniform (faint fine grain): low-texture areas
  kNoise,    // fractal value noise
  kStripes,  // wavy stripes (clothing)
  kChecker,  // checker with grain (pegboard, tiles)
  kCells,    // blocks of random brightness with sharp edges (clutter on shelves)
};

struct Material {
  float albedo = 0.5f;     // mean reflectance in [0, 1]
  float amplitude = 0.1f;  // texture amplitude (reflectance)
  Texture texture = Texture::kNoise;
  float scale = 40.0f;     // texture period, mm
  uint32_t seed = 1;
  Eigen::Vector3f stripe_direction = Eigen::Vector3f(0.f, 0.f, 1.f);  // for kStripes, object frame

  // Reflectance at a point given in the object's frame (mm), clamped to [0.02, 1].
  float reflectance(const Eigen::Vector3f& local) const;
};

// Value noise in [-1, 1] on the integer lattice, smooth between lattice points.
float valueNoise(const Eigen::Vector3f& p, uint32_t seed);
// Sum of `octaves` value noises, each of half the amplitude and double the frequency.
float fractalNoise(const Eigen::Vector3f& p, uint32_t seed, int octaves);

}  // namespace triact::synth
